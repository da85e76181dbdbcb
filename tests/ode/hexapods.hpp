// Two six-legged robots for the physics tests, shared by the model, world and simulator tests: a
// leg-wheel hexapod with Chariot III's wheels, and a walker without wheels. Legs L1, R1, L2, R2,
// L3, R3 (front to hind), hips at x = +0.6, 0, -0.6 and y = +-0.25; sectors 0.3-0.6 m, 60 degrees
// about the lateral direction (left legs [50, 110], [60, 120], [70, 130] degrees counter-clockwise
// from +x, right legs mirrored), so that neighbouring sectors do not overlap. Chariot III's links,
// joint limits, return, mass (65 kg) and centre of mass otherwise; the walker's hip pitch drives
// have 150 W instead of 60 W, since its legs alone carry the body (a tripod's foot carries about
// 210 N, 80-110 N m about the hip pitch axis; docs/physics.md).
#pragma once

#include "pedgait/robot.hpp"

namespace pedgait::ode::testing {

inline Robot hexapod(bool wheels) {
  Robot r = chariot3();
  r.name = wheels ? "hexapod-wheeled" : "hexapod-walker";
  r.wheels.present = wheels;
  if (!wheels) r.actuators.hip_pitch_power = 150;
  r.legs.clear();
  const double hip_x[3] = {0.6, 0.0, -0.6};
  const char* left[3] = {"L1", "L2", "L3"};
  const char* right[3] = {"R1", "R2", "R3"};
  for (int k = 0; k < 3; ++k) {
    const double from = 50 + 10 * k, to = 110 + 10 * k;  // [deg]
    r.legs.push_back(leg_from_absolute_sector(left[k], {hip_x[k], 0.25}, 0.3, 0.6, from, to));
    r.legs.push_back(leg_from_absolute_sector(right[k], {hip_x[k], -0.25}, 0.3, 0.6, -to, -from));
  }
  validate(r);
  return r;
}

inline Robot wheeled_hexapod() {
  return hexapod(true);
}
inline Robot walker_hexapod() {
  return hexapod(false);
}

}  // namespace pedgait::ode::testing
