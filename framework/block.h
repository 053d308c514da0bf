// The block API. A block is a const description: its constructor declares ports,
// states and feedthrough; its hooks are pure functions of (t, x, u). Values live in
// the compiled model's buffers and reach the hooks through a Context.
//
// A minimal block (see blocks/math/gain.h):
//
//   class Gain : public Block {
//    public:
//     static void declare_params(ParamSchema& s) { s.scalar("K", "-", "1", "gain"); }
//     explicit Gain(const Params& p) : k_(p.scalar("K")) {
//       u_ = declare_input("u", Width::inherited());
//       y_ = declare_output("y", Width::of(u_), Depends::on({u_}));
//     }
//     void outputs(const Context& c) const override {
//       auto u = c.in_vec(u_); auto y = c.out_vec(y_);
//       for (size_t i = 0; i < u.size(); ++i) y[i] = k_ * u[i];
//     }
//    private:
//     double k_; InputPort u_; OutputPort y_;
//   };
//   BLOCKSIM_REGISTER_BLOCK(Gain, "Gain", "math", "y = K*u, elementwise");
//
// Hybrid behaviour is opt-in; a block that declares none of it is evaluated exactly
// as before (its Context's hybrid accessors are simply never used):
// - Zero crossings and modes (Simulink's semantics): a block whose output switches
//   formula on a signal (Saturation entering a limit, a contact closing) declares
//   surfaces g(t, x, u) with `declare_zero_crossing` and integer modes with
//   `declare_mode`. Its outputs and derivatives use the *mode*, which stays fixed
//   while the solver integrates, so every step sees a smooth right-hand side; the
//   solver locates the root of g (CVODE's root-finding), and there the engine
//   calls `update_modes` until no mode changes, then `on_crossing`, which may reset
//   the block's continuous states (an integrator's reset, a restitution), then
//   settles the modes again and restarts the solver (order: simulator.h).
// - Discrete time: a block with `declare_sample_time(SampleTime::discrete(Ts))` is
//   evaluated only at its sample hits t = offset + k*Ts, where the solver stops;
//   between hits its outputs hold. Its `outputs` reads its discrete states (declared
//   with `declare_discrete_state`) and inputs; `update` then writes the states of the
//   next hit. Discrete blocks have no continuous states.
//
// Analytic partial derivatives are opt-in too (see `Partials` below): a block that
// calls `declare_partials()` in its constructor and overrides `partials` lets the
// solver assemble the model's Jacobian by the chain rule instead of by finite
// differences (framework/jacobian/analytic_jacobian.h).
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "framework/param.h"

