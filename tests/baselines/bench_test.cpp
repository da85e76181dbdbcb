// The benchmark runner and its writers: order, determinism over threads, errors.
#include "pedgait/baselines/bench.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "pedgait/baselines/baselines.hpp"

namespace pedgait::baselines {
namespace {

BenchOptions small_options(int threads) {
  BenchOptions o;
  o.gaits = {"fixed-period", "simple-trot@2.4", "intermittent-trot"};
  o.count = 3;
  o.seed = 11;
  o.duration = 8;
  o.threads = threads;
  Scenario s;
  s.name = "straight";
  s.duration = 6;
  s.table = {{0, 0.2, 0}};
  o.scenarios = {s};
  o.make = [](const std::string& g) { return make_baseline(g, chariot3()); };
  return o;
}

std::string csv_of(const BenchTable& t) {
  std::ostringstream s;
  write_bench_csv(s, t);
  return s.str();
}

TEST(RunBench, OneSectionPerSetAndOneRowPerGaitInOrder) {
  const BenchTable t = run_bench(small_options(2));
  ASSERT_EQ(t.sections.size(), 2u);
  EXPECT_EQ(t.sections[0].name, "random");
  EXPECT_EQ(t.sections[1].name, "straight");
  for (const BenchSection& sec : t.sections) {
    ASSERT_EQ(sec.rows.size(), 3u);
    EXPECT_EQ(sec.rows[0].gait, "fixed-period");
    EXPECT_EQ(sec.rows[1].gait, "simple-trot@2.4");
    EXPECT_EQ(sec.rows[2].gait, "intermittent-trot");
  }
  EXPECT_EQ(t.sections[0].rows[0].runs, 3);
  EXPECT_NEAR(t.sections[0].rows[0].duration, 3 * 266 * 0.03, 1e-9);  // 266 whole cycles each
  EXPECT_EQ(t.sections[1].rows[0].runs, 1);
  // 0.2 m/s straight lies below every cap here: after the start the body follows the command
  for (const BenchRow& r : t.sections[1].rows) {
    EXPECT_GT(r.speed_fraction, 0.8) << r.gait;
    EXPECT_EQ(r.workspace_violations, 0) << r.gait;
  }
}

TEST(RunBench, TheTableDoesNotDependOnTheThreads) {
  EXPECT_EQ(csv_of(run_bench(small_options(1))), csv_of(run_bench(small_options(2))));
}

TEST(RunBench, UnknownGaitFailsBeforeAnyRun) {
  BenchOptions o = small_options(1);
  o.gaits.push_back("no-such-gait");
  EXPECT_THROW(run_bench(o), std::invalid_argument);
}

TEST(BenchWriters, CsvHasAHeaderAndALinePerRowMarkdownATablePerSection) {
  const BenchTable t = run_bench(small_options(2));
  std::istringstream csv(csv_of(t));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("set,gait,runs,duration,speed_fraction,", 0), 0u);
  int lines = 0;
  while (std::getline(csv, line)) {
    ++lines;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 21) << line;
  }
  EXPECT_EQ(lines, 6);
  std::ostringstream md;
  write_bench_markdown(md, t);
  const std::string text = md.str();
  EXPECT_NE(text.find("### random"), std::string::npos);
  EXPECT_NE(text.find("### straight"), std::string::npos);
  EXPECT_NE(text.find("| simple-trot@2.4 |"), std::string::npos);
  // 17 columns in every line of the tables, the header's included
  std::istringstream table_text(text);
  int table_lines = 0;
  while (std::getline(table_text, line)) {
    if (line.empty() || line[0] != '|') continue;
    ++table_lines;
    EXPECT_EQ(std::count(line.begin(), line.end(), '|'), 18) << line;
  }
  EXPECT_EQ(table_lines, 2 * (2 + 3));
  EXPECT_NE(text.find("| stall time [s] | stops | stop time [s] | spikes |"), std::string::npos);
}

}  // namespace
}  // namespace pedgait::baselines
