// Speed of the ODE physics simulation (issue 3): the real-time factor of a 40 s paper-fig12 trot
// run, and the cost of one physics step. Results: docs/physics.md.
// Built as a stub when the ODE target is absent (PEDGAIT_HAVE_SIM_ODE comes with the target).
#include <benchmark/benchmark.h>

#ifdef PEDGAIT_HAVE_SIM_ODE

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "pedgait/sim_ode/ode_sim.hpp"

namespace pedgait::ode {
namespace {

// scenarios/paper-fig12.yaml under $PEDGAIT_SOURCE_DIR, else in the nearest parent folder
Scenario fig12() {
  namespace fs = std::filesystem;
  const fs::path file = "scenarios/paper-fig12.yaml";
  if (const char* root = std::getenv("PEDGAIT_SOURCE_DIR"))
    return load_scenario(fs::path(root) / file);
  for (fs::path dir = fs::current_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / file)) return load_scenario(dir / file);
    if (dir == dir.parent_path()) break;
  }
  return load_scenario(file);
}

Planner trot_planner() {
  return Planner(physics_planner_config(chariot3(), trot_gait()));
}

// one whole 40 s run (world built and settled inside): simulated seconds per wall second
void BM_OdeFig12Trot(benchmark::State& state) {
  const Scenario s = fig12();
  OdeOptions o;
  o.terrain.kind = state.range(0) ? TerrainKind::kRough : TerrainKind::kFlat;
  o.world.solver_iterations = static_cast<int>(state.range(1));
  for (auto _ : state) {
    Planner p = trot_planner();
    benchmark::DoNotOptimize(run_ode(p, s, "trot", o));
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      s.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
// arguments: rough ground (0/1), solver iterations
BENCHMARK(BM_OdeFig12Trot)
    ->ArgNames({"rough", "iterations"})
    ->Args({0, 10})
    ->Args({1, 10})
    ->Args({0, 30})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// one physics step of the robot walking (trot, straight): collisions, servos, QuickStep
void BM_OdePhysicsStep(benchmark::State& state) {
  Planner p = trot_planner();
  OdeOptions o;
  o.world.solver_iterations = static_cast<int>(state.range(0));
  OdeSimulator sim(p.robot(), o);
  RunLoop loop(p, sim);
  const long per_cycle = std::lround(p.cycle_time() / o.world.step);
  for (auto _ : state) {
    benchmark::DoNotOptimize(loop.step({0.5, 0.0}));
  }
  // each iteration is one gait cycle of per_cycle physics steps
  state.SetItemsProcessed(state.iterations() * per_cycle);
  state.counters["us_per_physics_step"] =
      benchmark::Counter(static_cast<double>(state.iterations() * per_cycle) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OdePhysicsStep)
    ->ArgName("iterations")
    ->Arg(10)
    ->Arg(30)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
}  // namespace pedgait::ode

#endif  // PEDGAIT_HAVE_SIM_ODE

BENCHMARK_MAIN();
