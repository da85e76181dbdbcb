// Cost of one planner cycle (update) on Chariot III and on the six-legged robots of robots/, and of
// a whole 40 s kinematic scenario.
//   build/bench/planner_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {
namespace {

// commands that change every cycle: a seeded random sequence (steps, ramps, spins, reversals)
std::vector<Twist> changing_commands(std::size_t n) {
  RandomCommandOptions opt;
  opt.seed = 42;
  opt.duration = static_cast<double>(n) * 0.03;
  const Scenario s = random_scenario(opt);
  std::vector<Twist> cmds(n);
  for (std::size_t k = 0; k < n; ++k) cmds[k] = command_at(s, static_cast<double>(k) * 0.03);
  return cmds;
}

void update_cycle(benchmark::State& state, const GaitSpec& gait, const Robot& robot = chariot3(),
                  PlannerRules rules = PlannerRules::kImproved) {
  const std::vector<Twist> cmds = changing_commands(1 << 16);
  Planner planner(PlannerConfig{robot, gait, rules});
  PlannerInput in;
  PlannerOutput out;
  std::size_t k = 0;
  for (auto _ : state) {
    in.command = cmds[k++ & (cmds.size() - 1)];
    planner.update(in, out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_UpdateTrot(benchmark::State& s) {
  update_cycle(s, trot_gait());
}
void BM_UpdatePace(benchmark::State& s) {
  update_cycle(s, pace_gait());
}
void BM_UpdateCreep(benchmark::State& s) {
  update_cycle(s, creep_gait());
}
BENCHMARK(BM_UpdateTrot);
BENCHMARK(BM_UpdatePace);
BENCHMARK(BM_UpdateCreep);

// the paper's rules (algorithm.md §15) on the same commands
void BM_UpdateTrotPaperRules(benchmark::State& s) {
  update_cycle(s, trot_gait(), chariot3(), PlannerRules::kPaper);
}
void BM_UpdatePacePaperRules(benchmark::State& s) {
  update_cycle(s, pace_gait(), chariot3(), PlannerRules::kPaper);
}
void BM_UpdateCreepPaperRules(benchmark::State& s) {
  update_cycle(s, creep_gait(), chariot3(), PlannerRules::kPaper);
}
BENCHMARK(BM_UpdateTrotPaperRules);
BENCHMARK(BM_UpdatePacePaperRules);
BENCHMARK(BM_UpdateCreepPaperRules);

// the six-legged leg-wheel robot (the planner does not depend on the wheels)
Robot hexapod() {
  return load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/hexapod-wheeled.yaml");
}
void BM_UpdateHexapodTripod(benchmark::State& s) {
  const Robot r = hexapod();
  update_cycle(s, *builtin_gait("tripod", r), r);
}
void BM_UpdateHexapodWave(benchmark::State& s) {
  const Robot r = hexapod();
  update_cycle(s, *builtin_gait("wave", r), r);
}
BENCHMARK(BM_UpdateHexapodTripod);
BENCHMARK(BM_UpdateHexapodWave);

// the free gait (algorithm.md §16) on Chariot III and on the six-legged robot
void BM_UpdateFree(benchmark::State& s) {
  update_cycle(s, *builtin_gait("free", chariot3()));
}
void BM_UpdateHexapodFree(benchmark::State& s) {
  const Robot r = hexapod();
  update_cycle(s, *builtin_gait("free", r), r);
}
BENCHMARK(BM_UpdateFree);
BENCHMARK(BM_UpdateHexapodFree);

// worst case of single cycles: each update timed on its own (the clock adds some 20 ns), over
// 200 000 cycles of changing commands; reports the largest and the 99.9th percentile [ns]
void BM_UpdateTrotWorstCase(benchmark::State& state, PlannerRules rules) {
  const std::vector<Twist> cmds = changing_commands(1 << 16);
  std::vector<double> ns(200000);
  for (auto _ : state) {
    Planner planner(PlannerConfig{chariot3(), trot_gait(), rules});
    PlannerInput in;
    PlannerOutput out;
    for (std::size_t k = 0; k < ns.size(); ++k) {
      in.command = cmds[k & (cmds.size() - 1)];
      const auto t0 = std::chrono::steady_clock::now();
      planner.update(in, out);
      const auto t1 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(out);
      ns[k] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    }
  }
  std::sort(ns.begin(), ns.end());
  state.counters["max_ns"] = ns.back();
  state.counters["p999_ns"] = ns[ns.size() * 999 / 1000];
  state.counters["median_ns"] = ns[ns.size() / 2];
}
BENCHMARK_CAPTURE(BM_UpdateTrotWorstCase, improved, PlannerRules::kImproved)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UpdateTrotWorstCase, paper, PlannerRules::kPaper)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// a whole paper-fig12 run (40 s, 1333 cycles) in the kinematic simulator, records included
void BM_KinematicFig12(benchmark::State& state) {
  const Scenario s = load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/paper-fig12.yaml");
  for (auto _ : state) {
    Planner planner(PlannerConfig{chariot3(), trot_gait()});
    RunLog log = run_kinematic(planner, s, "trot");
    benchmark::DoNotOptimize(log);
  }
}
BENCHMARK(BM_KinematicFig12)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pedgait

BENCHMARK_MAIN();
