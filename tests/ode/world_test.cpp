// Tests of src/ode/world.cpp: the model in ODE (masses, joints where the model puts them), the
// servos, the contact sensors and the wheel motors; six-legged robots with and without wheels.
#include "pedgait/sim_ode/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hexapods.hpp"

namespace pedgait::ode {
namespace {

double distance(Vec3 a, Vec3 b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

struct Fixture {
  Robot robot = chariot3();
  OdeModelParams params;
  LegArray<Vec3> stance = reference_stance(robot);
  ModelSpec spec = build_model_spec(robot, params, stance);

  // sets every leg's servo to hold its foot at the given point
  void servo(OdeWorld& w, const LegArray<Vec3>& feet) const {
    for (int i = 0; i < robot.leg_count(); ++i) {
      w.set_leg_servo(i, foot_joint_angles(robot, params, i, feet[i]), {});
    }
  }
  // holds the legs at the given foot points for `seconds`
  void hold(OdeWorld& w, const LegArray<Vec3>& feet, double seconds) const {
    const long steps = std::lround(seconds / w.options().step);
    for (long k = 0; k < steps; ++k) {
      servo(w, feet);
      w.step();
    }
  }
  // stands for 0.5 s with FL held 5 cm in the air, the other feet on their stance points;
  // returns the feet held
  LegArray<Vec3> stand_with_fl_raised(OdeWorld& w) const {
    LegArray<Vec3> feet = stance;
    feet[0].z = 0.05;
    hold(w, feet, 0.5);
    return feet;
  }
};

TEST(OdeWorld, BodiesWeighTheRobotsMass) {
  Fixture f;
  const OdeWorld w(f.robot, f.spec, TerrainOptions{}, WorldOptions{});
  EXPECT_NEAR(w.body_mass(), f.robot.mass, 1e-9);
}

TEST(OdeWorld, JointsAndFeetWhereTheModelPutsThem) {
  Fixture f;
  const OdeWorld w(f.robot, f.spec, TerrainOptions{}, WorldOptions{});
  for (int i = 0; i < f.robot.leg_count(); ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(distance(w.joint_anchor(i, j), f.spec.legs[i].joints[j].anchor), 0, 1e-9);
      EXPECT_NEAR(distance(w.joint_axis(i, j), f.spec.legs[i].joints[j].axis), 0, 1e-9);
      EXPECT_NEAR(w.joint_angles(i)[j], f.spec.legs[i].joints[j].q0, 1e-12);
    }
    EXPECT_NEAR(distance(w.foot_centre(i), f.spec.legs[i].foot_centre), 0, 1e-9);
  }
  const ChassisState c = w.chassis();
  EXPECT_NEAR(distance(c.origin, {0, 0, 0}), 0, 1e-12);
  EXPECT_NEAR(c.roll, 0, 1e-12);
  EXPECT_NEAR(c.pitch, 0, 1e-12);
  EXPECT_NEAR(c.yaw, 0, 1e-12);
}

// the default solver (10 iterations) and a converged one (30)
class StandingWorld : public ::testing::TestWithParam<int> {};

TEST_P(StandingWorld, StandsLevelWithTheWheelsCarryingWeight) {
  Fixture f;
  WorldOptions options;
  if (GetParam() > 0) options.solver_iterations = GetParam();
  OdeWorld w(f.robot, f.spec, TerrainOptions{}, options);
  // legs pressed 5 mm into the ground: they carry part of the weight
  LegArray<Vec3> pressed = f.stance;
  for (Vec3& p : pressed) p.z = -0.005;
  f.hold(w, pressed, 1.0);
  const ChassisState c = w.chassis();
  EXPECT_LT(std::abs(c.roll), 0.005);
  EXPECT_LT(std::abs(c.pitch), 0.005);
  EXPECT_NEAR(c.origin.z, 0, 0.01);
  const double weight = f.robot.mass * w.options().gravity;
  double legs = 0;
  for (int i = 0; i < f.robot.leg_count(); ++i) {
    EXPECT_GT(w.foot_force(i), 5.0) << f.robot.legs[i].name;
    legs += w.foot_force(i);
  }
  const double wheels = w.wheel_force(0) + w.wheel_force(1);
  // the reactions' magnitudes include the feet's friction: at least the weight, not much more
  EXPECT_GT(legs + wheels, 0.99 * weight);
  EXPECT_LT(legs + wheels, 1.15 * weight);
  EXPECT_GT(wheels, 0.2 * weight);
  EXPECT_LT(wheels, 0.95 * weight);
  // the measured joint angles put the feet where the sphere centres are
  // (the body frame turned by the chassis' yaw, pitch, roll: z-y-x); the hinges of the loaded
  // legs give a little under an iterative solver: about 2 mm after 30 iterations, 3 mm after 10
  const double give = w.options().solver_iterations >= 30 ? 2.5e-3 : 3.5e-3;
  const double cy = std::cos(c.yaw), sy = std::sin(c.yaw), cp = std::cos(c.pitch),
               sp = std::sin(c.pitch), cr = std::cos(c.roll), sr = std::sin(c.roll);
  for (int i = 0; i < f.robot.leg_count(); ++i) {
    const Vec3 b = leg_forward_kinematics(f.robot, i, w.joint_angles(i));
    const Vec3 fk{cy * cp * b.x + (cy * sp * sr - sy * cr) * b.y + (cy * sp * cr + sy * sr) * b.z,
                  sy * cp * b.x + (sy * sp * sr + cy * cr) * b.y + (sy * sp * cr - cy * sr) * b.z,
                  -sp * b.x + cp * sr * b.y + cp * cr * b.z};
    const Vec3 centre = w.foot_centre(i);
    EXPECT_NEAR(fk.x + c.origin.x, centre.x, give);
    EXPECT_NEAR(fk.y + c.origin.y, centre.y, give);
    EXPECT_NEAR(fk.z + c.origin.z, centre.z, give);
  }
}

INSTANTIATE_TEST_SUITE_P(Solver, StandingWorld, ::testing::Values(0, 30),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return info.param ? std::to_string(info.param) + "_iterations"
                                             : std::string("default_iterations");
                         });

TEST(OdeWorld, ContactForceAppearsWhenAFootTouches) {
  Fixture f;
  OdeWorld w(f.robot, f.spec, TerrainOptions{}, WorldOptions{});
  LegArray<Vec3> feet = f.stand_with_fl_raised(w);
  EXPECT_EQ(w.foot_force(0), 0.0);
  EXPECT_GT(w.foot_centre(0).z - f.params.foot_radius, 0.03);
  // lowered below the ground: the servo presses it down, the ground pushes back
  feet[0].z = -0.02;
  f.hold(w, feet, 0.5);
  EXPECT_GT(w.foot_force(0), 15.0);
  EXPECT_NEAR(w.foot_centre(0).z - f.params.foot_radius, 0, 3e-3);
}

// A foot held still in a body that stands still does not slide; a foot in the air has no
// sliding velocity; a foot held fixed in the chassis while the wheels drive the robot forward
// slides at the chassis' velocity (the foot moves with the body, the ground does not).
TEST(OdeWorld, FootSlipVelocityIsTheFootsSliding) {
  Fixture f;
  OdeWorld w(f.robot, f.spec, TerrainOptions{}, WorldOptions{});
  LegArray<Vec3> feet = f.stand_with_fl_raised(w);
  const auto length = [](Vec3 v) { return distance(v, {}); };
  EXPECT_EQ(length(w.foot_slip_velocity(0)), 0.0);
  for (int i = 1; i < f.robot.leg_count(); ++i)
    EXPECT_LT(length(w.foot_slip_velocity(i)), 2e-3) << i;

  // FR, HL, HR touching lightly and held in B while the wheels roll the robot forward: over the
  // steps in contact, the integral of the sliding velocity is the foot's own displacement (the
  // foot turns with the chassis, which barely turns: no rolling)
  for (int i = 1; i < f.robot.leg_count(); ++i) feet[i].z = 0.0;
  LegArray<Vec3> slid{}, moved{};
  LegArray<int> touching{};
  const double h = w.options().step;
  for (int k = 0; k < 1500; ++k) {
    f.servo(w, feet);
    w.set_wheel_speeds(1.0, 1.0);
    LegArray<Vec3> before{};
    for (int i = 0; i < f.robot.leg_count(); ++i) before[i] = w.foot_centre(i);
    w.step();
    if (k < 500) continue;  // under way
    for (int i = 1; i < f.robot.leg_count(); ++i) {
      const Vec3 v = w.foot_slip_velocity(i);
      if (length(v) == 0) continue;  // not touching
      EXPECT_NEAR(v.z, 0.0, 1e-12);  // tangential to the flat ground
      ++touching[i];
      const Vec3 c = w.foot_centre(i);
      slid[i] = {slid[i].x + v.x * h, slid[i].y + v.y * h, 0};
      moved[i] = {moved[i].x + c.x - before[i].x, moved[i].y + c.y - before[i].y, 0};
    }
  }
  for (int i = 1; i < f.robot.leg_count(); ++i) {
    ASSERT_GT(touching[i], 500) << i;
    EXPECT_GT(moved[i].x, 0.05) << i;
    EXPECT_NEAR(slid[i].x, moved[i].x, 0.1 * moved[i].x) << i;
    EXPECT_NEAR(slid[i].y, moved[i].y, 0.1 * moved[i].x) << i;
  }
}

TEST(OdeWorld, RejectsABadStepOrIterationCount) {
  Fixture f;
  WorldOptions o;
  o.solver_iterations = 0;
  EXPECT_THROW(OdeWorld(f.robot, f.spec, TerrainOptions{}, o), std::invalid_argument);
  o = WorldOptions{};
  o.step = 0;
  EXPECT_THROW(OdeWorld(f.robot, f.spec, TerrainOptions{}, o), std::invalid_argument);
  o.step = std::nan("");
  EXPECT_THROW(OdeWorld(f.robot, f.spec, TerrainOptions{}, o), std::invalid_argument);
}

TEST(OdeWorld, ServoTorqueIsBounded) {
  Fixture f;
  OdeWorld w(f.robot, f.spec, TerrainOptions{}, WorldOptions{});
  // a knee target far from the present angle: the joint moves no faster than its bounded
  // torque allows against the shank's inertia, and it never passes its limit
  JointAngles q = w.joint_angles(0);
  const JointAngles start = q;
  q[2] = f.robot.joint_limits.max[2] + 1.0;
  for (int k = 0; k < 400; ++k) {
    w.set_leg_servo(0, q, {});
    for (int i = 1; i < f.robot.leg_count(); ++i) {
      w.set_leg_servo(i, foot_joint_angles(f.robot, f.params, i, f.stance[i]), {});
    }
    w.step();
    EXPECT_LE(w.joint_angles(0)[2], f.robot.joint_limits.max[2] + 0.02);
  }
  EXPECT_GT(w.joint_angles(0)[2], start[2] + 0.1);
}

TEST(OdeWorld, WheelsTurnAtTheirMotorSpeed) {
  Fixture f;
  OdeWorld w(f.robot, f.spec, TerrainOptions{}, WorldOptions{});
  const double speed = 0.5;  // [rad/s], forward
  // feet just off the ground: the robot rolls on its wheels
  LegArray<Vec3> feet = f.stance;
  for (Vec3& p : feet) p.z = 0.01;
  for (int k = 0; k < 800; ++k) {
    f.servo(w, feet);
    w.set_wheel_speeds(speed, speed);
    w.step();
  }
  EXPECT_NEAR(w.wheel_speed(0), speed, 0.05);
  EXPECT_NEAR(w.wheel_speed(1), speed, 0.05);
  EXPECT_GT(w.wheel_angle(0), 0.25);
  EXPECT_GT(w.chassis().velocity.x, 0.0);
}

// The hexapods in ODE: a chassis, the wheels only when the robot has them, three links per leg;
// the bodies weigh the robot's mass. The walker is stepped with the direct solver.
TEST(OdeWorld, HexapodBodies) {
  for (const bool wheels : {true, false}) {
    const Robot r = testing::hexapod(wheels);
    const ModelSpec spec = build_model_spec(r, OdeModelParams{}, reference_stance(r));
    const OdeWorld w(r, spec, TerrainOptions{}, WorldOptions{});
    EXPECT_EQ(w.leg_count(), 6);
    EXPECT_EQ(w.wheel_count(), wheels ? 2 : 0);
    EXPECT_EQ(w.body_count(), 1 + (wheels ? 2 : 0) + 6 * 3) << r.name;
    EXPECT_NEAR(w.body_mass(), 65.0, 1e-9) << r.name;
    EXPECT_EQ(w.direct_solver(), !wheels) << r.name;
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(distance(w.foot_centre(i), spec.legs[i].foot_centre), 0, 1e-9);
    }
    EXPECT_NEAR(distance(w.chassis().origin, {0, 0, 0}), 0, 1e-12) << r.name;
  }
}

