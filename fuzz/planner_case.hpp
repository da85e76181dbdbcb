// One fuzz case of the planner. The first byte chooses
//   - the gait: byte % 3, among the robot's built-in gaits (modulo their number: creep, trot,
//     pace for Chariot III; tripod, wave for the hexapods);
//   - the touchdown: (byte / 3) % 2 == 1 from contact, else from geometry;
//   - the acceleration bounds: (byte / 6) % 2 == 1 bounded (the second byte gives their size);
//   - the robot: (byte / 12) % 3 (robots.hpp: Chariot III, hexapod wheeled, hexapod walker);
//   - gait changes: (byte / 36) % 2 == 1;
//   - the rules: (byte / 72) % 2 == 1 the paper's, else the improved;
//   - from 144 on, the free gait (algorithm.md §16) instead of the gait of byte % 3.
// Then one record per 5 bytes (6 with gait changes) until the input ends: a tag, the command (two
// 16-bit values over and beyond the robot's range, or a NaN, an infinity or a huge number, as the
// tag says), held for 1 to 8 cycles (tag >> 5); the contact flags of the n legs are the top n bits
// of the second value. With gait changes the sixth byte, when odd, requests the built-in gait
// (byte >> 1) % count before the record's first cycle (algorithm.md §14), the gait in force
// included. A first byte below 12 is Chariot III without gait changes, in 5-byte records.
// Every cycle is checked with tests/sim/invariant_checker.hpp (of the gait in force); with gait
// changes also that a change comes only on request, puts the requested gait in force, and comes
// within one return time of it. The first broken invariant is returned as text (empty: all
// held); `seen`, when given, counts what the case exercised. Used by the libFuzzer target
// (fuzz_planner.cpp) and by the regression test that replays the corpus
// (tests/sim/planner_fuzz_regression_test.cpp).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "../tests/sim/invariant_checker.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "robots.hpp"

namespace pedgait::fuzzing {

inline double command_value(std::uint8_t tag, std::uint16_t raw, double range) {
  switch (tag % 16) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return (raw & 1) ? std::numeric_limits<double>::infinity()
                       : -std::numeric_limits<double>::infinity();
    case 2:
      return (raw & 1) ? 1e300 : -1e300;
    case 3:
      return 0.0;
    default:
      // -2 range ... +2 range: beyond the absolute bounds too
      return (static_cast<double>(raw) / 65535.0 * 4.0 - 2.0) * range;
  }
}

// What a case exercised, added up over the cases it is given to.
struct PlannerCaseCounts {
  std::array<long, kFuzzRobots> cycles_by_robot{};  // cycles run on each robot of robots.hpp
  long lifts = 0;                                   // group lifts
  long gait_requests = 0, gait_changes = 0;
};

inline std::string run_planner_case(const std::uint8_t* data, std::size_t size,
                                    PlannerCaseCounts* seen = nullptr) {
  if (size < 2) return {};
  const int robot_index = (data[0] / 12) % kFuzzRobots;
  const Robot& robot = fuzz_robot(robot_index);
  const bool gait_changes = (data[0] / 36) % 2 == 1;
  const std::vector<std::string> gaits = builtin_gait_names(robot);
  const std::string first = data[0] >= 144 ? "free" : gaits[(data[0] % 3) % gaits.size()];
  PlannerConfig config{robot, *builtin_gait(first, robot)};
  config.touchdown_from_contact = (data[0] / 3) % 2 == 1;
  config.rules = (data[0] / 72) % 2 == 1 ? PlannerRules::kPaper : PlannerRules::kImproved;
  if ((data[0] / 6) % 2 == 1) {
    config.max_acceleration = 0.2 + (data[1] % 16) * 0.2;
    config.max_yaw_acceleration = 0.4 + (data[1] / 16) * 0.4;
  }
  Planner planner(config);
  testing_support::InvariantChecker check(planner);
  KinematicSimulator kinematic(planner.robot());
  RunLoop sim(planner, kinematic);
  const int n = planner.leg_count();
  // a requested gait is in force within one return time of the gait in force (counted in
  // executed cycles)
  const auto wait_bound = [&] {
    return static_cast<long>(std::ceil(planner.return_time_bound() / robot.cycle_time)) + 1;
  };
  std::string requested;  // the name of the gait last requested
  long waited = 0;        // executed cycles since the request that is pending
  const std::size_t record = gait_changes ? 6 : 5;
  long requests = 0, changes = 0;
  // the records in turn, to the first broken rule
  const auto run = [&]() -> std::string {
    for (std::size_t at = 2; at + record <= size; at += record) {
      const std::uint8_t tag = data[at];
      const auto raw_v = static_cast<std::uint16_t>(data[at + 1] | (data[at + 2] << 8));
      const auto raw_w = static_cast<std::uint16_t>(data[at + 3] | (data[at + 4] << 8));
      if (gait_changes && (data[at + 5] & 1)) {
        requested = gaits[(data[at + 5] >> 1) % gaits.size()];
        planner.request_gait(*builtin_gait(requested, robot));
        ++requests;
      }
      // a held command for a few cycles, so that the robot walks between the changes
      const int repeat = 1 + (tag >> 5);
      const Twist u{command_value(tag, raw_v, robot.max_speed),
                    command_value(static_cast<std::uint8_t>(tag >> 2), raw_w, robot.max_yaw_rate)};
      ContactFlags contact{};
      for (int i = 0; i < n; ++i) contact[i] = (raw_w >> (16 - n + i)) & 1;
      for (int k = 0; k < repeat; ++k) {
        const bool pending = planner.gait_change_pending();
        const CycleRecord& r = sim.step(u, contact);
        check.check(u, r);
        if (!check.failures().empty()) return check.failures().front();
        const auto broken = [&](const std::string& what) {
          return "cycle " + std::to_string(check.cycles()) + ": " + what;
        };
        if (r.out.gait_changed) {
          if (!pending) return broken("gait changed without a request");
          if (planner.gait().name != requested || planner.gait_change_pending()) {
            return broken("gait " + planner.gait().name + " in force, " + requested + " requested");
          }
          waited = 0;
          ++changes;
        } else if (pending && r.out.result == Result::kOk && ++waited > wait_bound()) {
          return broken("gait change pending for " + std::to_string(waited) + " cycles (bound " +
                        std::to_string(wait_bound()) + ")");
        }
      }
    }
    return {};
  };
  const std::string failure = run();
  if (seen) {
    seen->cycles_by_robot[robot_index] += check.cycles();
    seen->lifts += check.lifts();
    seen->gait_requests += requests;
    seen->gait_changes += changes;
  }
  return failure;
}

}  // namespace pedgait::fuzzing
