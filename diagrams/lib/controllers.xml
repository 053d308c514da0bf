<?xml version="1.0"?>
<!-- The two position controllers of MODEL.md 1.6 (paper eq. 18-19, Table 1).
     Both act on e = x_ref - x with the parallel PID (filtered derivative N,
     back-calculation anti-windup Kb, output clamped to +-umax). -->
<library name="controllers">
  <!-- Classical loop: the PID output goes straight to the valve. -->
  <define name="PidPositionController" doc="u = clamp(Kp e + I + D, -umax, umax)">
    <parameters>
      <param name="Kp" value="126.82" unit="V/m" doc="proportional gain (Table 1)"/>
      <param name="Ki" value="99.24" unit="V/(m s)" doc="integral gain (Table 1)"/>
      <param name="Kd" value="16.98" unit="V s/m" doc="derivative gain (Table 1)"/>
      <param name="N" value="100" unit="rad/s" doc="derivative filter bandwidth"/>
      <param name="Kb" value="1" unit="1/s" doc="back-calculation anti-windup gain"/>
      <param name="umax" value="10" unit="V" doc="output limit"/>
    </parameters>
    <inport name="ref" unit="m"/>
    <inport name="x" unit="m"/>
    <block type="Sum" name="error" signs="+-"/>
    <block type="PID" name="pid" Kp="Kp" Ki="Ki" Kd="Kd" N="N" Kb="Kb" umin="-umax" umax="umax"
           anti_windup="back-calculation"/>
    <connect from="ref" to="error.in1"/>
    <connect from="x" to="error.in2"/>
    <connect from="error" to="pid.e"/>
    <outport name="u" from="pid.u" unit="V"/>
    <outport name="e" from="error" unit="m"/>
  </define>

  <!-- Cascade: a P velocity loop inside the PID position loop,
       u = clamp(u_pid + Kv*(dx_ref/dt - v), -umax, umax), i.e. the inner loop's set
       point is dx_ref/dt + u_pid/Kv (MODEL.md 1.6). -->
  <define name="CascadeController" doc="PID position loop around a P velocity loop">
    <parameters>
      <param name="Kp" value="126.82" unit="V/m" doc="position PID proportional gain (Table 1)"/>
      <param name="Ki" value="99.24" unit="V/(m s)" doc="position PID integral gain (Table 1)"/>
      <param name="Kd" value="16.98" unit="V s/m" doc="position PID derivative gain (Table 1)"/>
      <param name="Kv" value="10" unit="V s/m" doc="velocity P gain (Table 1)"/>
      <param name="N" value="100" unit="rad/s" doc="derivative filter bandwidth"/>
      <param name="Kb" value="1" unit="1/s" doc="back-calculation anti-windup gain"/>
      <param name="umax" value="10" unit="V" doc="output limit"/>
    </parameters>
    <inport name="ref" unit="m"/>
    <inport name="dref" unit="m/s"/>
    <inport name="x" unit="m"/>
    <inport name="v" unit="m/s"/>
    <subsystem type="PidPositionController" name="position" Kp="Kp" Ki="Ki" Kd="Kd" N="N" Kb="Kb" umax="umax"/>
    <block type="Sum" name="velocity_error" signs="+-"/>
    <block type="P" name="velocity" Kp="Kv"/>
    <block type="Sum" name="total" signs="++"/>
    <block type="Saturation" name="limit" lower="-umax" upper="umax"/>
    <connect from="ref" to="position.ref"/>
    <connect from="x" to="position.x"/>
    <connect from="dref" to="velocity_error.in1"/>
    <connect from="v" to="velocity_error.in2"/>
    <connect from="velocity_error" to="velocity.u"/>
    <connect from="position.u" to="total.in1"/>
    <connect from="velocity" to="total.in2"/>
    <connect from="total" to="limit"/>
    <outport name="u" from="limit" unit="V"/>
    <outport name="e" from="position.e" unit="m"/>
  </define>
</library>
