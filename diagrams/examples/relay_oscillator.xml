<?xml version="1.0"?>
<!-- A relay with hysteresis closing a loop around an integrator: x' = relay(-x). x runs
     between -h and h at slope a, so the period is 4 h / a (here 1 s); each switch is a
     located zero crossing, at t = h/a + k * 2h/a. -->
<diagram name="relay_oscillator" version="1">
  <parameters>
    <param name="h" value="0.5" unit="-" doc="half the hysteresis band"/>
    <param name="a" value="2" unit="1/s" doc="relay output magnitude"/>
  </parameters>
  <block type="Integrator" name="x"/>
  <block type="Gain" name="negate" K="-1"/>
  <block type="Relay" name="relay" on_point="h" off_point="-h" on_value="a" off_value="-a"/>
  <connect from="x" to="negate"/>
  <connect from="negate" to="relay"/>
  <connect from="relay" to="x"/>
  <log signal="x" as="x"/>
  <log signal="relay" as="y"/>
  <simulation t_end="5" output_interval="1e-3"/>
</diagram>
