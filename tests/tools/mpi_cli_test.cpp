// `blocksim sweep` and `blocksim tune` under `mpirun -n 3 --oversubscribe`, against
// the same commands as one process with --jobs 1: the sweep's CSV and the tuner's
// parameter file are the same bytes; a sweep whose rank 0 is killed mid-way, or
// whose mpirun gets SIGINT or SIGTERM, resumes from its journal and ends with the
// uninterrupted CSV. Skipped without Open MPI.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim {
namespace mpi_cli_test {

namespace fs = std::filesystem;
using cli_testing::quote;
using cli_testing::slurp;
using ::testing::HasSubstr;

#ifdef BLOCKSIM_MPIEXEC
const std::string kMpirun = BLOCKSIM_MPIEXEC;
#else
const std::string kMpirun;
#endif

// mpirun's arguments for n ranks on this machine: more ranks than cores, and as
// root (CI containers) Open MPI's explicit consent.
std::vector<std::string> mpirun_args(int ranks) {
  std::vector<std::string> a{kMpirun, "-n", std::to_string(ranks), "--oversubscribe"};
  if (::geteuid() == 0) a.push_back("--allow-run-as-root");
  return a;
}

int lines_in(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// The rank of an Open MPI process, from its environment; -1 when it has none.
int mpi_rank_of(pid_t pid) {
  std::string env = slurp("/proc/" + std::to_string(pid) + "/environ");
  const std::string key = std::string("OMPI_COMM_WORLD_RANK=");
  for (size_t at = 0; at < env.size(); at = env.find('\0', at) + 1) {
    if (env.compare(at, key.size(), key) == 0) return std::stoi(env.substr(at + key.size()));
    if (env.find('\0', at) == std::string::npos) break;
  }
  return -1;
}

pid_t child_with_rank(pid_t parent, int rank) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string pid, comm, state;
    long ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid == parent && mpi_rank_of(std::stoi(name)) == rank) return std::stoi(name);
  }
  return -1;
}

// Starts argv[0] with argv, stderr to `err_path`, not waited for; its pid.
pid_t start(std::vector<std::string> argv, const std::string& err_path) {
  pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(err_path.c_str(), "w", stderr);
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    ::execv(c[0], c.data());
    ::_exit(127);
  }
  return pid;
}

class MpiCli : public cli_testing::CliTest {
 public:
  const std::string& loop() const { return loop_; }
  using CliTest::path;
  using CliTest::run;

 protected:
  void SetUp() override {
    if (kMpirun.empty() || !fs::exists(kMpirun)) GTEST_SKIP() << "no mpirun: blocksim was built without Open MPI";
    CliTest::SetUp();
    loop_ = path("loop.xml").string();
    std::ofstream(loop_) << testing::first_order_loop_xml("loop", "10", "1e-2");
  }

  // `mpirun -n ranks blocksim args...`, waited for.
 public:
  Result mpirun(int ranks, const std::vector<std::string>& args) const {
    std::vector<std::string> all = mpirun_args(ranks);
    all.push_back(cli_testing::kBinary);
    all.insert(all.end(), args.begin(), args.end());
    std::string cmd;
    for (const auto& a : all) cmd += (cmd.empty() ? "" : " ") + quote(a);
    std::string err = path("mpirun.err").string();
    cmd += " 2> " + quote(err);
    Result r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    char buffer[4096];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
    int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.err = slurp(err);
    return r;
  }

  std::string loop_;
};

TEST_F(MpiCli, SweepOnThreeRanksWritesTheCsvOfOneJob) {
  std::vector<std::string> args{"sweep", loop_, "--grid", "K=0.5,1,2,4,bad_name", "--monte-carlo", "7", "--dist",
                                "x0=normal(1,0.2)", "--seed", "5", "--metrics", "step", "-q"};
  auto with = [&](const std::vector<std::string>& extra) { return cli_testing::with_args(args, extra); };
  Result one = run(with({"--jobs", "1", "--out", path("one.csv")}));
  ASSERT_EQ(one.code, 0) << one.err;
  Result three = mpirun(3, with({"--jobs", "1", "--out", path("three.csv")}));
  ASSERT_EQ(three.code, 0) << three.err << three.out;
  EXPECT_EQ(three.out, "");  // -q on every rank
  std::string csv = slurp(path("one.csv"));
  EXPECT_EQ(lines_in(path("one.csv")), 1 + 5 * 7);
  EXPECT_THAT(csv, HasSubstr(",bad_name,"));  // the failed runs are rows
  EXPECT_EQ(slurp(path("three.csv")), csv);
  EXPECT_FALSE(fs::exists(path("three.csv.journal"))) << "the journal outlived the finished sweep";

  Result printed = mpirun(2, {"sweep", loop_, "--grid", "K=1,2,3", "--out", path("two.csv")});
  ASSERT_EQ(printed.code, 0) << printed.err;
  EXPECT_THAT(printed.out, HasSubstr("3 runs (3 ok, 0 solver failures, 0 bad input) on 2 ranks"));
}

