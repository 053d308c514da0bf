// libFuzzer target: the XML loader and the compiler. The input is a diagram, then
// (after lines "====") the texts of two libraries, written as lib1.xml and lib2.xml
// in the sandbox beside the diagram so that <include file="lib1.xml"/> finds them.
// Bad input must end in InputError; anything else escaping, a crash, a sanitizer
// report, a hang or runaway memory is a finding.
#include <cstdint>

#include "fuzz/fuzz_targets.h"

#include "framework/error.h"
#include "framework/loader/xml_loader.h"
#include "framework/model/compiled_model.h"
#include "fuzz/fuzz_support.h"

int blocksim::fuzzing::xml_loader_input(const uint8_t* data, size_t size) {
  using namespace blocksim;
  const std::vector<std::string> texts = fuzzing::split_input(data, size, 3);
  const auto& dir = fuzzing::sandbox();
  fuzzing::write_text(dir / "lib1.xml", texts.size() > 1 ? texts[1] : "<library/>");
  fuzzing::write_text(dir / "lib2.xml", texts.size() > 2 ? texts[2] : "<library/>");
  try {
    LoadedDiagram loaded = load_diagram_text(texts[0], (dir / "diagram.xml").string());
    compile(std::move(loaded.diagram));
  } catch (const InputError&) {
  }
  return 0;
}
