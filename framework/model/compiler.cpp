// compile(): checks a flat diagram, resolves port widths, orders the blocks along the
// feedthrough graph and lays out the signal buffer and state vector.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/model/compiled_model.h"
#include "framework/model/feedthrough_graph.h"
#include "framework/model/param_binding.h"
#include "framework/model/tearing.h"
#include "framework/text.h"

namespace blocksim {
namespace {

std::string describe_block(const BlockInstance& b) { return "'" + b.path + "' (" + b.type + ")"; }

// Every input connected exactly once.
void check_connections(const Diagram& d, const FeedthroughGraph& g) {
  std::vector<const Connection*> seen(g.num_inputs(), nullptr);
  for (const auto& c : d.connections()) {
    int gi = g.global_input(c.to);
    if (seen[gi]) {
      const Connection& first = *seen[gi];
      throw InputError(c.where, "input '" + d.input_name(c.to) + "' is connected twice: from '" +
                                    d.output_name(first.from) + "'" +
                                    (first.where.line ? " (line " + std::to_string(first.where.line) + ")" : "") +
                                    " and from '" + d.output_name(c.from) + "'");
    }
    seen[gi] = &c;
  }
  const auto& blocks = d.blocks();
  for (size_t b = 0; b < blocks.size(); ++b)
    for (size_t p = 0; p < blocks[b].block->inputs().size(); ++p)
      if (!seen[g.input_first(static_cast<int>(b)) + p])
        throw InputError(blocks[b].where,
                         "input '" + d.input_name({static_cast<int>(b), static_cast<int>(p)}) +
                             "' of block " + describe_block(blocks[b]) +
                             " is not connected; connect it or feed it a Constant" +
                             port_count_note(blocks[b].type, "inputs"));
}

struct Widths {
  std::vector<int> in, out;
};

// Propagates widths along connections to a fixed point; an inherited width nothing
// determines (a loop of inherited ports) becomes 1, as in Simulink.
Widths resolve_widths(const Diagram& d, const FeedthroughGraph& g) {
  Widths w{std::vector<int>(g.num_inputs(), 0), std::vector<int>(g.num_outputs(), 0)};
  const auto& blocks = d.blocks();
  auto sweep = [&]() {
    bool changed = false;
    for (size_t b = 0; b < blocks.size(); ++b) {
      const Block& block = *blocks[b].block;
      int i0 = g.input_first(static_cast<int>(b)), o0 = g.output_first(static_cast<int>(b));
      for (size_t i = 0; i < block.inputs().size(); ++i) {
        int& wi = w.in[i0 + i];
        if (wi) continue;
        const Width& spec = block.inputs()[i].width;
        int src = g.input_sources()[i0 + i];
        if (!spec.inherit) wi = spec.fixed;
        else if (src >= 0 && w.out[src]) wi = w.out[src];
        changed |= wi != 0;
      }
      for (size_t o = 0; o < block.outputs_decl().size(); ++o) {
        int& wo = w.out[o0 + o];
        if (wo) continue;
        const Width& spec = block.outputs_decl()[o].width;
        if (spec.sum_of_inputs) {
          int total = 0;
          bool known = true;
          for (size_t i = 0; i < block.inputs().size(); ++i) {
            known &= w.in[i0 + i] != 0;
            total += w.in[i0 + i];
          }
          if (known) wo = total;
        } else if (spec.same_as_input >= 0) {
          wo = w.in[i0 + spec.same_as_input];
        } else {
          wo = spec.fixed;
        }
        changed |= wo != 0;
      }
    }
    return changed;
  };
  for (;;) {
    while (sweep()) {
    }
    auto unresolved = std::find(w.in.begin(), w.in.end(), 0);
    if (unresolved == w.in.end()) break;
    *unresolved = 1;
  }
  for (int& wo : w.out)
    if (wo == 0) wo = 1;
  return w;
}

std::string at_line(const BlockInstance& b) {
  return b.where.line > 0 ? " (line " + std::to_string(b.where.line) + ")" : "";
}

// Where the width of global output `out` comes from, for a width mismatch: the block
// that sets it, back through the blocks that pass an input's width on (a Gain, an
// Integrator); "" when the output's own block sets it.
std::string output_width_origin(const Diagram& d, const FeedthroughGraph& g, int out) {
  std::vector<std::string> passed_on;
  for (size_t hops = 0; hops <= d.blocks().size(); ++hops) {
    const PortRef port = g.output_port(out);
    const BlockInstance& b = d.blocks()[static_cast<size_t>(port.block)];
    const Width& spec = b.block->outputs_decl()[static_cast<size_t>(port.port)].width;
    const int in = spec.same_as_input >= 0 ? g.input_first(port.block) + spec.same_as_input : -1;
    const int src = in >= 0 ? g.input_sources()[static_cast<size_t>(in)] : -1;
    const bool inherits = in >= 0 && b.block->inputs()[static_cast<size_t>(spec.same_as_input)].width.inherit;
    if (!inherits || src < 0) {
      if (passed_on.empty()) return " (set by block " + describe_block(b) + at_line(b) + ")";
      return " (set by block " + describe_block(b) + at_line(b) + ", passed on by " + join(passed_on) + ")";
    }
    passed_on.push_back("'" + b.path + "'");
    out = src;
  }
  return "";
}

void check_widths(const Diagram& d, const FeedthroughGraph& g, const Widths& w) {
  for (const auto& c : d.connections()) {
    int src = g.global_output(c.from), dst = g.global_input(c.to);
    if (w.out[src] != w.in[dst]) {
      const BlockInstance& sink = d.blocks()[static_cast<size_t>(c.to.block)];
      const bool fixed = !sink.block->inputs()[static_cast<size_t>(c.to.port)].width.inherit;
      throw InputError(c.where, "width mismatch: '" + d.output_name(c.from) + "' has width " +
                                    std::to_string(w.out[src]) + output_width_origin(d, g, src) + " but input '" +
                                    d.input_name(c.to) + "' takes width " + std::to_string(w.in[dst]) +
                                    (fixed ? " (set by block " + describe_block(sink) + at_line(sink) + ")" : ""));
    }
  }
  const auto& blocks = d.blocks();
  for (size_t b = 0; b < blocks.size(); ++b) {
    int i0 = g.input_first(static_cast<int>(b));
    std::span<const int> widths(w.in.data() + i0, blocks[b].block->inputs().size());
    if (std::string why = blocks[b].block->check_widths(widths); !why.empty())
      throw InputError(blocks[b].where, "block " + describe_block(blocks[b]) + ": " + why);
  }
}

// Each loop with its tearing (framework/model/tearing.h): the torn outputs, as global outputs.
struct TornLoop {
  std::vector<int> ports, torn;
};

std::vector<TornLoop> tear_loops(const FeedthroughGraph& g, const Widths& w) {
  std::vector<TornLoop> loops;
  for (auto& l : g.loops()) {
    std::vector<int> torn = choose_tearing(g.successors(), l, w.out);
    loops.push_back({std::move(l), std::move(torn)});
  }
  return loops;
}

AlgebraicLoop describe_loop(const Diagram& d, const FeedthroughGraph& g, const Widths& w, const TornLoop& l) {
  AlgebraicLoop loop;
  for (int o : l.ports) loop.ports.push_back(d.output_name(g.output_port(o)));
  for (int o : l.torn) {
    loop.tearing.push_back(d.output_name(g.output_port(o)));
    loop.unknowns += w.out[o];
  }
  loop.where = d.blocks()[g.output_port(l.ports.front()).block].where;
  return loop;
}

// Block evaluations for the outputs pass. A block whose outputs sit at different
// depths of the graph (a Chamber's pressure comes from its state, its volume from
// its input) is evaluated where each is needed; evaluations that nothing reads
// before the block's next one are merged away.
std::vector<int> evaluation_order(const FeedthroughGraph& g) {
  struct Eval {
    int block;
    std::vector<int> outputs;
  };
  std::vector<Eval> evals;
  for (int o : g.topological_order()) {
    int b = g.output_port(o).block;
    if (evals.empty() || evals.back().block != b) evals.push_back({b, {}});
    evals.back().outputs.push_back(o);
  }
  // Which evaluation computes (last writes) each output before position p: merging
  // evaluation j into the block's next one k is safe when no evaluation between j and
  // k reads an output of j.
  std::vector<int> eval_of_output(g.num_outputs(), -1);
  for (size_t j = 0; j < evals.size(); ++j)
    for (int o : evals[j].outputs) eval_of_output[o] = static_cast<int>(j);
  std::vector<bool> removed(evals.size(), false);
  // The block's next evaluation after each, from one backward sweep (a scan per
  // evaluation made compiling quadratic in the number of blocks). None after j is
  // removed yet when j's turn comes.
  int num_blocks = 0;
  for (const Eval& e : evals) num_blocks = std::max(num_blocks, e.block + 1);
  std::vector<size_t> next_of_block(evals.size());
  {
    std::vector<size_t> seen(num_blocks, evals.size());
    for (size_t j = evals.size(); j-- > 0;) {
      next_of_block[j] = seen[evals[j].block];
      seen[evals[j].block] = j;
    }
  }
  for (size_t j = 0; j < evals.size(); ++j) {
    const size_t k = next_of_block[j];
    if (k == evals.size()) continue;
    bool read_between = false;
    for (int o : evals[j].outputs)
      for (int consumer : g.successors()[o]) {
        int e = eval_of_output[consumer];
        if (e > static_cast<int>(j) && e < static_cast<int>(k)) read_between = true;
      }
    if (!read_between) {
      removed[j] = true;
      for (int o : evals[j].outputs) eval_of_output[o] = static_cast<int>(k);
      evals[k].outputs.insert(evals[k].outputs.end(), evals[j].outputs.begin(),
                              evals[j].outputs.end());
    }
  }
  // Then the other way: a later evaluation whose outputs depend only on what is
  // computed before the block's previous evaluation joins that one (a PID's u and
  // u_unsat placed apart by the sort).
  std::vector<std::vector<int>> preds(g.num_outputs());
  for (int o = 0; o < g.num_outputs(); ++o)
    for (int s : g.successors()[o]) preds[s].push_back(o);
  // The block's latest kept evaluation before k (those before k are final by then).
  std::vector<int> last_kept(num_blocks, -1);
  for (size_t k = 0; k < evals.size(); ++k) {
    if (removed[k]) continue;
    const int j = last_kept[evals[k].block];
    bool ready = j >= 0;
    if (ready)
      for (int o : evals[k].outputs)
        for (int p : preds[o]) ready &= eval_of_output[p] < j;
    if (!ready) last_kept[evals[k].block] = static_cast<int>(k);
    if (ready) {
      removed[k] = true;
      for (int o : evals[k].outputs) eval_of_output[o] = j;
      evals[j].outputs.insert(evals[j].outputs.end(), evals[k].outputs.begin(), evals[k].outputs.end());
    }
  }
  std::vector<int> order;
  for (size_t j = 0; j < evals.size(); ++j)
    if (!removed[j]) order.push_back(evals[j].block);
  return order;
}

}  // namespace

std::vector<AlgebraicLoop> find_algebraic_loops(const Diagram& diagram) {
  FeedthroughGraph g(diagram);
  Widths w = resolve_widths(diagram, g);
  std::vector<AlgebraicLoop> loops;
  for (const auto& l : tear_loops(g, w)) loops.push_back(describe_loop(diagram, g, w, l));
  return loops;
}

namespace {

// Signal buffer: every output port, contiguous, in global-output order; then one
// guess slot per element of each torn output, the algebraic unknowns.
void lay_out_signals(ModelLayout& L, const Diagram& d, const FeedthroughGraph& g, const Widths& w,
                     const std::vector<TornLoop>& loops) {
  L.out_offset.resize(g.num_outputs());
  int total = 0;
  for (int o = 0; o < g.num_outputs(); ++o) {
    L.out_offset[o] = total;
    total += w.out[o];
  }
  L.signal_names.resize(total);
  for (int o = 0; o < g.num_outputs(); ++o) {
    std::string name = d.output_name(g.output_port(o));
    for (int e = 0; e < w.out[o]; ++e)
      L.signal_names[L.out_offset[o] + e] = w.out[o] == 1 ? name : name + "[" + std::to_string(e + 1) + "]";
  }
  std::vector<int> guess_offset(g.num_outputs(), -1);
  LoopLayout& loop = L.loops;
  for (size_t k = 0; k < loops.size(); ++k) {
    loop.loops.push_back(describe_loop(d, g, w, loops[k]));
    for (int o : loops[k].torn) {
      guess_offset[o] = total;
      for (int e = 0; e < w.out[o]; ++e) {
        const std::string element = L.signal_names[L.out_offset[o] + e];
        loop.names.push_back(element);
        L.signal_names.push_back(element + " (algebraic loop unknown)");
        loop.computed.push_back(L.out_offset[o] + e);
        loop.guess.push_back(total++);
        loop.loop_of.push_back(static_cast<int>(k));
      }
    }
  }
  const size_t n_unknowns = loop.guess.size();
  // settle_loops' Newton solve is dense: n^2 doubles, n^3/3 flops per iteration.
  if (n_unknowns > static_cast<size_t>(kMaxLoopUnknowns))
    throw InputError("the algebraic loops have " + std::to_string(n_unknowns) + " unknowns, more than " +
                     std::to_string(kMaxLoopUnknowns) + " (their dense Newton solve would need " +
                     std::to_string(8.0 * static_cast<double>(n_unknowns * n_unknowns) / 1e9) +
                     " GB); break the loops with a state or a delay");
  L.num_signals = total;
  L.out_width = w.out;
  L.in_width = w.in;
  L.in_offset.resize(g.num_inputs());
  for (int i = 0; i < g.num_inputs(); ++i) {
    const int src = g.input_sources()[i];
    L.in_offset[i] = guess_offset[src] >= 0 ? guess_offset[src] : L.out_offset[src];
  }
}

// States: one vector, block by block.
void lay_out_states(ModelLayout& L, const Diagram& d, const FeedthroughGraph& g) {
  const auto& blocks = d.blocks();
  int x = 0;
  for (size_t b = 0; b < blocks.size(); ++b) {
    const Block& block = *blocks[b].block;
    L.slots.push_back({g.input_first(static_cast<int>(b)), g.output_first(static_cast<int>(b)), x});
    L.out_global_first.push_back(g.output_first(static_cast<int>(b)));
    for (const auto& s : block.states())
      for (int e = 0; e < s.width; ++e)
        L.state_names.push_back(blocks[b].path + "." + s.name +
                                (s.width == 1 ? "" : "[" + std::to_string(e + 1) + "]"));
    if (block.num_states() > 0) L.state_blocks.push_back(static_cast<int>(b));
    x += block.num_states();
  }
  L.num_states = x;
}

void lay_out_logs(ModelLayout& L, const Diagram& d, const FeedthroughGraph& g, const Widths& w) {
  for (const auto& l : d.logs()) {
    int o = g.global_output(l.signal);
    for (int e = 0; e < w.out[o]; ++e) {
      L.log_columns.push_back(w.out[o] == 1 ? l.column : l.column + "[" + std::to_string(e + 1) + "]");
      L.log_offsets.push_back(L.out_offset[o] + e);
      L.log_units.push_back(!l.unit.empty() ? l.unit
                                            : d.blocks()[l.signal.block].block->outputs_decl()[l.signal.port].unit);
    }
  }
}

}  // namespace

std::unique_ptr<CompiledModel> compile(Diagram diagram) {
  FeedthroughGraph g(diagram);
  check_connections(diagram, g);
  Widths w = resolve_widths(diagram, g);
  check_widths(diagram, g, w);
  // Algebraic loops: the consumers of each torn output read its guess slot, so the
  // graph without the edges out of torn outputs is acyclic and gives the order.
  const std::vector<TornLoop> loops = tear_loops(g, w);
  for (const auto& l : loops) g.cut(l.torn);

  auto layout = std::make_shared<ModelLayout>();
  ModelLayout& L = *layout;
  lay_out_signals(L, diagram, g, w, loops);
  lay_out_states(L, diagram, g);
  L.output_order = evaluation_order(g);
  for (int b : L.output_order) L.order_names.push_back(diagram.blocks()[b].path);
  lay_out_logs(L, diagram, g, w);
  lay_out_hybrid(L, diagram, g.input_sources());
  lay_out_conditionals(L, diagram);
  return std::unique_ptr<CompiledModel>(new CompiledModel(std::move(layout), std::move(diagram)));
}

std::unique_ptr<CompiledModel> compile(Diagram diagram, std::shared_ptr<const ModelLayout> layout) {
  // The structure is the layout's; only what a block checks of its own parameters
  // against the widths is left to check.
  const auto& blocks = diagram.blocks();
  for (size_t b = 0; b < blocks.size(); ++b) {
    std::span<const int> widths(layout->in_width.data() + layout->slots[b].in_first,
                                blocks[b].block->inputs().size());
    if (std::string why = blocks[b].block->check_widths(widths); !why.empty())
      throw InputError(blocks[b].where, "block " + describe_block(blocks[b]) + ": " + why);
  }
  return std::unique_ptr<CompiledModel>(new CompiledModel(std::move(layout), std::move(diagram)));
}

}  // namespace blocksim
