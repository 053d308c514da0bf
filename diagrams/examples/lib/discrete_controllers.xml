<?xml version="1.0"?>
<!-- The cascade controller of diagrams/lib/controllers.xml as a real-time
     implementation runs it: x and v are sampled every Ts (ADCs: ZeroOrderHold), the
     position PID and the velocity P loop are computed at the sample hits only
     (DiscretePID: forward-Euler integral, backward-Euler filtered derivative), and the
     valve voltage is held between hits (the DAC: a discrete output holds by itself).
     Every block after the samplers runs at Ts: the compiler checks that no continuous
     signal reaches the discrete PID without a sampler. -->
<library name="discrete_controllers">
  <define name="DiscreteCascadeController" doc="cascade controller sampled at Ts (MODEL.md 1.6, discretised)">
    <parameters>
      <param name="Kp" value="126.82" unit="V/m" doc="position PID proportional gain (Table 1)"/>
      <param name="Ki" value="99.24" unit="V/(m s)" doc="position PID integral gain (Table 1)"/>
      <param name="Kd" value="16.98" unit="V s/m" doc="position PID derivative gain (Table 1)"/>
      <param name="Kv" value="10" unit="V s/m" doc="velocity P gain (Table 1)"/>
      <param name="N" value="100" unit="rad/s" doc="derivative filter bandwidth"/>
      <param name="Kb" value="1" unit="1/s" doc="back-calculation anti-windup gain"/>
      <param name="umax" value="10" unit="V" doc="output limit"/>
      <param name="Ts" value="1e-3" unit="s" doc="sample time of the controller"/>
    </parameters>
    <inport name="ref" unit="m"/>
    <inport name="dref" unit="m/s"/>
    <inport name="x" unit="m"/>
    <inport name="v" unit="m/s"/>
    <block type="ZeroOrderHold" name="sample_ref" Ts="Ts"/>
    <block type="ZeroOrderHold" name="sample_dref" Ts="Ts"/>
    <block type="ZeroOrderHold" name="sample_x" Ts="Ts"/>
    <block type="ZeroOrderHold" name="sample_v" Ts="Ts"/>
    <block type="Sum" name="error" signs="+-"/>
    <block type="DiscretePID" name="pid" Kp="Kp" Ki="Ki" Kd="Kd" N="N" Kb="Kb" umin="-umax" umax="umax"
           anti_windup="back-calculation" derivative="backward-euler" Ts="Ts"/>
    <block type="Sum" name="velocity_error" signs="+-"/>
    <block type="P" name="velocity" Kp="Kv"/>
    <block type="Sum" name="total" signs="++"/>
    <block type="Saturation" name="limit" lower="-umax" upper="umax"/>
    <connect from="ref" to="sample_ref"/>
    <connect from="dref" to="sample_dref"/>
    <connect from="x" to="sample_x"/>
    <connect from="v" to="sample_v"/>
    <connect from="sample_ref" to="error.in1"/>
    <connect from="sample_x" to="error.in2"/>
    <connect from="error" to="pid.e"/>
    <connect from="sample_dref" to="velocity_error.in1"/>
    <connect from="sample_v" to="velocity_error.in2"/>
    <connect from="velocity_error" to="velocity.u"/>
    <connect from="pid.u" to="total.in1"/>
    <connect from="velocity" to="total.in2"/>
    <connect from="total" to="limit"/>
    <outport name="u" from="limit" unit="V"/>
    <outport name="e" from="error" unit="m"/>
  </define>
</library>
