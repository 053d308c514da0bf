<?xml version="1.0"?>
<!-- MODEL.md E2, cascade loop: P velocity loop inside the PID position loop, step x_ref = 0.35 m from t = 0, 10 s. -->
<diagram name="closed_loop_cascade" version="1">
  <parameters>
    <param name="ML" value="2.5" unit="kg" doc="load mass (2.5, 5 or 8 in the paper)"/>
    <param name="Kp" value="126.82" unit="V/m" doc="position PID proportional gain (Table 1)"/>
    <param name="Ki" value="99.24" unit="V/(m s)" doc="position PID integral gain (Table 1)"/>
    <param name="Kd" value="16.98" unit="V s/m" doc="position PID derivative gain (Table 1)"/>
    <param name="Kv" value="10" unit="V s/m" doc="velocity P gain (Table 1)"/>
    <param name="x_final" value="0.35" unit="m" doc="position set point, from t = 0"/>
  </parameters>
  <include file="lib/pneumatic_actuator.xml"/>
  <include file="lib/controllers.xml"/>
  <block type="Constant" name="ref" value="x_final"/>
  <block type="Constant" name="dref" value="0"/>
  <subsystem type="CascadeController" name="ctrl" Kp="Kp" Ki="Ki" Kd="Kd" Kv="Kv"/>
  <subsystem type="PneumaticActuator" name="plant" ML="ML"/>
  <connect from="ref" to="ctrl.ref"/>
  <connect from="dref" to="ctrl.dref"/>
  <connect from="plant.x" to="ctrl.x"/>
  <connect from="plant.v" to="ctrl.v"/>
  <connect from="ctrl.u" to="plant.u"/>

  <log signal="plant.X" as="X" unit="m"/>
  <log signal="ctrl.u" as="u" unit="V"/>
  <log signal="plant.x" as="x" unit="m"/>
  <log signal="plant.v" as="v" unit="m/s"/>
  <log signal="plant.PA" as="PA" unit="Pa"/>
  <log signal="plant.PB" as="PB" unit="Pa"/>
  <log signal="plant.mA" as="mA" unit="kg/s"/>
  <log signal="plant.mB" as="mB" unit="kg/s"/>
  <log signal="plant.Ff" as="Ff" unit="N"/>
  <log signal="ref" as="x_ref" unit="m"/>
  <log signal="ctrl.e" as="e" unit="m"/>
  <!-- jacobian="fd": the paper tables in README.md were computed with difference-quotient
       Jacobians. An analytic one (jacobian="auto" or "analytic") moves some cascade rows in
       the third or fourth digit at rtol 1e-6; both converge to the same values as rtol shrinks. -->
  <simulation t_end="10" solver="cvode-bdf" rtol="1e-6" output_interval="1e-3" jacobian="fd"/>
</diagram>
