// The PEDM gaits, the kinematic simulator, and the commands run and compare (interfaces.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "flag_checks.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/metrics.hpp"
#include "registry.hpp"
#include "run_support.hpp"

namespace pedgait::cli {
namespace {

// the paper's planner (no touchdown from contact, no acceleration bounds); no options of its own
SimulatorInfo kinematic_info() {
  SimulatorInfo s;
  s.make = [](const Robot& robot, const RunOptions&) -> std::unique_ptr<Simulator> {
    return std::make_unique<KinematicSimulator>(robot);
  };
  return s;
}
const Registration kinematic_reg("kinematic", kinematic_info());

// compare_runs integrates the windows of eqs. (23), (24), 0-33 s: a log must cover them
void check_comparable(const RunLog& log, const std::string& path) {
  constexpr double kWindowsEnd = 33;
  if (log.rows.size() < 2) {
    throw InputError(path, 1, "t",
                     "has " + std::to_string(log.rows.size()) +
                         " rows: compare needs a run that covers 0-33 s (eqs. 23, 24)");
  }
  if (log.rows.back().t < kWindowsEnd) {
    // the writer puts the header on line 1 and one row per line after it
    throw InputError(path, static_cast<int>(log.rows.size()) + 1, "t",
                     "the run ends at " + format_number(log.rows.back().t) +
                         " s, before 33 s, the end of the windows of eqs. (23), (24)");
  }
}

std::string joined(const std::vector<std::string>& names, const char* separator = "|") {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : separator) + n;
  return s;
}

// a flag's check by the range of its run option
CLI::Validator finite_range(const OptionRange& r) {
  return cli::finite_range(r.lo, r.hi, r.unit);
}

// pedgait run --gait G --scenario FILE [--robot FILE] [--sim S] [--out DIR]
void add_run(CLI::App& app) {
  auto rq = std::make_shared<RunRequest>();
  auto* sub = app.add_subcommand("run", "simulate one gait on one scenario");
  sub->add_option("--gait", rq->gait,
                  "gait: " + joined(gait_names(chariot3())) +
                      ", a gait built in for the robot, or a gait file (default: the scenario's "
                      "gait at t = 0, a table's first row, else its 'gait:'; given, it overrides "
                      "both, and later gait changes still apply)")
      ->check(non_empty());
  sub->add_option("--scenario", rq->scenario, "YAML scenario or CSV command table")
      ->required()
      ->check(non_empty());
  sub->add_option("--robot", rq->robot,
                  "YAML robot file (default: the scenario's 'robot:', else the built-in Chariot "
                  "III)")
      ->check(non_empty());
  sub->add_option("--sim", rq->simulator, "simulator: " + joined(simulator_names()))
      ->capture_default_str();
  sub->add_option("--out", rq->out, "output folder")->required()->check(non_empty());
  add_world_options(*sub, rq->options, "--seed");
  // given, the bounds replace the simulator's (RunOptions: none until given)
  auto bounds = std::make_shared<std::pair<double, double>>();
  auto* accel =
      sub->add_option(
             "--max-acceleration", bounds->first,
             "bound on the planner's speed change [m/s^2]; 0: none of its own (default: 0 with "
             "--sim kinematic, the paper's planner; 1 with --sim ode, docs/physics.md)")
          ->check(finite_range(kMaxAccelerationRange));
  auto* yaw_accel =
      sub->add_option("--max-yaw-acceleration", bounds->second,
                      "bound on the planner's yaw-rate change [rad/s^2]; 0: none (default: 0 "
                      "kinematic, 2 ode)")
          ->check(finite_range(kMaxYawAccelerationRange));
  add_rules_option(*sub, rq->options.rules);
  sub->add_flag(
      "--no-figures", [rq](std::int64_t) { rq->figures = false; }, "skip the figures");
  sub->add_flag(
      "--mcap", [rq](std::int64_t) { rq->mcap = true; },
      "also write DIR/run.mcap (Foxglove schemas, the robot's URDF; docs/tools.md)");
  sub->add_flag(
      "--strict", [rq](std::int64_t) { rq->strict = true; },
      "exit non-zero when the run breaks a check of its simulator (physics: tilt, path, stuck, "
      "slip, foot depth, sectors; all written to summary.json)");
  sub->callback([rq, sub, accel, yaw_accel, bounds] {
    if (accel->count() > 0) rq->options.max_acceleration = bounds->first;
    if (yaw_accel->count() > 0) rq->options.max_yaw_acceleration = bounds->second;
    // the PEDM gaits of the core; a gait named by the scenario is checked by execute_run
    rq->acceleration_bounds_given = accel->count() > 0 || yaw_accel->count() > 0;
    const bool pedm = rq->gait.empty() || !is_registered_gait(rq->gait);
    if (!pedm && rq->acceleration_bounds_given) {
      throw CLI::ValidationError(
          "--max-acceleration, --max-yaw-acceleration",
          "apply to the PEDM gaits (built in or from a file) only, not to '" + rq->gait + "'");
    }
    check_simulator_flags(*sub, rq->simulator);
    // the outputs are written as the run goes: a run of any length in memory of its own size
    rq->keep_rows = false;
    try {
      execute_run(*rq);
    } catch (const std::exception& e) {
      throw CLI::RuntimeError(report_error(e));
    }
  });
}

// pedgait compare A/ B/: eqs. (23), (24) and speed ratios of run A against run B
void add_compare(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto json = std::make_shared<bool>(false);
  auto* sub = app.add_subcommand("compare", "K_s, K_r (eqs. 23, 24) of run A against run B");
  sub->add_option("runs", *dirs, "two run folders A B (each with log.csv)")
      ->required()
      ->expected(2);
  sub->add_flag("--json", *json, "print JSON");
  sub->callback([dirs, json] {
    try {
      const std::string path_a = (std::filesystem::path((*dirs)[0]) / "log.csv").string();
      const std::string path_b = (std::filesystem::path((*dirs)[1]) / "log.csv").string();
      const RunLog a = read_log_csv(path_a);
      const RunLog b = read_log_csv(path_b);
      check_comparable(a, path_a);
      check_comparable(b, path_b);
      const Comparison c = compare_runs(a, b);
      // a ratio against a run B that neither moves nor turns in its window is undefined: null
      // in JSON, said so in the text
      const auto value = [](double x) {
        return std::isnan(x) ? nlohmann::json() : nlohmann::json(x);
      };
      const auto text = [](double x, const char* b_still) {
        if (std::isnan(x)) return std::string("undefined (") + b_still + ")";
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.3f", x);
        return std::string(buf);
      };
      if (*json) {
        nlohmann::json j = {{"a", (*dirs)[0]},
                            {"b", (*dirs)[1]},
                            {"K_s", value(c.k_s)},
                            {"K_r", value(c.k_r)},
                            {"mean_speed_ratio", value(c.mean_speed_ratio)},
                            {"mean_yaw_rate_ratio", value(c.mean_yaw_ratio)}};
        std::cout << dump_json(j) << '\n';
      } else {
        const char* still = "B does not move there";
        const char* straight = "B does not turn there";
        std::printf("A = %s, B = %s\n", (*dirs)[0].c_str(), (*dirs)[1].c_str());
        std::printf("  K_s (eq. 23, straight speed 0-10 s, 15-33 s)        %s\n",
                    text(c.k_s, still).c_str());
        std::printf("  K_r (eq. 24, yaw rate 10-15, 20-25, 30-33 s)        %s\n",
                    text(c.k_r, straight).c_str());
        std::printf("  mean |v'| A/B over the whole run                    %s\n",
                    text(c.mean_speed_ratio, still).c_str());
        std::printf("  mean |w'| A/B over the whole run                    %s\n",
                    text(c.mean_yaw_ratio, straight).c_str());
      }
    } catch (const std::exception& e) {
      throw CLI::RuntimeError(report_error(e));
    }
  });
}

const Registration run_cmd(10, add_run);
const Registration compare_cmd(20, add_compare);

}  // namespace

