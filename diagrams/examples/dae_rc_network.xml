<?xml version="1.0"?>
<!-- A stiff index-1 DAE: a resistive node N with no capacitance, fed by a 1 V step
     source through R1, tied to ground by R3, to a slow capacitor C2 through R2
     (R2 C2 = 1 s) and to a fast one C1 through R4 (R4 C1 = 10 us).

       C1 dv1/dt = (vN - v1)/R4            (differential)
       C2 dv2/dt = (vN - v2)/R2            (differential)
       vN = R3 (i1 - i2 - i4),  i1 = (Vs - vN)/R1,  i2 = (vN - v2)/R2,  i4 = (vN - v1)/R4

     The node's voltage is Kirchhoff's current law written as it reads, which makes
     an algebraic loop through vN: blocksim tears it at one signal and IDA solves the
     states and the node together. Without the loop one would solve the law by hand:
     vN = (Vs/R1 + v2/R2 + v1/R4) / (1/R1 + 1/R2 + 1/R3 + 1/R4).
     The time constants differ by 1e5: an explicit method would need > 1e5 steps. -->
<diagram name="dae_rc_network" version="1">
  <parameters>
    <param name="R1" value="1e3" unit="Ohm" doc="source resistance"/>
    <param name="R2" value="1e3" unit="Ohm" doc="to the slow capacitor"/>
    <param name="R3" value="1e3" unit="Ohm" doc="node to ground"/>
    <param name="R4" value="10" unit="Ohm" doc="to the fast capacitor"/>
    <param name="C1" value="1e-6" unit="F" doc="fast capacitor"/>
    <param name="C2" value="1e-3" unit="F" doc="slow capacitor"/>
  </parameters>

  <block type="Step" name="vs" time="0.1" final="1"/>
  <block type="Sum" name="e1" signs="+-"/>
  <block type="Gain" name="i1" K="1/R1"/>
  <block type="Sum" name="e2" signs="+-"/>
  <block type="Gain" name="i2" K="1/R2"/>
  <block type="Sum" name="e4" signs="+-"/>
  <block type="Gain" name="i4" K="1/R4"/>
  <block type="Sum" name="i3" signs="+--"/>
  <block type="Gain" name="vn" K="R3"/>
  <block type="Gain" name="dv1" K="1/C1"/>
  <block type="Integrator" name="v1"/>
  <block type="Gain" name="dv2" K="1/C2"/>
  <block type="Integrator" name="v2"/>

  <connect from="vs" to="e1.in1"/>
  <connect from="vn" to="e1.in2, e2.in1, e4.in1"/>
  <connect from="v2" to="e2.in2"/>
  <connect from="v1" to="e4.in2"/>
  <connect from="e1" to="i1"/>
  <connect from="e2" to="i2"/>
  <connect from="e4" to="i4"/>
  <connect from="i1" to="i3.in1"/>
  <connect from="i2" to="i3.in2, dv2"/>
  <connect from="i4" to="i3.in3, dv1"/>
  <connect from="i3" to="vn"/>
  <connect from="dv1" to="v1"/>
  <connect from="dv2" to="v2"/>

  <log signal="vs" as="Vs" unit="V"/>
  <log signal="vn" as="vN" unit="V"/>
  <log signal="v1" as="v1" unit="V"/>
  <log signal="v2" as="v2" unit="V"/>

  <simulation t_end="3" rtol="1e-6" output_interval="1e-3"/>
</diagram>
