// A sweep through the cluster layer in one process: the CSV is the bytes
// write_sweep_csv gives for run_sweep's rows, whatever rank 0's threads; with
// --resume, the journalled runs are not run again (a doctored journal row shows up
// in the CSV as it is) and the torn last line is run again.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/cluster/cluster_sweep.h"
#include "framework/cluster/sweep_journal.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim::cluster {
namespace cluster_sweep_test {

using ::testing::HasSubstr;

using blocksim::testing::read_file;

class ClusterSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    diagram_ = DiagramTemplate::load(testing::write_file(
        "cluster_loop.xml", testing::first_order_loop_xml("cluster_loop", "2", "1e-2")));
    spec_.grid = {{"K", {"0.5", "1", "2", "not_a_name"}}};
    spec_.monte_carlo = 3;
    spec_.distributions = {{"x0", Distribution::Kind::Uniform, 0.5, 1.5}};
    spec_.metrics = "tracking";
    spec_.jobs = 2;
    expected_ = path("expected.csv");
    write_sweep_csv(expected_, spec_, run_sweep(*diagram_, spec_));
  }
  std::string path(const std::string& name) const { return (testing::scratch_dir() / name).string(); }
  ClusterSweepOptions options(const std::string& name) const {
    ClusterSweepOptions o;
    o.csv = path(name + ".csv");
    o.journal = path(name + ".journal");
    o.identity = sweep_identity(*diagram_, spec_, {});
    return o;
  }

  std::shared_ptr<const DiagramTemplate> diagram_;
  SweepSpec spec_;
  std::string expected_;
};

TEST_F(ClusterSweep, OneRankWritesRunSweepsCsvAndRemovesItsJournal) {
  Session one;
  ASSERT_EQ(one.size(), 1);
  for (int root_jobs : {-1, 1, 3}) {
    ClusterSweepOptions o = options("one");
    o.root_jobs = root_jobs;
    size_t calls = 0;
    ClusterSweepResult r = run_cluster_sweep(one, *diagram_, spec_, o, [&](size_t, size_t) { ++calls; });
    EXPECT_EQ(r.rows.size(), 12u);
    EXPECT_EQ(calls, 12u);
    EXPECT_EQ(read_file(o.csv), read_file(expected_)) << root_jobs;
    EXPECT_FALSE(std::filesystem::exists(o.journal));
  }
}

TEST_F(ClusterSweep, ResumeRunsOnlyWhatTheJournalLacks) {
  Session one;
  ClusterSweepOptions o = options("resumed");
  std::vector<SweepRow> rows = run_sweep(*diagram_, spec_);
  {
    JournalWriter w(o.journal, o.identity, rows.size());
    SweepRow doctored = rows[4];
    doctored.message = "from the journal";
    w.append(journal_line(doctored));
    w.append(journal_line(rows[7]));
    std::string torn = journal_line(rows[9]);
    w.append(torn.substr(0, torn.size() - 3));
  }
  o.resume = true;
  ClusterSweepResult r = run_cluster_sweep(one, *diagram_, spec_, o);
  EXPECT_EQ(r.resumed, 2u);
  EXPECT_TRUE(r.torn_tail);
  std::string csv = read_file(o.csv), expected = read_file(expected_);
  EXPECT_NE(csv, expected);
  EXPECT_THAT(csv, HasSubstr("\n4,1,"));
  EXPECT_THAT(csv, HasSubstr(",ok,from the journal,"));
  // Without the doctored row, the rest is the uninterrupted sweep's.
  rows[4].message = "from the journal";
  write_sweep_csv(path("doctored.csv"), spec_, rows);
  EXPECT_EQ(csv, read_file(path("doctored.csv")));
}

TEST_F(ClusterSweep, TheIdentityFollowsThePlanAndTheSettings) {
  std::string id = sweep_identity(*diagram_, spec_, {});
  SweepSpec other = spec_;
  other.seed = 2;
  EXPECT_NE(sweep_identity(*diagram_, other, {}), id);
  other = spec_;
  other.simulation.rtol = 1e-3;
  EXPECT_NE(sweep_identity(*diagram_, other, {}), id);
  EXPECT_NE(sweep_identity(*diagram_, spec_, {{"x0", "2"}}), id);
  other = spec_;
  other.jobs = 1;  // how it runs is not what it computes
  EXPECT_EQ(sweep_identity(*diagram_, other, {}), id);
}

}  // namespace
}  // namespace blocksim::cluster
