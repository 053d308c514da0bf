<?xml version="1.0"?>
<!-- Manual to automatic control of a first-order plant 1/(s + 1), with conditional
     subsystems (diagrams/README.md, "Conditional subsystems"):
     - until t_auto the enabled subsystem `manual` drives the plant with u_manual;
     - from t_auto the enabled subsystem `pi` (a PI controller, its integrator reset
       at each enable) takes over; each controller's output is reset to 0 while it
       is disabled, so u is the sum of both;
     - the triggered subsystem `display` samples the plant output at the rising
       edges of a 2 Hz clock and holds it, as a slow display would.
     Before t_auto: y = u_manual (1 - e^-t). -->
<diagram name="controller_switching" version="1">
  <parameters>
    <param name="r" value="1" unit="-" doc="set point"/>
    <param name="t_auto" value="3" unit="s" doc="switch from manual to automatic"/>
    <param name="u_manual" value="0.5" unit="-" doc="manual controller output"/>
    <param name="Kp" value="4" unit="-" doc="PI proportional gain"/>
    <param name="Ki" value="3" unit="1/s" doc="PI integral gain"/>
  </parameters>

  <define name="Manual" doc="a fixed controller output">
    <parameters><param name="u0" value="0" unit="-"/></parameters>
    <block type="Constant" name="c" value="u0"/>
    <outport name="u" from="c"/>
  </define>

  <define name="PI" doc="u = Kp e + Ki integral of e">
    <parameters>
      <param name="Kp" value="1" unit="-"/>
      <param name="Ki" value="1" unit="1/s"/>
    </parameters>
    <inport name="e"/>
    <block type="Gain" name="p" K="Kp"/>
    <block type="Gain" name="ki" K="Ki"/>
    <block type="Integrator" name="i"/>
    <block type="Sum" name="u" signs="++"/>
    <connect from="e" to="p, ki"/>
    <connect from="ki" to="i"/>
    <connect from="p" to="u.in1"/>
    <connect from="i" to="u.in2"/>
    <outport name="u" from="u"/>
  </define>

  <define name="Hold" doc="y = u, sampled where the subsystem runs">
    <inport name="u"/>
    <block type="Gain" name="g" K="1"/>
    <connect from="u" to="g"/>
    <outport name="y" from="g"/>
  </define>

  <block type="Step" name="automatic" time="t_auto" initial="-1" final="1"/>
  <block type="Gain" name="manual_on" K="-1"/>
  <subsystem type="Manual" name="manual" u0="u_manual" enable="manual_on" outputs="reset"/>
  <subsystem type="PI" name="pi" Kp="Kp" Ki="Ki" enable="automatic" states="reset" outputs="reset"/>

  <block type="Constant" name="ref" value="r"/>
  <block type="Sum" name="err" signs="+-"/>
  <block type="Sum" name="u" signs="++"/>
  <block type="TransferFunction" name="plant" num="1" den="1, 1"/>
  <block type="Pulse" name="clock" period="0.5" duty="0.5"/>
  <subsystem type="Hold" name="display" trigger="clock"/>

  <connect from="automatic" to="manual_on"/>
  <connect from="ref" to="err.in1"/>
  <connect from="plant" to="err.in2, display.u"/>
  <connect from="err" to="pi.e"/>
  <connect from="manual.u" to="u.in1"/>
  <connect from="pi.u" to="u.in2"/>
  <connect from="u" to="plant"/>

  <log signal="u" as="u"/>
  <log signal="plant" as="y"/>
  <log signal="display.y" as="y_display"/>

  <simulation t_end="8" solver="cvode-bdf" rtol="1e-8" output_interval="1e-2"/>
</diagram>
