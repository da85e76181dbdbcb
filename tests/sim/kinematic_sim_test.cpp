// Tests of the kinematic simulator (src/sim/kinematic_sim.cpp): exact body motion, feet fixed
// in the world, touchdown from geometry, byte-identical logs.
#include "pedgait/sim/kinematic_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "chariot_legs.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

TEST(KinematicSim, BodyExecutesTheLimitedTwistExactly) {
  Planner p(PlannerConfig{chariot3(), trot_gait()});
  KinematicSimulator kinematic(p.robot());
  RunLoop sim(p, kinematic);
  // pure spin at a yaw rate trot holds without limiting for the first cycle: the position
  // stays, the heading grows by w' dt each cycle
  double yaw = 0;
  for (int k = 0; k < 50; ++k) {
    const CycleRecord& r = sim.step({0.0, 0.2});
    yaw += r.out.limited.w * 0.03;
    EXPECT_NEAR(r.pose.x, 0.0, 1e-15);
    EXPECT_NEAR(r.pose.y, 0.0, 1e-15);
    EXPECT_NEAR(r.pose.yaw, yaw, 1e-12);
  }
}

TEST(KinematicSim, CircleOfConstantTwistClosesOnItself) {
  // a body turning at (v, w) for 2 pi / w returns to its start: radius v/w
  const Twist u{0.1, 0.25};
  Pose2 pose;
  const int n = 1000;
  const double tau = 2 * std::numbers::pi / u.w / n;
  for (int k = 0; k < n; ++k) pose = advance_pose(pose, u, tau);
  EXPECT_NEAR(pose.x, 0.0, 1e-9);
  EXPECT_NEAR(pose.y, 0.0, 1e-9);
  // halfway it is at (0, 2 v/w)
  Pose2 half;
  for (int k = 0; k < n / 2; ++k) half = advance_pose(half, u, tau);
  EXPECT_NEAR(half.x, 0.0, 1e-9);
  EXPECT_NEAR(half.y, 2 * u.v / u.w, 1e-9);
}

TEST(KinematicSim, SupportFeetStayFixedInTheWorld) {
  Planner p(PlannerConfig{chariot3(), pace_gait()});
  KinematicSimulator kinematic(p.robot());
  RunLoop sim(p, kinematic);
  LegArray<Vec2> anchor{};
  LegArray<Phase> phase{};
  for (int i = 0; i < kChariotLegs; ++i) anchor[i] = p.sector(i).reference_point();
  for (int k = 0; k < 1500; ++k) {
    const CycleRecord& r = sim.step({0.4 * std::cos(k * 0.004), 0.5 * std::sin(k * 0.006)});
    for (int i = 0; i < kChariotLegs; ++i) {
      if (r.out.legs[i].phase == Phase::kSupport) {
        if (phase[i] != Phase::kSupport) anchor[i] = r.foot_world[i];
        ASSERT_NEAR(norm(r.foot_world[i] - anchor[i]), 0.0, 1e-9) << "cycle " << k;
      }
      phase[i] = r.out.legs[i].phase;
    }
  }
}

// touchdown from geometry: a placing foot at or below the flat ground, reported for the next cycle
TEST(KinematicSim, APlacingFootAtTheGroundIsReportedAsContact) {
  KinematicSimulator sim(chariot3());
  EXPECT_EQ(sim.contacts(), ContactFlags{});  // nothing before the first cycle
  PlannerOutput out;
  out.leg_count = kChariotLegs;
  out.legs[0].phase = Phase::kPlacing;  // FL at the ground
  out.legs[0].foot.z = 0;
  out.legs[1].phase = Phase::kPlacing;  // FR 1 cm above it
  out.legs[1].foot.z = 0.01;
  out.legs[2].phase = Phase::kSupport;  // HL standing (already down: no touchdown)
  out.legs[3].phase = Phase::kPlacing;  // HR below it (the margin depth)
  out.legs[3].foot.z = -0.02;
  CycleRecord at_end;
  sim.step(out, at_end);
  ContactFlags want{};
  want[0] = true, want[3] = true;
  EXPECT_EQ(sim.contacts(), want);
  EXPECT_EQ(at_end.t, 0.03);
  EXPECT_TRUE(at_end.extra.empty());
}

TEST(KinematicSim, SameInputsGiveAByteIdenticalLog) {
  Scenario s;
  s.name = "determinism";
  s.duration = 20;
  s.table = {{0, 0.2, 0}, {5, 0.6, 0.3}, {5, 0, -0.5}, {12, 0.4, 0.2}, {20, -0.3, 0}};
  std::string text[2];
  for (std::string& t : text) {
    Planner p(PlannerConfig{chariot3(), trot_gait()});
    std::ostringstream out;
    write_log_csv(out, run_kinematic(p, s, "trot"));
    t = out.str();
  }
  EXPECT_GT(text[0].size(), 100000u);
  EXPECT_EQ(text[0], text[1]);
}

TEST(KinematicSim, RunLastsTheScenarioDuration) {
  Scenario s;
  s.name = "short";
  s.duration = 3;
  s.table = {{0, 0.1, 0}};
  Planner p(PlannerConfig{chariot3(), creep_gait()});
  const RunLog log = run_kinematic(p, s, "creep");
  ASSERT_EQ(log.rows.size(), 100u);  // 3 s / 30 ms
  EXPECT_NEAR(log.rows.back().t, 3.0, 1e-12);
  EXPECT_NEAR(log.rows.front().t, 0.03, 1e-15);
}

}  // namespace
}  // namespace pedgait
