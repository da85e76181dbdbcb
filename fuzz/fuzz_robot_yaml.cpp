// libFuzzer target: a robot file (parse_robot_yaml). A robot that loads must give finite geometry.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "pedgait/kinematics.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/workspace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pedgait::fuzz::accept_or_input_error([&] {
    const pedgait::Robot robot = pedgait::parse_robot_yaml(text, "fuzz.yaml");
    // issue 9: never a NaN from finite input
    for (int i = 0; i < robot.leg_count(); ++i) {
      const pedgait::Sector sector(robot.legs[i]);
      const pedgait::Vec2 p = sector.reference_point();
      pedgait::fuzz::require_finite(p.x, "reference point x");
      pedgait::fuzz::require_finite(p.y, "reference point y");
      const auto ik = pedgait::leg_inverse_kinematics(robot, i, {p.x, p.y, 0.0});
      for (double q : ik.q) pedgait::fuzz::require_finite(q, "joint angle at the reference point");
    }
  });
  return 0;
}
