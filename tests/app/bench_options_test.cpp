// Tests of bench_options (app/baselines_cli.cpp) with the physics simulation: `bench-gaits --sim
// ode` runs its simulations in parallel and makes the same table whatever the number of threads.
#include "bench_options.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace pedgait::cli {
namespace {

std::string table_csv(const BenchRequest& rq, int threads) {
  baselines::BenchOptions o = bench_options(rq);
  o.scenarios.clear();  // the random set only: the paper scenarios are long in the physics
  o.threads = threads;
  std::ostringstream out;
  baselines::write_bench_csv(out, baselines::run_bench(o));
  return out.str();
}

BenchRequest physics_request() {
  BenchRequest rq;
  rq.simulator = "ode";
  rq.count = 2;
  rq.duration = 6;
  rq.gaits = {"trot", "creep"};
  rq.rules = "improved";
  rq.world.terrain = "rough";
  rq.world.seed = 5;
  rq.terrain_seeds = 2;
  return rq;
}

TEST(BenchOptions, PhysicsStudiesGiveTheSameTableOnOneThreadAndOnFour) {
  if (find_simulator("ode") == nullptr || !find_simulator("ode")->missing.empty()) {
    GTEST_SKIP() << "this build has no physics simulation";
  }
  const BenchRequest rq = physics_request();
  const std::string one = table_csv(rq, 1);
  EXPECT_EQ(table_csv(rq, 4), one);
  // 2 gaits, 2 sequences x 2 terrain seeds each: 4 runs of 6 s in each row
  EXPECT_NE(one.find("random,trot,4,"), std::string::npos) << one;
  EXPECT_NE(one.find("random,creep,4,"), std::string::npos) << one;
}

TEST(BenchOptions, TheTerrainSeedsAreDifferentWorlds) {
  if (find_simulator("ode") == nullptr || !find_simulator("ode")->missing.empty()) {
    GTEST_SKIP() << "this build has no physics simulation";
  }
  BenchRequest a = physics_request();
  a.terrain_seeds = 1;
  BenchRequest b = a;
  b.world.seed = 6;
  // (6 s: the robot leaves the flat pad around the start, where every seed is the same)
  // the planner's numbers may match (the feet touch down in the same cycles), the ground's not
  const auto last_two = [](const std::string& csv) {
    std::istringstream in(csv);
    std::string line, fields;
    std::getline(in, line);
    while (std::getline(in, line)) fields += line.substr(line.rfind(',', line.rfind(',') - 1)) + ";";
    return fields;
  };
  EXPECT_NE(last_two(table_csv(a, 2)), last_two(table_csv(b, 2)));
  // flat ground is one world whatever the seeds: one run per sequence
  BenchRequest flat = a;
  flat.world.terrain = "flat";
  flat.terrain_seeds = 3;
  const baselines::BenchOptions o = bench_options(flat);
  EXPECT_EQ(o.terrain_seeds, 1);
  EXPECT_EQ(o.worlds, "flat ground, 10 solver iterations");
}

TEST(BenchOptions, UnknownSimulatorIsNamed) {
  BenchRequest rq;
  rq.simulator = "bullet";
  try {
    (void)bench_options(rq);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--sim: unknown simulator 'bullet'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pedgait::cli
