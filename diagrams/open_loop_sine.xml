<?xml version="1.0"?>
<!-- MODEL.md E1b: open-loop valve voltage u = 1.5 sin(2 pi 0.5 t) V; 6 s. -->
<diagram name="open_loop_sine" version="1">
  <parameters>
    <param name="ML" value="2.5" unit="kg" doc="load mass (2.5, 5 or 8 in the paper)"/>
    <param name="u_amp" value="1.5" unit="V" doc="voltage amplitude"/>
    <param name="f" value="0.5" unit="Hz" doc="voltage frequency"/>
  </parameters>
  <include file="lib/pneumatic_actuator.xml"/>
  <block type="Sine" name="u" amplitude="u_amp" frequency="f"/>
  <subsystem type="PneumaticActuator" name="plant" ML="ML"/>
  <connect from="u.y" to="plant.u"/>
  <block type="Terminator" name="unused_du"/>
  <connect from="u.dy" to="unused_du"/>

  <log signal="plant.X" as="X" unit="m"/>
  <log signal="u.y" as="u" unit="V"/>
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
  <simulation t_end="6" solver="cvode-bdf" rtol="1e-6" output_interval="1e-3" jacobian="fd"/>
</diagram>
