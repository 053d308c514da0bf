<?xml version="1.0"?>
<!-- The signal sources side by side, each through a first-order lag so the solver's
     stops at their edges show: Pulse, Square, Sawtooth, a logarithmic Chirp,
     RepeatingSequence, and two seeded noise sources (the same seed gives the same
     sequence on every run, whatever the solver's steps or --jobs). -->
<diagram name="signal_generators" version="1">
  <block type="Pulse" name="pulse" amplitude="2" period="0.5" duty="0.2" delay="0.1"/>
  <block type="Square" name="square" amplitude="1" frequency="2"/>
  <block type="Sawtooth" name="saw" amplitude="1" frequency="1"/>
  <block type="Chirp" name="chirp" f0="0.5" f1="20" T="4" sweep="logarithmic"/>
  <block type="RepeatingSequence" name="profile" times="0, 0.5, 1, 1, 2" values="0, 1, 1, -1, 0"/>
  <block type="RandomNumber" name="rand" mean="0" variance="0.01" seed="1" Ts="0.05"/>
  <block type="BandLimitedWhiteNoise" name="noise" power="1e-4" Ts="0.01" seed="2"/>
  <block type="TransferFunction" name="lag" num="1" den="0.05, 1"/>
  <block type="Sum" name="mix" signs="+++"/>

  <connect from="pulse" to="mix.in1"/>
  <connect from="square" to="mix.in2"/>
  <connect from="noise" to="mix.in3"/>
  <connect from="mix" to="lag"/>

  <log signal="pulse" as="pulse"/>
  <log signal="square" as="square"/>
  <log signal="saw" as="sawtooth"/>
  <log signal="chirp" as="chirp"/>
  <log signal="profile" as="profile"/>
  <log signal="rand" as="random"/>
  <log signal="noise" as="noise"/>
  <log signal="lag" as="filtered"/>

  <simulation t_end="4" output_interval="1e-3"/>
</diagram>