namespace blocksim {

struct InputPort {
  int index = -1;
};
struct OutputPort {
  int index = -1;
};
// A block-local state vector slice: `offset` into the block's states, `width` long.
struct State {
  int offset = -1;
  int width = 0;
};

// Width of a port: fixed, inherited from the connected signal (inputs), or the same
// as one of the block's inputs or their total (outputs). Unresolvable inherited widths become 1.
struct Width {
  int fixed = 1;
  int same_as_input = -1;
  bool inherit = false;
  bool sum_of_inputs = false;
  Width(int n) : fixed(n) {}  // NOLINT: implicit on purpose, `declare_input("u", 3)`
  static Width inherited() { Width w(0); w.inherit = true; return w; }
  static Width of(InputPort p) { Width w(0); w.same_as_input = p.index; return w; }
  // An output as wide as all inputs together (Mux).
  static Width total_of_inputs() { Width w(0); w.sum_of_inputs = true; return w; }
};

// Which inputs an output depends on directly (in the same instant). Outputs that
// depend on states only (Integrator) declare `none()`: that is what breaks loops.
struct Depends {
  bool all = true;
  std::vector<int> inputs;
  static Depends all_inputs() { return {}; }
  static Depends none() { return {false, {}}; }
  static Depends on(std::initializer_list<InputPort> ports) {
    Depends d{false, {}};
    for (auto p : ports) d.inputs.push_back(p.index);
    return d;
  }
};

// A block-local zero-crossing surface, mode or discrete state: the declaration's
// index; its elements are read through the Context (`c.mode(m, i)`).
struct ZeroCrossing {
  int index = -1;
};
struct Mode {
  int index = -1;
};
struct DiscreteState {
  int index = -1;
};

// Which sign changes of a surface are events. A reset triggered by a falling signal
// declares Falling so that the signal leaving the surface again is not an event.
enum class Crossing : int { Either = 0, Rising = 1, Falling = -1 };

// When a block runs. Continuous blocks run at every evaluation (all blocks with
// continuous states, and all sources but Constant); discrete ones at their sample hits
// offset + k*period only, holding their outputs in between; constant ones never change;
// inherited (the default for blocks without states that have inputs) take the rate of
// their inputs, which only matters to the compile-time rate check.
struct SampleTime {
  double period = -1;  // < 0 inherited, 0 continuous, inf constant, > 0 discrete
  double offset = 0;
  static SampleTime inherited() { return {-1, 0}; }
  static SampleTime continuous() { return {0, 0}; }
  static SampleTime constant() { return {std::numeric_limits<double>::infinity(), 0}; }
  static SampleTime discrete(double period, double offset = 0) { return {period, offset}; }
  bool is_inherited() const { return period < 0; }
  bool is_continuous() const { return period == 0; }
  bool is_constant() const { return std::isinf(period); }
  bool is_discrete() const { return period > 0 && !std::isinf(period); }
};

// Which input rates a discrete block accepts. Rate transitions are explicit: a
// discrete block takes inputs of its own rate (or constants); only a block declared
// `Any` (ZeroOrderHold, RateTransition) samples a continuous signal or another rate.
enum class InputRates { Same, Any };

struct InputDecl {
  std::string name;
  Width width;
  std::string unit;
};
struct OutputDecl {
  std::string name;
  Width width;
  Depends depends;
  std::string unit;
};
struct StateDecl {
  std::string name;
  int offset = 0;
  int width = 1;
  double initial = 0.0;
  double nominal = 1.0;  // magnitude used for the solver's absolute tolerance
  std::string unit;
};

struct ZeroCrossingDecl {
  std::string name;
  Width width;
  Crossing direction;
};
struct ModeDecl {
  std::string name;
  Width width;
  int initial = 0;
};
struct DiscreteStateDecl {
  std::string name;
  Width width;
  double initial = 0.0;
};

// Where the engine keeps one block's modes, zero-crossing values and discrete states
// (global buffers, and per declaration of the block the offset of its first element
// and its width). Built once at compile time; a block never sees it directly.
struct HybridView {
  int* modes = nullptr;
  const int* mode_at = nullptr;
  const int* mode_width = nullptr;
  double* zc = nullptr;
  const int* zc_at = nullptr;
  const int* zc_width = nullptr;
  const signed char* crossed = nullptr;  // per zc element: +1, -1 at this instant, else 0
  double* xd = nullptr;
  double* xd_next = nullptr;
  const int* xd_at = nullptr;
  const int* xd_width = nullptr;
};

// What a hook may write besides its outputs and derivatives: the engine grants it per
// call, so a block cannot, say, change its mode while the solver is integrating.
enum class Access : unsigned char {
  None,
  Initialize,     // set_x, set_mode, set_xd
  Modes,          // set_mode (update_modes)
  ZeroCrossings,  // zc (zero_crossings)
  Crossing,       // set_x, set_mode (on_crossing)
  Update,         // xd_next (update)
};

// What a hook sees: time, its inputs, outputs, states and derivatives. Built by the
// engine from precomputed pointers, once per block; costs nothing to construct.
class Context {
 public:
  Context(double t, const double* const* in, const int* in_width, double* const* out,
          const int* out_width, const double* x, double* dx, double* x_mut = nullptr,
          const HybridView* hybrid = nullptr, Access access = Access::None)
      : t_(t), in_(in), in_width_(in_width), out_(out), out_width_(out_width), x_(x),
        dx_(dx), x_mut_(x_mut), h_(hybrid), access_(access) {}

  double time() const { return t_; }

  double in(InputPort p) const { return in_[p.index][0]; }
  std::span<const double> in_vec(InputPort p) const {
    return {in_[p.index], static_cast<size_t>(in_width_[p.index])};
  }
  double& out(OutputPort p) const { return out_[p.index][0]; }
  std::span<double> out_vec(OutputPort p) const {
    return {out_[p.index], static_cast<size_t>(out_width_[p.index])};
  }

  double x(State s, int i = 0) const { return x_[s.offset + i]; }
  std::span<const double> x_vec(State s) const {
    return {x_ + s.offset, static_cast<size_t>(s.width)};
  }
  double& dx(State s, int i = 0) const { return dx_[s.offset + i]; }
  std::span<double> dx_vec(State s) const { return {dx_ + s.offset, static_cast<size_t>(s.width)}; }

  // Only during `initialize` (a state from the inputs at the start time) and
  // `on_crossing` (a reset at an event).
  void set_x(State s, double value, int i = 0) const;