TEST_F(MpiCli, TuneOnThreeRanksFindsWhatOneProcessFinds) {
  for (std::string method : {"direct", "crs2"}) {
    std::vector<std::string> args{"tune", loop_, "--vary", "K=0.2:5", "--vary", "x0=0.5:2", "--objective", "ise",
                                  "--experiment", "x0=1", "--experiment", "K=2; weight:0.5", "--global", method,
                                  "--max-evals", "40"};  // not -q: the report is what is compared
    std::vector<std::string> one = args, three = args;
    for (auto* a : {&one, &three}) a->insert(a->end(), {"--jobs", "1"});
    one.insert(one.end(), {"--out", path("one.xml").string()});
    three.insert(three.end(), {"--out", path("three.xml").string()});
    Result r1 = run(one);
    ASSERT_EQ(r1.code, 0) << r1.err;
    Result r3 = mpirun(3, three);
    ASSERT_EQ(r3.code, 0) << r3.err << r3.out;
    EXPECT_EQ(slurp(path("three.xml")), slurp(path("one.xml"))) << method;
    // The printed result too, from the first line's evaluation count to the parameters.
    auto result_of = [](const std::string& s) {
      size_t end_of_first = s.find('\n');
      return s.substr(0, s.find(" in ")) + s.substr(end_of_first, s.find("  parameters -> ") - end_of_first);
    };
    EXPECT_EQ(result_of(r3.out), result_of(r1.out)) << method;
    EXPECT_THAT(r3.out, HasSubstr("evaluations (0 infeasible)"));
  }
}

TEST_F(MpiCli, ASweepWhoseRankZeroIsKilledResumesToTheUninterruptedCsv) {
  // 60 runs of some 20 ms each: long enough to kill mid-way.
  std::vector<std::string> args{"sweep", loop_, "--grid", "K=0.5,2", "--monte-carlo", "30", "--dist",
                                "x0=uniform(0.5,1.5)", "--metrics", "tracking", "--output-interval", "1e-4",
                                "--jobs", "1", "-q"};
  auto with = [&](const std::vector<std::string>& extra) { return cli_testing::with_args(args, extra); };
  ASSERT_EQ(run(with({"--out", path("whole.csv")})).code, 0);

  const fs::path out = path("killed.csv"), journal = path("killed.csv.journal");
  std::vector<std::string> argv = mpirun_args(3);
  argv.push_back(cli_testing::kBinary);
  for (const auto& a : with({"--out", out.string()})) argv.push_back(a);
  pid_t mpirun_pid = start(argv, path("killed.err").string());
  ASSERT_GE(mpirun_pid, 0);
  // Wait for a tenth of the runs in the journal, then kill rank 0 with SIGKILL.
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines_in(journal) < 1 + 6 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  pid_t rank0 = child_with_rank(mpirun_pid, 0);
  ASSERT_GT(rank0, 0) << "rank 0 not found";
  ASSERT_EQ(::kill(rank0, SIGKILL), 0);
  int status = 0;
  ::waitpid(mpirun_pid, &status, 0);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the job ended well although rank 0 was killed";
  EXPECT_FALSE(fs::exists(out)) << "a CSV of a sweep that did not finish";
  int journalled = lines_in(journal) - 1;
  ASSERT_GE(journalled, 6);
  ASSERT_LT(journalled, 60) << "the sweep finished before the kill: make the runs longer";

  // A torn last line, as a kill in the middle of a write leaves it.
  std::ofstream(journal, std::ios::app) << "59\tok\t\t4,0x1p+0";
  Result resumed = mpirun(3, with({"--out", out.string(), "--resume"}));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(slurp(out), slurp(path("whole.csv")));
  EXPECT_FALSE(fs::exists(journal));
}

