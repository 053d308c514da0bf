<?xml version="1.0"?>
<!-- Tables and functions on a recorded signal. FromFile plays back a valve command
     from data/valve_test_bench.csv (found relative to this file); a Lookup1D maps it
     through a characteristic with a dead band, a Lookup2D through a flow map over
     command and supply pressure; a second-order filter in zero-pole form smooths it
     and a SecondOrderIntegrator with end stops integrates it twice.
     The other blocks show the math library: Polynomial, MathFunction, Trigonometric,
     Bias, MatrixGain, DotProduct, Selector. -->
<diagram name="tables_and_functions" version="1">
  <block type="FromFile" name="rec" file="data/valve_test_bench.csv" columns="u, supply"/>
  <block type="Selector" name="u" indices="1"/>
  <block type="Selector" name="supply" indices="2"/>
  <block type="Lookup1D" name="deadband" breakpoints="-10, -0.5, 0.5, 10" table="-1, 0, 0, 1"/>
  <block type="Lookup2D" name="flow_map" breakpoints1="-10, 0, 10" breakpoints2="1, 6"
         table="-1, -3, 0, 0, 1, 3" method="spline"/>
  <block type="ZeroPole" name="filter" poles="-5, -5" poles_imag="5, -5" K="50"/>
  <block type="SecondOrderIntegrator" name="stroke" lower="0" upper="0.2" x0="0.1"/>
  <block type="Polynomial" name="cubic" coefficients="0.01, 0, 0.1, 0"/>
  <block type="MathFunction" name="magnitude" function="hypot"/>
  <block type="MathFunction" name="wrap" function="mod"/>
  <block type="Constant" name="period" value="1"/>
  <block type="Clock" name="clock"/>
  <block type="Trigonometric" name="phase" function="atan2"/>
  <block type="Bias" name="offset" bias="-0.1"/>
  <block type="MatrixGain" name="rotate" K="[0 -1; 1 0]" rows="2"/>
  <block type="DotProduct" name="power"/>

  <connect from="rec" to="u, supply, rotate, power.u1, power.u2"/>
  <connect from="u" to="deadband, flow_map.u1, cubic, magnitude.u1, phase.u1"/>
  <connect from="supply" to="flow_map.u2, magnitude.u2, phase.u2"/>
  <connect from="deadband" to="filter"/>
  <connect from="filter" to="offset"/>
  <connect from="offset" to="stroke"/>
  <connect from="clock" to="wrap.u1"/>
  <connect from="period" to="wrap.u2"/>

  <log signal="u" as="u"/>
  <log signal="deadband" as="deadband"/>
  <log signal="flow_map" as="flow"/>
  <log signal="filter" as="filtered"/>
  <log signal="stroke.x" as="x"/>
  <log signal="cubic" as="cubic"/>
  <log signal="magnitude" as="magnitude"/>
  <log signal="wrap" as="sawtooth"/>
  <log signal="phase" as="angle"/>
  <log signal="rotate" as="rotated"/>
  <log signal="power" as="power"/>

  <simulation t_end="4" output_interval="1e-3"/>
</diagram>
