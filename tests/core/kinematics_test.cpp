// Tests of src/core/kinematics.cpp: inverse and forward kinematics of the 3-link leg (hip yaw,
// hip pitch, knee; knee up), joint conventions as in kinematics.hpp.
#include "pedgait/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "chariot_legs.hpp"
#include "pedgait/robot.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Chariot III: hips at (+-0.46, +-0.20), hip height 0.30, links 0.08 / 0.30 / 0.38 (algorithm.md
// §1).
struct LegFrame {
  Vec2 base;
  double lat;  // +1 left (outward +y), -1 right
  double end;  // +1 fore (own end +x), -1 hind
};
constexpr LegFrame kFrames[kChariotLegs] = {{{0.46, 0.20}, +1, +1},
                                            {{0.46, -0.20}, -1, +1},
                                            {{-0.46, 0.20}, +1, -1},
                                            {{-0.46, -0.20}, -1, -1}};

// the horizontal point at distance r and workspace angle phi from leg's hip (algorithm.md §1.2)
Vec3 foot_at(int leg, double r, double phi, double z) {
  const LegFrame& f = kFrames[leg];
  return {f.base.x + f.end * r * std::sin(phi), f.base.y + f.lat * r * std::cos(phi), z};
}

void expect_near(Vec3 a, Vec3 b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(InverseKinematics, HandDerivedFootStraightOutFromTheHip) {
  // FL foot at b + (0, 0.48) on the ground (phi = 0, so hip yaw 0).
  // From the pitch axis (0.08 out from the yaw axis, 0.30 up): reach r = 0.48 - 0.08 = 0.40,
  // drop dz = -0.30, so d = 0.5 (a 3-4-5 triangle).
  // Law of cosines with thigh a = 0.30, shank b = 0.38:
  //   at the hip:  cos(alpha) = (a^2 + d^2 - b^2) / (2 a d) = (0.09 + 0.25 - 0.1444) / 0.3 = 0.652
  //                alpha = 0.860577; q1 = atan2(-0.3, 0.4) + alpha = -0.643501 + 0.860577 =
  //                0.217076
  //   at the knee: cos(gamma) = (a^2 + b^2 - d^2) / (2 a b) = -0.0156 / 0.228 = -0.068421
  //                gamma = 1.639271; q2 = -(pi - gamma) = -1.502322
  const Robot robot = chariot3();
  const IkResult ik = leg_inverse_kinematics(robot, 0, {0.46, 0.68, 0.0});
  EXPECT_TRUE(ik.reachable);
  EXPECT_NEAR(ik.q[0], 0.0, 1e-12);
  EXPECT_NEAR(ik.q[1], std::atan2(-0.3, 0.4) + std::acos(0.652), 1e-12);
  EXPECT_NEAR(ik.q[1], 0.217076, 1e-6);
  EXPECT_NEAR(ik.q[2], -(kPi - std::acos(-0.0156 / 0.228)), 1e-12);
  EXPECT_NEAR(ik.q[2], -1.502322, 1e-6);
}

TEST(InverseKinematics, HipYawFollowsTheWorkspaceAngleOnEveryLeg) {
  // q[0] is the workspace angle phi of the foot (kinematics.hpp): phi = 35 deg on every leg
  const Robot robot = chariot3();
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    const IkResult ik = leg_inverse_kinematics(robot, leg, foot_at(leg, 0.45, 35 * kDeg, 0));
    EXPECT_TRUE(ik.reachable) << kChariotLegNames[leg];
    EXPECT_NEAR(ik.q[0], 35 * kDeg, 1e-12) << kChariotLegNames[leg];
  }
}

TEST(ForwardKinematics, HandDerivedPose) {
  // q = (0, 0, -90 deg): thigh horizontal, shank straight down.
  // r = 0.08 + 0.30 + 0.38 cos(-90) = 0.38, z = 0.30 + 0 - 0.38 = -0.08.
  const Robot robot = chariot3();
  expect_near(leg_forward_kinematics(robot, 0, {0, 0, -kPi / 2}), {0.46, 0.58, -0.08}, 1e-12);
  // HR with yaw 30 deg: (-0.46 - 0.38 sin 30, -0.20 - 0.38 cos 30) = (-0.65, -0.529090)
  expect_near(leg_forward_kinematics(robot, 3, {30 * kDeg, 0, -kPi / 2}),
              {-0.65, -0.20 - 0.38 * std::cos(30 * kDeg), -0.08}, 1e-12);
  // q = (0, 90 deg, 0): leg straight up: r = 0.08, z = 0.30 + 0.68 = 0.98
  expect_near(leg_forward_kinematics(robot, 1, {0, kPi / 2, 0}), {0.46, -0.28, 0.98}, 1e-12);
}