// The walker stands on its six legs and then on a tripod (L1, R2, L3 lifted 5 cm): level, its
// body at the hip height within a centimetre, the vertical ground reactions of the feet carrying
// the whole weight, the feet still. (QuickStep's 10 iterations instead leave the standing feet
// creeping at centimetres per second.)
TEST(OdeWorld, TheWalkerStandsOnItsLegs) {
  const Robot r = testing::walker_hexapod();
  const OdeModelParams params;
  const LegArray<Vec3> stance = reference_stance(r);
  OdeWorld w(r, build_model_spec(r, params, stance), TerrainOptions{}, WorldOptions{});
  LegArray<Vec3> feet = stance;
  const auto hold = [&](double seconds) {
    for (long k = 0; k < std::lround(seconds / w.options().step); ++k) {
      for (int i = 0; i < 6; ++i) w.set_leg_servo(i, foot_joint_angles(r, params, i, feet[i]), {});
      w.step();
    }
  };
  const double weight = r.mass * w.options().gravity;
  for (const bool tripod : {false, true}) {
    if (tripod) {
      for (int i : {0, 3, 4}) feet[i].z = 0.05;
    }
    hold(1.0);
    const ChassisState c = w.chassis();
    EXPECT_LT(std::abs(c.roll), 0.01) << tripod;
    EXPECT_LT(std::abs(c.pitch), 0.01) << tripod;
    EXPECT_NEAR(c.origin.z, 0, 0.01) << tripod;
    double carried = 0;
    for (int i = 0; i < 6; ++i) {
      carried += w.foot_reaction(i).z;
      EXPECT_LT(distance(w.foot_slip_velocity(i), {}), 1e-3) << r.legs[i].name;
      const bool lifted = tripod && (i == 0 || i == 3 || i == 4);
      EXPECT_EQ(w.foot_force(i) == 0, lifted) << r.legs[i].name;
    }
    EXPECT_NEAR(carried, weight, 0.01 * weight) << tripod;
  }
}

TEST(OdeWorld, RoughGroundUnderTheWorld) {
  Fixture f;
  TerrainOptions t;
  t.kind = TerrainKind::kRough;
  t.extent = 10;
  t.bump_height = 0.04;
  const OdeWorld w(f.robot, f.spec, t, WorldOptions{});
  const TerrainShape shape(t);
  for (double x : {-2.0, 0.3, 1.7, 3.1})
    EXPECT_EQ(w.ground_height(x, 0.5 * x), shape.height(x, 0.5 * x));
}

}  // namespace
}  // namespace pedgait::ode
