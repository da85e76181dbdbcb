#include "registry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace pedgait::cli {
namespace {

// function-local statics: safe whatever the order of static initialisation
std::map<std::string, GaitFactory>& gaits() {
  static std::map<std::string, GaitFactory> m;
  return m;
}
std::map<std::string, SimulatorInfo>& simulators() {
  static std::map<std::string, SimulatorInfo> m;
  return m;
}
std::vector<std::pair<int, CommandAdder>>& commands() {
  static std::vector<std::pair<int, CommandAdder>> v;
  return v;
}

}  // namespace

Registration::Registration(std::string gait, GaitFactory factory) {
  gaits()[std::move(gait)] = std::move(factory);
}
Registration::Registration(std::string simulator, SimulatorInfo info) {
  simulators()[std::move(simulator)] = std::move(info);
}
Registration::Registration(int order, CommandAdder add_command) {
  commands().emplace_back(order, std::move(add_command));
}

std::vector<std::string> gait_names(const Robot& robot) {
  std::vector<std::string> names = builtin_gait_names(robot);
  for (const auto& [name, f] : gaits()) names.push_back(name);
  return names;
}
bool is_registered_gait(const std::string& name) {
  return gaits().count(name) > 0;
}
PlannerConfig planner_config(const GaitSpec& gait, const Robot& robot, const RunOptions& options) {
  PlannerConfig config{robot, gait};
  config.touchdown_from_contact = options.touchdown_from_contact;
  config.touchdown_depth = options.touchdown_depth;
  // none: no default was applied (no bound); anything else, NaN included, is validated
  config.max_acceleration = options.max_acceleration.value_or(0.0);
  config.max_yaw_acceleration = options.max_yaw_acceleration.value_or(0.0);
  config.rules = options.rules;
  return config;
}
std::unique_ptr<GaitPlanner> make_pedm(const GaitSpec& gait, const Robot& robot,
                                       const RunOptions& options) {
  return std::make_unique<Planner>(planner_config(gait, robot, options));
}
std::vector<std::string> simulator_names() {
  std::vector<std::string> names;
  for (const auto& [name, info] : simulators()) {
    if (info.missing.empty()) names.push_back(name);
  }
  return names;
}
std::unique_ptr<GaitPlanner> make_gait(const std::string& name, const Robot& robot,
                                       const RunOptions& options) {
  const auto it = gaits().find(name);
  if (it == gaits().end()) return make_pedm(resolve_gait(name, robot), robot, options);
  return it->second(robot, options);
}
const SimulatorInfo* find_simulator(const std::string& name) {
  const auto it = simulators().find(name);
  return it == simulators().end() ? nullptr : &it->second;
}
const SimulatorInfo& require_simulator(const std::string& name) {
  std::string available;
  for (const std::string& n : simulator_names()) available += (available.empty() ? "" : ", ") + n;
  const SimulatorInfo* info = find_simulator(name);
  if (!info) {
    throw OptionError("--sim", "unknown simulator '" + name + "' (available: " + available + ")");
  }
  if (!info->missing.empty()) {
    throw OptionError("--sim " + name, info->missing + "; available: " + available);
  }
  return *info;
}
void apply_planner_options(RunOptions& options, const SimulatorInfo& simulator) {
  options.touchdown_from_contact = simulator.touchdown_from_contact;
  if (!options.max_acceleration) options.max_acceleration = simulator.max_acceleration;
  if (!options.max_yaw_acceleration) options.max_yaw_acceleration = simulator.max_yaw_acceleration;
}
void check_range(const OptionRange& r, double x) {
  // 1000000, not 1e+06
  const auto text = [](double y) {
    return std::isfinite(y) && y == std::trunc(y) && std::abs(y) < 1e15
               ? std::to_string(static_cast<long long>(y))
               : format_number(y);
  };
  if (!std::isfinite(x) || x < r.lo || x > r.hi) {
    throw ConfigError(r.field, "must be a finite number from " + text(r.lo) + " to " + text(r.hi) +
                                   (*r.unit ? " " : "") + r.unit + ", not " + text(x));
  }
}
void check_run_options(const RunOptions& options) {
  if (options.terrain != "flat" && options.terrain != "rough") {
    throw ConfigError("terrain", "must be 'flat' or 'rough', not '" + options.terrain + "'");
  }
  check_range(kBumpHeightRange, options.bump_height);
  check_range(kTouchdownDepthRange, options.touchdown_depth);
  check_range(kSolverIterationsRange, options.solver_iterations);
  if (options.max_acceleration) check_range(kMaxAccelerationRange, *options.max_acceleration);
  if (options.max_yaw_acceleration) {
    check_range(kMaxYawAccelerationRange, *options.max_yaw_acceleration);
  }
}
void add_all_commands(CLI::App& app) {
  auto& v = commands();
  std::stable_sort(v.begin(), v.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [order, add] : v) add(app);
}

}  // namespace pedgait::cli
