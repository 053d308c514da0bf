#include "tools/cli/progress_line.h"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "framework/text.h"
#include "tools/cli/tuning_options.h"

namespace blocksim::cli {

std::string g(double v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string point_text(const std::vector<std::string>& names, const std::vector<double>& x) {
  std::vector<std::string> items;
  for (size_t i = 0; i < names.size() && i < x.size(); ++i) items.push_back(names[i] + "=" + g(x[i], 5));
  return join(items, " ");
}

ProgressLine::ProgressLine(std::string command, std::string value_name, std::vector<std::string> names, bool quiet)
    : command_(std::move(command)),
      value_name_(std::move(value_name)),
      names_(std::move(names)),
      terminal_(stderr_is_terminal()),
      quiet_(quiet) {}

void ProgressLine::update(const ProgressStep& p) {
  if (quiet_) return;
  std::string best = p.best_feasible ? g(p.best_value, 5) : "none feasible";
  if (!terminal_) {
    std::string failure = p.failure.size() > 120 ? p.failure.substr(0, 117) + "..." : p.failure;
    std::string value = p.feasible ? g(p.value, 6) : "infeasible (" + (failure.empty() ? "?" : failure) + ")";
    std::fprintf(stderr, "%s: eval %d/%d [%s] %s = %s, best %s, %s\n", command_.c_str(), p.evaluation, p.budget,
                 p.stage.c_str(), value_name_.c_str(), value.c_str(), best.c_str(), point_text(names_, p.x).c_str());
    return;
  }
  const int width = 24;
  int filled = p.budget > 0 ? std::min(width, width * p.evaluation / p.budget) : 0;
  std::string bar = "[" + std::string(static_cast<size_t>(filled), '#') +
                    std::string(static_cast<size_t>(width - filled), '.') + "]";
  std::string line = bar + " " + std::to_string(p.evaluation) + "/" + std::to_string(p.budget) + " " + p.stage +
                     "  best " + best + "  " + point_text(names_, p.best_x);
  size_t cols = static_cast<size_t>(terminal_columns() - 1);
  if (line.size() > cols) line.resize(cols);
  std::fprintf(stderr, "\r%-*s", static_cast<int>(cols), line.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void ProgressLine::finish() {
  if (shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

}  // namespace blocksim::cli