TEST(InverseKinematics, ThenForwardReturnsTheFootOverEverySector) {
  // a grid over every sector (r in [0.30, 0.60], phi in [-20, 60] deg), on the ground and at
  // the lift height 0.15
  const Robot robot = chariot3();
  const double a = robot.links.thigh, b = robot.links.shank;
  int checked = 0;
  for (int leg = 0; leg < kChariotLegs; ++leg) {
    for (double z : {0.0, 0.15}) {
      for (int i = 0; i <= 12; ++i) {
        for (int j = 0; j <= 16; ++j) {
          const double r = 0.30 + 0.30 * i / 12, phi = (-20 + 80.0 * j / 16) * kDeg;
          const Vec3 foot = foot_at(leg, r, phi, z);
          SCOPED_TRACE(std::string(kChariotLegNames[leg]) + " r=" + std::to_string(r) +
                       " phi=" + std::to_string(phi) + " z=" + std::to_string(z));
          const IkResult ik = leg_inverse_kinematics(robot, leg, foot);
          ASSERT_TRUE(ik.reachable);
          expect_near(leg_forward_kinematics(robot, leg, ik.q), foot, 1e-9);
          // joint limits respected
          for (int k = 0; k < 3; ++k) {
            EXPECT_GE(ik.q[k], robot.joint_limits.min[k]);
            EXPECT_LE(ik.q[k], robot.joint_limits.max[k]);
          }
          // knee up: in the leg's vertical plane (horizontal reach from the yaw axis, height),
          // the knee lies above the line from the pitch axis (0.08, 0.30) to the foot (r, z)
          const double kr = 0.08 + a * std::cos(ik.q[1]), kz = 0.30 + a * std::sin(ik.q[1]);
          const double line = 0.30 + (z - 0.30) * (kr - 0.08) / (r - 0.08);
          EXPECT_GT(kz, line + 1e-3);
          // the shank reaches from the knee to the foot
          EXPECT_NEAR(std::hypot(r - kr, z - kz), b, 1e-9);
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 4 * 2 * 13 * 17);
}

TEST(InverseKinematics, UnreachablePoints) {
  const Robot robot = chariot3();
  // too far: horizontal 0.90 from the hip: d = sqrt(0.82^2 + 0.3^2) = 0.873 > 0.30 + 0.38
  EXPECT_FALSE(leg_inverse_kinematics(robot, 0, foot_at(0, 0.90, 20 * kDeg, 0)).reachable);
  // too close: 0.08 out (under the pitch axis), 0.05 below the hip: d = 0.05 < 0.38 - 0.30
  EXPECT_FALSE(leg_inverse_kinematics(robot, 1, foot_at(1, 0.08, 20 * kDeg, 0.25)).reachable);
  // on the yaw axis itself
  EXPECT_FALSE(leg_inverse_kinematics(robot, 2, {-0.46, 0.20, 0.0}).reachable);
  // within the links' reach but the knee would have to straighten past its -5 deg limit:
  // d = 0.6797 > sqrt(a^2 + b^2 + 2 a b cos 5) = 0.679362; horizontal 0.08 + sqrt(d^2 - 0.09)
  const double d = 0.6797;
  const double far = 0.08 + std::sqrt(d * d - 0.09);
  EXPECT_TRUE(leg_inverse_kinematics(robot, 3, foot_at(3, far - 0.002, 20 * kDeg, 0)).reachable);
  EXPECT_FALSE(leg_inverse_kinematics(robot, 3, foot_at(3, far, 20 * kDeg, 0)).reachable);
  // hip yaw beyond its 110 deg limit: phi = 120 deg (toward the body's middle), r = 0.45
  EXPECT_FALSE(leg_inverse_kinematics(robot, 0, foot_at(0, 0.45, 120 * kDeg, 0)).reachable);
  EXPECT_TRUE(leg_inverse_kinematics(robot, 0, foot_at(0, 0.45, 100 * kDeg, 0)).reachable);
  // hip pitch beyond 90 deg: foot 0.01 beyond the pitch axis and 0.5 above the hip:
  // q1 = atan2(0.5, 0.01) + acos((0.09 + 0.2501 - 0.1444) / (0.6 * 0.5001)) = 1.5508 + 0.8612 >
  // pi/2
  EXPECT_FALSE(leg_inverse_kinematics(robot, 0, foot_at(0, 0.09, 20 * kDeg, 0.80)).reachable);
}

TEST(InverseKinematics, TighterJointLimitsAreHonoured) {
  // narrowing the hip-yaw range to +-30 deg makes a foot at phi = 45 deg unreachable
  Robot robot = chariot3();
  robot.joint_limits.min[0] = -30 * kDeg;
  robot.joint_limits.max[0] = 30 * kDeg;
  EXPECT_TRUE(leg_inverse_kinematics(robot, 0, foot_at(0, 0.45, 25 * kDeg, 0)).reachable);
  EXPECT_FALSE(leg_inverse_kinematics(robot, 0, foot_at(0, 0.45, 45 * kDeg, 0)).reachable);
  EXPECT_FALSE(leg_inverse_kinematics(robot, 2, foot_at(2, 0.45, -35 * kDeg, 0)).reachable);
}

}  // namespace
}  // namespace pedgait
