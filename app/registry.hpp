// Registries of the command-line tool: subcommands, gaits and simulators. Each module adds its
// own entries with a static Registration object, so the tool grows without editing main().
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pedgait/planner.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/scenario.hpp"
#include "pedgait/sim/simulator.hpp"

namespace pedgait::cli {

// Options of a run that a gait or a simulator may read.
struct RunOptions {
  std::string terrain = "flat";         // flat | rough
  std::uint64_t seed = 1;               // terrain seed
  double bump_height = 0.03;            // rough terrain bump height [m]
  double touchdown_depth = 0.03;        // margin depth d [m] (physics simulation)
  int solver_iterations = 10;           // ODE QuickStep iterations per physics step
  bool touchdown_from_contact = false;  // set from the simulator (apply_planner_options)
  // PlannerConfig::max_acceleration, max_yaw_acceleration; none: the simulator's default
  std::optional<double> max_acceleration;        // [m/s^2]
  std::optional<double> max_yaw_acceleration;    // [rad/s^2]
  PlannerRules rules = PlannerRules::kImproved;  // the PEDM gaits' rules (algorithm.md §15)
};

// The range of a number among the run options: the command line's flags and the Python module's
// keywords take these, and check_run_options refuses a value outside them.
struct OptionRange {
  const char* field;  // the RunOptions field (Python's keyword)
  double lo, hi;
  const char* unit;
};
inline constexpr OptionRange kBumpHeightRange{"bump_height", 0.0, 1.0, "m"};
inline constexpr OptionRange kTouchdownDepthRange{"touchdown_depth", 0.0, 0.5, "m"};
inline constexpr OptionRange kSolverIterationsRange{"solver_iterations", 1, 1000, ""};
inline constexpr OptionRange kMaxAccelerationRange{"max_acceleration", 0.0, 100.0, "m/s^2"};
inline constexpr OptionRange kMaxYawAccelerationRange{"max_yaw_acceleration", 0.0, 100.0,
                                                      "rad/s^2"};
// Throws ConfigError naming the field of an option outside its range, or a terrain other than
// flat and rough: every run (`pedgait run`, reproduce, Python's run()) and every bench (the
// command line's and Python's) goes through it. (`serve` takes none of these options: its
// simulators run with their defaults.)
void check_run_options(const RunOptions& options);
// The same check of one number: ConfigError(r.field, "must be a finite number from LO to HI UNIT,
// not X"), whole numbers written as such.
void check_range(const OptionRange& r, double x);

// An error in an option of a run or a bench, in the command line's words: the message names the
// flag ("--gait: unknown gait 'x'...", "--gait trot: ..."); keyword() is the option's name as the
// Python module's keyword ("gait"), and keyword_message() the message with it in the flag's place,
// so that the module raises a ConfigError naming its keyword.
class OptionError : public std::runtime_error {
 public:
  OptionError(const std::string& flag, const std::string& message)
      : std::runtime_error(flag + ": " + message) {
    const std::string named = as_keywords(flag);
    keyword_ = named.substr(0, named.find_first_of(" ,"));
    // flags named in the message ("give --gait") are keywords too
    keyword_message_ = named + ": " + as_keywords(message);
  }
  // A flag whose keyword is not its name ("--bump" and "bump_height").
  OptionError(const std::string& flag, const std::string& message, const std::string& keyword)
      : std::runtime_error(flag + ": " + message),
        keyword_(keyword),
        keyword_message_(keyword + ": " + as_keywords(message)) {}
  const std::string& keyword() const { return keyword_; }
  const std::string& keyword_message() const { return keyword_message_; }

 private:
  // each "--flag-name" of `text` (at its start or after a space or '(') as "flag_name"; the rest
  // (a gait's name) as it is
  static std::string as_keywords(const std::string& text) {
    std::string named;
    bool in_flag = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text.compare(i, 2, "--") == 0 && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '(') &&
          i + 2 < text.size() && text[i + 2] >= 'a' && text[i + 2] <= 'z') {
        in_flag = true;
        ++i;
        continue;
      }
      if (text[i] == ' ' || text[i] == ',' || text[i] == ')') in_flag = false;
      named += in_flag && text[i] == '-' ? '_' : text[i];
    }
    return named;
  }
  std::string keyword_, keyword_message_;
};

