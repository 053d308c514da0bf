// Python classes as block types. blocksim.register_block(name, cls) adds a type to
// the registry whose factory asks Python for an instance (blocksim/__init__.py's
// Block: the constructor records declare_input/declare_output/declare_state calls);
// PythonBlock replays those declarations as a C++ block and calls the instance's
// outputs(ctx) and derivatives(ctx) with a Context whose ports and states are NumPy
// views of the engine's buffers.
//
// Threads: the engine calls blocks with the GIL released (run, sweep and tune release
// it), so every call into Python takes it back (py::gil_scoped_acquire) and calls from
// parallel runs are serialised by it: a sweep with jobs > 1 is safe, its Python blocks
// just do not run in parallel. An exception in a hook becomes a solver failure at that
// time, with the Python error as its message; one in the constructor is bad input
// naming the block (FILE:LINE).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "framework/registry.h"
#include "python/src/bindings.h"

namespace blocksim::python {
namespace {

class PythonBlock;

// What a hook sees; valid only during the call (the views point into the engine's buffers).
struct BlockContext {
  const Context* context = nullptr;
  const PythonBlock* block = nullptr;
  const Context& get() const {
    if (!context) throw py::value_error("a blocksim Context is valid only during the hook it was passed to");
    return *context;
  }
};

class PythonBlock final : public Block {
 public:
  // With the GIL held.
  PythonBlock(std::string type, py::object instance) : type_(std::move(type)), instance_(std::move(instance)) {
    for (const auto& d : instance_.attr("_declarations").cast<py::list>()) declare(d.cast<py::tuple>());
    if (py::hasattr(instance_, "outputs")) outputs_ = instance_.attr("outputs");
    if (!states_.empty()) derivatives_ = instance_.attr("derivatives");
  }
  ~PythonBlock() override {
    py::gil_scoped_acquire gil;
    outputs_ = py::object();
    derivatives_ = py::object();
    instance_ = py::object();
  }

  void outputs(const Context& c) const override { call("outputs", outputs_, c); }
  void derivatives(const Context& c) const override {
    if (!states_.empty()) call("derivatives", derivatives_, c);
  }
  State state(int index) const {
    if (index < 0 || index >= static_cast<int>(states_.size())) throw py::index_error("no state " + std::to_string(index));
    return states_[static_cast<size_t>(index)];
  }

 private:
  void declare(const py::tuple& d) {
    const std::string kind = d[0].cast<std::string>(), name = d[1].cast<std::string>();
    if (kind == "input") {
      declare_input(name, d[2].is_none() ? Width::inherited() : Width(d[2].cast<int>()), d[3].cast<std::string>());
    } else if (kind == "output") {
      declare_output(name, d[2].cast<int>(), depends_of(d[3]), d[4].cast<std::string>());
    } else if (kind == "state") {
      states_.push_back(declare_state(name, d[2].cast<double>(), d[4].cast<double>(), d[5].cast<std::string>(),
                                      d[3].cast<int>()));
    } else {
      throw InputError("Python block " + type_ + ": unknown declaration '" + kind + "'");
    }
  }
  static Depends depends_of(const py::handle& feedthrough) {
    if (py::isinstance<py::bool_>(feedthrough)) return feedthrough.cast<bool>() ? Depends::all_inputs() : Depends::none();
    Depends d = Depends::none();
    for (const auto& port : feedthrough.cast<py::sequence>()) d.inputs.push_back(port.cast<int>());
    return d;
  }
  void call(const char* hook, const py::object& fn, const Context& c) const {
    std::string error;
    {
      py::gil_scoped_acquire gil;
      py::object ctx = py::cast(BlockContext{&c, this});
      try {
        fn(ctx);
      } catch (py::error_already_set& e) {
        error = e.what();
      }
      ctx.cast<BlockContext&>().context = nullptr;
    }
    if (!error.empty()) throw SolverError(c.time(), "Python block " + type_ + "." + hook + ": " + error);
  }

