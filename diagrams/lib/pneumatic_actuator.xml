<?xml version="1.0"?>
<!-- The industrial servo-pneumatic actuator of MODEL.md, wired from the pneumatic
     library: a zero-lapped 4-way proportional valve, four orifices (supply to A,
     A to exhaust, supply to B, B to exhaust), two adiabatic chambers, the piston with
     its load and end stops, and LuGre friction. Voltage in; position, velocity,
     pressures, net mass flows, spool displacement and friction force out.
     Every canonical parameter of MODEL.md section 2 is a parameter of this subsystem:
     override one with `--set plant/NAME=VALUE` (or by an instance attribute). -->
<library name="pneumatic">
  <define name="PneumaticActuator" doc="servo-pneumatic cylinder with 5/3 proportional valve (MODEL.md 1.1-1.5)">
    <parameters>
      <param name="k" value="1.4" unit="-" doc="ratio of specific heats"/>
      <param name="R" value="287" unit="J/(kg K)" doc="specific gas constant of air"/>
      <param name="T" value="293.15" unit="K" doc="air temperature (ISO 6358)"/>
      <param name="Pa" value="1.0e5" unit="Pa" doc="ambient pressure, absolute"/>
      <param name="Ps" value="5.0e5" unit="Pa" doc="supply pressure, absolute"/>
      <param name="Cf" value="0.75" unit="-" doc="discharge coefficient"/>
      <param name="Cv" value="3.158e-4" unit="m/V" doc="spool displacement per volt"/>
      <param name="umax" value="10" unit="V" doc="control voltage saturation"/>
      <param name="L" value="0.5" unit="m" doc="stroke"/>
      <param name="d" value="0.015" unit="m" doc="bore"/>
      <param name="drod" value="0.006" unit="m" doc="rod diameter"/>
      <param name="V0A" value="5.0e-6" unit="m^3" doc="dead volume, side A"/>
      <param name="V0B" value="5.0e-6" unit="m^3" doc="dead volume, side B"/>
      <param name="Mp" value="0.15" unit="kg" doc="piston and rod mass"/>
      <param name="ML" value="2.5" unit="kg" doc="load mass"/>
      <param name="FL" value="0" unit="N" doc="external force"/>
      <param name="sigma0" value="1.0e5" unit="N/m" doc="LuGre bristle stiffness"/>
      <param name="sigma1" value="500" unit="N s/m" doc="LuGre bristle damping"/>
      <param name="B" value="10" unit="N s/m" doc="viscous friction"/>
      <param name="Fc" value="4" unit="N" doc="Coulomb friction"/>
      <param name="Fs" value="6" unit="N" doc="static friction"/>
      <param name="vs" value="0.01" unit="m/s" doc="Stribeck velocity"/>
      <param name="kstop" value="1.0e6" unit="N/m" doc="end-stop stiffness"/>
      <param name="cstop" value="3.0e3" unit="N s/m" doc="end-stop damping"/>
      <param name="r_lam" value="0.999" unit="-" doc="laminar band of the orifices"/>
      <param name="x0" value="0.25" unit="m" doc="initial position (mid-stroke)"/>
      <param name="AA" value="pi*d^2/4" unit="m^2" doc="piston area, side A"/>
      <param name="Ar" value="pi*drod^2/4" unit="m^2" doc="rod area"/>
      <param name="AB" value="AA - Ar" unit="m^2" doc="annulus area, side B"/>
    </parameters>
    <inport name="u" unit="V"/>

    <block type="Valve4Way" name="valve" Cv="Cv" umax="umax"/>
    <block type="Constant" name="supply" value="Ps"/>
    <block type="Constant" name="ambient" value="Pa"/>
    <block type="Constant" name="load" value="FL"/>

    <!-- MODEL.md 1.2: mA = mdot(Ps, PA, Av_PA) - mdot(PA, Pa, Av_AE), likewise B. -->
    <block type="Orifice" name="supply_to_A" Cf="Cf" T="T" k="k" R="R" r_lam="r_lam"/>
    <block type="Orifice" name="A_to_exhaust" Cf="Cf" T="T" k="k" R="R" r_lam="r_lam"/>
    <block type="Orifice" name="supply_to_B" Cf="Cf" T="T" k="k" R="R" r_lam="r_lam"/>
    <block type="Orifice" name="B_to_exhaust" Cf="Cf" T="T" k="k" R="R" r_lam="r_lam"/>
    <block type="Sum" name="net_A" signs="+-"/>
    <block type="Sum" name="net_B" signs="+-"/>

    <block type="Chamber" name="chamberA" side="A" area="AA" L="L" V0="V0A" k="k" R="R" T="T" P0="Pa"/>
    <block type="Chamber" name="chamberB" side="B" area="AB" L="L" V0="V0B" k="k" R="R" T="T" P0="Pa"/>
    <block type="Piston" name="piston" ML="ML" Mp="Mp" d="d" drod="drod" L="L" Pa="Pa"
           kstop="kstop" cstop="cstop" x0="x0"/>
    <block type="LuGreFriction" name="friction" sigma0="sigma0" sigma1="sigma1" B="B" Fc="Fc" Fs="Fs" vs="vs"/>

    <connect from="u" to="valve.u"/>
    <connect from="supply" to="supply_to_A.p1, supply_to_B.p1"/>
    <connect from="ambient" to="A_to_exhaust.p2, B_to_exhaust.p2"/>
    <connect from="chamberA.P" to="supply_to_A.p2, A_to_exhaust.p1, piston.PA"/>
    <connect from="chamberB.P" to="supply_to_B.p2, B_to_exhaust.p1, piston.PB"/>
    <connect from="valve.area_PA" to="supply_to_A.area"/>
    <connect from="valve.area_AE" to="A_to_exhaust.area"/>
    <connect from="valve.area_PB" to="supply_to_B.area"/>
    <connect from="valve.area_BE" to="B_to_exhaust.area"/>
    <connect from="supply_to_A" to="net_A.in1"/>
    <connect from="A_to_exhaust" to="net_A.in2"/>
    <connect from="supply_to_B" to="net_B.in1"/>
    <connect from="B_to_exhaust" to="net_B.in2"/>
    <connect from="net_A" to="chamberA.mdot"/>
    <connect from="net_B" to="chamberB.mdot"/>
    <connect from="piston.x" to="chamberA.x, chamberB.x"/>
    <connect from="piston.v" to="chamberA.v, chamberB.v, friction.v"/>
    <connect from="friction.Ff" to="piston.Ff"/>
    <connect from="load" to="piston.FL"/>

    <outport name="x" from="piston.x" unit="m"/>
    <outport name="v" from="piston.v" unit="m/s"/>
    <outport name="PA" from="chamberA.P" unit="Pa"/>
    <outport name="PB" from="chamberB.P" unit="Pa"/>
    <outport name="mA" from="net_A" unit="kg/s"/>
    <outport name="mB" from="net_B" unit="kg/s"/>
    <outport name="X" from="valve.X" unit="m"/>
    <outport name="Av" from="valve.Av" unit="m^2"/>
    <outport name="Ff" from="friction.Ff" unit="N"/>
    <outport name="Fstop" from="piston.Fstop" unit="N"/>
  </define>
</library>
