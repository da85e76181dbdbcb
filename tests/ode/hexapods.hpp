// Two six-legged robots for the physics tests, shared by the model, world and simulator tests, read
// from the project's robot files: a leg-wheel hexapod with Chariot III's wheels
// (robots/hexapod-wheeled.yaml) and a walker without wheels (robots/hexapod-walker.yaml). Legs L1,
// R1, L2, R2, L3, R3 (front to hind), hips at x = +0.6, 0, -0.6 and y = +-0.25; sectors 0.3-0.6 m,
// 60 degrees about the lateral direction (left legs [50, 110], [60, 120], [70, 130] degrees
// counter-clockwise from +x, right legs mirrored), so that neighbouring sectors do not overlap.
// Chariot III's links, joint limits, return, mass (65 kg), centre of mass and wheels (0.6 m, tread
// 0.58 m, axle at x = 0) otherwise, and a yaw rate bound of 1 rad/s (Chariot III: 1.5; the tests
// turn at 0.3 rad/s); the walker's hip pitch drives have 150 W instead of 60 W, since its legs
// alone carry the body (a tripod's foot carries about 210 N, 80-110 N m about the hip pitch axis;
// docs/physics.md).
#pragma once

#include <string>

#include "pedgait/robot.hpp"
#include "pedgait/robot_yaml.hpp"

namespace pedgait::ode::testing {

inline Robot hexapod(bool wheels) {
  return load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) +
                         (wheels ? "/robots/hexapod-wheeled.yaml" : "/robots/hexapod-walker.yaml"));
}

inline Robot wheeled_hexapod() {
  return hexapod(true);
}
inline Robot walker_hexapod() {
  return hexapod(false);
}

}  // namespace pedgait::ode::testing
