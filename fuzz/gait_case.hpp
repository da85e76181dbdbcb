// One fuzz case of a gait file on one robot of robots.hpp: parse_gait_yaml, whose InputError is
// passed on (bad input, the expected way out). A gait that loads must be a valid gait of the robot
// (validate) with a name log.csv can hold (no comma), start a planner, and be accepted by a planner
// walking in the robot's first built-in gait (request_gait) at cycle 30 of 400 (a curve, then
// straight at full speed); the change must come within one return time, and every cycle keep the
// invariants of tests/sim/invariant_checker.hpp in the gait in force. The first broken rule is
// returned as text (empty: all held). Used by the libFuzzer target (fuzz_gait_yaml.cpp) and by the
// test that replays the corpus (tests/sim/fuzz_inputs_test.cpp).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "../tests/sim/invariant_checker.hpp"
#include "pedgait/errors.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "robots.hpp"

namespace pedgait::fuzzing {

inline std::string run_gait_case(const std::string& text, const std::string& file,
                                 int robot_index) {
  const Robot& robot = fuzz_robot(robot_index);
  const GaitSpec gait = parse_gait_yaml(text, file, robot);
  const std::vector<std::string> builtin = builtin_gait_names(robot);
  const char* stage = "validate";  // where a ConfigError came from
  try {
    validate(gait, robot);
    if (gait.name.find(',') != std::string::npos) return "a comma in the name " + gait.name;
    stage = "a planner in the gait";
    Planner own({robot, gait});
    Planner planner({robot, *builtin_gait(builtin.front(), robot)});
    stage = "request_gait";
    testing_support::InvariantChecker check(planner);
    KinematicSimulator kinematic(planner.robot());
    RunLoop sim(planner, kinematic);
    const long wait_bound =
        static_cast<long>(std::ceil(planner.return_time_bound() / robot.cycle_time)) + 1;
    long requested_at = -1, changed_at = -1;
    for (long k = 0; k < 400; ++k) {
      if (k == 30) {
        planner.request_gait(gait);
        requested_at = k;
      }
      const Twist u = k < 200 ? Twist{0.3, 0.2} : Twist{robot.max_speed, 0.0};
      const CycleRecord& r = sim.step(u);
      check.check(u, r);
      if (!check.failures().empty()) return check.failures().front();
      if (r.out.gait_changed) {
        if (requested_at < 0 || changed_at >= 0) return "gait changed without a request";
        if (planner.gait().name != gait.name || planner.gait().group_of_leg != gait.group_of_leg) {
          return "gait " + planner.gait().name + " in force, " + gait.name + " requested";
        }
        changed_at = k;
      }
    }
    if (changed_at < 0 || changed_at - requested_at > wait_bound) {
      return "requested at cycle " + std::to_string(requested_at) + ", in force at " +
             std::to_string(changed_at) + " (bound " + std::to_string(wait_bound) + " cycles)";
    }
  } catch (const ConfigError& e) {
    return std::string(stage) + ": " + e.what();
  }
  return {};
}

}  // namespace pedgait::fuzzing
