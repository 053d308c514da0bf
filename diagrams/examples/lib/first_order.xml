<?xml version="1.0"?>
<!-- A library holds subsystem definitions for diagrams to <include>. -->
<library name="first_order" doc="first-order plants">
  <define name="FirstOrderPlant" doc="y = K/(tau s + 1) u">
    <parameters>
      <param name="K" value="1" unit="-" doc="static gain"/>
      <param name="tau" value="1" unit="s" doc="time constant"/>
    </parameters>
    <inport name="u"/>
    <block type="TransferFunction" name="tf" num="K" den="tau, 1"/>
    <connect from="u" to="tf"/>
    <outport name="y" from="tf"/>
  </define>
</library>
