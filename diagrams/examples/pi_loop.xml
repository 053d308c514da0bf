<?xml version="1.0"?>
<!-- A PI controller on the plant K/(tau s + 1) of lib/first_order.xml. With
     Kp/Ki = tau the controller's zero cancels the plant's pole, so the closed loop
     is first order with bandwidth wc: x = 1 - exp(-wc (t - 0.5)) after the step. -->
<diagram name="pi_loop" version="1">
  <parameters>
    <param name="K" value="2" unit="-" doc="plant gain"/>
    <param name="tau" value="0.5" unit="s" doc="plant time constant"/>
    <param name="wc" value="4" unit="rad/s" doc="closed-loop bandwidth"/>
    <param name="Ki" value="wc/K" unit="1/s"/>
    <param name="Kp" value="tau*Ki" unit="-"/>
  </parameters>
  <include file="lib/first_order.xml"/>

  <block type="Step" name="ref" time="0.5" final="1"/>
  <block type="Sum" name="err" signs="+-"/>
  <block type="PID" name="pi" Kp="Kp" Ki="Ki" Kd="0"/>
  <subsystem type="FirstOrderPlant" name="plant" K="K" tau="tau"/>

  <connect from="ref" to="err.in1"/>
  <connect from="plant.y" to="err.in2"/>
  <connect from="err" to="pi.e"/>
  <connect from="pi.u" to="plant.u"/>

  <log signal="ref" as="x_ref"/>
  <log signal="plant" as="x"/>
  <log signal="pi.u" as="u"/>

  <simulation t_end="3" output_interval="1e-2"/>
</diagram>
