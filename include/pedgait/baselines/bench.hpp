// The side-by-side benchmark of gaits (`pedgait bench-gaits`, issue 4): every gait over the same
// seeded random command sequences and the paper scenarios, one table row per gait and set.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "pedgait/gait.hpp"
#include "pedgait/gait_planner.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait::baselines {

// Response of the executed twist to the command's changes. A change starts where the command
// begins to move (a step, a ramp, or a new slope). It asks for an answer when the executed twist
// differs from the new command, unless the command only asks for more of what the twist already
// falls short of, in the same direction (no gait can answer that). The twist answers in the
// first cycle where it moves toward the command: its direction comes closer to the command's, or
// its component along the command comes closer to the command's magnitude. The delay runs from
// the start of the cycle that first sees the change to the end of that cycle (one cycle: an
// answer in the same cycle). Twists are weighed by the robot's max_speed and max_yaw_rate.
struct ResponseStats {
  int changes = 0;       // changes that asked for an answer
  int answered = 0;      // answered before the next change
  double delay_sum = 0;  // [s] over the answered changes
  double max_delay = 0;  // [s]
  double mean_delay() const { return answered > 0 ? delay_sum / answered : 0.0; }
};
ResponseStats response_delays(const RunLog& log);

// Stride use: per stance (touchdown to lift-off in the run), the foot's path in the body frame
// over the mean full stroke l_max of the stance's moving cycles (finite t_m); pooled.
struct StrideUse {
  double stride_sum = 0;  // [m]
  double stroke_sum = 0;  // [m] sum of the stances' mean l_max
  int stances = 0;
  double use() const { return stroke_sum > 0 ? stride_sum / stroke_sum : 0.0; }
};
StrideUse stride_use(const RunLog& log);

// The numbers of one run that the table pools.
struct RunSummary {
  double duration = 0;              // [s]
  double cmd_speed = 0, speed = 0;  // integrals of |v| command / limited [m]
  double cmd_yaw = 0, yaw = 0;      // integrals of |w| command / limited [rad]
  ResponseStats response;
  double stall_time = 0;  // [s]
  int stops = 0;          // RunMetrics::stop_count()
  double stop_time = 0;   // [s]
  int spikes = 0;         // RunMetrics::spike_count()
  int limit_hits = 0, workspace_violations = 0, incomplete_returns = 0;
  double longest_return = 0;        // [s] the longest a leg stayed off the ground
  double air_time = 0;              // [s] time with a group off the ground
  double min_stability_margin = 0;  // [m]
  int lifts = 0;
  double distance = 0;  // [m]
  StrideUse stride;
  int problems = 0;  // limits of its simulator the run broke (RunLog::problems)
  // the simulator's own measures, where it reports them (RunLog::simulator_checks of the physics
  // simulation: "max_tilt", "max_slip"); 0 otherwise
  double max_tilt = 0;  // [rad]
  double max_slip = 0;  // [m] per stance
};
RunSummary summarize_run(const RunLog& log);

// One row of the table: one gait over one set of runs.
struct BenchRow {
  std::string gait;
  int runs = 0;
  double duration = 0;        // total [s]
  double speed_fraction = 0;  // integral |v'| / integral |v_cmd|
  double yaw_fraction = 0;    // integral |w'| / integral |w_cmd|
  double mean_delay = 0;      // [s] mean response delay over answered changes
  double max_delay = 0;       // [s]
  int changes = 0, unanswered = 0;
  double stall_time = 0;  // total [s]
  int stops = 0;          // total
  double stop_time = 0;   // total [s]
  int spikes = 0;         // total
  int limit_hits = 0, workspace_violations = 0, incomplete_returns = 0;
  double longest_return = 0;        // [s] over all runs
  double air_fraction = 0;          // share of the time with a group off the ground
  double min_stability_margin = 0;  // [m] over all runs
  double lifts_per_metre = 0;
  double stride_use = 0;
  int failed_runs = 0;  // runs that broke a limit of their simulator (physics: tilt, slip, ...)
  double max_tilt = 0;  // [rad] over all runs (the simulator's measure)
  double max_slip = 0;  // [m] over all runs (the simulator's measure)
};
BenchRow pool_runs(const std::string& gait, const std::vector<RunSummary>& runs);

