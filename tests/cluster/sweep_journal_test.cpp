// The sweep journal: a row survives its line exactly (texts with tabs and newlines,
// absent and non-finite metrics, every digit of a double); a torn last line is
// ignored and cut off before appending; a bad line before the last, or the journal
// of another sweep, is an error naming the file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "framework/cluster/sweep_journal.h"
#include "framework/error.h"
#include "tests/framework/tuning_fixtures.h"

namespace blocksim::cluster {
namespace sweep_journal_test {

using ::testing::HasSubstr;

SweepRow sample_row(size_t index) {
  SweepRow row;
  row.run.index = index;
  row.status = index % 2 ? "failed" : "ok";
  row.message = index % 2 ? "solver failed at t = 0.5:\tstep\nback\\slash" : "";
  row.metrics = {0.1 + static_cast<double>(index) * 1e-17 + 1.0 / 3.0, std::nullopt,
                 std::numeric_limits<double>::infinity(), -0.0};
  row.stats.steps = 1234567890123;
  row.stats.rhs_evals = static_cast<long>(index);
  row.stats.restarts = -1;
  row.stats.root_evals = 7;
  return row;
}

void expect_same(const SweepRow& a, const SweepRow& b) {
  EXPECT_EQ(a.run.index, b.run.index);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  ASSERT_EQ(a.metrics.size(), b.metrics.size());
  for (size_t k = 0; k < a.metrics.size(); ++k) {
    ASSERT_EQ(a.metrics[k].has_value(), b.metrics[k].has_value()) << k;
    if (a.metrics[k]) {
      EXPECT_EQ(std::signbit(*a.metrics[k]), std::signbit(*b.metrics[k])) << k;
      EXPECT_EQ(*a.metrics[k], *b.metrics[k]) << k;
    }
  }
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  EXPECT_EQ(a.stats.rhs_evals, b.stats.rhs_evals);
  EXPECT_EQ(a.stats.restarts, b.stats.restarts);
  EXPECT_EQ(a.stats.root_evals, b.stats.root_evals);
}

std::string journal_path(const std::string& name) { return (testing::scratch_dir() / name).string(); }

TEST(SweepJournal, ALineGivesBackItsRowExactly) {
  for (size_t i : {0u, 1u}) {
    std::string line = journal_line(sample_row(i));
    ASSERT_EQ(line.back(), '\n');
    EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << "a newline of the message leaked";
    auto row = parse_journal_line(line.substr(0, line.size() - 1));
    ASSERT_TRUE(row);
    expect_same(*row, sample_row(i));
  }
  EXPECT_FALSE(parse_journal_line(journal_line(SweepRow{}))) << "the newline is not part of what parses";
}

TEST(SweepJournal, AnyChangedCharacterFailsTheChecksum) {
  std::string line = journal_line(sample_row(1));
  line.pop_back();
  for (size_t at = 0; at < line.size(); ++at) {
    std::string bad = line;
    bad[at] = bad[at] == 'x' ? 'y' : 'x';
    EXPECT_FALSE(parse_journal_line(bad)) << "changed at " << at << ": " << bad;
  }
  EXPECT_FALSE(parse_journal_line(line.substr(0, line.size() / 2)));
}

TEST(SweepJournal, ATornLastLineIsIgnoredAndCutOffBeforeAppending) {
  const std::string path = journal_path("torn.journal");
  {
    JournalWriter w(path, "id", 5);
    w.append(journal_line(sample_row(0)));
    w.append(journal_line(sample_row(3)));
    w.close();
  }
  std::uintmax_t whole = std::filesystem::file_size(path);
  std::string torn = journal_line(sample_row(4));
  std::ofstream(path, std::ios::app) << torn.substr(0, torn.size() - 5);

  JournalContents c = read_journal(path, "id", 5);
  EXPECT_TRUE(c.torn_tail);
  EXPECT_EQ(c.valid_bytes, whole);
  ASSERT_EQ(c.rows.size(), 2u);
  expect_same(c.rows.at(3), sample_row(3));

  {
    JournalWriter w(path, "id", 5, &c);
    w.append(journal_line(sample_row(2)));
  }
  JournalContents again = read_journal(path, "id", 5);
  EXPECT_FALSE(again.torn_tail);
  EXPECT_EQ(again.rows.size(), 3u);
  EXPECT_EQ(again.rows.count(2), 1u);
  EXPECT_EQ(again.rows.count(4), 0u);
}

TEST(SweepJournal, ABadLineBeforeTheLastAndAnotherSweepAreErrors) {
  const std::string path = journal_path("bad.journal");
  {
    JournalWriter w(path, "id", 5);
    w.append("0\tok\tgarbage\n");
    w.append(journal_line(sample_row(1)));
  }
  try {
    read_journal(path, "id", 5);
    FAIL() << "a corrupt journal was read";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":2: error: the journal is corrupt"));
  }
  EXPECT_THROW(read_journal(path, "other", 5), InputError);
  EXPECT_THROW(read_journal(path, "id", 6), InputError);
  // A run number outside the plan is corruption too.
  {
    JournalWriter w(path, "id", 2);
    w.append(journal_line(sample_row(3)));
    w.append(journal_line(sample_row(1)));
  }
  EXPECT_THROW(read_journal(path, "id", 2), InputError);
}

TEST(SweepJournal, IdentityDependsOnEveryByte) {
  EXPECT_EQ(journal_identity("a b"), journal_identity("a b"));
  EXPECT_NE(journal_identity("a b"), journal_identity("a c"));
  EXPECT_EQ(journal_identity("").size(), 16u);
}

}  // namespace
}  // namespace blocksim::cluster
