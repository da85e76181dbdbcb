// The robots the fuzz targets drive, each loaded once: Chariot III (built in) and the two
// hexapods of robots/ in the leg-list form, read from the source tree (PEDGAIT_SOURCE_DIR, an
// absolute path set at build time), so that a target runs from any folder. Shared by the fuzz
// targets and by the tests that replay their inputs.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "pedgait/robot.hpp"
#include "pedgait/robot_yaml.hpp"

namespace pedgait::fuzzing {

inline constexpr int kFuzzRobots = 3;

// 0: Chariot III (four legs, two wheels), 1: robots/hexapod-wheeled.yaml (six legs, two
// wheels), 2: robots/hexapod-walker.yaml (six legs, no wheels)
inline const Robot& fuzz_robot(int k) {
  static const std::array<Robot, kFuzzRobots> robots = {
      chariot3(),
      load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/hexapod-wheeled.yaml"),
      load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/hexapod-walker.yaml"),
  };
  return robots[static_cast<std::size_t>(k)];
}

}  // namespace pedgait::fuzzing
