#include "framework/studies/metric_sink.h"

#include <algorithm>
#include <stdexcept>

#include "framework/error.h"
#include "framework/text.h"

namespace blocksim {

namespace {
std::size_t index_of(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw InputError("no logged column '" + name + "' (columns: " + join(columns) + ")");
  return static_cast<std::size_t>(it - columns.begin());
}
}  // namespace

MetricSink::MetricSink(MetricRequest request, double t_last, std::size_t keep_rows_up_to)
    : request_(std::move(request)), t_last_(t_last), keep_up_to_(keep_rows_up_to) {
  metric_set(request_.set);
  if (request_.set == "step") {
    // The final value is the constant's, else the reference's at the step (held to the end).
    metrics::StepAccumulator::Setup setup{request_.step_time, request_.ref_value, std::nullopt, t_last, 1.0};
    step_first_.emplace(setup);
    setup.step_time.reset();
    if (!request_.step_time && !request_.ref_value) step_departed_.emplace(setup);
  }
  if (request_.step_time) tracking_first_.set_step_time(*request_.step_time);
}

void MetricSink::begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) {
  width_ = columns.size();
  signal_ = index_of(columns, request_.signal);
  has_reference_ = !request_.ref_value && request_.set != "travel";
  if (has_reference_) reference_ = index_of(columns, request_.reference);
  std::vector<std::string> kept{request_.signal};
  if (has_reference_) kept.push_back(request_.reference);
  keeper_ = std::make_unique<ColumnsSink>(kept_, kept);
  keeper_->begin(columns, units);
}

void MetricSink::write(const double* rows, std::size_t count) {
  if (keeping_ && request_.set != "travel" && rows_ + count > keep_up_to_) {
    keeping_ = false;  // long: the streamed figures only
    kept_.values = {};
  }
  if (keeping_) keeper_->write(rows, count);
  for (std::size_t i = 0; i < count; ++i) {
    const double* row = rows + i * width_;
    add(row[0], row[signal_], has_reference_ ? row[reference_] : request_.ref_value.value_or(0.0));
  }
}

void MetricSink::add(double t, double x, double r) {
  if (request_.set == "travel") return;
  if (rows_++ == 0) {
    t_first_ = t;
    if (!request_.step_time) {
      tracking_first_.set_step_time(t);
      if (step_first_) step_first_->set_step_time(t);
    }
  }
  t_end_ = t;
  r_last_ = r;
  const bool departs = !request_.step_time && !request_.ref_value && finder_.add(t, r);
  if (departs) {
    tracking_departed_.set_step_time(t);
    if (step_departed_) step_departed_->set_step_time(t);
  }
  if (step_first_) step_first_->add(t, x, r);
  if (step_departed_) step_departed_->add(t, x, r);
  tracking_first_.add(t, r - x);
  tracking_departed_.add(t, r - x);
}

void check_step_in_record(const std::optional<double>& step_time, double t_first, double t_end) {
  if (step_time && !(*step_time >= t_first && *step_time < t_end))
    throw InputError("the step time " + message_number(*step_time) + " s is outside the record [" +
                     message_number(t_first) + ", " + message_number(t_end) + ") s");
}

MetricReport MetricSink::from_kept_rows(const std::string& why) const {
  if (keeping_) return measure_metrics(request_, kept_);
  throw InputError("the " + request_.set + " metrics of a run of more than " + std::to_string(keep_up_to_) +
                   " rows are measured as the rows stream, and " + why +
                   ": measure them from the output file (blocksim's Python module, metrics.h)");
}

MetricReport MetricSink::report() const {
  if (request_.set == "travel") return from_kept_rows("the travel band needs the whole record");
  if (rows_ < 2) throw std::invalid_argument("metrics need at least 2 rows, got " + std::to_string(rows_));
  check_step_in_record(request_.step_time, t_first_, t_end_);
  const bool departed = finder_.departure().has_value();
  MetricReport report;
  report.request = request_;
  report.step_found = departed;
  report.step.time = request_.step_time ? *request_.step_time : departed ? *finder_.departure() : t_first_;
  report.step.final_value = request_.ref_value ? *request_.ref_value : r_last_;
  std::vector<std::optional<double>> values;
  if (request_.set == "step") {
    const metrics::StepAccumulator& step = departed && step_departed_ ? *step_departed_ : *step_first_;
    if (!step.reference_held())
      return from_kept_rows("the reference '" + request_.reference + "' leaves the value it steps to later on");
    if (t_end_ != t_last_)
      return from_kept_rows("the run ended at t = " + message_number(t_end_) + " s, before its last output time " +
                            message_number(t_last_) + " s");
    values = step_set_values(step.finish());
  } else {
    values = tracking_set_values((departed ? tracking_departed_ : tracking_first_).finish());
  }
  set_values(report, values);
  return report;
}

}  // namespace blocksim
