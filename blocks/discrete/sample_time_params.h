// The sample-time parameters every discrete block takes: Ts [s] > 0 and offset [s]
// in [0, Ts); hits at offset + k*Ts.
#pragma once

#include "framework/block.h"
#include "framework/param.h"

namespace blocksim::blocks {

void declare_sample_time_params(ParamSchema& s);
// ParamError naming 'offset' when it is not in [0, Ts).
SampleTime sample_time_from(const Params& p);

}  // namespace blocksim::blocks
