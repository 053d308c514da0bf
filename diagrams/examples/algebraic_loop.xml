<?xml version="1.0"?>
<!-- An algebraic loop: y = u - a*y. Every block in the loop passes its input straight
     through, so no order of evaluation computes y; blocksim tears the loop at one
     signal and solves it with IDA (the default solver for a diagram with loops).
     Closed form: y = u/(1 + a), here u = 1 + sin(2 pi f t) from t = 0.5 s. -->
<diagram name="algebraic_loop" version="1">
  <parameters>
    <param name="a" value="0.5" unit="-" doc="feedback gain; the loop is singular at a = -1"/>
    <param name="f" value="0.5" unit="Hz" doc="frequency of the input"/>
  </parameters>

  <block type="Step" name="on" time="0.5" final="1"/>
  <block type="Sine" name="wave" frequency="f"/>
  <block type="Product" name="u" ops="**"/>
  <block type="Sum" name="bias" signs="++"/>
  <block type="Sum" name="s" signs="+-"/>
  <block type="Gain" name="g" K="a"/>

  <connect from="on" to="bias.in1, u.in1"/>
  <connect from="wave.y" to="u.in2"/>
  <connect from="u" to="bias.in2"/>
  <connect from="bias" to="s.in1"/>
  <connect from="s" to="g"/>
  <connect from="g" to="s.in2"/>

  <log signal="bias" as="u"/>
  <log signal="s" as="y"/>

  <simulation t_end="4" rtol="1e-6" output_interval="1e-2"/>
</diagram>
