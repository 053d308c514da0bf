#include "framework/cluster/cluster_sweep.h"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "framework/cluster/sweep_journal.h"
#include "framework/cluster/work_pool.h"
#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/solvers/solver_choices.h"

namespace blocksim::cluster {

namespace {

template <class T>
void describe(std::ostream& out, const char* name, const std::optional<T>& v) {
  if (!v) return;
  if constexpr (std::is_enum_v<T>)
    out << name << "=" << name_of(*v) << "\n";
  else
    out << name << "=" << *v << "\n";
}

}  // namespace

std::string sweep_identity(const DiagramTemplate& diagram, const SweepSpec& spec, const Overrides& base) {
  std::ostringstream d;
  d.precision(17);
  d << std::ifstream(diagram.file(), std::ios::binary).rdbuf() << "\n";
  for (const auto& [name, value] : base) d << "base " << name << "=" << value << "\n";
  for (const auto& run : plan_sweep(spec)) {
    d << "run";
    for (const auto& [name, value] : run.values) d << " " << name << "=" << value;
    d << "\n";
  }
  d << "metrics " << spec.metrics << " " << spec.signal << " " << spec.reference << "\n";
  const SimulationOverrides& sim = spec.simulation;
  describe(d, "t_end", sim.t_end);
  describe(d, "rtol", sim.rtol);
  describe(d, "atol", sim.atol);
  describe(d, "output_interval", sim.output_interval);
  describe(d, "max_step", sim.max_step);
  describe(d, "fixed_step", sim.fixed_step);
  describe(d, "solver", sim.solver);
  describe(d, "linear_solver", sim.linear_solver);
  describe(d, "jacobian", sim.jacobian);
  describe(d, "max_consecutive_crossings", sim.max_consecutive_crossings);
  if (sim.output_times)
    for (double t : *sim.output_times) d << "output_time " << t << "\n";
  d << "zero_crossing " << !sim.no_zero_crossing << "\n";
  for (const auto& state : sim.initial_values) d << "initial " << state.name << "=" << state.value << "\n";
  return journal_identity(d.str());
}

namespace {

// Rank 0's part: the journal read and continued, the rows gathered, the CSV written.
// An error before the round (a journal of another sweep, one that cannot be written)
// lets the other ranks go, then ends this one as usual; one during the round, while
// the others compute, ends the job (WorkPool::run_round); the CSV is written after
// the others are gone.
void gather_sweep(WorkPool& pool, const std::vector<SweepRun>& plan, const SweepSpec& spec,
                  const ClusterSweepOptions& options, const std::function<void(size_t, size_t)>& done,
                  ClusterSweepResult& result) {
  JournalContents journalled;
  std::unique_ptr<JournalWriter> journal;
  try {
    if (options.resume && std::filesystem::exists(options.journal))
      journalled = read_journal(options.journal, options.identity, plan.size());
    journal = std::make_unique<JournalWriter>(options.journal, options.identity, plan.size(),
                                              options.resume ? &journalled : nullptr);
  } catch (...) {
    pool.finish();
    throw;
  }
  result.resumed = journalled.rows.size();
  result.torn_tail = journalled.torn_tail;

  std::vector<SweepRow> rows(plan.size());
  std::vector<size_t> todo;
  for (size_t i = 0; i < plan.size(); ++i) {
    auto it = journalled.rows.find(i);
    if (it == journalled.rows.end()) {
      todo.push_back(i);
      continue;
    }
    rows[i] = std::move(it->second);
    rows[i].run = plan[i];
  }
  size_t finished = result.resumed;
  pool.run_round("", todo, [&](size_t i, const std::string& line) {
    std::optional<SweepRow> row = parse_journal_line(line.substr(0, line.size() - 1));
    if (!row || row->run.index != i) throw IoError("cluster: a rank sent a garbled row");
    if (row->status != "interrupted") journal->append(line);  // --resume runs it again
    rows[i] = std::move(*row);
    rows[i].run = plan[i];
    if (done) done(++finished, plan.size());
  });
  pool.finish();
  journal->close();
  write_sweep_csv(options.csv, spec, rows);
  // Interrupted: the CSV has every finished run (and says which were not), and the
  // journal stays for --resume.
  const bool cut = std::any_of(rows.begin(), rows.end(), [](const SweepRow& r) { return r.status == "interrupted"; });
  result.interrupted = cut ? (interrupt_signal() ? interrupt_signal() : SIGINT) : 0;
  if (!cut) journal->remove();
  result.rows = std::move(rows);
}

}  // namespace

ClusterSweepResult run_cluster_sweep(const Session& session, const DiagramTemplate& diagram, const SweepSpec& spec,
                                     const ClusterSweepOptions& options,
                                     const std::function<void(size_t, size_t)>& done) {
  const std::vector<SweepRun> plan = plan_sweep(spec);
  WorkPool pool(
      session, spec.jobs,
      [&](const std::string&) -> WorkPool::Compute {
        return [&](size_t i) { return journal_line(run_sweep_row(diagram, spec, plan[i])); };
      },
      options.root_jobs < 0 ? spec.jobs : options.root_jobs);
  ClusterSweepResult result;
  result.ranks = session.size();
  if (!session.is_root()) {
    pool.serve();
    return result;
  }
  result.threads = pool.total_threads();
  gather_sweep(pool, plan, spec, options, done, result);
  return result;
}

}  // namespace blocksim::cluster
