#include "framework/studies/tuner.h"

#include "framework/module.h"

namespace blocksim {

const std::vector<std::string>& local_algorithms() {
  static const std::vector<std::string> names{"bobyqa", "sbplx", "neldermead", "cobyla"};
  return names;
}

const std::vector<std::string>& global_algorithms() {
  static const std::vector<std::string> names{"direct", "crs2"};
  return names;
}

TuneResult minimize(const std::vector<TunedParameter>& parameters, const TunerObjective& objective,
                    const TunerOptions& options) {
  return load_module<TunerModule>("nlopt", "tuning parameters (NLopt)").minimize(parameters, objective, options);
}

const char* bound_reached(const TunedParameter& p, double value) {
  const double margin = kBoundTolerance * (p.upper - p.lower);
  if (value <= p.lower + margin) return "lower";
  if (value >= p.upper - margin) return "upper";
  return nullptr;
}

}  // namespace blocksim