  std::string type_;
  py::object instance_, outputs_, derivatives_;
  std::vector<State> states_;
};

py::array view(const py::object& owner, const double* data, size_t n, bool writable) {
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(n)}, {py::ssize_t{sizeof(double)}}, data, owner);
  if (!writable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

template <typename Span>
py::array port_view(const py::object& self, int index, int count, Span (*of)(const Context&, int), bool writable) {
  if (index < 0 || index >= count) throw py::index_error("no port " + std::to_string(index));
  Span s = of(self.cast<BlockContext&>().get(), index);
  return view(self, s.data(), s.size(), writable);
}

std::span<const double> input_of(const Context& c, int i) { return c.in_vec(InputPort{i}); }
std::span<double> output_of(const Context& c, int i) { return c.out_vec(OutputPort{i}); }

// The registered Python factory, blocksim._create_block(type, params); kept for the
// interpreter's lifetime (never released, so no decref runs after finalisation).
PyObject* factory = nullptr;

std::unique_ptr<Block> create(const std::string& type, const ParamSchema& schema, const Params& params) {
  py::gil_scoped_acquire gil;
  try {
    py::dict values;
    for (const auto& spec : schema.specs()) values[py::str(spec.name)] = params.scalar(spec.name);
    py::object instance = py::reinterpret_borrow<py::object>(factory)(type, values);
    return std::make_unique<PythonBlock>(type, instance);
  } catch (py::error_already_set& e) {
    throw InputError("Python block " + type + ": " + e.what());
  } catch (const py::cast_error& e) {
    throw InputError("Python block " + type + ": a declaration has a value of the wrong type (" + e.what() + ")");
  }
}

void register_block(const std::string& name, const std::vector<std::tuple<std::string, std::string, std::string, std::string>>& parameters,
                    const std::string& doc, const py::object& make) {
  if (Registry::instance().find(name))
    throw InputError("block type '" + name + "' exists already (" +
                     (Registry::instance().find(name)->library) + "); choose another name");
  if (!factory) factory = make.inc_ref().ptr();
  BlockType t;
  t.name = name;
  t.library = "python";
  t.doc = doc;
  for (const auto& [param, default_text, unit, param_doc] : parameters) t.schema.scalar(param, unit, default_text, param_doc);
  t.create = [name, schema = t.schema](const Params& p) { return create(name, schema, p); };
  Registry::instance().add(std::move(t));
}

}  // namespace

void bind_python_blocks(py::module_& m) {
  py::class_<BlockContext>(m, "Context", "What a Python block's hook sees: time, port and state views.")
      .def_property_readonly("time", [](const BlockContext& c) { return c.get().time(); }, "t [s]")
      .def("input", [](const py::object& self, int port) {
        const BlockContext& c = self.cast<BlockContext&>();
        return port_view(self, port, static_cast<int>(c.block->inputs().size()), &input_of, false);
      }, py::arg("port"), "the input's values (read-only view)")
      .def("output", [](const py::object& self, int port) {
        const BlockContext& c = self.cast<BlockContext&>();
        return port_view(self, port, static_cast<int>(c.block->outputs_decl().size()), &output_of, true);
      }, py::arg("port"), "the output to write (a view)")
      .def("state", [](const py::object& self, int index) {
        const BlockContext& c = self.cast<BlockContext&>();
        return view(self, c.get().x_vec(c.block->state(index)).data(), static_cast<size_t>(c.block->state(index).width), false);
      }, py::arg("state"), "the state's values (read-only view)")
      .def("derivative", [](const py::object& self, int index) {
        const BlockContext& c = self.cast<BlockContext&>();
        return view(self, c.get().dx_vec(c.block->state(index)).data(), static_cast<size_t>(c.block->state(index).width), true);
      }, py::arg("state"), "d(state)/dt to write (a view)");
  m.def("_register_block", &register_block, py::arg("name"), py::arg("parameters"), py::arg("doc"), py::arg("factory"));
  m.def("block_types", [] {
    std::vector<std::string> names;
    for (const BlockType* t : Registry::instance().all()) names.push_back(t->name);
    return names;
  }, "every registered block type (built in, from block libraries, and Python)");
}

}  // namespace blocksim::python