// A flag that other simulators read but the chosen one does not is an error naming the flag, not
// an option silently ignored.
void check_simulator_flags(const CLI::App& sub, const std::string& simulator,
                           const std::vector<std::pair<std::string, std::string>>& renamed) {
  const SimulatorInfo* chosen = find_simulator(simulator);
  if (!chosen) return;  // unknown: the command says so
  const auto reads = [](const SimulatorInfo& info, const std::string& flag) {
    return std::find(info.options.begin(), info.options.end(), flag) != info.options.end();
  };
  // the command's own name of a simulator's flag (bench-gaits: --seed is --terrain-seed)
  const auto command_flags = [&](const std::string& flag) {
    std::vector<std::string> names;
    for (const auto& [run_flag, own] : renamed) {
      if (run_flag == flag) names.push_back(own);
    }
    if (names.empty()) names.push_back(flag);
    return names;
  };
  for (const std::string& name : simulator_names()) {
    for (const std::string& flag : find_simulator(name)->options) {
      if (reads(*chosen, flag)) continue;
      for (const std::string& own : command_flags(flag)) {
        const CLI::Option* given = sub.get_option_no_throw(own);
        if (!given || given->count() == 0) continue;
        std::vector<std::string> readers;
        for (const std::string& other : simulator_names()) {
          if (reads(*find_simulator(other), flag)) readers.push_back("--sim " + other);
        }
        throw CLI::ValidationError(own, "applies to " + joined(readers, ", ") +
                                            " only, not to the " + simulator + " simulator");
      }
    }
  }
}

void add_world_options(CLI::App& sub, RunOptions& options, const std::string& seed_flag) {
  sub.add_option("--terrain", options.terrain, "flat|rough (physics simulation)")
      ->check(CLI::IsMember({"flat", "rough"}))
      ->capture_default_str();
  if (!seed_flag.empty()) {
    sub.add_option(seed_flag, options.seed, "terrain seed")
        ->check(unsigned_decimal())
        ->capture_default_str();
  }
  sub.add_option("--bump", options.bump_height, "rough terrain bump height [m]")
      ->check(finite_range(kBumpHeightRange))
      ->capture_default_str();
  sub.add_option("--touchdown-depth", options.touchdown_depth,
                 "margin depth d below the ground for touchdown from contact [m]")
      ->check(finite_range(kTouchdownDepthRange))
      ->capture_default_str();
  sub.add_option("--solver-iterations", options.solver_iterations,
                 "physics solver iterations per step: fewer run faster, feet slip more "
                 "(docs/physics.md)")
      ->check(CLI::Range(static_cast<int>(kSolverIterationsRange.lo),
                         static_cast<int>(kSolverIterationsRange.hi)))
      ->capture_default_str();
}

}  // namespace pedgait::cli
