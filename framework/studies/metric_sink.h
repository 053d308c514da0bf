// The figures of a metric request (run_metrics.h) measured as a run's rows stream by:
// `run --metrics` on a run of any length. The step and tracking sets are computed
// one row at a time (metric_accumulators.h, the code measure_metrics runs too), in
// memory that does not grow with the run, and equal measure_metrics on the same rows
// to the last bit. What cannot be streamed is measured from the rows kept while the
// run is short: the travel set (its band is a fraction of the whole record's
// range), and step figures against a reference that leaves its stepped value later
// or a run that ends before its last output time (a Stop block), since the step
// figures take the reference's final value and the last second of the record.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/simulation/result.h"
#include "framework/simulation/row_sink.h"
#include "framework/studies/metric_accumulators.h"
#include "framework/studies/run_metrics.h"

namespace blocksim {

// InputError unless a given step time lies in the record [t_first, t_end): known
// before the solve from the output grid, so the run can refuse it up front.
void check_step_in_record(const std::optional<double>& step_time, double t_first, double t_end);

class MetricSink : public RowSink {
 public:
  // `request` resolved against the run's columns (resolve_metric_columns); `t_last`
  // the run's last output time [s]; the columns the request reads are also kept
  // (8 bytes a row and column) while the run has at most `keep_rows_up_to` rows
  // (the travel set keeps them always).
  MetricSink(MetricRequest request, double t_last, std::size_t keep_rows_up_to);
  void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) override;
  void write(const double* rows, std::size_t count) override;

  // What measure_metrics gives on the same rows, with its exceptions; InputError when
  // the figures need rows that were not kept (see above), saying why.
  MetricReport report() const;
  bool keeps_rows() const { return keeping_; }

 private:
  void add(double t, double x, double r);
  MetricReport from_kept_rows(const std::string& why) const;

  MetricRequest request_;
  double t_last_;
  std::size_t keep_up_to_;
  std::size_t signal_ = 0, reference_ = 0, width_ = 0;
  bool has_reference_ = false;
  SimulationResult kept_;
  std::unique_ptr<ColumnsSink> keeper_;
  bool keeping_ = true;
  std::size_t rows_ = 0;
  double t_first_ = 0.0, t_end_ = 0.0, r_last_ = 0.0;
  metrics::StepFinder finder_;
  // From the first row (a given step, a constant reference, or a reference that never
  // departs) and from the departure found in the reference.
  std::optional<metrics::StepAccumulator> step_first_, step_departed_;
  metrics::TrackingAccumulator tracking_first_, tracking_departed_;
};

}  // namespace blocksim
