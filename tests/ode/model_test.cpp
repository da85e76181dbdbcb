// Tests of src/ode/model.cpp: masses, joint placement and axes, limits and torque bounds taken
// from the robot (also from a robot YAML); six-legged robots with and without wheels.
#include "pedgait/sim_ode/model.hpp"
#include "pedgait/sim_ode/ode_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "hexapods.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait::ode {
namespace {

double distance(Vec3 a, Vec3 b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

// p rotated by angle about the axis through anchor (Rodrigues)
Vec3 rotate_about(Vec3 p, Vec3 anchor, Vec3 axis, double angle) {
  const Vec3 v{p.x - anchor.x, p.y - anchor.y, p.z - anchor.z};
  const double c = std::cos(angle), s = std::sin(angle);
  const double d = axis.x * v.x + axis.y * v.y + axis.z * v.z;
  const Vec3 k{axis.y * v.z - axis.z * v.y, axis.z * v.x - axis.x * v.z,
               axis.x * v.y - axis.y * v.x};
  return {anchor.x + v.x * c + k.x * s + axis.x * d * (1 - c),
          anchor.y + v.y * c + k.y * s + axis.y * d * (1 - c),
          anchor.z + v.z * c + k.z * s + axis.z * d * (1 - c)};
}

std::string chariot_yaml() {
  std::ifstream in(std::filesystem::path(PEDGAIT_SOURCE_DIR) / "robots" / "chariot3.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(OdeModel, MassesSumToTheRobotsMass) {
  for (double mass : {65.0, 40.0, 120.0}) {
    Robot r = chariot3();
    r.mass = mass;
    const ModelSpec m = build_model_spec(r, OdeModelParams{}, reference_stance(r));
    EXPECT_NEAR(m.total_mass(), mass, 1e-9);
    EXPECT_GT(m.chassis_mass, 0);
    // the wheels and legs keep the masses of the parameters
    EXPECT_DOUBLE_EQ(m.wheels[0].mass, OdeModelParams{}.wheel_mass);
  }
}

TEST(OdeModel, TooLightARobotIsAConfigError) {
  Robot r = chariot3();
  r.mass = 10;  // less than the wheels and legs
  try {
    build_model_spec(r, OdeModelParams{}, reference_stance(r));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "mass");
  }
}

// A hip or a wheel beyond kMaxPhysicsReach (5 m): a hip at 100 m made a chassis of 200 m, whose
// collisions with the rough ground's height field took minutes a step. Up to it the simulation
// is made; the model itself (for a URDF) is built whatever the reach.
TEST(OdeModel, ARobotReachingBeyondTheSimulationsReachIsAConfigError) {
  const auto field_of = [](const Robot& r) {
    try {
      check_physics_reach(r);
    } catch (const ConfigError& e) {
      return e.field();
    }
    return std::string("held");
  };
  Robot r = chariot3();
  EXPECT_EQ(field_of(r), "held");
  r.legs[0].base.x = 5.01;
  EXPECT_EQ(field_of(r), "legs");
  EXPECT_NO_THROW(build_model_spec(r, OdeModelParams{}, reference_stance(r)));
  EXPECT_THROW(OdeSimulator(r, OdeOptions{}), ConfigError);
  r = chariot3();
  r.legs[2].base.y = -100;
  EXPECT_EQ(field_of(r), "legs");
  r = chariot3();
  r.wheels.tread = 2 * (5.0 - r.wheels.diameter / 2) + 0.01;
  EXPECT_EQ(field_of(r), "wheels");
  r.wheels.tread -= 0.02;
  EXPECT_EQ(field_of(r), "held");
}

TEST(OdeModel, CentreOfMassProjectsOnTheRobots) {
  Robot r = chariot3();
  r.center_of_mass = {0.05, -0.02};
  const ModelSpec m = build_model_spec(r, OdeModelParams{}, reference_stance(r));
  double mx = m.chassis_mass * m.chassis_com.x, my = m.chassis_mass * m.chassis_com.y;
  for (const WheelModel& w : m.wheels) {
    mx += w.mass * w.centre.x;
    my += w.mass * w.centre.y;
  }
  for (const LegModel& leg : m.legs) {
    for (const LinkModel& l : leg.links) {
      mx += l.mass * (l.from.x + l.to.x) / 2;
      my += l.mass * (l.from.y + l.to.y) / 2;
    }
  }
  EXPECT_NEAR(mx / r.mass, 0.05, 1e-9);
  EXPECT_NEAR(my / r.mass, -0.02, 1e-9);
}

TEST(OdeModel, JointsSitAtTheHipsWithTheLinkLengths) {
  const Robot r = chariot3();
  const OdeModelParams p;
  const LegArray<Vec3> stance = reference_stance(r);
  const ModelSpec m = build_model_spec(r, p, stance);
  for (int i = 0; i < r.leg_count(); ++i) {
    const LegModel& leg = m.legs[i];
    // hip yaw on the leg base at hip height, vertical axis
    EXPECT_NEAR(distance(leg.joints[0].anchor, {r.legs[i].base.x, r.legs[i].base.y, r.hip_height}),
                0, 1e-12);
    EXPECT_NEAR(std::abs(leg.joints[0].axis.z), 1, 1e-12);
    // links: hip-yaw offset (horizontal), thigh, shank
    EXPECT_NEAR(distance(leg.links[0].from, leg.links[0].to), r.links.hip_offset, 1e-12);
    EXPECT_NEAR(leg.links[0].to.z, r.hip_height, 1e-12);
    EXPECT_NEAR(distance(leg.links[1].from, leg.links[1].to), r.links.thigh, 1e-12);
    EXPECT_NEAR(distance(leg.links[2].from, leg.links[2].to), r.links.shank, 1e-12);
    // the chain ends at the foot sphere, whose bottom is the stance foot point
    EXPECT_NEAR(distance(leg.foot_centre, leg.links[2].to), 0, 1e-12);
    EXPECT_NEAR(leg.foot_centre.x, stance[i].x, 1e-9);
    EXPECT_NEAR(leg.foot_centre.y, stance[i].y, 1e-9);
    EXPECT_NEAR(leg.foot_centre.z - p.foot_radius, stance[i].z, 1e-9);
    const Vec3 f = foot_point(r, p, i, {leg.joints[0].q0, leg.joints[1].q0, leg.joints[2].q0});
    EXPECT_NEAR(distance(f, stance[i]), 0, 1e-9);
  }
}

TEST(OdeModel, JointAxesTurnTheFootLikeTheKinematics) {
  const Robot r = chariot3();
  const OdeModelParams p;
  const ModelSpec m = build_model_spec(r, p, reference_stance(r));
  const double eps = 1e-3;
  for (int i = 0; i < r.leg_count(); ++i) {
    const LegModel& leg = m.legs[i];
    const JointAngles q0{leg.joints[0].q0, leg.joints[1].q0, leg.joints[2].q0};
    for (int j = 0; j < 3; ++j) {
      // a positive turn about the joint's axis moves the foot as a larger joint angle does
      const Vec3 turned =
          rotate_about(leg.foot_centre, leg.joints[j].anchor, leg.joints[j].axis, eps);
      JointAngles q = q0;
      q[j] += eps;
      const Vec3 expected = leg_forward_kinematics(r, i, q);
      EXPECT_NEAR(distance(turned, expected), 0, 1e-9) << r.legs[i].name << " joint " << j;
    }
  }
}

TEST(OdeModel, LimitsAndTorquesComeFromTheRobotFile) {
  // joint limits and actuator powers changed in the YAML reach the model
  std::string yaml = chariot_yaml();
  yaml = replaced(yaml, "knee: [-170, -5]", "knee: [-160, -10]");
  yaml = replaced(yaml, "hip_yaw_power: 40", "hip_yaw_power: 30");
  yaml = replaced(yaml, "hip_pitch_power: 60", "hip_pitch_power: 90");
  yaml = replaced(yaml, "knee_power: 60", "knee_power: 75");
  yaml = replaced(yaml, "wheel_power: 40", "wheel_power: 50");
  const Robot r = parse_robot_yaml(yaml, "robot.yaml");
  OdeModelParams p;
  p.nominal_joint_speed = 1.5;
  const ModelSpec m = build_model_spec(r, p, reference_stance(r));
  const double deg = std::numbers::pi / 180;
  for (const LegModel& leg : m.legs) {
    EXPECT_NEAR(leg.joints[2].min, -160 * deg, 1e-12);
    EXPECT_NEAR(leg.joints[2].max, -10 * deg, 1e-12);
    EXPECT_NEAR(leg.joints[0].min, r.joint_limits.min[0], 1e-12);
    EXPECT_NEAR(leg.joints[1].max, r.joint_limits.max[1], 1e-12);
    // torque = power / nominal joint speed (algorithm.md §1)
    EXPECT_NEAR(leg.joints[0].max_torque, 30 / 1.5, 1e-12);
    EXPECT_NEAR(leg.joints[1].max_torque, 90 / 1.5, 1e-12);
    EXPECT_NEAR(leg.joints[2].max_torque, 75 / 1.5, 1e-12);
    for (const JointModel& j : leg.joints) {
      EXPECT_GE(j.q0, j.min);
      EXPECT_LE(j.q0, j.max);
    }
  }
  // wheels: power over the speed of the robot's top speed
  const double nominal = r.max_speed / (r.wheels.diameter / 2);
  EXPECT_NEAR(m.wheels[0].max_torque, 50 / nominal, 1e-12);
  // DC motor curve: peak power at the nominal speed, half the no-load speed
  EXPECT_NEAR(m.wheels[0].no_load_speed, 2 * nominal, 1e-12);
  EXPECT_NEAR(m.wheels[0].stall_torque, 2 * 50 / nominal, 1e-12);
  const double w = nominal;
  EXPECT_NEAR(m.wheels[0].stall_torque * (1 - w / m.wheels[0].no_load_speed) * w, 50, 1e-9);
  p.wheel_no_load_factor = 0;  // a constant bound
  const ModelSpec flat = build_model_spec(r, p, reference_stance(r));
  EXPECT_EQ(flat.wheels[1].no_load_speed, 0);
}

TEST(OdeModel, WheelsOnTheAxleAtTheTread) {
  Robot r = chariot3();
  r.wheels.tread = 0.5;
  r.wheels.diameter = 0.5;
  r.hip_height = 0.25;
  const ModelSpec m = build_model_spec(r, OdeModelParams{}, reference_stance(r));
  EXPECT_NEAR(m.wheels[0].centre.y, 0.25, 1e-12);
  EXPECT_NEAR(m.wheels[1].centre.y, -0.25, 1e-12);
  EXPECT_NEAR(m.wheels[0].centre.z, 0.25, 1e-12);
  EXPECT_NEAR(m.wheels[0].radius, 0.25, 1e-12);
  EXPECT_NEAR(m.axle_height, 0.25, 1e-12);
}

// The hexapods' parts, by hand: six legs of 0.6 + 1.8 + 1.0 = 3.4 kg (20.4 kg), two wheels of
// 4 kg with wheels; the chassis takes the rest of 65 kg: 36.6 kg with wheels, 44.6 kg without.
TEST(OdeModel, HexapodMassesSumToTheRobotsMass) {
  for (const bool wheels : {true, false}) {
    const Robot r = testing::hexapod(wheels);
    const ModelSpec m = build_model_spec(r, OdeModelParams{}, reference_stance(r));
    ASSERT_EQ(m.legs.size(), 6u);
    ASSERT_EQ(m.wheels.size(), wheels ? 2u : 0u);
    EXPECT_NEAR(m.chassis_mass, wheels ? 36.6 : 44.6, 1e-9) << r.name;
    EXPECT_NEAR(m.total_mass(), 65.0, 1e-9) << r.name;
    for (const LegModel& leg : m.legs) {
      EXPECT_DOUBLE_EQ(leg.links[0].mass + leg.links[1].mass + leg.links[2].mass, 3.4);
    }
  }
}

// The hexapods' legs mirror each other front to hind (sectors [50, 110] and [70, 130] degrees
// about hips at x = +-0.6) and left to right, and the wheels sit at (0, +-0.29): the parts'
// moments about the origin cancel, so the chassis alone puts the centre of mass on
// robot.center_of_mass: chassis x = 65 kg x 0.1 m / m_chassis (0.1776 m with wheels, 0.1457 m
// without), y = 65 kg x -0.05 m / m_chassis. The sum over all parts checks the same.
TEST(OdeModel, HexapodCentreOfMassProjectsOnTheRobots) {
  for (const bool wheels : {true, false}) {
    Robot r = testing::hexapod(wheels);
    r.center_of_mass = {0.1, -0.05};
    const ModelSpec m = build_model_spec(r, OdeModelParams{}, reference_stance(r));
    const double chassis = wheels ? 36.6 : 44.6;
    EXPECT_NEAR(m.chassis_com.x, 65 * 0.1 / chassis, 1e-9) << r.name;
    EXPECT_NEAR(m.chassis_com.y, 65 * -0.05 / chassis, 1e-9) << r.name;
    double mx = m.chassis_mass * m.chassis_com.x, my = m.chassis_mass * m.chassis_com.y;
    for (const WheelModel& w : m.wheels) {
      mx += w.mass * w.centre.x;
      my += w.mass * w.centre.y;
    }
    for (const LegModel& leg : m.legs) {
      for (const LinkModel& l : leg.links) {
        mx += l.mass * (l.from.x + l.to.x) / 2;
        my += l.mass * (l.from.y + l.to.y) / 2;
      }
    }
    EXPECT_NEAR(mx / r.mass, 0.1, 1e-9) << r.name;
    EXPECT_NEAR(my / r.mass, -0.05, 1e-9) << r.name;
  }
}

// Without wheels: no wheel parts, no axle; the body frame's origin is measured from the chassis
// point at hip height, and the chassis' centre of mass sits there.
TEST(OdeModel, TheWalkerHasNoWheels) {
  const Robot r = testing::walker_hexapod();
  const ModelSpec m = build_model_spec(r, OdeModelParams{}, reference_stance(r));
  EXPECT_TRUE(m.wheels.empty());
  EXPECT_EQ(m.axle_height, 0.0);
  EXPECT_NEAR(m.origin_height, r.hip_height, 1e-12);
  EXPECT_NEAR(m.chassis_com.z, r.hip_height, 1e-12);
  // the chassis spans the hips (+-0.6, +-0.25) and the 6 cm margin
  EXPECT_NEAR(m.chassis_size.x, 1.32, 1e-12);
  EXPECT_NEAR(m.chassis_size.y, 0.62, 1e-12);
  // with wheels the origin is measured at the axle
  const ModelSpec w = build_model_spec(testing::wheeled_hexapod(), OdeModelParams{},
                                       reference_stance(testing::wheeled_hexapod()));
  EXPECT_NEAR(w.origin_height, 0.3, 1e-12);
  EXPECT_NEAR(w.wheels[0].centre.y, 0.29, 1e-12);
}

// The hexapods' legs where the robot puts them: every hinge at its hip, the foot sphere's bottom
// on the sector's reference point, the joints turning the foot like the kinematics.
TEST(OdeModel, HexapodLegsFollowTheKinematics) {
  for (const bool wheels : {true, false}) {
    const Robot r = testing::hexapod(wheels);
    const OdeModelParams p;
    const LegArray<Vec3> stance = reference_stance(r);
    const ModelSpec m = build_model_spec(r, p, stance);
    for (int i = 0; i < r.leg_count(); ++i) {
      const LegModel& leg = m.legs[i];
      const Vec3 hip{r.legs[i].base.x, r.legs[i].base.y, r.hip_height};
      EXPECT_NEAR(distance(leg.joints[0].anchor, hip), 0, 1e-12) << r.legs[i].name;
      const JointAngles q0{leg.joints[0].q0, leg.joints[1].q0, leg.joints[2].q0};
      EXPECT_NEAR(distance(foot_point(r, p, i, q0), stance[i]), 0, 1e-9) << r.legs[i].name;
      for (int j = 0; j < 3; ++j) {
        const Vec3 turned =
            rotate_about(leg.foot_centre, leg.joints[j].anchor, leg.joints[j].axis, 1e-3);
        JointAngles q = q0;
        q[j] += 1e-3;
        EXPECT_NEAR(distance(turned, leg_forward_kinematics(r, i, q)), 0, 1e-9)
            << r.legs[i].name << " joint " << j;
      }
    }
  }
}

// A joint of another torque bound than the gains are for gets gains scaled by the bounds' ratio:
// the walker's 150 W hip pitch (150 N m at 1 rad/s) has 2.5 times Chariot III's gains; Chariot
// III keeps them exactly.
TEST(OdeModel, ServoGainsScaleWithTheTorqueBound) {
  const OdeModelParams p;
  const Robot walker = testing::walker_hexapod();
  const ModelSpec m = build_model_spec(walker, p, reference_stance(walker));
  EXPECT_NEAR(m.legs[0].joints[1].max_torque, 150, 1e-12);
  EXPECT_NEAR(m.legs[0].joints[1].gains.kp, 1350 * 2.5, 1e-9);
  EXPECT_NEAR(m.legs[0].joints[1].gains.kd, 22.5 * 2.5, 1e-12);
  EXPECT_EQ(m.legs[0].joints[0].gains.kp, p.gains[0].kp);
  const Robot c = chariot3();
  const ModelSpec chariot = build_model_spec(c, p, reference_stance(c));
  for (const LegModel& leg : chariot.legs) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(leg.joints[j].gains.kp, p.gains[j].kp);
      EXPECT_EQ(leg.joints[j].gains.kd, p.gains[j].kd);
    }
  }
}

TEST(OdeModel, FootJointAnglesAreClampedToTheLimits) {
  const Robot r = chariot3();
  // far out of reach: the inverse kinematics saturates, the servo target stays within limits
  const JointAngles q = foot_joint_angles(r, OdeModelParams{}, 0, {0.46, 3.0, -1.0});
  for (int j = 0; j < 3; ++j) {
    EXPECT_GE(q[j], r.joint_limits.min[j]);
    EXPECT_LE(q[j], r.joint_limits.max[j]);
  }
}

}  // namespace
}  // namespace pedgait::ode