struct BenchSection {
  std::string name;  // "random" or the scenario's name
  std::string description;
  std::vector<BenchRow> rows;  // in the order of BenchOptions::gaits
};

struct BenchTable {
  std::string simulator = "kinematic";  // BenchOptions::simulator_name
  std::string worlds;                   // the simulator's worlds, e.g. "rough terrain, seeds 1 to 4"
  int count = 0;
  std::uint64_t seed = 0;
  double duration = 0;  // [s] of each random sequence
  std::vector<BenchSection> sections;
};

// Makes the planner of a gait by name (the CLI passes its registry); must be callable from two
// threads at once.
using GaitMaker = std::function<std::unique_ptr<GaitPlanner>(const std::string& gait)>;
// Makes the simulator of a run for its planner's robot in the world of a terrain seed (the CLI
// passes its registry's; a simulator without terrain ignores the seed); must be callable from
// several threads at once.
using SimulatorMaker =
    std::function<std::unique_ptr<Simulator>(const Robot& robot, std::uint64_t terrain_seed)>;

struct BenchOptions {
  std::vector<std::string> gaits = {
      "creep", "trot", "pace", "simple-trot", "intermittent-trot", "fixed-period"};
  int count = 100;  // random sequences, seeds seed, seed + 1, ...
  std::uint64_t seed = 1;
  double duration = 60;             // [s] of each random sequence
  std::vector<Scenario> scenarios;  // further sets of one run each (the paper scenarios)
  int threads = 2;  // worker threads, at least 1 (more than the jobs are not started)
  GaitMaker make;
  SimulatorMaker simulator;  // empty: the kinematic simulator
  std::string simulator_name = "kinematic";  // for the table's headings
  // Each run once per terrain seed terrain_seed, terrain_seed + 1, ... (terrain_seeds of them),
  // all pooled in the run's row; 1: one world, terrain_seed's. worlds describes them.
  int terrain_seeds = 1;
  std::uint64_t terrain_seed = 1;
  std::string worlds;
  ProgressFn progress;       // called from the calling thread with the fraction done
};

// Runs every gait over the random set and each scenario with run_simulation, the runs spread over
// options.threads threads. Deterministic: the result does not depend on the number of threads
// (each run has its own planner and simulator, and its own slot for the result). Throws std::invalid_argument for an unknown
// gait.
BenchTable run_bench(const BenchOptions& options);

// run_bench in three steps, for runs spread over processes or machines (the Python sweep on
// Dask): the plan (the command sets and one job per gait and run, the same for the same
// options), one job, and the table from the jobs' results in the plan's order.
struct BenchJob {
  int gait = 0;      // index into BenchOptions::gaits
  int set = 0;       // 0: the random set, 1..: options.scenarios[set - 1]
  int scenario = 0;  // index into the scenarios of the set
  int terrain = 0;   // terrain seed BenchOptions::terrain_seed + terrain
};
struct BenchPlan {
  std::vector<std::vector<Scenario>> sets;
  std::vector<BenchJob> jobs;
};
BenchPlan plan_bench(const BenchOptions& options);
RunSummary run_bench_job(const BenchOptions& options, const BenchPlan& plan, std::size_t job);
BenchTable pool_bench(const BenchOptions& options, const BenchPlan& plan,
                      const std::vector<RunSummary>& results);

void write_bench_markdown(std::ostream& out, const BenchTable& table);
// One line per section and gait; header first.
void write_bench_csv(std::ostream& out, const BenchTable& table);

}  // namespace pedgait::baselines