  // Modes: integers the engine keeps; fixed while the solver integrates.
  int mode(Mode m, int i = 0) const { return h_->modes[h_->mode_at[m.index] + i]; }
  int mode_width(Mode m) const { return h_->mode_width[m.index]; }
  // Only in `initialize`, `update_modes` and `on_crossing`.
  void set_mode(Mode m, int value, int i = 0) const;
  // The surfaces' values, written by `zero_crossings` only.
  std::span<double> zc_vec(ZeroCrossing z) const;
  double& zc(ZeroCrossing z, int i = 0) const { return zc_vec(z)[static_cast<size_t>(i)]; }
  // At an event instant: +1 when element i of surface z has just crossed rising, -1
  // falling, 0 otherwise (always 0 while integrating).
  int crossed(ZeroCrossing z, int i = 0) const {
    return h_->crossed[h_->zc_at[z.index] + i];
  }
  // Discrete states: the values of the current sample hit.
  double xd(DiscreteState s, int i = 0) const { return h_->xd[h_->xd_at[s.index] + i]; }
  std::span<const double> xd_vec(DiscreteState s) const {
    return {h_->xd + h_->xd_at[s.index], static_cast<size_t>(h_->xd_width[s.index])};
  }
  // Only in `update`: the values for the next hit (they start as the current ones).
  std::span<double> xd_next(DiscreteState s) const;
  // Only in `initialize`: a discrete state from the inputs at the start time.
  void set_xd(DiscreteState s, double value, int i = 0) const;

 private:
  // The compiled model keeps one context per block, built once; an evaluation only
  // moves it to its time and states (framework/model/compiled_model.h).
  friend class CompiledModel;
  void place(double t, const double* x, double* dx) {
    t_ = t;
    x_ = x;
    dx_ = dx;
  }
  Context granting(Access access) const {
    Context c = *this;
    c.access_ = access;
    return c;
  }

  double t_;
  const double* const* in_;
  const int* in_width_;
  double* const* out_;
  const int* out_width_;
  const double* x_;
  double* dx_;
  double* x_mut_;
  const HybridView* h_;
  Access access_;
};

// Where a block writes its local partial derivatives at the current t, states, inputs
// and modes: one dense matrix per block (blocks are small), zeroed before every call,
// so a block writes only its nonzeros. f is dx/dt. Element i of a port or state slice
// is the row, element j the column:
//   dy_du(y, u, i, j) = d y[i] / d u[j]     (only for inputs y feeds through from)
//   dy_dx(y, s, i, j) = d y[i] / d s[j]
//   df_du(s, u, i, j) = d (ds[i]/dt) / d u[j]
//   df_dx(s, r, i, j) = d (ds[i]/dt) / d r[j]
// A mass-spring-damper block (states p, v; input F; output x = p):
//
//   Msd(...) { ...; declare_partials(); }
//   void partials(const Context&, const Partials& p) const override {
//     p.dy_dx(x_, pos_) = 1;                        // x = p
//     p.df_dx(pos_, vel_) = 1;                      // dp/dt = v
//     p.df_dx(vel_, pos_) = -k_ / m_;               // dv/dt = (F - k p - c v) / m
//     p.df_dx(vel_, vel_) = -c_ / m_;
//     p.df_du(vel_, f_) = 1 / m_;
//   }
//
// A mode-dependent block gives the partials of the formula its current mode selects
// (Saturation: 1 inside, 0 at a limit), as its outputs do. The Context is the one
// `outputs` sees, with the outputs already computed at this point.
class Partials {
 public:
  // `m` is row-major with `cols` columns; out_row/in_col: per port, the row of its
  // first element (outputs) and the column of its first element (inputs).
  Partials(double* m, int cols, const int* out_row, const int* in_col, int ny, int nu)
      : m_(m), cols_(cols), out_row_(out_row), in_col_(in_col), ny_(ny), nu_(nu) {}

  double& dy_du(OutputPort y, InputPort u, int i = 0, int j = 0) const {
    return at(out_row_[y.index] + i, in_col_[u.index] + j);
  }
  double& dy_dx(OutputPort y, State s, int i = 0, int j = 0) const {
    return at(out_row_[y.index] + i, nu_ + s.offset + j);
  }
  double& df_du(State s, InputPort u, int i = 0, int j = 0) const {
    return at(ny_ + s.offset + i, in_col_[u.index] + j);
  }
  double& df_dx(State s, State r, int i = 0, int j = 0) const {
    return at(ny_ + s.offset + i, nu_ + r.offset + j);
  }

 private:
  double& at(int row, int col) const { return m_[static_cast<size_t>(row) * cols_ + col]; }
  double* m_;
  int cols_;
  const int* out_row_;
  const int* in_col_;
  int ny_, nu_;
};

class Block {
 public:
  virtual ~Block() = default;
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  // Every block with no parameters inherits this empty schema.
  static void declare_params(ParamSchema&) {}

  // Writes every output from t, x and the inputs its outputs depend on.
  virtual void outputs(const Context& c) const = 0;
  // Writes dx/dt of every state. Blocks without states need not override. Always
  // called after `outputs` at the same (t, x, u, modes), so it may read this block's
  // own outputs (c.out) instead of computing them again.
  virtual void derivatives(const Context& c) const;
  // Called once at the start time, inputs already computed, before this block's
  // outputs are; may overwrite initial states (a filter starting at rest on its input).
  virtual void initialize(const Context& c) const;
  // Appends the times in [t0, t_end] where this block's outputs jump or kink; the
  // solver stops and restarts there so an edge is never smeared.
  virtual void discontinuities(double t0, double t_end, std::vector<double>& times) const;
  // Called at compile time with the resolved input widths; returns why they are
  // unacceptable (e.g. Sum's inputs differ), or "" when fine.
  virtual std::string check_widths(std::span<const int> input_widths) const;

