#include "framework/studies/diagram_template.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "framework/expression.h"
#include "framework/loader/override_check.h"
#include "framework/model/param_binding.h"
#include "framework/loader/parameter_scope.h"
#include "framework/registry.h"

namespace blocksim {

struct DiagramTemplate::Scopes {
  std::vector<std::unique_ptr<ParameterScope>> scopes;  // as recipe_->scopes
};

// Entries are numbered across scopes: scope s's entry k is first[s] + k.
struct DiagramTemplate::Dependencies {
  std::vector<int> first;
  std::vector<std::vector<int>> of_entry;  // the entries an entry's text refers to
  struct Text {
    std::string param;
    std::vector<int> refers;  // the entries the text refers to
    bool always = false;      // names it could not resolve: evaluate it every time
  };
  std::vector<std::vector<Text>> of_block;  // per block, its expression texts
  std::vector<Params> params;               // each block's values with the base overrides
  std::vector<ParameterRecord> top;        // the diagram's parameters with the base overrides
  SimulationOptions simulation;            // <simulation> with the base overrides
  std::vector<int> of_simulation;          // the entries <simulation> refers to
  bool simulation_always = false;
};

std::shared_ptr<const DiagramTemplate> DiagramTemplate::load(const std::string& path, const LoadOptions& base) {
  std::shared_ptr<DiagramTemplate> t(new DiagramTemplate);
  LoadedDiagram loaded = load_diagram(path, base);
  t->path_ = path;
  t->file_ = loaded.file;
  t->name_ = loaded.diagram.name();
  t->base_ = base.overrides;
  t->recipe_ = loaded.recipe;  // already holds the base overrides
  t->layout_ = compile(std::move(loaded.diagram));
  t->find_dependencies();
  return t;
}

void DiagramTemplate::find_dependencies() {
  const DiagramRecipe& r = *recipe_;
  auto d = std::make_shared<Dependencies>();
  int n = 0;
  for (const auto& s : r.scopes) {
    d->first.push_back(n);
    n += static_cast<int>(s.entries.size());
  }
  // What NAME means in scope s, as ParameterScope::lookup resolves it.
  auto resolve = [&](int s, const std::string& name) {
    for (; s >= 0; s = r.scopes[s].parent)
      for (size_t k = 0; k < r.scopes[s].entries.size(); ++k)
        if (r.scopes[s].entries[k].name == name) return d->first[s] + static_cast<int>(k);
    return -1;
  };
  // The entries the `names` of a text refer to; false when it cannot tell.
  auto refers_by = [&](int s, const std::vector<std::string>& names, std::vector<int>& out) {
    for (const auto& name : names) {
      int e = resolve(s, name);
      if (e >= 0) out.push_back(e);
      else if (!builtin_constant(name)) return false;  // pi, e, inf: no entry to depend on
    }
    return true;
  };
  auto refers = [&](int s, const std::string& text, std::vector<int>& out) {
    try {
      return refers_by(s, expression_names(text), out);
    } catch (const ParamError&) {
      return false;
    }
  };
  d->of_entry.resize(n);
  for (size_t s = 0; s < r.scopes.size(); ++s)
    for (size_t k = 0; k < r.scopes[s].entries.size(); ++k) {
      const auto& e = r.scopes[s].entries[k];
      // An entry that cannot be resolved is never evaluated by the load (it would have
      // failed); an override replaces it before anything could use it.
      refers(e.eval_scope >= 0 ? e.eval_scope : static_cast<int>(s), e.text, d->of_entry[d->first[s] + k]);
    }
  std::unique_ptr<Scopes> scopes = evaluate_scopes({});
  const auto& blocks = layout_->diagram().blocks();
  for (size_t b = 0; b < blocks.size(); ++b) {
    const DiagramRecipe::Block& rb = r.blocks[b];
    const BlockType& t = Registry::instance().get(blocks[b].type);
    std::vector<Dependencies::Text> texts;
    for (const auto& [name, text] : rb.given) {
      const ParamSpec* spec = t.schema.find(name);
      // Numeric expressions and expression Texts (Fcn's expr) read the scope.
      if (spec && (spec->kind == ParamKind::Scalar || spec->kind == ParamKind::Integer ||
                   spec->kind == ParamKind::Vector || spec->own_names)) {
        Dependencies::Text x{name, {}, false};
        try {
          x.always = !refers_by(rb.scope, scope_names(*spec, text), x.refers);
        } catch (const ParamError&) {
          x.always = true;
        }
        texts.push_back(std::move(x));
      }
    }
    d->of_block.push_back(std::move(texts));
    d->params.push_back(bind_params(t.schema, rb.given, scopes->scopes[rb.scope]->lookup_function()));
  }
  for (const auto& [entry, value] : scopes->scopes.front()->evaluated()) {
    ParameterRecord record{entry.name, entry.text, entry.unit, value, "", "", "default", {}};
    for (const auto& recorded : r.scopes.front().entries)
      if (recorded.name == entry.name) record.doc = recorded.doc, record.origin = recorded.origin, record.set_at = recorded.set_at;
    d->top.push_back(std::move(record));
  }
  apply_simulation_attributes(r, *scopes->scopes.front(), d->simulation);
  for (const auto& [name, text] : r.simulation)
    if (name != "solver" && name != "linear_solver" && name != "jacobian")
      d->simulation_always = !refers(0, text, d->of_simulation) || d->simulation_always;
  deps_ = std::move(d);
}

namespace {
std::pair<std::string, std::string> split_name(const std::string& name) {
  auto slash = name.rfind('/');
  if (slash == std::string::npos) return {"", name};
  return {name.substr(0, slash), name.substr(slash + 1)};
}

const DiagramRecipe::Scope* find_scope(const DiagramRecipe& r, const std::string& path) {
  for (const auto& s : r.scopes)
    if (s.path == path) return &s;
  return nullptr;
}

bool defines(const DiagramRecipe::Scope& s, const std::string& name) {
  for (const auto& e : s.entries)
    if (e.name == name) return true;
  return false;
}
}  // namespace

std::unique_ptr<DiagramTemplate::Scopes> DiagramTemplate::evaluate_scopes(const Overrides& overrides,
                                                                        std::vector<int>* overridden) const {
  const DiagramRecipe& r = *recipe_;
  check_overrides(r, file_, overrides);
  std::vector<std::map<std::string, std::string>> by_scope(r.scopes.size());
  for (const auto& [full, value] : overrides) {
    auto [path, name] = split_name(full);
    const DiagramRecipe::Scope* s = find_scope(r, path);
    by_scope[static_cast<size_t>(s - r.scopes.data())][name] = value;
  }
  auto out = std::make_unique<Scopes>();
  for (size_t i = 0; i < r.scopes.size(); ++i) {
    const DiagramRecipe::Scope& s = r.scopes[i];
    auto scope = std::make_unique<ParameterScope>(s.label, s.parent >= 0 ? out->scopes[s.parent].get() : nullptr);
    for (const auto& e : s.entries) {
      scope->define(e.name, e.text, e.unit, e.where, e.eval_scope >= 0 ? out->scopes[e.eval_scope].get() : nullptr);
      if (auto o = by_scope[i].find(e.name); o != by_scope[i].end()) {
        scope->override_value(e.name, o->second);
        if (overridden) overridden->push_back(deps_->first[i] + static_cast<int>(&e - s.entries.data()));
      }
    }
    out->scopes.push_back(std::move(scope));
  }
  return out;
}

// The entries the overrides reach: theirs, and every one referring to a reached one.
std::vector<char> DiagramTemplate::reached_by(const std::vector<int>& overridden) const {
  const Dependencies& deps = *deps_;
  std::vector<char> reached(deps.of_entry.size(), 0);
  for (int e : overridden) reached[e] = 1;
  for (bool changed = !overridden.empty(); changed;) {
    changed = false;
    for (size_t e = 0; e < reached.size(); ++e)
      if (!reached[e])
        for (int on : deps.of_entry[e])
          if (reached[on]) {
            reached[e] = 1;
            changed = true;
            break;
          }
  }
  return reached;
}

// The blocks with the kept values, the texts the overrides reach evaluated again;
// not yet wired.
Diagram DiagramTemplate::construct_blocks(const Scopes& scopes, const std::vector<char>& reached) const {
  const Dependencies& deps = *deps_;
  const Diagram& layout = layout_->diagram();
  Diagram d(layout.name());
  for (size_t b = 0; b < layout.blocks().size(); ++b) {
    const BlockInstance& bi = layout.blocks()[b];
    const DiagramRecipe::Block& rb = recipe_->blocks[b];
    const BlockType& t = Registry::instance().get(bi.type);
    try {
      Params params = deps.params[b];
      for (const auto& text : deps.of_block[b]) {
        bool again = text.always;
        for (int on : text.refers) again = again || reached[on];
        if (again)
          params.set(text.param, parse_param_value(*t.schema.find(text.param), rb.given.at(text.param),
                                                   scopes.scopes[rb.scope]->lookup_function()));
      }
      d.add_block(bi.path, bi.type, t.create(params), bi.where);
    } catch (const ParamError& e) {
      throw InputError(bi.where, "block '" + bi.path + "' (" + bi.type + "): " + e.what());
    } catch (const InputError& e) {
      if (!e.where().file.empty()) throw;
      throw InputError(bi.where, "block '" + bi.path + "' (" + bi.type + "): " + e.message());
    }
  }
  return d;
}

DiagramInstance DiagramTemplate::instantiate(const Overrides& overrides) const {
  std::vector<int> overridden;
  std::unique_ptr<Scopes> scopes = evaluate_scopes(overrides, &overridden);
  const Dependencies& deps = *deps_;
  const std::vector<char> reached = reached_by(overridden);
  DiagramInstance inst;
  const ParameterScope& top = *scopes->scopes.front();
  const Diagram& layout = layout_->diagram();
  Diagram d = construct_blocks(*scopes, reached);
  // The diagram's parameters and <simulation>: evaluated again only where reached.
  inst.parameters = deps.top;
  for (size_t k = 0; k < inst.parameters.size(); ++k)
    if (reached[k]) {
      inst.parameters[k].value = *top.lookup(inst.parameters[k].name);
      inst.parameters[k].text = recipe_->scopes.front().entries[k].text;
      for (const auto& [name, text] : overrides)
        if (name == inst.parameters[k].name) inst.parameters[k].text = text;
    }
  bool simulation = deps.simulation_always;
  for (int on : deps.of_simulation) simulation = simulation || reached[on];
  if (simulation) apply_simulation_attributes(*recipe_, top, inst.simulation);
  else inst.simulation = deps.simulation;
  bool same = true;
  for (size_t b = 0; b < layout.blocks().size() && same; ++b)
    same = same_structure(*layout.blocks()[b].block, *d.blocks()[b].block);
  if (same) {
    // The connections and logs name ports by index: valid for blocks with the same ports.
    for (const auto& c : layout.connections()) d.connect(c.from, c.to, c.where);
    for (const auto& l : layout.logs()) d.log(l.signal, l.column, l.where, l.unit);
    for (const auto& g : layout.conditionals()) d.add_conditional(g);
    inst.model = compile(std::move(d), layout_->layout());
    inst.reused = true;
  } else {
    // A parameter changed some block's structure (ports, states, sample time): load
    // and compile this run from the file, as run_diagram would.
    LoadOptions options;
    options.overrides = base_;
    options.overrides.insert(options.overrides.end(), overrides.begin(), overrides.end());
    LoadedDiagram loaded = load_diagram(path_, options);
    inst.simulation = loaded.simulation;
    inst.parameters = std::move(loaded.parameters);
    inst.model = compile(std::move(loaded.diagram));
  }
  return inst;
}

RunOutcome DiagramTemplate::run(const Overrides& overrides, const SimulationOverrides& simulation) const {
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  DiagramInstance inst = instantiate(overrides);
  RunOutcome out;
  out.diagram_name = name_;
  out.file = file_;
  out.parameters = std::move(inst.parameters);
  out.options = inst.simulation;
  simulation.apply(out.options);
  out.load_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  out.num_blocks = inst.model->num_blocks();
  out.num_states = inst.model->num_states();
  for (const AlgebraicLoop& loop : inst.model->algebraic_loops()) out.algebraic_loops.push_back(loop.describe());
  out.units.push_back("s");
  for (const auto& u : inst.model->log_units()) out.units.push_back(u);
  out.result = simulate(*inst.model, out.options);
  return out;
}

bool DiagramTemplate::has_parameter(const std::string& name) const {
  auto [path, param] = split_name(name);
  const DiagramRecipe::Scope* s = find_scope(*recipe_, path);
  return s && defines(*s, param);
}

std::string DiagramTemplate::unknown_parameter_reason(const std::string& name) const {
  return unknown_parameter(*recipe_, name);
}

double DiagramTemplate::parameter_value(const std::string& name, const Overrides& overrides) const {
  if (std::string why = unknown_parameter(*recipe_, name); !why.empty()) throw InputError({file_, 0}, why);
  auto [path, param] = split_name(name);
  std::unique_ptr<Scopes> scopes = evaluate_scopes(overrides);
  const DiagramRecipe::Scope* s = find_scope(*recipe_, path);
  return *scopes->scopes[static_cast<size_t>(s - recipe_->scopes.data())]->lookup(param);
}

std::vector<ParameterRecord> DiagramTemplate::parameter_table(const Overrides& overrides) const {
  std::unique_ptr<Scopes> scopes = evaluate_scopes(overrides);
  std::vector<ParameterRecord> table;
  for (size_t i = 0; i < recipe_->scopes.size(); ++i) {
    const ParameterScope& scope = *scopes->scopes[i];
    for (const auto& e : recipe_->scopes[i].entries) {
      double value = std::numeric_limits<double>::quiet_NaN();  // a default no block uses may not evaluate
      try {
        value = *scope.lookup(e.name);
      } catch (const std::exception&) {
      }
      auto set = std::find_if(overrides.begin(), overrides.end(), [&](const auto& o) {
        return o.first == (recipe_->scopes[i].path.empty() ? e.name : recipe_->scopes[i].path + "/" + e.name);
      });
      table.push_back({e.name, set == overrides.end() ? e.text : set->second, e.unit, value, e.doc,
                       recipe_->scopes[i].path, set == overrides.end() ? e.origin : "override",
                       set == overrides.end() ? e.set_at : SourceLocation{}});
    }
  }
  return table;
}

std::vector<std::string> DiagramTemplate::top_level_parameters() const {
  std::vector<std::string> names;
  for (const auto& e : recipe_->scopes.front().entries) names.push_back(e.name);
  return names;
}

}  // namespace blocksim
