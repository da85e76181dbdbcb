// The shared geometry of the baselines: the stop-at-edge rule, the nearest reachable point, the
// stance fit that derives the static caps.
#include "pedgait/baselines/baseline_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chariot_legs.hpp"

namespace pedgait::baselines {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

LegArray<Sector> sectors_of(const Robot& r) {
  LegArray<Sector> s;
  for (int i = 0; i < kChariotLegs; ++i) s[i] = Sector(r.legs[i]);
  return s;
}

LegArray<BaselineLeg> legs_at_reference(const LegArray<Sector>& s) {
  LegArray<BaselineLeg> legs;
  for (int i = 0; i < kChariotLegs; ++i) legs[i] = {Phase::kSupport, s[i].reference_point(), 0, {}};
  return legs;
}

TEST(EdgeStop, FarFromTheEdgeTheBodyMovesFreely) {
  const auto s = sectors_of(chariot3());
  const EdgeStop stop = edge_stop(s, legs_at_reference(s), kChariotLegs, {0.3, 0.1}, 0.03);
  EXPECT_EQ(stop.scale, 1.0);
  EXPECT_EQ(stop.leg, -1);
}

TEST(EdgeStop, TheFootJustReachesTheEdge) {
  const auto s = sectors_of(chariot3());
  auto legs = legs_at_reference(s);
  const Twist u{0.5, 0};
  // put FL 5 mm before its movable limit: a cycle at 0.5 m/s would carry it 15 mm
  const Trajectory tr = instantaneous_trajectory(s[0], foot_motion(u), legs[0].p);
  legs[0].p = tr.exit + Vec2{0.005, 0};
  const EdgeStop stop = edge_stop(s, legs, kChariotLegs, u, 0.03);
  EXPECT_EQ(stop.leg, 0);
  EXPECT_NEAR(stop.scale, 0.005 / 0.015, 1e-9);
  const Vec2 after = world_fixed_point_after(legs[0].p, {u.v * stop.scale, 0}, 0.03);
  EXPECT_NEAR(norm(after - tr.exit), 0.0, 1e-9);
  // at the edge the body stops
  legs[0].p = after;
  EXPECT_NEAR(edge_stop(s, legs, kChariotLegs, u, 0.03).scale, 0.0, 1e-6);
}

TEST(EdgeStop, FeetInTheAirDoNotStopTheBody) {
  const auto s = sectors_of(chariot3());
  auto legs = legs_at_reference(s);
  legs[0].p = instantaneous_trajectory(s[0], foot_motion({0.5, 0}), legs[0].p).exit;
  legs[0].phase = Phase::kSwinging;
  EXPECT_EQ(edge_stop(s, legs, kChariotLegs, {0.5, 0}, 0.03).scale, 1.0);
}

// random feet and twists: under the scaled twist no support foot leaves its sector
TEST(EdgeStop, NoSupportFootLeavesItsSector) {
  const Robot robot = chariot3();
  const auto s = sectors_of(robot);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    LegArray<BaselineLeg> legs;
    for (int i = 0; i < kChariotLegs; ++i) {
      const double r = 0.3 + 0.3 * unit(rng), phi = -0.349 + 1.396 * unit(rng);
      legs[i] = {Phase::kSupport, s[i].point_at(r, phi), 0, {}};
    }
    const Twist u{2 * unit(rng) - 1, 3 * unit(rng) - 1.5};
    const double dt = 0.03 + 0.3 * unit(rng);
    const EdgeStop stop = edge_stop(s, legs, kChariotLegs, u, dt);
    ASSERT_GE(stop.scale, 0.0);
    ASSERT_LE(stop.scale, 1.0);
    for (int i = 0; i < kChariotLegs; ++i) {
      const Vec2 after =
          world_fixed_point_after(legs[i].p, {u.v * stop.scale, u.w * stop.scale}, dt);
      ASSERT_LE(s[i].distance_outside(after), 1e-9) << "trial " << trial << " leg " << i;
    }
  }
}

TEST(NearestPointInSector, InsidePointsStayAndOutsidePointsGoToTheClosestPoint) {
  const Sector s(chariot3().legs[1]);
  const Vec2 c = s.reference_point();
  EXPECT_EQ(nearest_point_in_sector(s, c), c);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-1.2, 1.2);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 p{s.base().x + coord(rng), s.base().y + coord(rng)};
    const Vec2 q = nearest_point_in_sector(s, p);
    ASSERT_TRUE(s.contains(q, 1e-9));
    // no point of a fine polar grid of the sector is closer
    for (int a = 0; a <= 80; ++a) {
      for (int b = 0; b <= 30; ++b) {
        const Vec2 g =
            s.point_at(0.3 + 0.01 * b, -0.3490658503988659 + a * 1.3962634015954636 / 80);
        ASSERT_GE(norm(g - p), norm(q - p) - 1e-9) << "trial " << trial;
      }
    }
  }
}

TEST(StanceFitScale, TheStanceJustFitsAtTheScale) {
  const Robot robot = chariot3();
  const double stance = 1.8;
  const double k = stance_fit_scale(robot, {1, 0}, stance, 0, robot.max_speed);
  // straight: from c the stroke reaches 0.271 m forward (the outer arc), so S/2 = k T/2
  EXPECT_GT(k, 0.25);
  EXPECT_LT(k, 0.35);
  for (const LegSpec& leg : robot.legs) {
    const Sector s(leg);
    const Vec2 c = s.reference_point();
    EXPECT_TRUE(s.contains(stance_landing_point(c, {k, 0}, stance), 1e-9));
    EXPECT_TRUE(s.contains(world_fixed_point_after(c, {k, 0}, stance / 2), 1e-9));
  }
  // a little faster and some leg's stance leaves its sector
  bool leaves = false;
  for (const LegSpec& leg : robot.legs) {
    const Sector s(leg);
    const Vec2 c = s.reference_point();
    leaves = leaves || !s.contains(stance_landing_point(c, {1.01 * k, 0}, stance), 1e-9) ||
             !s.contains(world_fixed_point_after(c, {1.01 * k, 0}, stance / 2), 1e-9);
  }
  EXPECT_TRUE(leaves);
}

TEST(StanceFitScale, TheSwingTimeBoundsTheStride) {
  const Robot robot = chariot3();
  // a 0.2 s horizontal swing at v_r = 0.5 m/s covers 0.1 m: stride k * 1.8 <= 0.1
  const double k = stance_fit_scale(robot, {1, 0}, 1.8, 0.2, robot.max_speed);
  EXPECT_NEAR(k * 1.8, 0.1, 1e-9);
}

TEST(CapTwist, ScalesUniformly) {
  Twist u{0.6, 0.9};
  EXPECT_NEAR(cap_twist(u, 0.3, 1.5), 0.5, 1e-15);
  EXPECT_NEAR(u.v, 0.3, 1e-15);
  EXPECT_NEAR(u.w, 0.45, 1e-15);
  Twist w{0.1, -2.0};
  EXPECT_NEAR(cap_twist(w, 0.3, 0.5), 0.25, 1e-15);
  EXPECT_NEAR(w.v, 0.025, 1e-15);
}

}  // namespace
}  // namespace pedgait::baselines
