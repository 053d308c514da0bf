// reproduce-paper --report: the whole study as one HTML page (framework/io/html_report.h):
// Tables 2 and 3, then every run with its drawing (once per diagram), parameters,
// solver figures and plots.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "framework/io/html_report.h"
#include "tools/paper/paper_experiments.h"

namespace blocksim::cli {

// `studies`: (gains name, study), as reproduce-paper runs them. The report points
// into the studies' results, which must outlive it.
HtmlReport paper_report(const std::vector<std::pair<std::string, paper::Study>>& studies);

}  // namespace blocksim::cli
