// Tests of the planner's predictions, lift rule and velocity limiter (src/core/planner.cpp),
// against values derived by hand from the geometry of algorithm.md §1 and the equations of §4-§5.
#include "pedgait/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "chariot_legs.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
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

// From rest with all feet at c, trot at 0.6 m/s straight (algorithm.md §5; the paper's rules). t_m
// of the support feet: fore legs (c - edge)/0.6, hind legs (outer - c)/0.6 = 0.45 s (a hind leg
// moving toward its own end leaves through the outer circle). cycle 1: four legs in support. Eq.
// (17) with g = 2 lifts group A = {FL, HR} at once, since
//   t_m(B) = 0.45 s < t_r(1) > 1 s. The body then moves on B alone, so eq. (19) holds for B in
//   this cycle: t'_r(0) = max over A of T_up + |x_d - x|/v_r + T_down + T_cr, largest for HR
//   whose way back is c - edge; B's tightest foot is HL with outer - c to go.
// cycle 2: A is lifting (h = 0.015 m): t'_r(0) = (0.15 - 0.015)/0.5 + (c - edge)/0.5 + 0.36;
//   B's feet have moved by v'_1 dt.
TEST(Planner, TrotLimiterMatchesEquations18To20) {
  const Line g;
  Planner p(PlannerConfig{chariot3(), trot_gait(), PlannerRules::kPaper});
  PlannerOutput out;
  p.update({{0.6, 0}}, out);
  EXPECT_TRUE(out.legs[0].events & kEventLift);  // FL
  EXPECT_TRUE(out.legs[3].events & kEventLift);  // HR
  EXPECT_FALSE(out.legs[1].events & kEventLift);
  EXPECT_FALSE(out.legs[2].events & kEventLift);
  const double v1 = (g.outer - g.c) / (0.3 + (g.c - g.edge) / 0.5 + 0.3 + 0.06);
  EXPECT_NEAR(out.limited.v, v1, 1e-9);

  p.update({{0.6, 0}}, out);
  const double moved = v1 * kDt;
  const double t0 = (0.15 - 0.015) / 0.5 + (g.c - g.edge) / 0.5 + 0.3 + 0.06;
  const double rem_fr = (g.c - moved) - g.edge;
  const double rem_hl = g.outer - (g.c + moved);
  const double expected = std::min(rem_fr, rem_hl) / t0;
  EXPECT_NEAR(out.limited.v, expected, 1e-9);
  EXPECT_EQ(out.limit_reason, LimitReason::kWorkspace);
  EXPECT_EQ(out.limiting_leg, 2);  // HL
  // t_m reported at the end of the cycle: HL's remaining stroke over v'
  EXPECT_NEAR(out.legs[2].time_to_limit, (rem_hl - expected * kDt) / expected, 1e-9);
}

// With four legs in support and no lift in the cycle, trot and pace do not limit (rule 5):
// a slow command gives an intermittent gait whose four-leg phases run at the full command
TEST(Planner, TrotDoesNotLimitWithFourLegsInSupport) {
  for (const GaitSpec& gait : {trot_gait(), pace_gait()}) {
    Planner p(PlannerConfig{chariot3(), gait});
    PlannerOutput out;
    int four = 0;
    bool all_before = true;  // four legs in support at the start of the cycle
    for (int k = 0; k < 700; ++k) {
      p.update({{0.1, 0.05}}, out);
      bool all = true, lift = false;
      for (const LegOutput& l : out.legs) {
        all = all && l.phase == Phase::kSupport;
        lift = lift || (l.events & kEventLift);
      }
      const bool check = all_before && all && !lift;
      all_before = all;
      if (check) {
        ++four;
        EXPECT_EQ(out.scale, 1.0);
        EXPECT_EQ(out.limited, (Twist{0.1, 0.05}));
      }
    }
    EXPECT_GT(four, 50) << gait.name;
  }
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
    for (int i = 0; i < kChariotLegs; ++i) {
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
  int limited = 0;
  for (int k = 0; k < 300; ++k) {
    p.update({{0.5, 0.3}}, out);
    if (out.scale < 1) {
      ++limited;
      EXPECT_NEAR(out.limited.v * 0.3, out.limited.w * 0.5, 1e-12);
      EXPECT_GE(out.limited.v, 0);
      EXPECT_GE(out.limited.w, 0);
    }
  }
  // 0.5 m/s is above what trot sustains (0.32 m/s straight): the limit must have acted
  EXPECT_GT(limited, 30);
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
