// Shared by the fuzz targets: what every reader must do with any input.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "pedgait/errors.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait::fuzz {

// The only way out of a reader besides success is InputError; anything else (another exception,
// a crash, a sanitizer report) is a bug. libFuzzer reports an uncaught exception as a crash.
template <typename Read>
void accept_or_input_error(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

// a value that must be finite: abort (a crash for libFuzzer) otherwise
inline void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) {
    std::fprintf(stderr, "not finite: %s\n", what);
    std::abort();
  }
}

// What a scenario that loads (YAML or CSV) must give: a finite command at 65 times from 0 to its
// duration, and a run length at 30 ms that is counted or refused with an InputError.
inline void check_scenario(const Scenario& s) {
  for (int k = 0; k <= 64; ++k) {
    const Twist c = command_at(s, s.duration * k / 64);
    require_finite(c.v, "command v");
    require_finite(c.w, "command w");
  }
  run_cycles(s, 0.03);
}

// A gait to drive a robot that loads: the first that is statically stable for it (validate) of
// trot, tripod, its other built-in gaits and one leg per group; none when no such gait exists (a
// four-legged walker, or a centre of mass that no support polygon holds). A robot without a
// stable gait is a robot file the planner refuses, not a bug.
inline std::optional<GaitSpec> drivable_gait(const Robot& robot) {
  std::vector<GaitSpec> candidates;
  for (const char* name : {"trot", "tripod"}) {
    if (auto g = builtin_gait(name, robot)) candidates.push_back(*g);
  }
  for (const std::string& name : builtin_gait_names(robot)) {
    candidates.push_back(*builtin_gait(name, robot));
  }
  GaitSpec one_by_one;
  one_by_one.name = "one-by-one";
  one_by_one.leg_count = robot.leg_count();
  one_by_one.group_count = robot.leg_count();
  for (int i = 0; i < robot.leg_count(); ++i) one_by_one.group_of_leg[i] = i;
  one_by_one.limiter = LimiterPolicy::kEverySupportGroup;
  candidates.push_back(one_by_one);
  for (const GaitSpec& g : candidates) {
    try {
      validate(g, robot);
      return g;
    } catch (const ConfigError&) {
    }
  }
  return std::nullopt;
}

}  // namespace pedgait::fuzz
