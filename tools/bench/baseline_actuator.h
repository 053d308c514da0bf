// Hand-coded baseline of the servo-pneumatic actuator (MODEL.md sections 1.1-1.6, 2):
// one monolithic right-hand side in plain C++, integrated with CVODE (BDF, Newton,
// dense direct solver, difference-quotient Jacobian). It does not use the block
// framework at all, so it is an independent cross-check of the diagrams
// (same equations written a second way) and the speed reference for benchmarks.
//
// States: x [m], v [m/s], PA, PB [Pa abs], z [m] (LuGre bristle); closed loops add
// the PID integrator I [V] and derivative filter state F [V s].
//
// Input discontinuities (the E1a voltage edges, or any listed breakpoint) are not
// left to the error test: the integration stops exactly at each breakpoint
// (CVodeSetStopTime) and restarts there (CVodeReInit), and inside a segment the
// inputs are evaluated as that segment sees them, so no step straddles an edge.
#pragma once

#include <functional>
#include <vector>

namespace blocksim::bench {

// MODEL.md section 2, canonical values; ML lives in BaselineConfig.
struct ActuatorParams {
  double k = 1.4;           // [-] heat capacity ratio
  double R = 287.0;         // [J/(kg K)]
  double T = 293.15;        // [K] supply temperature
  double Pa = 1.0e5;        // [Pa abs] ambient
  double Ps = 5.0e5;        // [Pa abs] supply
  double Cf = 0.75;         // [-] discharge coefficient
  double Cv = 3.158e-4;     // [m/V] spool displacement per volt
  double umax = 10.0;       // [V] control-voltage saturation
  double L = 0.5;           // [m] stroke
  double d = 0.015;         // [m] bore
  double drod = 0.006;      // [m] rod diameter
  double V0A = 5.0e-6;      // [m^3] dead volume A
  double V0B = 5.0e-6;      // [m^3] dead volume B
  double Mp = 0.15;         // [kg] piston and rod
  double FL = 0.0;          // [N] external load force
  double sigma0 = 1.0e5;    // [N/m] LuGre bristle stiffness
  double sigma1 = 500.0;    // [N s/m] LuGre bristle damping
  double B = 10.0;          // [N s/m] viscous friction
  double Fc = 4.0;          // [N] Coulomb friction
  double Fs = 6.0;          // [N] static friction
  double vs = 0.01;         // [m/s] Stribeck velocity
  double kstop = 1.0e6;     // [N/m] end-stop stiffness
  double cstop = 3.0e3;     // [N s/m] end-stop damping
  double r_lam = 0.999;     // [-] laminar band of the orifice
};

// MODEL.md section 2: every experiment starts at mid-stroke, at rest, at ambient.
struct InitialState {
  double x = 0.25;   // [m]
  double v = 0.0;    // [m/s]
  double PA = 1.0e5; // [Pa]
  double PB = 1.0e5; // [Pa]
  double z = 0.0;    // [m]
};

enum class BaselineMode {
  kOpenLoop,           // u = clamp(u_open(t))
  kClosedLoopPid,      // u = PID u_sat (MODEL.md 1.6)
  kClosedLoopCascade,  // u = clamp(u_sat + Kv (dx_ref/dt - v))
};

// MODEL.md 1.6, Table 1.
struct BaselineGains {
  double Kp = 126.82;  // [V/m]
  double Ki = 99.24;   // [V/(m s)]
  double Kd = 16.98;   // [V s/m]
  double N = 100.0;    // [rad/s] derivative filter
  double Kb = 1.0;     // [1/s] back-calculation
  double Kv = 10.0;    // [V s/m] cascade velocity loop
};

// MODEL.md section 3, E1a: 0 V before 0.1 s, +2 V until 2.0 s, then -2 V.
double e1a_voltage(double t);

// Default-constructed: E1a (open loop, ML = 2.5 kg, 4 s, edges at 0.1 s and 2.0 s).
struct BaselineConfig {
  BaselineMode mode = BaselineMode::kOpenLoop;
  double ML = 2.5;                 // [kg] load mass
  double t_end = 4.0;              // [s], from t = 0
  double output_interval = 1e-3;   // [s] sampling of the interpolated solution
  double rtol = 1e-6;              // atol = rtol * nominal per state
  BaselineGains gains;
  ActuatorParams plant;
  InitialState initial;
  std::function<double(double)> u_open = e1a_voltage;               // [V], open loop
  std::function<double(double)> x_ref = [](double) { return 0.35; };  // [m], closed loops
  std::function<double(double)> dx_ref = [](double) { return 0.0; }; // [m/s], cascade
  // Times in (0, t_end) where an input jumps (or kinks): integration restarts there.
  std::vector<double> breakpoints = {0.1, 2.0};
};

// E1a as in MODEL.md section 3.
BaselineConfig e1a_config(double ML = 2.5);
// E2: step x_ref = 0.35 m from t = 0; 10 s (cascade) or 15 s (PID), no breakpoints.
BaselineConfig step_config(BaselineMode mode, double ML = 2.5);

struct BaselineResult {
  std::vector<double> t, x, v, PA, PB, z, u;  // u: control voltage after saturation [V]
  std::vector<double> mA, mB, Ff;             // net mass flows into A, B [kg/s]; friction [N]
  long steps = 0;             // CVODE steps, summed over restarts
  long rhs_evals = 0;         // every call of the right-hand side, Jacobian quotients included
  long jac_evals = 0;
  long error_test_fails = 0;
  long nonlinear_fails = 0;   // nonlinear-solver convergence failures
  double solve_seconds = 0.0; // wall time of set-up plus integration
};

// Runs the configured experiment. Throws std::invalid_argument for a bad config,
// std::runtime_error naming the SUNDIALS call (and time) when CVODE fails.
BaselineResult run_baseline(const BaselineConfig& config);

// MODEL.md 1.1: signed orifice mass flow [kg/s] from P1 to P2 through area Av,
// choked / subsonic / laminar band; mdot(P1, P2) = -mdot(P2, P1).
double orifice_mass_flow(double P1, double P2, double Av, const ActuatorParams& p);

// MODEL.md 1.2: valve opening area [m^2] for a (saturated) voltage u.
double valve_area(double u, const ActuatorParams& p);

}  // namespace blocksim::bench
