#include "blocks/discrete/sample_time_params.h"

#include <sstream>

#include "framework/error.h"

namespace blocksim::blocks {

void declare_sample_time_params(ParamSchema& s) {
  s.scalar("Ts", "s", std::nullopt, "sample time: the block runs at offset + k*Ts",
           checks::in_range(limits::kMinSampleTime, limits::kMaxSampleTime))
      .scalar("offset", "s", "0", "time of the first sample hit, in [0, Ts)", checks::nonnegative());
}

SampleTime sample_time_from(const Params& p) {
  const double ts = p.scalar("Ts"), offset = p.scalar("offset");
  if (!(offset < ts)) {
    std::ostringstream m;
    m << "parameter 'offset' (" << offset << " s) must be below the sample time Ts (" << ts << " s)";
    throw ParamError("offset", m.str());
  }
  return SampleTime::discrete(ts, offset);
}

}  // namespace blocksim::blocks
