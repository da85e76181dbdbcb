// Registries of the command-line tool: subcommands, gaits and simulators. Each module adds its
// own entries with a static Registration object, so the tool grows without editing main().
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pedgait/planner.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait::cli {

// Options of a run that a gait or a simulator may read.
struct RunOptions {
  std::string terrain = "flat";   // flat | rough
  std::uint64_t seed = 1;         // terrain seed
  double bump_height = 0.03;      // rough terrain bump height [m]
  double touchdown_depth = 0.03;  // margin depth d [m] (physics simulation)
  int solver_iterations = 10;     // ODE QuickStep iterations per physics step
  bool touchdown_from_contact = false;
  // PlannerConfig::max_acceleration, max_yaw_acceleration; negative: the simulator's default
  double max_acceleration = -1;      // [m/s^2]
  double max_yaw_acceleration = -1;  // [rad/s^2]
};

// The planner options that go with a simulator: the physics simulation senses touchdown from
// contact and bounds the accelerations by what its drives follow (docs/physics.md); the
// kinematic simulator runs the paper's planner (no bounds). Bounds set by the user are kept.
void apply_simulator_defaults(RunOptions& options, const std::string& simulator);

using GaitFactory =
    std::function<std::unique_ptr<GaitPlanner>(const Robot& robot, const RunOptions& options)>;
using SimulatorFn =
    std::function<RunLog(GaitPlanner& planner, const Scenario& scenario, const std::string& gait,
                         const RunOptions& options, const ProgressFn& progress)>;
using CommandAdder = std::function<void(CLI::App& app)>;

struct Registration {
  Registration(std::string gait, GaitFactory factory);
  Registration(std::string simulator, SimulatorFn sim, bool /*tag*/);
  Registration(int order, CommandAdder add_command);
};

// The gaits of a run: the PEDM gaits built in for the robot (creep, trot, pace for four legs;
// tripod, wave for six), then the registered planners (the baselines), then any gait file.
std::vector<std::string> gait_names(const Robot& robot);
// Names registered by a module (the baselines), not PEDM gaits.
bool is_registered_gait(const std::string& name);
std::vector<std::string> simulator_names();
// The planner of a gait: a registered name, else a PEDM gait by built-in name or gait file
// (resolve_gait). Throws ConfigError or InputError for an unknown name or a bad gait file.
std::unique_ptr<GaitPlanner> make_gait(const std::string& name, const Robot& robot,
                                       const RunOptions& options);
// The PEDM planner of a gait with a run's options.
std::unique_ptr<GaitPlanner> make_pedm(const GaitSpec& gait, const Robot& robot,
                                       const RunOptions& options);
const SimulatorFn* find_simulator(const std::string& name);
void add_all_commands(CLI::App& app);

}  // namespace pedgait::cli
