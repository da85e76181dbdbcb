// The options of `pedgait bench-gaits`, shared with the Python sweep (examples/python/sweep.py),
// so that a sweep spread over processes or machines makes the same table.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pedgait/baselines/bench.hpp"
#include "registry.hpp"

namespace pedgait::cli {

struct BenchRequest {
  int count = 100;
  std::uint64_t seed = 1;
  double duration = 60;
  std::string out = "bench-gaits";
  std::string scenarios;  // folder of paper-fig11.yaml, paper-fig12.yaml
  std::string robot;
  std::vector<std::string> gaits;
  int threads = default_threads();
  bool sweep = false;
  std::string rules = "both";  // the PEDM gaits' rules: paper, improved or both
  std::string simulator = "kinematic";
  RunOptions world;       // the simulator's world: terrain, bump, solver (world.seed: the first seed)
  int terrain_seeds = 1;  // each run on terrain seeds world.seed, world.seed + 1, ...

  // one worker per core of the machine
  static int default_threads();
};

// The ranges of bench-gaits' own numbers (its flags and the Python Bench's keywords)
inline constexpr OptionRange kCountRange{"count", 0, 1000000, "random sequences"};
inline constexpr OptionRange kDurationRange{"duration", 0.001, kMaxScenarioDuration, "s"};
inline constexpr OptionRange kTerrainSeedsRange{"terrain_seeds", 1, 10000, "seeds"};

// The benchmark of a request: the gaits (each PEDM gait with the rules asked for, checked against
// the registry), the seeded random set and the paper scenarios, the registry's planners and
// simulator (with the planner options that go with it, as in `run`), in each terrain seed's world. Throws ConfigError for a number out of its range (check_run_options
// for the world), std::runtime_error for an unknown gait, InputError for a bad file.
baselines::BenchOptions bench_options(const BenchRequest& request);

}  // namespace pedgait::cli