  // --- Zero crossings and modes (only blocks that declare them) ---
  // Writes every declared surface g (c.zc) from t, x, inputs and modes. An event is a
  // sign change of g; the solver locates it. Called after the outputs at (t, x).
  virtual void zero_crossings(const Context& c) const;
  // Chooses the modes (c.set_mode) from the inputs and states, and from c.crossed()
  // at a located crossing (where g is zero up to rounding, so the value alone cannot
  // tell which side the signal is going to). Called at the start, at every event
  // instant (repeatedly, until no mode changes), and, when detection is off or
  // suspended for the block, before every evaluation of its outputs: the modes then
  // follow the signals directly, as a block without modes would.
  virtual void update_modes(const Context& c) const;
  // Once per located crossing of one of this block's surfaces, after the modes have
  // settled at the instant (update_modes until none changes, with c.crossed() set):
  // may reset the block's continuous states (c.set_x) or count (c.set_mode). The
  // engine then settles the modes again on the reset states, so update_modes sees
  // both the states before and after the reset and must be idempotent.
  virtual void on_crossing(const Context& c) const;

  // --- Discrete time (blocks with a discrete sample time) ---
  // At each sample hit, after `outputs` computed this hit's outputs from the current
  // discrete states and inputs: writes the next hit's states (c.xd_next).
  virtual void update(const Context& c) const;

  // --- Analytic partial derivatives (blocks that call declare_partials) ---
  // Writes this block's nonzero partials at (t, x, u, modes) into p (see Partials).
  // Called after the outputs at the same point; never called on a block that did not
  // declare them.
  virtual void partials(const Context& c, const Partials& p) const;
  bool provides_partials() const { return provides_partials_; }

  const std::vector<InputDecl>& inputs() const { return inputs_; }
  const std::vector<OutputDecl>& outputs_decl() const { return outputs_; }
  const std::vector<StateDecl>& states() const { return states_; }
  int num_states() const { return num_states_; }
  int find_input(const std::string& name) const;
  int find_output(const std::string& name) const;
  // True if output `out` depends directly on input `in`.
  bool feeds_through(int out, int in) const;
  const std::vector<ZeroCrossingDecl>& zero_crossings_decl() const { return zero_crossings_; }
  const std::vector<ModeDecl>& modes_decl() const { return modes_; }
  const std::vector<DiscreteStateDecl>& discrete_states() const { return discrete_states_; }
  bool is_hybrid() const {
    return !zero_crossings_.empty() || !modes_.empty() || !discrete_states_.empty() ||
           sample_time().is_discrete();
  }
  // The declared sample time, else continuous for blocks with states or without
  // inputs (sources vary with time), else inherited.
  SampleTime sample_time() const;
  InputRates input_rates() const { return input_rates_; }

 protected:
  Block() = default;
  InputPort declare_input(std::string name, Width width = 1, std::string unit = "");
  OutputPort declare_output(std::string name, Width width = 1,
                            Depends depends = Depends::all_inputs(), std::string unit = "");
  State declare_state(std::string name, double initial, double nominal, std::string unit = "",
                      int width = 1);
  // A surface of `width` elements (fixed, or Width::of(input)); see zero_crossings().
  ZeroCrossing declare_zero_crossing(std::string name, Width width = 1,
                                     Crossing direction = Crossing::Either);
  // An integer mode of `width` elements starting at `initial`; see update_modes().
  Mode declare_mode(std::string name, int initial = 0, Width width = 1);
  // A discrete state of `width` elements starting at `initial`; see update().
  DiscreteState declare_discrete_state(std::string name, double initial = 0.0, Width width = 1);
  void declare_sample_time(SampleTime st, InputRates inputs = InputRates::Same);
  // This block overrides `partials`: the model's Jacobian may then be analytic.
  void declare_partials() { provides_partials_ = true; }

 private:
  std::vector<InputDecl> inputs_;
  std::vector<OutputDecl> outputs_;
  std::vector<StateDecl> states_;
  int num_states_ = 0;
  std::vector<ZeroCrossingDecl> zero_crossings_;
  std::vector<ModeDecl> modes_;
  std::vector<DiscreteStateDecl> discrete_states_;
  bool sample_time_declared_ = false;
  SampleTime sample_time_;
  InputRates input_rates_ = InputRates::Same;
  bool provides_partials_ = false;
};

}  // namespace blocksim
