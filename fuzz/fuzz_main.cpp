// One libFuzzer entry point per executable: BLOCKSIM_FUZZ_TARGET names the body.
#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return blocksim::fuzzing::BLOCKSIM_FUZZ_TARGET(data, size);
}
