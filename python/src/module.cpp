// The compiled half of the `blocksim` package (blocksim/_core); blocksim/__init__.py
// is the other half (load(), Block, to_pandas).
#include "python/src/bindings.h"

#include "framework/version.h"

PYBIND11_MODULE(_core, m) {
  namespace bp = blocksim::python;
  m.doc() = "blocksim's engine: diagrams, runs, sweeps, tuning and Python blocks";
  m.attr("__version__") = BLOCKSIM_VERSION_STRING;
  bp::bind_errors(m);
  bp::bind_result(m);
  bp::bind_simulation(m);
  bp::bind_python_blocks(m);
}
