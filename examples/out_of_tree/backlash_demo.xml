<?xml version="1.0"?>
<!-- A 1 Hz sine of amplitude 1 through a backlash of width 0.4: once in contact the
     driven side follows at distance 0.2, so it swings between -0.8 and 0.8 and holds
     for the 0.4 of travel after every reversal. The block comes from the library
     beside this file (the example's build copies both to the same folder). -->
<diagram name="backlash_demo" version="1">
  <plugin file="libbacklash_blocks.so"/>
  <parameters>
    <param name="width" value="0.4" unit="-" doc="total play"/>
  </parameters>
  <block type="Sine" name="drive" amplitude="1" frequency="1"/>
  <block type="ExampleBacklash" name="play" width="width" T="1e-3"/>
  <connect from="drive.y" to="play.u"/>
  <log signal="drive.y" as="u"/>
  <log signal="play" as="y"/>
  <simulation t_end="3" rtol="1e-8" output_interval="1e-3"/>
</diagram>
