#include "framework/simulation/simulation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "framework/error.h"
#include "framework/simulation/simulator.h"
#include "framework/simulation/validate.h"

namespace blocksim {
std::vector<double> SimulationResult::column(const std::string& name) const {
  auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw std::out_of_range("no column '" + name + "'");
  size_t c = static_cast<size_t>(it - columns.begin());
  std::vector<double> v(rows());
  for (size_t r = 0; r < v.size(); ++r) v[r] = values[r * columns.size() + c];
  return v;
}

std::vector<double> output_times(const SimulationOptions& o) {
  validate(o);  // the last line of defence: every setting in range, whoever set it
  if (!(o.t_end > o.t0)) throw InputError("t_end must be greater than the start time");
  if (!o.output_times.empty()) {
    std::vector<double> t = o.output_times;
    std::sort(t.begin(), t.end());
    for (double ti : t)
      if (ti < o.t0 || ti > o.t_end) {
        std::ostringstream s;
        s << "output time " << ti << " is outside [" << o.t0 << ", " << o.t_end << "]";
        throw InputError(s.str());
      }
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
  }
  if (!(o.output_interval > 0)) throw InputError("output interval must be > 0");
  double n_real = (o.t_end - o.t0) / o.output_interval;
  if (n_real > 5e7) throw InputError("output interval gives more than 5e7 rows; use a larger one");
  auto n = static_cast<long>(std::floor(n_real + 1e-9));
  std::vector<double> t;
  t.reserve(n + 2);
  for (long k = 0; k <= n; ++k) t.push_back(o.t0 + static_cast<double>(k) * o.output_interval);
  if (o.t_end - t.back() > 1e-9 * o.output_interval) t.push_back(o.t_end);
  else t.back() = o.t_end;
  return t;
}

SimulationResult simulate(CompiledModel& model, const SimulationOptions& options) {
  return Simulator(model, options).run();
}

}  // namespace blocksim
