// One fuzz case of the planner: the bytes choose a gait and a mode (touchdown from geometry or
// from contact, acceleration bounds or none), then one cycle per 5 bytes: the command (two
// 16-bit values over and beyond the robot's range, or a NaN, an infinity or a huge number) and
// four contact flags. The invariants of tests/sim/invariant_checker.hpp are checked every cycle;
// the first broken one is returned as text (empty: all held). Used by the libFuzzer target
// (fuzz_planner.cpp) and by the regression test that replays the corpus
// (tests/sim/planner_fuzz_regression_test.cpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "../tests/sim/invariant_checker.hpp"
#include "chariot_legs.hpp"
#include "pedgait/sim/kinematic_sim.hpp"

namespace pedgait::fuzzing {
using namespace pedgait::testing_support;  // Chariot III's legs by name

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

inline std::string run_planner_case(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return {};
  const char* gaits[] = {"creep", "trot", "pace"};
  PlannerConfig config{chariot3(), *gait_by_name(gaits[data[0] % 3])};
  config.touchdown_from_contact = (data[0] / 3) % 2 == 1;
  if ((data[0] / 6) % 2 == 1) {
    config.max_acceleration = 0.2 + (data[1] % 16) * 0.2;
    config.max_yaw_acceleration = 0.4 + (data[1] / 16) * 0.4;
  }
  Planner planner(config);
  testing_support::InvariantChecker check(planner);
  KinematicSimulator kinematic(planner.robot());
  RunLoop sim(planner, kinematic);
  for (std::size_t at = 2; at + 5 <= size; at += 5) {
    const std::uint8_t tag = data[at];
    const auto raw_v = static_cast<std::uint16_t>(data[at + 1] | (data[at + 2] << 8));
    const auto raw_w = static_cast<std::uint16_t>(data[at + 3] | (data[at + 4] << 8));
    // a held command for a few cycles, so that the robot walks between the changes
    const int repeat = 1 + (tag >> 5);
    const Twist u{
        command_value(tag, raw_v, config.robot.max_speed),
        command_value(static_cast<std::uint8_t>(tag >> 2), raw_w, config.robot.max_yaw_rate)};
    LegArray<bool> contact{};
    for (int i = 0; i < kChariotLegs; ++i) contact[i] = (raw_w >> (12 + i)) & 1;
    for (int k = 0; k < repeat; ++k) {
      check.check(u, sim.step(u, contact));
      if (!check.failures().empty()) return check.failures().front();
    }
  }
  return {};
}

}  // namespace pedgait::fuzzing
