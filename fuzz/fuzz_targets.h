// The fuzz targets' bodies: each takes one input, must return for any input, and
// lets only a bug escape (a crash, a sanitizer report, an unexpected exception).
// fuzz_main.cpp makes each a libFuzzer target; tests/framework/
// fuzz_regressions_test.cpp runs the inputs kept in tests/fuzz_regressions/.
#pragma once

#include <cstddef>
#include <cstdint>

namespace blocksim::fuzzing {

int xml_loader_input(const uint8_t* data, size_t size);
int expression_input(const uint8_t* data, size_t size);
int parameter_file_input(const uint8_t* data, size_t size);
int cli_options_input(const uint8_t* data, size_t size);

}  // namespace blocksim::fuzzing
