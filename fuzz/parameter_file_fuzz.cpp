// libFuzzer target: parameter files (<parameters><param name value/>...), read from
// the sandbox as `run --params` reads them, then applied to a small diagram as
// overrides. Bad input must end in InputError.
#include <cstdint>

#include "fuzz/fuzz_targets.h"

#include "framework/error.h"
#include "framework/io/parameter_file.h"
#include "framework/loader/xml_loader.h"
#include "fuzz/fuzz_support.h"

namespace {
const char* const kDiagram = R"(<diagram name="lag">
  <parameters><param name="K" value="2"/><param name="tau" value="0.5"/></parameters>
  <block type="Step" name="u" time="0.1"/>
  <block type="TransferFunction" name="lag" num="K" den="tau, 1"/>
  <connect from="u" to="lag"/><log signal="lag" as="y"/>
</diagram>)";
}  // namespace

int blocksim::fuzzing::parameter_file_input(const uint8_t* data, size_t size) {
  using namespace blocksim;
  const auto path = fuzzing::sandbox() / "params.xml";
  fuzzing::write_text(path, std::string(reinterpret_cast<const char*>(data), size));
  try {
    ParameterFile file = read_parameter_file(path.string());
    LoadOptions options;
    options.overrides = file.overrides();
    options.override_locations = file.override_locations();
    load_diagram_text(kDiagram, (fuzzing::sandbox() / "lag.xml").string(), options);
  } catch (const InputError&) {
  }
  return 0;
}
