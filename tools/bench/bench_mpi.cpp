// Rank 0's capacity as a coordinator, for the 1000-rank scaling model of
// docs/cluster.md: under `mpirun -n N bench_mpi`, rank 0 only coordinates and the
// other ranks answer every item at once with a journal-sized row, so the rate is
// what rank 0 can hand out and absorb (journal written, as in a sweep), not what
// they compute. Once with chunks of one item (the cost per message), once with the
// sweep's own chunk sizes (the cost per run).
//
//   mpirun -n 3 --oversubscribe build/bin/bench_mpi [--items N]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "framework/cluster/session.h"
#include "framework/cluster/sweep_journal.h"
#include "framework/cluster/work_pool.h"

using namespace blocksim;
using namespace blocksim::cluster;

namespace {

SweepRow tiny_row(size_t i) {
  SweepRow row;
  row.run.index = i;
  row.status = "ok";
  row.metrics = {0.123456789, 1.5e-3, 2.25, 0.0};
  row.stats.steps = 120;
  row.stats.rhs_evals = 150;
  return row;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timing {
  double wall = 0, cpu = 0;  // rank 0's wall time and its processor time (polling included)
};

Timing measure(WorkPool& pool, size_t items, size_t chunk_limit) {
  std::string journal_path = (std::filesystem::temp_directory_path() / "bench_mpi.journal").string();
  JournalWriter journal(journal_path, "bench", items);
  std::vector<size_t> all(items);
  for (size_t i = 0; i < items; ++i) all[i] = i;
  pool.set_chunk_limit(chunk_limit);
  auto start = std::chrono::steady_clock::now();
  double cpu_start = cpu_seconds();
  pool.run_round("", all, [&](size_t, const std::string& line) { journal.append(line); });
  Timing t;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.cpu = cpu_seconds() - cpu_start;
  journal.remove();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  size_t items = 200000;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--items") == 0) items = std::strtoul(argv[i + 1], nullptr, 10);
  Session session;
  WorkPool pool(session, 1, [](const std::string&) -> WorkPool::Compute {
    return [](size_t i) { return journal_line(tiny_row(i)); };
  }, 0);
  if (!session.is_root()) {
    pool.serve();
    return 0;
  }
  if (session.size() < 2) {
    std::fprintf(stderr, "bench_mpi: run it under mpirun with 2 or more ranks\n");
    pool.finish();
    return 2;
  }
  size_t per_message = std::max<size_t>(1000, items / 50);
  Timing one = measure(pool, per_message, 1);
  size_t chunks_before = pool.stats().chunks;
  Timing guided = measure(pool, items, 0);
  pool.finish();
  // On a busy machine the wall rate is the round trip of one message (the workers
  // wait for rank 0 to wake); rank 0's processor time per message is its capacity.
  auto rate = [](size_t n, double s) { return s > 0 ? static_cast<double>(n) / s : 0.0; };
  std::printf("bench_mpi: %d ranks (rank 0 coordinates only; the others answer at once)\n", session.size());
  std::printf("  chunks of 1 run:    %zu messages in %.3f s wall (%.0f/s), rank 0 busy %.3f s: capacity %.0f "
              "messages/s\n", per_message, one.wall, rate(per_message, one.wall), one.cpu, rate(per_message, one.cpu));
  std::printf("  the sweep's chunks: %zu runs in %zu chunks, %.3f s wall (%.0f runs/s), rank 0 busy %.3f s: capacity "
              "%.0f runs/s absorbed and journalled\n", items, pool.stats().chunks - chunks_before, guided.wall,
              rate(items, guided.wall), guided.cpu, rate(items, guided.cpu));
  return 0;
}
