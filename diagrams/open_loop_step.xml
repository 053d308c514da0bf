<?xml version="1.0"?>
<!-- MODEL.md E1a: open-loop valve voltage step, 0 V, +2 V from 0.1 s, -2 V from 2.0 s; 4 s. The piston runs into its end stops. -->
<diagram name="open_loop_step" version="1">
  <parameters>
    <param name="ML" value="2.5" unit="kg" doc="load mass (2.5, 5 or 8 in the paper)"/>
    <param name="u_amp" value="2" unit="V" doc="step amplitude"/>
    <param name="t_on" value="0.1" unit="s" doc="time of the +u_amp step"/>
    <param name="t_rev" value="2.0" unit="s" doc="time of the reversal to -u_amp"/>
  </parameters>
  <include file="lib/pneumatic_actuator.xml"/>
  <!-- E1a input: 0 V until 0.1 s, +2 V until 2.0 s, then -2 V: two steps summed. -->
  <block type="Step" name="up" time="t_on" final="u_amp"/>
  <block type="Step" name="down" time="t_rev" final="-2*u_amp"/>
  <block type="Sum" name="u" signs="++"/>
  <connect from="up" to="u.in1"/>
  <connect from="down" to="u.in2"/>
  <subsystem type="PneumaticActuator" name="plant" ML="ML"/>
  <connect from="u" to="plant.u"/>

  <log signal="plant.X" as="X" unit="m"/>
  <log signal="u" as="u" unit="V"/>
  <log signal="plant.x" as="x" unit="m"/>
  <log signal="plant.v" as="v" unit="m/s"/>
  <log signal="plant.PA" as="PA" unit="Pa"/>
  <log signal="plant.PB" as="PB" unit="Pa"/>
  <log signal="plant.mA" as="mA" unit="kg/s"/>
  <log signal="plant.mB" as="mB" unit="kg/s"/>
  <log signal="plant.Ff" as="Ff" unit="N"/>
  <!-- jacobian="fd": the paper tables in README.md were computed with difference-quotient
       Jacobians. An analytic one (jacobian="auto" or "analytic") moves some cascade rows in
       the third or fourth digit at rtol 1e-6; both converge to the same values as rtol shrinks. -->
  <simulation t_end="4" solver="cvode-bdf" rtol="1e-6" output_interval="1e-3" jacobian="fd"/>
</diagram>
