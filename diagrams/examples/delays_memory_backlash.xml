<?xml version="1.0"?>
<!-- The history blocks side by side on a 0.25 Hz drive:
     - `wobbly`: the drive through a variable delay tau(t) = 0.5 + 0.25 sin t,
       y = u(t - tau(t));
     - `held`: a Memory of the drive: its value at the solver's previous step (the
       steps are capped at 0.05 s here), a lag of one step;
     - `play`: a triangle wave of amplitude 1 through a backlash of width 0.4: it
       follows at 0.2 once in contact and holds for 0.4 of travel after each turn. -->
<diagram name="delays_memory_backlash" version="1">
  <block type="Sine" name="drive" frequency="0.25"/>
  <block type="Sine" name="tau" amplitude="0.25" frequency="0.15915494309189535" bias="0.5"/>
  <block type="VariableTransportDelay" name="wobbly" max_delay="1"/>
  <block type="Memory" name="held" x0="0"/>
  <block type="RepeatingSequence" name="triangle" times="0, 1, 3, 4" values="0, 1, -1, 0"/>
  <block type="Backlash" name="play" width="0.4" y0="0"/>
  <block type="Integrator" name="travel"/>

  <connect from="drive.y" to="wobbly.u"/>
  <connect from="tau.y" to="wobbly.tau"/>
  <connect from="drive.y" to="held"/>
  <connect from="triangle" to="play"/>
  <connect from="play" to="travel"/>

  <log signal="drive.y" as="u"/>
  <log signal="wobbly" as="u_delayed"/>
  <log signal="held" as="u_previous"/>
  <log signal="triangle" as="drive_position"/>
  <log signal="play" as="driven_position"/>

  <simulation t_end="8" rtol="1e-8" max_step="0.05" output_interval="1e-2"/>
</diagram>