// A user's Ctrl-C (SIGINT) or a batch system's SIGTERM goes to mpirun, not to the
// ranks. Open MPI's mpirun (4.1) does not forward either as it is: it ends the job by
// sending every rank SIGTERM (SIGKILL after odls_base_sigkill_timeout). blocksim's
// ranks take that as any SIGTERM: runs under way stop, rank 0 writes the CSV with the
// finished runs and `interrupted` for the rest, keeps the journal and says so
// ("sweep interrupted (SIGTERM)", whichever signal mpirun got); mpirun itself exits 1.
// --resume then completes the CSV of an uninterrupted run.
void expect_signal_to_mpirun_resumes(MpiCli& test, int signal, const std::string& stem) {
  SCOPED_TRACE(stem);
  // 12 runs of some 0.2 s each: long enough for the signal to land mid-way (mpirun
  // passes it on about a second later).
  std::vector<std::string> args{"sweep", test.loop(), "--grid", "K=0.5,2", "--monte-carlo", "6", "--dist",
                                "x0=uniform(0.5,1.5)", "--metrics", "tracking", "--output-interval", "1e-5",
                                "--jobs", "1", "-q"};
  auto with = [&](const std::vector<std::string>& extra) { return cli_testing::with_args(args, extra); };
  const std::string whole = test.path(stem + "_whole.csv").string();
  ASSERT_EQ(test.run(with({"--out", whole})).code, 0);
  const fs::path out = test.path(stem + ".csv"), journal = test.path(stem + ".csv.journal");
  std::vector<std::string> argv = mpirun_args(2);
  argv.push_back(cli_testing::kBinary);
  for (const auto& a : with({"--out", out.string()})) argv.push_back(a);
  const std::string err_path = test.path(stem + ".err").string();
  pid_t mpirun_pid = start(argv, err_path);
  ASSERT_GE(mpirun_pid, 0);
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines_in(journal) < 1 + 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(::kill(mpirun_pid, signal), 0);
  int status = 0;
  ::waitpid(mpirun_pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << "mpirun's exit code for a job its signal ended";
  EXPECT_THAT(slurp(err_path), HasSubstr("blocksim: sweep interrupted (SIGTERM): " + out.string() +
                                         " has the finished runs; continue with --resume"));
  const int journalled = lines_in(journal) - 1;
  ASSERT_GE(journalled, 2);
  ASSERT_LT(journalled, 12) << "the sweep finished before the signal: make the runs longer";
  const std::string cut = slurp(out);
  int interrupted = 0;
  for (size_t at = cut.find(",interrupted,"); at != std::string::npos; at = cut.find(",interrupted,", at + 1))
    ++interrupted;
  EXPECT_EQ(interrupted, 12 - journalled) << cut;
  cli_testing::CliResult resumed = test.mpirun(2, with({"--out", out.string(), "--resume"}));
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(slurp(out), slurp(whole));
  EXPECT_FALSE(fs::exists(journal));
}

TEST_F(MpiCli, SigintToMpirunKeepsTheJournalAndResumesToTheUninterruptedCsv) {
  expect_signal_to_mpirun_resumes(*this, SIGINT, "sigint");
}

TEST_F(MpiCli, SigtermToMpirunKeepsTheJournalAndResumesToTheUninterruptedCsv) {
  expect_signal_to_mpirun_resumes(*this, SIGTERM, "sigterm");
}

TEST_F(MpiCli, ResumeRefusesTheJournalOfAnotherSweep) {
  ASSERT_EQ(run({"sweep", loop_, "--grid", "K=1,2", "--out", path("a.csv"), "--journal", path("j").string(), "-q"})
                .code,
            0);
  std::ofstream(path("j")) << "blocksim-sweep-journal 1 0123456789abcdef 2\n";
  Result r = mpirun(2, {"sweep", loop_, "--grid", "K=1,2,3", "--out", path("b.csv"), "--journal",
                        path("j").string(), "--resume", "-q"});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(path("j").string() + ":1: error: the journal is of another sweep"));
  EXPECT_FALSE(fs::exists(path("b.csv")));
}

}  // namespace
}  // namespace blocksim
