// bench_paper: wall time of `blocksim reproduce-paper`'s two tables (paper::run_study:
// E2 step responses for Table 2, E3 tracking for Table 3, 24 runs), serially and on two
// threads, median of --reps studies each, and the speed-up. Target: under 5 s on two
// cores. Also checks that both thread counts give the same tables (runs are
// independent, so they must), and names the slowest runs, which bound the speed-up.
//
//   bench_paper [--reps N] [--json FILE] [--diagram-dir DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/bench/bench_options.h"
#include "tools/paper/paper_experiments.h"

namespace {

using namespace blocksim;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Series {
  int jobs = 0;
  std::vector<double> wall_s;
  double load_s = 0, solve_s = 0;  // summed over the runs of the last study
  paper::Study last;
};

Series run_series(const std::string& dir, int jobs, int reps) {
  Series s;
  s.jobs = jobs;
  paper::Options o;
  o.diagram_dir = dir;
  o.jobs = jobs;
  for (int i = 0; i < reps; ++i) {
    s.last = paper::run_study(o);
    s.wall_s.push_back(s.last.wall_seconds);
  }
  for (const auto& r : s.last.runs) {
    s.load_s += r.outcome.load_seconds;
    s.solve_s += r.outcome.result.solve_seconds;
  }
  return s;
}

void print_series(const Series& serial, const Series& parallel, int reps) {
  const double t1 = median(serial.wall_s), t2 = median(parallel.wall_s);
  std::printf("bench_paper: paper::run_study (Tables 2 and 3, %zu runs), median of %d studies; %u hardware threads\n\n",
              serial.last.runs.size(), reps, std::thread::hardware_concurrency());
  std::printf("%-6s %10s %10s %10s %14s %14s\n", "jobs", "median [s]", "min [s]", "max [s]",
              "sum load [s]", "sum solve [s]");
  for (const Series* s : {&serial, &parallel})
    std::printf("%-6d %10.3f %10.3f %10.3f %14.3f %14.3f\n", s->jobs, median(s->wall_s),
                *std::min_element(s->wall_s.begin(), s->wall_s.end()),
                *std::max_element(s->wall_s.begin(), s->wall_s.end()), s->load_s, s->solve_s);
  std::printf("\nspeed-up jobs=2 over jobs=1: %.2fx; target: under 5 s on 2 cores (%s)\n", t1 / t2,
              t2 < 5.0 ? "met" : "NOT met");

  // The slowest runs: with 24 runs on 2 threads the longest one bounds the wall time.
  std::vector<const paper::Run*> runs;
  for (const auto& r : serial.last.runs) runs.push_back(&r);
  std::sort(runs.begin(), runs.end(), [](const paper::Run* a, const paper::Run* b) {
    return a->outcome.result.solve_seconds > b->outcome.result.solve_seconds;
  });
  std::printf("slowest runs (jobs=1):");
  for (size_t i = 0; i < std::min<size_t>(4, runs.size()); ++i)
    std::printf("  %s %.0f ms (%ld steps)", runs[i]->name.c_str(), 1e3 * runs[i]->outcome.result.solve_seconds,
                runs[i]->outcome.result.stats.steps);
  std::printf("\n");
}

int run_bench_paper(const bench::CommonOptions& o) {
  const Series serial = run_series(o.diagram_dir, 1, o.reps);
  const Series parallel = run_series(o.diagram_dir, 2, o.reps);
  const double t1 = median(serial.wall_s), t2 = median(parallel.wall_s);
  print_series(serial, parallel, o.reps);
  const bool same = paper::tables_json(serial.last)["table2"] == paper::tables_json(parallel.last)["table2"] &&
                    paper::tables_json(serial.last)["table3_rmse_mm"] ==
                        paper::tables_json(parallel.last)["table3_rmse_mm"];
  std::printf("tables identical for jobs=1 and jobs=2: %s\n", same ? "yes" : "NO");
  if (!o.json.empty())
    bench::write_json(o.json, {{"repetitions", o.reps},
                               {"runs", serial.last.runs.size()},
                               {"jobs1_median_s", t1},
                               {"jobs2_median_s", t2},
                               {"jobs1_wall_s", serial.wall_s},
                               {"jobs2_wall_s", parallel.wall_s},
                               {"speedup", t1 / t2},
                               {"tables_identical", same}});
  return same ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"the reproduce-paper study serial against two threads", "bench_paper"};
  bench::CommonOptions o{3, "", BLOCKSIM_DIAGRAM_DIR};
  bench::add_common_options(app, o);
  return bench::run_bench(app, argc, argv, [&] { return run_bench_paper(o); });
}
