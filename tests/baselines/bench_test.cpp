// The benchmark runner and its writers: order, determinism over threads, errors.
#include "pedgait/baselines/bench.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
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

// No random sequence (count 0): the table has the scenarios' sections alone (it had a random
// section of zeros, "0 seeded random command sequences ... (seeds 11 to 11)")
TEST(RunBench, NoRandomSequenceGivesNoRandomSection) {
  BenchOptions o = small_options(1);
  o.count = 0;
  const BenchTable t = run_bench(o);
  ASSERT_EQ(t.sections.size(), 1u);
  EXPECT_EQ(t.sections[0].name, "straight");
  EXPECT_EQ(t.sections[0].rows[0].runs, 1);
  EXPECT_EQ(csv_of(t).find("random,"), std::string::npos);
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
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 24) << line;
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

TEST(RunBench, EveryRunOncePerTerrainSeedPooledInItsRow) {
  BenchOptions o = small_options(2);
  o.terrain_seeds = 3;
  o.terrain_seed = 40;
  o.simulator_name = "recording";
  o.worlds = "rough terrain, seeds 40 to 42";
  std::mutex mutex;
  std::vector<std::uint64_t> seeds;
  o.simulator = [&](const Robot& robot, std::uint64_t seed) -> std::unique_ptr<Simulator> {
    const std::lock_guard<std::mutex> lock(mutex);
    seeds.push_back(seed);
    return std::make_unique<KinematicSimulator>(robot);
  };
  const BenchPlan plan = plan_bench(o);
  // 3 gaits x (3 random sequences + 1 scenario) x 3 terrain seeds
  EXPECT_EQ(plan.jobs.size(), 3u * 4u * 3u);
  const BenchTable t = run_bench(o);
  ASSERT_EQ(seeds.size(), plan.jobs.size());
  for (std::uint64_t s : {40U, 41U, 42U}) {
    EXPECT_EQ(std::count(seeds.begin(), seeds.end(), s), 12) << s;
  }
  EXPECT_EQ(t.sections[0].rows[0].runs, 9);
  EXPECT_EQ(t.sections[1].rows[0].runs, 3);
  // the kinematic simulator is the same world whatever the seed: each run's three copies match
  EXPECT_NEAR(t.sections[1].rows[0].duration, 3 * 6.0, 0.1);
  EXPECT_DOUBLE_EQ(t.sections[1].rows[0].speed_fraction,
                   run_bench(small_options(1)).sections[1].rows[0].speed_fraction);
  // a simulator other than the kinematic one is named, and its broken runs counted
  std::ostringstream md;
  write_bench_markdown(md, t);
  const std::string text = md.str();
  EXPECT_NE(text.find("; simulator recording, rough terrain, seeds 40 to 42"), std::string::npos);
  EXPECT_NE(text.find("| runs breaking a check |"), std::string::npos);
  EXPECT_NE(text.find(" 0 of 9 |"), std::string::npos);
}

TEST(RunBench, TerrainSeedsMustBeOneOrMore) {
  BenchOptions o = small_options(1);
  o.terrain_seeds = 0;
  EXPECT_THROW(plan_bench(o), std::invalid_argument);
}

TEST(PoolRuns, CountsTheRunsThatBrokeALimitOfTheirSimulatorAndKeepsItsWorstMeasures) {
  RunSummary clean, broken;
  clean.max_tilt = 0.05;
  clean.max_slip = 0.004;
  broken.problems = 2;
  broken.max_tilt = 0.02;
  broken.max_slip = 0.03;
  const BenchRow row = pool_runs("g", {clean, broken, broken, clean});
  EXPECT_EQ(row.failed_runs, 2);
  EXPECT_DOUBLE_EQ(row.max_tilt, 0.05);
  EXPECT_DOUBLE_EQ(row.max_slip, 0.03);
  EXPECT_EQ(pool_runs("g", {clean}).failed_runs, 0);
}

TEST(SummarizeRun, TakesTheSimulatorsTiltAndSlip) {
  RunLog log;
  log.simulator_checks = {{"max_tilt", 0.1}, {"max_slip", 0.02}, {"stances", 8}};
  log.problems = {"tilt"};
  const RunSummary s = summarize_run(log);
  EXPECT_DOUBLE_EQ(s.max_tilt, 0.1);
  EXPECT_DOUBLE_EQ(s.max_slip, 0.02);
  EXPECT_EQ(s.problems, 1);
}

}  // namespace
}  // namespace pedgait::baselines