using GaitFactory =
    std::function<std::unique_ptr<GaitPlanner>(const Robot& robot, const RunOptions& options)>;
// Builds a simulator for a planner's robot; throws for options it cannot honour.
using SimulatorFactory =
    std::function<std::unique_ptr<Simulator>(const Robot& robot, const RunOptions& options)>;
using CommandAdder = std::function<void(CLI::App& app)>;

// A simulator of the tool and what goes with it, as data: the commands read these fields, never
// the simulator's name.
struct SimulatorInfo {
  // The planner options that go with it (apply_planner_options): touchdown from its contact
  // sensors, and the acceleration bounds its drives follow (0: none, the paper's planner).
  bool touchdown_from_contact = false;
  double max_acceleration = 0;      // [m/s^2]
  double max_yaw_acceleration = 0;  // [rad/s^2]
  // The flags of `run` it reads beyond those of every run ("--terrain", ...); a flag that only
  // other simulators read is refused with it.
  std::vector<std::string> options;
  SimulatorFactory make;
  // Checks the options it reads against each other before any run (OptionError naming the
  // flag); make() checks them again. Empty: nothing to check.
  std::function<void(const RunOptions&)> check;
  // Why this build cannot run it (a part that was not built); empty when it can.
  std::string missing;
};

struct Registration {
  Registration(std::string gait, GaitFactory factory);
  Registration(std::string simulator, SimulatorInfo info);
  Registration(int order, CommandAdder add_command);
};

// The gaits of a run: the PEDM gaits built in for the robot (creep, trot, pace for four legs;
// tripod, wave for six), then the registered planners (the baselines), then any gait file.
std::vector<std::string> gait_names(const Robot& robot);
// Names registered by a module (the baselines), not PEDM gaits.
bool is_registered_gait(const std::string& name);
// the simulators this build can run
std::vector<std::string> simulator_names();
// The planner of a gait: a registered name, else a PEDM gait by built-in name or gait file
// (resolve_gait). Throws ConfigError or InputError for an unknown name or a bad gait file.
std::unique_ptr<GaitPlanner> make_gait(const std::string& name, const Robot& robot,
                                       const RunOptions& options);
// The configuration of a PEDM planner of a gait with a run's options (not validated).
PlannerConfig planner_config(const GaitSpec& gait, const Robot& robot, const RunOptions& options);
// The PEDM planner of a gait with a run's options.
std::unique_ptr<GaitPlanner> make_pedm(const GaitSpec& gait, const Robot& robot,
                                       const RunOptions& options);
// nullptr when the name is unknown (an entry whose `missing` says why it cannot run is found)
const SimulatorInfo* find_simulator(const std::string& name);
// The simulator that this build can run by that name; else throws std::runtime_error saying
// "--sim: unknown simulator 'x' (available: kinematic, ode)" or why it is missing.
const SimulatorInfo& require_simulator(const std::string& name);
// The planner options that go with a simulator; bounds set by the user (not negative) are kept.
void apply_planner_options(RunOptions& options, const SimulatorInfo& simulator);
void add_all_commands(CLI::App& app);

// The options of a simulator's world, as `run` has them: --terrain, the terrain seed (under the
// name seed_flag; none when empty), --bump, --touchdown-depth, --solver-iterations.
void add_world_options(CLI::App& sub, RunOptions& options, const std::string& seed_flag);
// Refuses (CLI::ValidationError naming the flag) a flag given on `sub` that the simulator does not
// read but another does. `renamed` pairs a simulator's flag name with the command's own name of it
// (bench-gaits calls run's --seed --terrain-seed).
void check_simulator_flags(const CLI::App& sub, const std::string& simulator,
                           const std::vector<std::pair<std::string, std::string>>& renamed = {});

}  // namespace pedgait::cli
