<?xml version="1.0"?>
<!-- A DC-motor position servo. The motor is one StateSpace block (states angle theta,
     speed omega, current i; the classic armature-controlled model, e.g. Franklin,
     Powell & Emami-Naeini, Feedback Control of Dynamic Systems, sec. 2.3):
       theta' = omega
       J omega' = -b omega + K i
       L i'     = -K omega - R i + V
     A PID with setpoint weighting and the derivative on the measurement (c = 0)
     drives the voltage within +-Vmax; an incremental encoder (Quantizer) measures the
     angle. With G(s) = 2 / (s (s^2 + 12 s + 20)) the closed loop's characteristic
     polynomial is s^4 + 12 s^3 + 60 s^2 + 300 s + 60 (Routh: stable). Each encoder
     count moves the derivative term by N Kd q = 3 V. Without StateSpace the motor
     alone takes about twelve primitive blocks. -->
<diagram name="dc_motor_servo" version="1">
  <parameters>
    <param name="J" value="0.01" unit="kg m^2" doc="rotor inertia"/>
    <param name="b" value="0.1" unit="N m s" doc="viscous friction"/>
    <param name="K" value="0.01" unit="N m/A" doc="torque and back-emf constant"/>
    <param name="R" value="1" unit="Ohm" doc="armature resistance"/>
    <param name="L" value="0.5" unit="H" doc="armature inductance"/>
    <param name="Vmax" value="24" unit="V" doc="supply limit"/>
    <param name="counts" value="4096" unit="1/rev" doc="encoder resolution"/>
  </parameters>

  <block type="Step" name="ref" time="0.2" final="1"/>
  <block type="PID" name="ctrl" structure="setpoint" b="1" c="0" Kp="150" Ki="30" Kd="20" N="100"
         umin="-Vmax" umax="Vmax" anti_windup="clamping"/>
  <block type="StateSpace" name="motor"
         A="[0 1 0; 0 -b/J K/J; 0 -K/L -R/L]" B="[0; 0; 1/L]" C="[1 0 0; 0 1 0; 0 0 1]" D="0"/>
  <block type="Selector" name="angle" indices="1"/>
  <block type="Quantizer" name="encoder" q="2*pi/counts"/>

  <connect from="ref" to="ctrl.r"/>
  <connect from="encoder" to="ctrl.y"/>
  <connect from="ctrl.u" to="motor.u"/>
  <connect from="motor" to="angle"/>
  <connect from="angle" to="encoder"/>

  <log signal="ref" as="theta_ref"/>
  <log signal="angle" as="theta"/>
  <log signal="encoder" as="theta_measured"/>
  <log signal="ctrl.u" as="V"/>

  <simulation t_end="3" output_interval="1e-3"/>
</diagram>
