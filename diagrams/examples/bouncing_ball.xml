<?xml version="1.0"?>
<!-- A ball dropped from h0 onto the floor with restitution e: the velocity integrator
     is reset, where the height falls through 0 (a located zero crossing), to -e times
     the impact velocity. Bounce k at t1 (1 + 2 (e + ... + e^(k-1))), t1 = sqrt(2 h0/g).
     `blocksim run bouncing_ball.xml --events bounces.csv` lists them. -->
<diagram name="bouncing_ball" version="1">
  <parameters>
    <param name="h0" value="1" unit="m" doc="drop height"/>
    <param name="g" value="9.81" unit="m/s^2" doc="gravity"/>
    <param name="restitution" value="0.8" unit="-" doc="coefficient of restitution (e in the formula above; `e` itself is Euler's number)"/>
  </parameters>
  <block type="Constant" name="gravity" value="-g"/>
  <block type="Integrator" name="v" reset="falling"/>
  <block type="Integrator" name="h" x0="h0"/>
  <block type="Gain" name="rebound" K="-restitution"/>
  <connect from="gravity" to="v.u"/>
  <connect from="v" to="h.u, rebound.u"/>
  <connect from="h" to="v.reset"/>
  <connect from="rebound" to="v.x0"/>
  <log signal="h" as="h" unit="m"/>
  <log signal="v" as="v" unit="m/s"/>
  <simulation t_end="3.5" rtol="1e-8" output_interval="1e-3"/>
</diagram>
