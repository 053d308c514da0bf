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
#pragma once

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

// What a hook sees: time, its inputs, outputs, states and derivatives. Built by the
// engine per call from precomputed pointers; costs nothing to construct.
class Context {
 public:
  Context(double t, const double* const* in, const int* in_width, double* const* out,
          const int* out_width, const double* x, double* dx, double* x_mut = nullptr)
      : t_(t), in_(in), in_width_(in_width), out_(out), out_width_(out_width), x_(x),
        dx_(dx), x_mut_(x_mut) {}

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

  // Only during `initialize`: set a state from the inputs at the start time.
  void set_x(State s, double value, int i = 0) const;

 private:
  double t_;
  const double* const* in_;
  const int* in_width_;
  double* const* out_;
  const int* out_width_;
  const double* x_;
  double* dx_;
  double* x_mut_;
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
  // Writes dx/dt of every state. Blocks without states need not override.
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

  const std::vector<InputDecl>& inputs() const { return inputs_; }
  const std::vector<OutputDecl>& outputs_decl() const { return outputs_; }
  const std::vector<StateDecl>& states() const { return states_; }
  int num_states() const { return num_states_; }
  int find_input(const std::string& name) const;
  int find_output(const std::string& name) const;
  // True if output `out` depends directly on input `in`.
  bool feeds_through(int out, int in) const;

 protected:
  Block() = default;
  InputPort declare_input(std::string name, Width width = 1, std::string unit = "");
  OutputPort declare_output(std::string name, Width width = 1,
                            Depends depends = Depends::all_inputs(), std::string unit = "");
  State declare_state(std::string name, double initial, double nominal, std::string unit = "",
                      int width = 1);

 private:
  std::vector<InputDecl> inputs_;
  std::vector<OutputDecl> outputs_;
  std::vector<StateDecl> states_;
  int num_states_ = 0;
};

}  // namespace blocksim
