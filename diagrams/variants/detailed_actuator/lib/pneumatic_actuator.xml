<?xml version="1.0"?>
<!-- The actuator of MODEL.md with issue 19's deeper pneumatic library (docs/blocks.md,
     "Pneumatic library, deeper"): the same interface and parameters as
     diagrams/lib/pneumatic_actuator.xml, plus
     - a proportional valve whose spool has second-order dynamics (ProportionalValve,
       wn, zeta) and whose metering area follows a flow characteristic read from
       data/valve_characteristic.csv by a Lookup1D (natural spline), split into the
       four paths by ValvePaths;
     - leakage past the piston seal from chamber A to chamber B (ChamberLeakage);
     - a tube between each valve port and its chamber (PneumaticLine: the valve flow
       delayed by exactly l/c, attenuated by laminar friction);
     - sampled sensors with noise and quantisation (Sensor): the outports x, PA, PB are
       what the position and pressure sensors read, as on a test bench; v is the true
       velocity (the cascade's inner loop uses it as the paper does).
     Its define is called PneumaticActuator so that the shipped experiments, linked
     into this folder, run unchanged on it: `blocksim reproduce-paper --diagrams
     diagrams/variants/detailed_actuator`. -->
<library name="pneumatic_detailed">
  <define name="PneumaticActuator" doc="servo-pneumatic cylinder with spool dynamics, valve characteristic, lines, leakage and sensors">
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
      <param name="wn" value="2*pi*100" unit="rad/s" doc="spool natural frequency (a 100 Hz valve)"/>
      <param name="zeta" value="0.7" unit="-" doc="spool damping ratio"/>
      <param name="Avmax" value="pi/4*(Cv*umax)^2" unit="m^2" doc="metering area at full stroke (MODEL.md 1.2)"/>
      <param name="line_l" value="0.5" unit="m" doc="tube length, valve to each chamber"/>
      <param name="line_D" value="4e-3" unit="m" doc="tube inner diameter"/>
      <param name="mu" value="1.81e-5" unit="Pa s" doc="dynamic viscosity of air"/>
      <param name="leak_h" value="3e-6" unit="m" doc="radial gap past the piston seal"/>
      <param name="leak_l" value="3e-3" unit="m" doc="piston seal length"/>
      <param name="Ts_sensor" value="1e-3" unit="s" doc="sensor sample time"/>
      <param name="sigma_x" value="10e-6" unit="m" doc="position sensor noise, standard deviation"/>
      <param name="q_x" value="L/2^16" unit="m" doc="position resolution (16-bit ADC over the stroke)"/>
      <param name="sigma_P" value="500" unit="Pa" doc="pressure sensor noise, standard deviation"/>
      <param name="q_P" value="1e6/2^12" unit="Pa" doc="pressure resolution (12-bit ADC over 0-10 bar)"/>
    </parameters>
    <inport name="u" unit="V"/>

    <block type="ProportionalValve" name="valve" Cv="Cv" umax="umax" wn="wn" zeta="zeta"/>
    <block type="Lookup1D" name="characteristic" file="data/valve_characteristic.csv" x_column="s"
           y_column="area_fraction" method="spline" extrapolation="clip"/>
    <block type="Gain" name="metering_area" K="Avmax"/>
    <block type="ValvePaths" name="paths"/>
    <block type="Constant" name="supply" value="Ps"/>
    <block type="Constant" name="ambient" value="Pa"/>
    <block type="Constant" name="load" value="FL"/>

    <block type="Orifice" name="supply_to_A" Cf="Cf" T="T" k="k" R="R" r_lam="r_lam"/>
    <block type="Orifice" name="A_to_exhaust" Cf="Cf" T="T" k="k" R="R" r_lam="r_lam"/>
    <block type="Orifice" name="supply_to_B" Cf="Cf" T="T" k="k" R="R" r_lam="r_lam"/>
    <block type="Orifice" name="B_to_exhaust" Cf="Cf" T="T" k="k" R="R" r_lam="r_lam"/>
    <block type="Sum" name="port_A" signs="+-"/>
    <block type="Sum" name="port_B" signs="+-"/>
    <block type="PneumaticLine" name="line_A" l="line_l" D="line_D" mu="mu" k="k" R="R" T="T"/>
    <block type="PneumaticLine" name="line_B" l="line_l" D="line_D" mu="mu" k="k" R="R" T="T"/>
    <block type="ChamberLeakage" name="leak" d="d" h="leak_h" l="leak_l" mu="mu" R="R" T="T"/>
    <block type="Sum" name="net_A" signs="+-"/>
    <block type="Sum" name="net_B" signs="++"/>

    <block type="Chamber" name="chamberA" side="A" area="AA" L="L" V0="V0A" k="k" R="R" T="T" P0="Pa"/>
    <block type="Chamber" name="chamberB" side="B" area="AB" L="L" V0="V0B" k="k" R="R" T="T" P0="Pa"/>
    <block type="Piston" name="piston" ML="ML" Mp="Mp" d="d" drod="drod" L="L" Pa="Pa"
           kstop="kstop" cstop="cstop" x0="x0"/>
    <block type="LuGreFriction" name="friction" sigma0="sigma0" sigma1="sigma1" B="B" Fc="Fc" Fs="Fs" vs="vs"/>

    <block type="Sensor" name="position_sensor" sigma="sigma_x" q="q_x" seed="1" Ts="Ts_sensor"/>
    <block type="Sensor" name="pressure_sensor_A" sigma="sigma_P" q="q_P" lower="0" upper="1e6" seed="2" Ts="Ts_sensor"/>
    <block type="Sensor" name="pressure_sensor_B" sigma="sigma_P" q="q_P" lower="0" upper="1e6" seed="3" Ts="Ts_sensor"/>

    <connect from="u" to="valve.u"/>
    <connect from="valve.s" to="characteristic"/>
    <connect from="characteristic" to="metering_area"/>
    <connect from="metering_area" to="paths"/>
    <connect from="supply" to="supply_to_A.p1, supply_to_B.p1"/>
    <connect from="ambient" to="A_to_exhaust.p2, B_to_exhaust.p2"/>
    <connect from="chamberA.P" to="supply_to_A.p2, A_to_exhaust.p1, piston.PA, line_A.P, leak.PA, pressure_sensor_A"/>
    <connect from="chamberB.P" to="supply_to_B.p2, B_to_exhaust.p1, piston.PB, line_B.P, leak.PB, pressure_sensor_B"/>
    <connect from="paths.area_PA" to="supply_to_A.area"/>
    <connect from="paths.area_AE" to="A_to_exhaust.area"/>
    <connect from="paths.area_PB" to="supply_to_B.area"/>
    <connect from="paths.area_BE" to="B_to_exhaust.area"/>
    <connect from="supply_to_A" to="port_A.in1"/>
    <connect from="A_to_exhaust" to="port_A.in2"/>
    <connect from="supply_to_B" to="port_B.in1"/>
    <connect from="B_to_exhaust" to="port_B.in2"/>
    <connect from="port_A" to="line_A.mdot_in"/>
    <connect from="port_B" to="line_B.mdot_in"/>
    <connect from="line_A" to="net_A.in1"/>
    <connect from="leak" to="net_A.in2, net_B.in2"/>
    <connect from="line_B" to="net_B.in1"/>
    <connect from="net_A" to="chamberA.mdot"/>
    <connect from="net_B" to="chamberB.mdot"/>
    <connect from="piston.x" to="chamberA.x, chamberB.x, position_sensor"/>
    <connect from="piston.v" to="chamberA.v, chamberB.v, friction.v"/>
    <connect from="friction.Ff" to="piston.Ff"/>
    <connect from="load" to="piston.FL"/>

    <outport name="x" from="position_sensor" unit="m"/>
    <outport name="x_true" from="piston.x" unit="m"/>
    <outport name="v" from="piston.v" unit="m/s"/>
    <outport name="PA" from="pressure_sensor_A" unit="Pa"/>
    <outport name="PB" from="pressure_sensor_B" unit="Pa"/>
    <outport name="mA" from="net_A" unit="kg/s"/>
    <outport name="mB" from="net_B" unit="kg/s"/>
    <outport name="X" from="valve.X" unit="m"/>
    <outport name="Av" from="metering_area" unit="m^2"/>
    <outport name="Ff" from="friction.Ff" unit="N"/>
    <outport name="Fstop" from="piston.Fstop" unit="N"/>
    <outport name="leak" from="leak" unit="kg/s"/>
  </define>
</library>
