#include "framework/simulation/validate.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/error.h"
#include "framework/text.h"
#include "framework/model/compiled_model.h"

namespace blocksim {
namespace {

// "" when lo <= v <= hi (v finite), else the range in words.
std::string outside(double v, double lo, double hi, const char* unit = "") {
  if (std::isfinite(v) && v >= lo && v <= hi) return "";
  return "must be a number in [" + message_number(lo) + ", " + message_number(hi) + "]" + unit + ", got " + message_number(v);
}

std::string positive_at_most(double v, double hi, const char* unit) {
  if (std::isfinite(v) && v > 0 && v <= hi) return "";
  return "must be a number > 0 and <= " + message_number(hi) + unit + ", got " + message_number(v);
}

std::string whole_in(double v, double lo, double hi) {
  if (std::isfinite(v) && v >= lo && v <= hi && v == std::round(v)) return "";
  return "must be a whole number in [" + message_number(lo) + ", " + message_number(hi) + "], got " + message_number(v);
}

[[noreturn]] void fail(const std::string& name, const std::string& why) { throw InputError(name + ": " + why); }

void check(const std::string& name, double value) {
  if (std::string why = setting_problem(name, value); !why.empty()) fail(name, why);
}

}  // namespace

std::string setting_problem(const std::string& name, double v) {
  using namespace limits;
  if (name == "t_start" || name == "t_end" || name == "output_times") return outside(v, -kMaxAbsTime, kMaxAbsTime, " s");
  if (name == "rtol") return outside(v, kMinRtol, kMaxRtol);
  if (name == "atol") return outside(v, 0, 1e10);  // 0: the same as rtol
  if (name == "max_step") return outside(v, 0, 2 * kMaxAbsTime, " s");  // 0: unlimited
  if (name == "fixed_step" || name == "output_interval") return positive_at_most(v, 2 * kMaxAbsTime, " s");
  if (name == "max_steps") return whole_in(v, 1, kMaxMaxSteps);
  if (name == "chatter_interval") return outside(v, 0, 1, " s");
  if (name == "max_consecutive_crossings") return whole_in(v, 1, kMaxConsecutiveCrossings);
  return "is not a simulation setting";
}

void validate(const SimulationOptions& o) {
  using namespace limits;
  check("t_start", o.t0);
  check("t_end", o.t_end);
  if (!(o.t_end > o.t0)) fail("t_end", "t_end must be greater than the start time (" + message_number(o.t0) + " s)");
  check("rtol", o.solver.rtol);
  check("atol", o.solver.atol);
  check("max_step", o.solver.max_step);
  check("fixed_step", o.solver.fixed_step);
  check("max_steps", static_cast<double>(o.solver.max_steps));
  check("chatter_interval", o.chatter_interval);
  check("max_consecutive_crossings", o.max_consecutive_crossings);
  const double span = o.t_end - o.t0;
  if (o.output_times.empty()) {
    if (!(o.output_interval > 0)) fail("output_interval", "output interval must be > 0, got " + message_number(o.output_interval));
    check("output_interval", o.output_interval);
    if (span / o.output_interval > kMaxStreamedRows)
      fail("output_interval", "output interval " + message_number(o.output_interval) + " s gives more than " +
                                  message_number(kMaxStreamedRows) + " rows over " + message_number(span) + " s; use a larger one");
  } else {
    if (static_cast<double>(o.output_times.size()) > kMaxOutputRows)
      fail("output_times", "more than " + message_number(kMaxOutputRows) + " output times");
    for (double t : o.output_times) {
      check("output_times", t);
      if (t < o.t0 || t > o.t_end)
        fail("output_times", "output time " + message_number(t) + " is outside [" + message_number(o.t0) + ", " + message_number(o.t_end) + "]");
    }
  }
  if (o.solver.method == SolverMethod::Rk4 && span / o.solver.fixed_step > kMaxFixedSteps)
    fail("fixed_step", "rk4 step " + message_number(o.solver.fixed_step) + " s gives " + message_number(span / o.solver.fixed_step) +
                           " steps over " + message_number(span) + " s, more than " + message_number(kMaxFixedSteps) + "; use a larger one");
}

void validate_sample_rates(const CompiledModel& model, const SimulationOptions& o) {
  const double span = o.t_end - o.t0;
  // The loop tells hits apart to within eps (simulation.cpp): a shorter period merges them.
  const double eps = 1e-12 * std::max(1.0, std::abs(o.t_end));
  for (const SampleRate& rate : model.sample_rates()) {
    const std::string who = rate.blocks.empty() ? "a discrete rate" : "block '" + model.block_path(rate.blocks.front()) + "'";
    if (!(rate.period > 4 * eps))
      throw InputError(who + ": sample time " + message_number(rate.period) + " s is below the time resolution " + message_number(4 * eps) +
                       " s of a run to t_end = " + message_number(o.t_end) + " s");
    // The loop counts hits from time 0 in a long: k = ceil((t0 - offset) / period).
    if (std::abs(o.t0) / rate.period > 1e15)
      throw InputError(who + ": sample time " + message_number(rate.period) + " s is too short for a start at t = " + message_number(o.t0) +
                       " s (the hit count would pass 1e15)");
    if (span / rate.period > limits::kMaxSampleHits)
      throw InputError(who + ": sample time " + message_number(rate.period) + " s gives " + message_number(span / rate.period) +
                       " sample hits over " + message_number(span) + " s, more than " + message_number(limits::kMaxSampleHits));
  }
}

double result_memory_limit() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 4e9;
  return 0.5 * static_cast<double>(pages) * static_cast<double>(page);
}

void validate_kept_rows(size_t rows, size_t columns) {
  if (static_cast<double>(rows) > limits::kMaxOutputRows)
    throw InputError("output_interval: the output grid has " + message_number(static_cast<double>(rows)) +
                     " rows, more than the " + message_number(limits::kMaxOutputRows) +
                     " a result held in memory may have; use a larger output interval, or stream the rows to a "
                     "file (blocksim run)");
  validate_result_size(rows, columns);
}

void validate_result_size(size_t rows, size_t columns) {
  const double bytes = static_cast<double>(rows) * static_cast<double>(columns) * 8.0, limit = result_memory_limit();
  if (bytes <= limit) return;
  std::ostringstream s;
  s << "the result needs " << rows << " rows x " << columns << " columns x 8 bytes = " << bytes / 1e9
    << " GB, more than the limit of " << limit / 1e9
    << " GB (half of this machine's memory: the result is held whole before it is written); "
       "use fewer output times or log fewer signals";
  throw InputError(s.str());
}

}  // namespace blocksim
