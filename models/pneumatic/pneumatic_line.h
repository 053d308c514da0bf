// PneumaticLine: the tube between a valve port and a chamber, as a delayed and
// attenuated mass flow (Richer & Hurmuzlu, "A High Performance Pneumatic Force
// Actuator System: Part I - Nonlinear Mathematical Model", ASME J. Dyn. Syst. Meas.
// Control 122(3), 2000, the tube model: the flow at the chamber end is the valve-end
// flow delayed by the acoustic travel time and attenuated by the tube's laminar
// friction):
//   mdot_out(t) = phi(P(t)) * mdot_in(t - tau),   tau = l / c,   c = sqrt(k R T)
//   phi(P) = exp(-Rt R T l / (2 P c)),             Rt = 32 mu / D^2   (laminar resistance)
// and phi = 0 for P <= 0 (its limit as P -> 0+; no chamber gets there, a Newton
// iterate may). mdot_in's past is the engine's record of the solver's dense output
// (framework/history_block.h), as for TransportDelay: mdot_out follows the closed
// form to about the run's rtol.
// Before the start, mdot_in is the parameter y0 [kg/s] (0: the tube carries no flow
// at t0), so mdot_out = phi(P) y0 until t0 + tau.
// Solver stops, as TransportDelay's: the step is capped at tau; t0 + k tau, k = 1..5
// (the output's jump from phi y0 to phi mdot_in(t0), and its derivatives' jumps in a
// loop); the diagram's other edges moved by k tau (HistoryRecorder::stops), where a
// jump in mdot_in arrives at the chamber.
// Direct feedthrough from P only: the present mdot_in is never read, so a loop
// through mdot_in (valve flow -> chamber pressure -> valve flow) is not algebraic.
// Without a recorded past (a BlockHarness, `blocksim linearize`) every read gives y0,
// so a linearisation sees the line as the constant flow phi(P) y0, as it sees a
// TransportDelay as a constant (docs/blocks.md, "History").
// Ports: in mdot_in [kg/s] (valve end), P [Pa abs] (the line's pressure, the
// chamber's); out mdot [kg/s] (chamber end). No states.
// Parameters: l [m] length, D [m] inner diameter, mu [Pa s], k [-] > 1, R [J/(kg K)],
// T [K], all finite and > 0 (ParamSchema checks); y0 [kg/s], buffer_limit [-]
// (declare_delay_history_params).
// Partials: dmdot/dP = phi(P) * Rt R T l / (2 c P^2) * mdot_in(t - tau) for P > 0,
// else 0; dmdot/dmdot_in = 0 (the delayed value is not a same-time dependency).
#pragma once

#include "framework/block.h"
#include "framework/history_block.h"

namespace blocksim::pneumatic {

class PneumaticLine : public Block, public HistoryBlock {
 public:
  static void declare_params(ParamSchema& s);
  explicit PneumaticLine(const Params& p);
  void outputs(const Context& c) const override;
  void discontinuities(double t0, double t_end, std::vector<double>& times) const override;
  void partials(const Context& c, const Partials& p) const override;

  double delay() const { return tau_; }       // tau [s]
  double attenuation(double pressure) const;  // phi(P) [-]

 private:
  double tau_;
  double decay_;  // [Pa] Rt R T l / (2 c): phi = exp(-decay_ / P)
  double y0_;     // [kg/s] mdot_in before the start
  InputPort mdot_in_, p_;
  OutputPort mdot_;
  History past_;
};

}  // namespace blocksim::pneumatic
