// Tests of the planner's predictions, lift rule and velocity limiter (src/core/planner.cpp),
// against values derived by hand from the geometry of spec §1 and the equations of §4-§5.
#include "pedgait/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pedgait {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kDt = 0.03;

// Chariot III, straight motion through the reference point c (r = 0.45, phi = 20 deg): the
// foot runs on the line at lateral distance d = 0.45 cos 20 from the hip. Along the body axis,
// measured from the hip toward the leg's own end ("along"): c is at 0.45 sin 20, the phi_min
// edge at -d tan 20, the outer circle at sqrt(0.6^2 - d^2). The inner circle (0.3 < d) is never
// met.
struct Line {
  double d = 0.45 * std::cos(20 * kDeg);
  double c = 0.45 * std::sin(20 * kDeg);
  double edge = -d * std::tan(20 * kDeg);
  double outer = std::sqrt(0.36 - d * d);
};

TEST(Planner, ValidatesItsConfiguration) {
  PlannerConfig c{chariot3(), trot_gait()};
  c.touchdown_depth = -0.01;
  try {
    Planner p(c);
    FAIL() << "accepted a negative touchdown depth";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "touchdown_depth");
  }
  c = PlannerConfig{chariot3(), trot_gait()};
  c.robot.ret.swing_speed = 0;
  try {
    Planner p(c);
    FAIL() << "accepted a zero swing speed";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "return.swing_speed");
  }
  c = PlannerConfig{chariot3(), trot_gait()};
  c.gait.group_of_leg = {0, 0, 0, 0};
  EXPECT_THROW(Planner p(c), ConfigError);
}

// From rest with all feet at c, trot at 0.6 m/s straight (spec §5):
// cycle 1: four legs in support, so no limitation (rule 5) and v' = 0.6. t_m of the hind legs
//   (c - edge... for a hind leg moving toward its own end the exit is the outer circle):
//   fore: (c - edge)/0.6, hind: (outer - c)/0.6. Eq. (17) with g = 2 lifts group A at once,
//   since t_m(B) = (outer - c)/0.6 = 0.45 s < t_r(1) > 1 s.
// cycle 2: A returns (lifting, h = 0.015). Eq. (18): t'_r(0) = (0.15 - 0.015)/0.5
//   + |x_d - x|/0.5 + 0.3 + 0.06, largest for HR whose way is c - edge. Eq. (20): the speed is
//   bounded by the support feet of B: FR has c - 0.018 - edge left, HL outer - (c + 0.018).
TEST(Planner, TrotLimiterMatchesEquations18To20) {
  const Line g;
  Planner p(PlannerConfig{chariot3(), trot_gait()});
  PlannerOutput out;
  p.update({{0.6, 0}}, out);
  EXPECT_DOUBLE_EQ(out.limited.v, 0.6);
  EXPECT_TRUE(out.legs[0].events & kEventLift);  // FL
  EXPECT_TRUE(out.legs[3].events & kEventLift);  // HR
  EXPECT_FALSE(out.legs[1].events & kEventLift);
  EXPECT_FALSE(out.legs[2].events & kEventLift);

  p.update({{0.6, 0}}, out);
  const double moved = 0.6 * kDt;
  const double t_return_hr = (0.15 - 0.015) / 0.5 + (g.c - g.edge) / 0.5 + 0.3 + 0.06;
  const double t_return_fl = (0.15 - 0.015) / 0.5 + (g.outer - g.c) / 0.5 + 0.3 + 0.06;
  const double t0 = std::max(t_return_hr, t_return_fl);
  const double rem_fr = (g.c - moved) - g.edge;
  const double rem_hl = g.outer - (g.c + moved);
  const double expected = std::min(rem_fr, rem_hl) / t0;
  EXPECT_NEAR(out.limited.v, expected, 1e-9);
  EXPECT_EQ(out.limit_reason, LimitReason::kWorkspace);
  EXPECT_EQ(out.limiting_leg, 2);  // HL
  // t_m reported at the end of the cycle: HL's remaining stroke over v'
  EXPECT_NEAR(out.legs[2].time_to_limit, (rem_hl - expected * kDt) / expected, 1e-9);
}

// With four legs in support, trot and pace do not limit (only while a group returns)
TEST(Planner, TrotDoesNotLimitWithFourLegsInSupport) {
  Planner p(PlannerConfig{chariot3(), pace_gait()});
  PlannerOutput out;
  p.update({{0.9, 0.4}}, out);
  EXPECT_DOUBLE_EQ(out.scale, 1.0);
  EXPECT_EQ(out.limited, (Twist{0.9, 0.4}));
}

// Creep, eqs. (7)-(13): with no leg returning t'_r(0) = T_cr bounds leg 1 by
// (l_max - l)/T_cr, and the chain bounds the later legs; the limited speed is positive and
// leg 1 lifts when t_m(1) reaches t_r(0) = T_cr.
TEST(Planner, CreepLiftsTheLegClosestToItsLimit) {
  const Line g;
  Planner p(PlannerConfig{chariot3(), creep_gait()});
  PlannerOutput out;
  p.update({{0.6, 0}}, out);
  // the hind legs are closest to their limit (outer - c < c - edge); HL is numbered first
  // among equals; creep lifts one leg, at the latest when its t_m reaches T_cr
  int lifted = -1;
  for (int k = 0; k < 100 && lifted < 0; ++k) {
    for (int i = 0; i < kLegCount; ++i) {
      if (out.legs[i].events & kEventLift) lifted = i;
    }
    if (lifted < 0) p.update({{0.6, 0}}, out);
  }
  EXPECT_EQ(lifted, 2);
  EXPECT_LT(g.outer - g.c, g.c - g.edge);
  EXPECT_GT(out.limited.v, 0.0);
  EXPECT_LT(out.limited.v, 0.6);
}

// Spec §5.1: a combined command is scaled uniformly, so the turning centre is kept
TEST(Planner, LimitingKeepsTheTurningCentre) {
  Planner p(PlannerConfig{chariot3(), trot_gait()});
  PlannerOutput out;
  for (int k = 0; k < 300; ++k) {
    p.update({{0.5, 0.3}}, out);
    if (out.scale < 1) {
      EXPECT_NEAR(out.limited.v * 0.3, out.limited.w * 0.5, 1e-12);
      EXPECT_GE(out.limited.v, 0);
      EXPECT_GE(out.limited.w, 0);
    }
  }
}

// Spec §2, special case: a foot at its movable limit has t_m = 0, and the lift rule frees it
// (rather than the speed decaying to zero with the leg held on the boundary)
TEST(Planner, CreepNeverStallsOnAStraightCommand) {
  Planner p(PlannerConfig{chariot3(), creep_gait()});
  PlannerOutput out;
  double slowest = 1;
  for (int k = 0; k < 2000; ++k) {
    p.update({{0.6, 0}}, out);
    if (k > 100) slowest = std::min(slowest, out.limited.v);
  }
  EXPECT_GT(slowest, 0.01);
}

}  // namespace
}  // namespace pedgait
