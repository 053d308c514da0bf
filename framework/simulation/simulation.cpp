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

OutputGrid::OutputGrid(const SimulationOptions& o) : t0_(o.t0), dt_(o.output_interval), t_end_(o.t_end) {
  validate(o);  // the last line of defence: every setting in range, whoever set it
  if (!(o.t_end > o.t0)) throw InputError("t_end must be greater than the start time");
  if (!o.output_times.empty()) {
    listed_ = o.output_times;
    std::sort(listed_.begin(), listed_.end());
    for (double ti : listed_)
      if (ti < o.t0 || ti > o.t_end) {
        std::ostringstream s;
        s << "output time " << ti << " is outside [" << o.t0 << ", " << o.t_end << "]";
        throw InputError(s.str());
      }
    listed_.erase(std::unique(listed_.begin(), listed_.end()), listed_.end());
    size_ = listed_.size();
    return;
  }
  if (!(o.output_interval > 0)) throw InputError("output interval must be > 0");
  double n_real = (o.t_end - o.t0) / o.output_interval;
  auto n = static_cast<std::size_t>(std::floor(n_real + 1e-9));
  // The last grid point is t_end itself when it lies within 1e-9 intervals of it;
  // otherwise t_end is one more row.
  const double last = o.t0 + static_cast<double>(n) * o.output_interval;
  size_ = n + (o.t_end - last > 1e-9 * o.output_interval ? 2 : 1);
}

double OutputGrid::operator[](std::size_t k) const {
  if (!listed_.empty()) return listed_[k];
  return k + 1 == size_ ? t_end_ : t0_ + static_cast<double>(k) * dt_;
}

std::vector<double> output_times(const SimulationOptions& o) {
  const OutputGrid grid(o);
  std::vector<double> t(grid.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = grid[k];
  return t;
}

SimulationResult simulate(CompiledModel& model, const SimulationOptions& options) {
  return Simulator(model, options).run();
}

SimulationResult simulate(CompiledModel& model, const SimulationOptions& options, const std::vector<RowSink*>& sinks) {
  return Simulator(model, options, sinks).run();
}

}  // namespace blocksim
