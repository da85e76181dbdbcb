#include "pedgait/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pedgait {

IkResult leg_inverse_kinematics(const Robot& robot, int leg, Vec3 foot) {
  const LegSpec& spec = robot.legs[leg];
  const LegLinks& k = robot.links;
  IkResult res;
  // hip yaw: the horizontal direction from the hip to the foot, in the workspace's angle convention
  const Vec2 q{foot.x - spec.base.x, foot.y - spec.base.y};
  const double horizontal = norm(q);
  res.q[0] = std::atan2(q.x * spec.end_sign, q.y * spec.lateral_sign);
  // planar 2-link problem from the pitch axis: reach r forward, dz down
  const double r = horizontal - k.hip_offset;
  const double dz = foot.z - robot.hip_height;
  const double d2 = r * r + dz * dz;
  const double d = std::sqrt(d2);
  const double lo = std::abs(k.thigh - k.shank), hi = k.thigh + k.shank;
  bool reachable = d >= lo && d <= hi && d > 0 && horizontal > 0;
  // law of cosines: alpha at the hip between the hip-foot line and the thigh (knee up),
  // gamma at the knee between thigh and shank
  const double cos_alpha = std::clamp(
      (k.thigh * k.thigh + d2 - k.shank * k.shank) / (2 * k.thigh * std::max(d, 1e-12)), -1.0, 1.0);
  const double cos_gamma =
      std::clamp((k.thigh * k.thigh + k.shank * k.shank - d2) / (2 * k.thigh * k.shank), -1.0, 1.0);
  res.q[1] = std::atan2(dz, r) + std::acos(cos_alpha);
  res.q[2] = -(std::numbers::pi - std::acos(cos_gamma));
  for (int j = 0; j < 3; ++j) {
    if (res.q[j] < robot.joint_limits.min[j] || res.q[j] > robot.joint_limits.max[j]) {
      reachable = false;
    }
  }
  res.reachable = reachable;
  return res;
}

Vec3 leg_forward_kinematics(const Robot& robot, int leg, const JointAngles& q) {
  const LegSpec& spec = robot.legs[leg];
  const LegLinks& k = robot.links;
  const double r = k.hip_offset + k.thigh * std::cos(q[1]) + k.shank * std::cos(q[1] + q[2]);
  const double z = robot.hip_height + k.thigh * std::sin(q[1]) + k.shank * std::sin(q[1] + q[2]);
  return {spec.base.x + r * spec.end_sign * std::sin(q[0]),
          spec.base.y + r * spec.lateral_sign * std::cos(q[0]), z};
}

std::string joint_name(const Robot& robot, int leg, int joint) {
  return robot.legs[static_cast<std::size_t>(leg)].name + "_" + kJointNames[static_cast<std::size_t>(joint)];
}

}  // namespace pedgait
