#include "framework/studies/run_metrics.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "framework/error.h"
#include "framework/near_names.h"
#include "framework/studies/metric_accumulators.h"
#include "framework/studies/metrics.h"
#include "framework/text.h"

namespace blocksim {

const std::vector<MetricName>& metric_set(const std::string& set) {
  static const std::vector<MetricName> step{{"rise_time", "s"},
                                            {"settling_time", "s"},
                                            {"overshoot_percent", "%"},
                                            {"steady_state_error", ""},
                                            {"peak_time", "s"}};
  static const std::vector<MetricName> tracking{{"rmse", ""}, {"ise", ""}, {"iae", ""}, {"itae", ""}};
  static const std::vector<MetricName> travel{{"extend_time", "s"}, {"retract_time", "s"}};
  if (set == "step") return step;
  if (set == "tracking") return tracking;
  if (set == "travel") return travel;
  throw InputError("unknown metric set '" + set + "' (step, tracking, travel)");
}

std::vector<std::string> metric_names(const std::string& set) {
  std::vector<std::string> names;
  for (const auto& m : metric_set(set)) names.push_back(m.name);
  return names;
}

std::vector<double> logged_column(const SimulationResult& result, const std::string& name,
                                  const std::string& needed_by) {
  try {
    return result.column(name);
  } catch (const std::out_of_range&) {
    throw InputError("no logged column '" + name + "' for " + needed_by + " (columns: " + join(result.columns) + ")");
  }
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The rule of resolve_metric_columns for a reference's name.
bool reads_as_reference(const std::string& name) {
  const std::string n = lower(name);
  return n == "ref" || n == "reference" || n == "setpoint" || ends_with(n, "_ref") || n.rfind("ref_", 0) == 0 ||
         ends_with(n, "_reference") || ends_with(n, "_setpoint");
}

bool has(const std::vector<std::string>& columns, const std::string& name) {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

std::string find_reference(const std::vector<std::string>& columns, const std::string& set) {
  std::vector<std::string> candidates;
  for (const auto& c : columns)
    if (c != "time" && reads_as_reference(c)) candidates.push_back(c);
  if (candidates.size() == 1) return candidates.front();
  if (candidates.empty())
    throw InputError("the " + set + " metrics need a reference, and no logged column reads as one (named ref, "
                     "setpoint, NAME_ref or ref_NAME; columns: " + join(columns) +
                     "): name the reference column or give a constant reference value");
  throw InputError("the " + set + " metrics need one reference, and several logged columns read as one: " +
                   quoted_list(candidates) + ": name the reference column");
}

std::string find_signal(const std::vector<std::string>& columns, const std::string& reference,
                        const std::string& set) {
  const std::string n = lower(reference);
  if (ends_with(n, "_ref") && has(columns, reference.substr(0, reference.size() - 4)))
    return reference.substr(0, reference.size() - 4);
  if (n.rfind("ref_", 0) == 0 && has(columns, reference.substr(4))) return reference.substr(4);
  std::vector<std::string> candidates;
  for (const auto& c : columns)
    if (c != "time" && c != reference && !reads_as_reference(c)) candidates.push_back(c);
  if (candidates.size() == 1) return candidates.front();
  throw InputError("the " + set + " metrics judge one logged signal, and " +
                   (candidates.empty() ? std::string("none is left besides the reference")
                                       : "it could be any of " + quoted_list(candidates)) +
                   ": name the signal column");
}

}  // namespace

MetricRequest resolve_metric_columns(const MetricRequest& request, const std::vector<std::string>& columns) {
  metric_set(request.set);  // an unknown set is an error before any column is looked at
  MetricRequest out = request;
  if (out.set == "travel") {  // an open-loop stroke: a signal, no reference
    if (out.signal.empty()) out.signal = find_signal(columns, "", out.set);
    return out;
  }
  if (out.ref_value && !out.reference.empty())
    throw InputError("the " + out.set + " metrics take a reference column ('" + out.reference +
                     "') or a constant reference value (" + message_number(*out.ref_value) + "), not both");
  if (out.ref_value && !std::isfinite(*out.ref_value))
    throw InputError("the constant reference value must be finite, got " + message_number(*out.ref_value));
  if (!out.ref_value && out.reference.empty()) out.reference = find_reference(columns, out.set);
  if (out.signal.empty()) out.signal = find_signal(columns, out.reference, out.set);
  return out;
}

namespace {

// The step the figures are measured from: given, found in the reference column, or
// the first sample against a constant.
metrics::Step metric_step(const MetricRequest& q, const std::vector<double>& t, const std::vector<double>& ref,
                          bool& found) {
  found = false;
  const double final_value = q.ref_value ? *q.ref_value : ref.back();
  if (q.step_time) {
    if (!(*q.step_time >= t.front() && *q.step_time < t.back()))
      throw InputError("the step time " + message_number(*q.step_time) + " s is outside the record [" +
                       message_number(t.front()) + ", " + message_number(t.back()) + ") s");
    return {*q.step_time, final_value};
  }
  if (q.ref_value) return {t.front(), final_value};
  const metrics::Step step = metrics::find_step(t, ref);
  found = step.time > t.front();
  return step;
}

// RMSE over the whole record (the paper's eq. 16 over [0, T]); ISE, IAE and ITAE over
// the record from the step, ITAE weighted by the time since it: before the step the
// reference has not asked anything, and a step between two samples would otherwise
// count as an error ramp over that interval.
std::vector<std::optional<double>> figures(const std::string& set, const std::vector<double>& t,
                                           const std::vector<double>& x, const std::vector<double>& ref,
                                           const metrics::Step& step) {
  if (set == "step") {
    return step_set_values(metrics::step_metrics(t, x, step));
  }
  metrics::TrackingAccumulator tracking;
  tracking.set_step_time(step.time);
  for (size_t i = 0; i < t.size(); ++i) tracking.add(t[i], ref[i] - x[i]);
  return tracking_set_values(tracking.finish());
}

}  // namespace

MetricReport measure_metrics(const MetricRequest& request, const SimulationResult& result) {
  MetricReport report;
  report.request = resolve_metric_columns(request, result.columns);
  const MetricRequest& q = report.request;
  const std::string needed_by = "the " + q.set + " metrics";
  const std::vector<double> t = logged_column(result, "time", needed_by);
  const std::vector<double> x = logged_column(result, q.signal, needed_by);
  if (q.set == "travel") {
    const metrics::TravelMetrics m = metrics::travel_metrics(t, x);
    set_values(report, {m.extend_time, m.retract_time});
    return report;
  }
  const std::vector<double> ref = q.ref_value ? std::vector<double>(t.size(), *q.ref_value)
                                              : logged_column(result, q.reference, needed_by);
  if (t.size() < 2)
    throw std::invalid_argument("metrics need at least 2 rows, got " + std::to_string(t.size()));
  report.step = metric_step(q, t, ref, report.step_found);
  set_values(report, figures(q.set, t, x, ref, report.step));
  return report;
}

std::vector<std::optional<double>> step_set_values(const metrics::StepMetrics& m) {
  return {m.rise_time, m.settling_time, m.overshoot_percent, m.steady_state_error, m.peak_time};
}

std::vector<std::optional<double>> tracking_set_values(const metrics::TrackingAccumulator::Figures& f) {
  return {f.rmse, f.ise, f.iae, f.itae};
}

void set_values(MetricReport& report, const std::vector<std::optional<double>>& values) {
  const auto& names = metric_set(report.request.set);
  for (size_t i = 0; i < names.size(); ++i) report.values.emplace_back(metric_key(names[i]), values[i]);
}

std::vector<std::optional<double>> metric_values(const std::string& set, const SimulationResult& result,
                                                 const std::string& signal, const std::string& reference) {
  std::vector<std::optional<double>> values;
  for (auto& keyed : measure_metrics({set, signal, reference, {}, {}}, result).values) values.push_back(keyed.second);
  return values;
}

std::string metric_key(const MetricName& metric) { return metric.name + (metric.unit == "s" ? "_s" : ""); }

std::vector<std::pair<std::string, std::optional<double>>> keyed_metric_values(
    const std::string& set, const SimulationResult& result, const std::string& signal, const std::string& reference) {
  return measure_metrics({set, signal, reference, {}, {}}, result).values;
}

}  // namespace blocksim
