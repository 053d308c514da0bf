// same_structure: whether a block laid out by an earlier compile still fits its
// layout (compile(Diagram, layout)).
#include "framework/model/compiled_model.h"

namespace blocksim {
namespace {

bool same_width(const Width& a, const Width& b) {
  return a.fixed == b.fixed && a.same_as_input == b.same_as_input && a.inherit == b.inherit &&
         a.sum_of_inputs == b.sum_of_inputs;
}

bool same_ports(const Block& a, const Block& b) {
  if (a.inputs().size() != b.inputs().size() || a.outputs_decl().size() != b.outputs_decl().size()) return false;
  for (size_t i = 0; i < a.inputs().size(); ++i) {
    const InputDecl &x = a.inputs()[i], &y = b.inputs()[i];
    if (x.name != y.name || !same_width(x.width, y.width) || x.unit != y.unit) return false;
  }
  for (size_t o = 0; o < a.outputs_decl().size(); ++o) {
    const OutputDecl &x = a.outputs_decl()[o], &y = b.outputs_decl()[o];
    if (x.name != y.name || !same_width(x.width, y.width) || x.unit != y.unit || x.depends.all != y.depends.all ||
        x.depends.inputs != y.depends.inputs)
      return false;
  }
  return true;
}

bool same_states(const Block& a, const Block& b) {
  if (a.states().size() != b.states().size() || a.num_states() != b.num_states()) return false;
  for (size_t s = 0; s < a.states().size(); ++s) {
    const StateDecl &x = a.states()[s], &y = b.states()[s];
    if (x.name != y.name || x.offset != y.offset || x.width != y.width) return false;
  }
  return true;
}

// Modes, surfaces and discrete states by name and width (their initial values are
// the run's), surfaces with their direction; the sample time and its input rule.
bool same_hybrid(const Block& a, const Block& b) {
  const auto &ma = a.modes_decl(), &mb = b.modes_decl();
  const auto &za = a.zero_crossings_decl(), &zb = b.zero_crossings_decl();
  const auto &da = a.discrete_states(), &db = b.discrete_states();
  if (ma.size() != mb.size() || za.size() != zb.size() || da.size() != db.size()) return false;
  for (size_t k = 0; k < ma.size(); ++k)
    if (ma[k].name != mb[k].name || !same_width(ma[k].width, mb[k].width)) return false;
  for (size_t k = 0; k < za.size(); ++k)
    if (za[k].name != zb[k].name || !same_width(za[k].width, zb[k].width) || za[k].direction != zb[k].direction)
      return false;
  for (size_t k = 0; k < da.size(); ++k)
    if (da[k].name != db[k].name || !same_width(da[k].width, db[k].width)) return false;
  const SampleTime sa = a.sample_time(), sb = b.sample_time();
  const bool same_time = sa.period == sb.period && sa.offset == sb.offset;
  return same_time && a.input_rates() == b.input_rates();
}

}  // namespace

bool same_structure(const Block& a, const Block& b) {
  return same_ports(a, b) && same_states(a, b) && same_hybrid(a, b);
}

}  // namespace blocksim
