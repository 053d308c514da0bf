<?xml version="1.0"?>
<!-- A first-order lag K/(tau s + 1) driven by a unit step at t = 0.5 s:
     y(t) = K (1 - exp(-(t - 0.5)/tau)) after the step. -->
<diagram name="first_order_lag" version="1">
  <parameters>
    <param name="K" value="2" unit="-" doc="static gain"/>
    <param name="tau" value="0.5" unit="s" doc="time constant"/>
  </parameters>

  <block type="Step" name="u" time="0.5" final="1"/>
  <block type="TransferFunction" name="lag" num="K" den="tau, 1"/>

  <connect from="u" to="lag"/>

  <log signal="u" as="u"/>
  <log signal="lag" as="y"/>

  <simulation t_end="4" solver="cvode-bdf" rtol="1e-6" output_interval="1e-2"/>
</diagram>
