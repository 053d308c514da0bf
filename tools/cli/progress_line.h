// The progress of a study that evaluates points one after another (`tune`, `fit`) on
// stderr: a bar redrawn in place on a terminal, one line per evaluation otherwise
// (logs, CI), nothing with --quiet.
#pragma once

#include <string>
#include <vector>

namespace blocksim::cli {

struct ProgressStep {
  int evaluation = 0, budget = 0;
  std::string stage;
  std::vector<double> x;
  bool feasible = false;
  double value = 0;     // at x, when feasible
  std::string failure;  // why x is not
  bool best_feasible = false;
  double best_value = 0;
  std::vector<double> best_x;
};

// "3 s" style numbers with `digits` significant digits.
std::string g(double v, int digits = 6);
// "K=1.5 tau=0.3".
std::string point_text(const std::vector<std::string>& names, const std::vector<double>& x);

class ProgressLine {
 public:
  // `command` and `value_name` head the lines: "tune: eval 3/150 [stage] J = ...".
  ProgressLine(std::string command, std::string value_name, std::vector<std::string> names, bool quiet);
  ~ProgressLine() { finish(); }
  void update(const ProgressStep& step);
  void finish();  // ends the bar's line

 private:
  std::string command_, value_name_;
  std::vector<std::string> names_;
  bool terminal_, quiet_, shown_ = false;
};

}  // namespace blocksim::cli
