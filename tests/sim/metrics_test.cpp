// Tests of src/sim/metrics.cpp: stability_margin, compute_metrics, integral_speed and
// compare_runs (eqs. (23), (24)) on small hand-made run logs with answers derived by hand.
#include "pedgait/sim/metrics.hpp"

#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "chariot_legs.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

// reference points of Chariot III: (+-(0.46 + 0.45 sin 20), +-(0.20 + 0.45 cos 20))
//   = (+-0.613909, +-0.622862)
const double kCx = 0.46 + 0.45 * std::sin(20 * std::numbers::pi / 180);
const double kCy = 0.20 + 0.45 * std::cos(20 * std::numbers::pi / 180);
const Vec2 kRef[kChariotLegs] = {{kCx, kCy}, {kCx, -kCy}, {-kCx, kCy}, {-kCx, -kCy}};

PlannerOutput all_support_at(const Vec2 (&feet)[kChariotLegs]) {
  PlannerOutput out;
  for (int i = 0; i < kChariotLegs; ++i) {
    out.legs[i].phase = Phase::kSupport;
    out.legs[i].foot = {feet[i].x, feet[i].y, 0};
  }
  return out;
}

// Row k of a run at 0.1 m/s straight ahead, every foot standing at its reference point (the world
// frame is the body frame): the tests below put legs in the air.
CycleRecord slow_row_at_reference(int k) {
  CycleRecord r;
  r.t = 0.03 * (k + 1);
  r.command = {0.1, 0};
  r.out = all_support_at(kRef);
  r.out.limited = {0.1, 0};
  for (int i = 0; i < kChariotLegs; ++i) r.foot_world[i] = kRef[i];
  return r;
}

// ---- stability margin

TEST(StabilityMargin, SquareOfFeetWithTheCentreOfMassInTheMiddle) {
  // feet at (+-0.5, +-0.5); the wheels (0, +-0.29) lie inside the square, so the hull is the
  // square and the margin is the distance to its sides, 0.5
  const Robot robot = chariot3();
  const Vec2 square[kChariotLegs] = {{0.5, 0.5}, {0.5, -0.5}, {-0.5, 0.5}, {-0.5, -0.5}};
  EXPECT_NEAR(stability_margin(robot, all_support_at(square)), 0.5, 1e-12);
  // centre of mass at (0.1, 0.05): nearest sides x = 0.5 at 0.4 (y = 0.5 is 0.45 away)
  Robot shifted = robot;
  shifted.center_of_mass = {0.1, 0.05};
  EXPECT_NEAR(stability_margin(shifted, all_support_at(square)), 0.4, 1e-12);
  // the reference points: a rectangle, margin min(0.613909, 0.622862)
  EXPECT_NEAR(stability_margin(robot, all_support_at(kRef)), kCx, 1e-12);
}

TEST(StabilityMargin, DiagonalPairWithTheWheels) {
  // trot support: FL (0.5, 0.5) and HR (-0.5, -0.5) with the wheels W+ (0, 0.29), W- (0, -0.29).
  // The hull is the quadrilateral FL, W+, HR, W-. Distance of the origin to the side W- -> FL:
  //   |cross(FL - W-, O - W-)| / |FL - W-| = |0.5 * 0.29 - 0.79 * 0| / sqrt(0.5^2 + 0.79^2)
  //   = 0.145 / 0.934933 = 0.155091;
  // to the side FL -> W+: 0.145 / sqrt(0.5^2 + 0.21^2) = 0.267370; the other two by symmetry.
  const Robot robot = chariot3();
  const Vec2 square[kChariotLegs] = {{0.5, 0.5}, {0.5, -0.5}, {-0.5, 0.5}, {-0.5, -0.5}};
  PlannerOutput out = all_support_at(square);
  out.legs[1].phase = Phase::kSwinging;
  out.legs[2].phase = Phase::kLifting;
  const double expected = 0.145 / std::sqrt(0.25 + 0.79 * 0.79);
  EXPECT_NEAR(expected, 0.155091, 1e-6);
  EXPECT_NEAR(stability_margin(robot, out), expected, 1e-12);
  // a foot in the air does not count, wherever it is
  out.legs[1].foot = {10, -10, 0.15};
  EXPECT_NEAR(stability_margin(robot, out), expected, 1e-12);
}

TEST(StabilityMargin, CentreOfMassOutsideTheSupportIsNegative) {
  // FL, FR at (0.5, +-0.5) with the wheels: a trapezoid with x in [0, 0.5]; the centre of mass
  // at (-0.1, 0) lies 0.1 behind the wheel axle
  Robot robot = chariot3();
  robot.center_of_mass = {-0.1, 0};
  const Vec2 square[kChariotLegs] = {{0.5, 0.5}, {0.5, -0.5}, {-0.5, 0.5}, {-0.5, -0.5}};
  PlannerOutput out = all_support_at(square);
  out.legs[2].phase = Phase::kPlacing;
  out.legs[3].phase = Phase::kPlacing;
  EXPECT_NEAR(stability_margin(robot, out), -0.1, 1e-12);
  // no leg in support: the wheels alone support nothing
  for (auto& leg : out.legs) leg.phase = Phase::kSwinging;
  EXPECT_LT(stability_margin(chariot3(), out), 0.0);
}

// ---- hand-made runs

// n rows at t = dt, 2 dt, ..., n dt, all legs in support at the reference points, command and
// limited twist (0.3, 0), pose from the limited twist (straight along x); edit(k, row) changes
// row k afterwards
RunLog make_log(int n, double dt, const std::function<void(int, CycleRecord&)>& edit = {}) {
  RunLog log;
  log.robot = chariot3();
  log.gait = "test";
  double x = 0;
  for (int k = 0; k < n; ++k) {
    CycleRecord r;
    r.t = dt * (k + 1);
    r.command = {0.3, 0};
    r.out = all_support_at(kRef);
    r.out.limited = {0.3, 0};
    for (auto& leg : r.out.legs) {
      leg.normalized_position = 0.5;
      leg.time_to_limit = 1.0;
      leg.target_landing_point = {leg.foot.x, leg.foot.y};
    }
    if (edit) edit(k, r);
    x += r.out.limited.v * dt;
    r.pose = {x, 0, 0};
    for (int i = 0; i < kChariotLegs; ++i) {
      r.foot_world[i] = {x + r.out.legs[i].foot.x, r.out.legs[i].foot.y};
    }
    log.rows.push_back(r);
  }
  return log;
}

// dt = 1/16 s is exact in binary, so row boundaries fall exactly on the windows
constexpr double kDt = 0.0625;

TEST(ComputeMetrics, ConstantSpeedForTwoSeconds) {
  // v' = 0.3 for 32 cycles of 1/16 s = 2 s: distance 0.6 m, mean speed 0.3 m/s
  const RunMetrics m = compute_metrics(make_log(32, kDt));
  EXPECT_DOUBLE_EQ(m.duration, 2.0);
  EXPECT_NEAR(m.distance, 0.6, 1e-12);
  EXPECT_NEAR(m.mean_speed, 0.3, 1e-12);
  EXPECT_NEAR(m.mean_yaw_rate, 0.0, 1e-12);
  EXPECT_NEAR(m.mean_speed_ratio, 1.0, 1e-12);
  EXPECT_EQ(m.stall_time, 0.0);
  EXPECT_TRUE(m.stalls.empty());
  EXPECT_EQ(m.slow_time, 0.0);
  EXPECT_EQ(m.stop_count(), 0);
  EXPECT_EQ(m.spike_count(), 0);
  EXPECT_EQ(m.limit_hits, 0);
  EXPECT_EQ(m.workspace_violations, 0);
  EXPECT_EQ(m.incomplete_returns, 0);
  EXPECT_EQ(m.lifts_per_metre, 0.0);
  for (int i = 0; i < kChariotLegs; ++i) {
    EXPECT_EQ(m.lifts[i], 0);
    EXPECT_NEAR(m.duty_factor[i], 1.0, 1e-12);  // always in support
  }
  // feet at the reference points all along: margin min(0.613909, 0.622862) = 0.613909
  EXPECT_NEAR(m.min_stability_margin, kCx, 1e-12);
  EXPECT_NEAR(m.mean_stability_margin, kCx, 1e-12);
}

TEST(ComputeMetrics, LimitedToHalfTheCommandWithYaw) {
  // command (0.6, 0.4), limited (0.3, -0.2) for 16 cycles = 1 s: speed ratio 0.3 / 0.6 = 0.5,
  // mean |w'| = 0.2
  const RunMetrics m = compute_metrics(make_log(16, kDt, [](int, CycleRecord& r) {
    r.command = {0.6, 0.4};
    r.out.limited = {0.3, -0.2};
  }));
  EXPECT_NEAR(m.distance, 0.3, 1e-12);
  EXPECT_NEAR(m.mean_speed_ratio, 0.5, 1e-12);
  EXPECT_NEAR(m.mean_yaw_rate, 0.2, 1e-12);
  EXPECT_EQ(m.stall_time, 0.0);  // half the command is no stall, nor a slow-down
  EXPECT_EQ(m.slow_time, 0.0);
}

TEST(ComputeMetrics, StallOfThreeCyclesWithANonZeroCommand) {
  // 32 cycles, command 0.3 except cycles 25-27 (command 0: standing still there is no stall).
  //  - cycles 10, 11, 12: v' = 0 -> a stall of 3 dt = 0.1875 s from t = 10 dt = 0.625 s to
  //    t = 13 dt = 0.8125 s; FR at its movable limit (l/l_max = 1, t_m = 0) names the leg
  //  - cycle 20: v' = 0.02, under 10 % but over 1 % of 0.3: a slow-down, not a stall
  //  - cycle 5: FL's t_m = 0 while moving: one limit hit
  //  distance: 25 cycles at 0.3 and one at 0.02: (25 * 0.3 + 0.02) / 16 = 0.47
  const RunMetrics m = compute_metrics(make_log(32, kDt, [](int k, CycleRecord& r) {
    if (k >= 10 && k <= 12) {
      r.out.limited = {0, 0};
      r.out.legs[1].normalized_position = 1.0;
      r.out.legs[1].time_to_limit = 0.0;
    }
    if (k == 20) r.out.limited = {0.02, 0};
    if (k >= 25 && k <= 27) {
      r.command = {0, 0};
      r.out.limited = {0, 0};
    }
    if (k == 5) r.out.legs[0].time_to_limit = 0.0;
  }));
  EXPECT_NEAR(m.distance, 0.47, 1e-12);
  EXPECT_NEAR(m.stall_time, 3 * kDt, 1e-12);
  ASSERT_EQ(m.stalls.size(), 1u);
  EXPECT_NEAR(m.stalls[0].start, 10 * kDt, 1e-12);
  EXPECT_NEAR(m.stalls[0].end, 13 * kDt, 1e-12);
  EXPECT_EQ(m.stalls[0].leg, 1);
  EXPECT_NE(m.stalls[0].reason.find("FR"), std::string::npos) << m.stalls[0].reason;
  // slow-downs: the stall and cycle 20
  EXPECT_NEAR(m.slow_time, 4 * kDt, 1e-12);
  ASSERT_EQ(m.slowdowns.size(), 2u);
  EXPECT_NEAR(m.slowdowns[1].start, 20 * kDt, 1e-12);
  EXPECT_NEAR(m.slowdowns[1].end, 21 * kDt, 1e-12);
  // the stall at t = 0.8125 (FR at l/l_max = 1, t_m = 0) has v' = 0: no limit hit; cycle 5 has
  EXPECT_EQ(m.limit_hits, 1);
  // 0.47 m over 29 cycles with a command of 0.3: 0.47 / (29 * 0.3 / 16) = 0.864368
  EXPECT_NEAR(m.mean_speed_ratio, 0.47 / (29 * 0.3 / 16), 1e-12);
}

TEST(ComputeMetrics, ASlowDownWithNoLegAtItsLimitNamesNoLeg) {
  // every support foot at l/l_max = 0.5, far from its movable limit (t_m = 1 s): the interval's
  // leg is "the support leg at its movable limit, or -1" (metrics.hpp) -> -1
  const RunMetrics m = compute_metrics(make_log(8, kDt, [](int k, CycleRecord& r) {
    if (k == 4) r.out.limited = {0.0, 0};
  }));
  ASSERT_EQ(m.stalls.size(), 1u);
  EXPECT_EQ(m.stalls[0].leg, -1) << m.stalls[0].reason;
}

TEST(ComputeMetrics, ASlowStartAtTheAccelerationBoundsSaysSo) {
  // the first two cycles ramp up (the planner reports kAcceleration), no leg near its limit
  const RunMetrics m = compute_metrics(make_log(8, kDt, [](int k, CycleRecord& r) {
    if (k < 2) {
      r.out.limited = {0.0, 0};
      r.out.limit_reason = LimitReason::kAcceleration;
    }
  }));
  ASSERT_EQ(m.stalls.size(), 1u);
  EXPECT_EQ(m.stalls[0].leg, -1);
  EXPECT_NE(m.stalls[0].reason.find("acceleration bounds"), std::string::npos)
      << m.stalls[0].reason;
}

TEST(ComputeMetrics, SupportFootOutsideItsSectorIsAViolation) {
  // cycle 7: FL at its hip + (0, 0.70): 0.10 beyond the outer radius (phi = 0 is in range);
  // cycle 9: HR at its hip + (0, -0.25): 0.05 inside the inner radius.
  // cycle 11: HL outside but in the air: not counted.
  const RunMetrics m = compute_metrics(make_log(16, kDt, [](int k, CycleRecord& r) {
    if (k == 7) r.out.legs[0].foot = {0.46, 0.90, 0};
    if (k == 9) r.out.legs[3].foot = {-0.46, -0.45, 0};
    if (k == 11) {
      r.out.legs[2].phase = Phase::kSwinging;
      r.out.legs[2].foot = {-2.0, 2.0, 0.15};
    }
  }));
  EXPECT_EQ(m.workspace_violations, 2);
  EXPECT_NEAR(m.max_violation, 0.10, 1e-12);
}

TEST(ComputeMetrics, DutyFactorFromAPhaseSequence) {
  // FL repeats a 10-cycle pattern: 6 in support, lifting, swinging, swinging, placing.
  // Over 40 cycles it lifts at cycles 6, 16, 26, 36 (4 lifts); between the first and the last
  // lift-off (30 cycles) it is in support 3 x 6 = 18 cycles: beta = 18 / 30 = 0.6 = 6 / 10.
  // The other legs never lift: beta = 1.
  // Cycle 19 (the last one in the air before the touchdown at 20): FL is 2 mm from its target:
  // one incomplete return, and it was a forced placing.
  // Distance 40 * 0.3 / 16 = 0.75 m, so 4 / 0.75 = 5.333 lifts per metre.
  const Phase pattern[10] = {Phase::kSupport,  Phase::kSupport, Phase::kSupport, Phase::kSupport,
                             Phase::kSupport,  Phase::kSupport, Phase::kLifting, Phase::kSwinging,
                             Phase::kSwinging, Phase::kPlacing};
  const RunMetrics m = compute_metrics(make_log(40, kDt, [&](int k, CycleRecord& r) {
    LegOutput& fl = r.out.legs[0];
    fl.phase = pattern[k % 10];
    if (fl.phase != Phase::kSupport) fl.foot.z = 0.1;
    if (k == 19) {
      fl.target_landing_point = {fl.foot.x + 0.002, fl.foot.y};
      fl.events = kEventForcedPlacing;
    }
  }));
  EXPECT_EQ(m.lifts[0], 4);
  EXPECT_NEAR(m.duty_factor[0], 0.6, 1e-12);
  for (int i = 1; i < kChariotLegs; ++i) {
    EXPECT_EQ(m.lifts[i], 0);
    EXPECT_NEAR(m.duty_factor[i], 1.0, 1e-12);
  }
  EXPECT_EQ(m.incomplete_returns, 1);
  EXPECT_EQ(m.forced_placings, 1);
  EXPECT_NEAR(m.distance, 0.75, 1e-12);
  EXPECT_NEAR(m.lifts_per_metre, 4 / 0.75, 1e-12);
}

// Legs in the air and the sets that lift together, from a hand-made phase sequence of 8 cycles
// of 1/16 s: FL and HR lift together in cycle 2 and are off the ground for cycles 2-4; FR lifts
// alone in cycle 4 and is off the ground for cycles 4-5. So 0 legs in the air for cycles 0, 1,
// 6, 7 (4 cycles), 1 leg for cycle 5 (FR), 2 legs for cycles 2, 3 (FL, HR), 3 legs for cycle 4.
TEST(ComputeMetrics, LegsInTheAirAndTheSetsThatLiftTogether) {
  const RunMetrics m = compute_metrics(make_log(8, kDt, [&](int k, CycleRecord& r) {
    const auto air = [&](int leg, bool lift) {
      r.out.legs[leg].phase = lift ? Phase::kLifting : Phase::kSwinging;
      r.out.legs[leg].foot.z = 0.1;
      if (lift) r.out.legs[leg].events = kEventLift;
    };
    if (k >= 2 && k <= 4) {
      air(0, k == 2);
      air(3, k == 2);
    }
    if (k == 4 || k == 5) air(1, k == 4);
  }));
  ASSERT_EQ(m.legs_in_air_time.size(), 5u);
  EXPECT_DOUBLE_EQ(m.legs_in_air_time[0], 4 * kDt);
  EXPECT_DOUBLE_EQ(m.legs_in_air_time[1], 1 * kDt);
  EXPECT_DOUBLE_EQ(m.legs_in_air_time[2], 2 * kDt);
  EXPECT_DOUBLE_EQ(m.legs_in_air_time[3], 1 * kDt);
  EXPECT_DOUBLE_EQ(m.legs_in_air_time[4], 0.0);
  EXPECT_EQ(m.lifts_together.size(), 2u);
  EXPECT_EQ(m.lifts_together.at("FL+HR"), 1);
  EXPECT_EQ(m.lifts_together.at("FR"), 1);
}

TEST(ComputeMetrics, EmptyLog) {
  RunLog log;
  log.robot = chariot3();
  const RunMetrics m = compute_metrics(log);
  EXPECT_EQ(m.duration, 0.0);
  EXPECT_EQ(m.distance, 0.0);
  EXPECT_TRUE(m.stalls.empty());
}

// ---- stops and spikes (cycles of 30 ms, as the planner's)

constexpr double kCycle = 0.03;

// the metrics of n rows of make_log with the command and the limited twist of row k cmd(k), lim(k)
RunMetrics twists_run(int n, const std::function<Twist(int)>& cmd,
                      const std::function<Twist(int)>& lim,
                      const std::function<void(int, CycleRecord&)>& edit = {}) {
  return compute_metrics(make_log(n, kCycle, [&](int k, CycleRecord& r) {
    r.command = cmd(k);
    r.out.limited = lim(k);
    if (edit) edit(k, r);
  }));
}

TEST(Stops, TenCyclesOfThirtyMillisecondsAreAStopNineAreNot) {
  // command 0.3 throughout; v' = 0 in rows 5-14 (10 cycles: 0.15 to 0.45 s, 0.30 s) and in rows
  // 20-28 (9 cycles, 0.27 s). FR is at its movable limit at the first stop's start.
  const RunMetrics m = twists_run(
      40,
      [](int) {
        return Twist{0.3, 0};
      },
      [](int k) {
        return Twist{(k >= 5 && k <= 14) || (k >= 20 && k <= 28) ? 0.0 : 0.3, 0};
      },
      [](int k, CycleRecord& r) {
        if (k == 5) r.out.legs[1].normalized_position = 1.0;
      });
  ASSERT_EQ(m.stop_count(), 1);
  ASSERT_EQ(m.stops.size(), 1u);
  EXPECT_NEAR(m.stops[0].start, 0.15, 1e-12);
  EXPECT_NEAR(m.stops[0].end, 0.45, 1e-12);
  EXPECT_NEAR(m.stop_time, 0.30, 1e-12);
  EXPECT_EQ(m.stops[0].leg, 1);
  EXPECT_NE(m.stops[0].reason.find("FR"), std::string::npos) << m.stops[0].reason;
  // both are slow-downs, of any length
  EXPECT_EQ(m.slowdowns.size(), 2u);
  // between them v' = 0.3 in rows 15-19 only: 0 -> 0.3 -> 0 from row 14 (t = 0.45 s) to row 20
  // (t = 0.63 s) is a spike; the dips themselves are not
  ASSERT_EQ(m.spike_count(), 1);
  EXPECT_NEAR(m.spikes[0].start, 0.45, 1e-12);
  EXPECT_NEAR(m.spikes[0].end, 0.63, 1e-12);
}

TEST(Stops, AStopStillOpenAtTheEndOfTheRunCounts) {
  // v' = 0 in the last 12 rows of 30: 0.54 to 0.90 s
  const RunMetrics m = twists_run(
      30,
      [](int) {
        return Twist{0.3, 0};
      },
      [](int k) {
        return Twist{k >= 18 ? 0.0 : 0.3, 0};
      });
  ASSERT_EQ(m.stop_count(), 1);
  EXPECT_NEAR(m.stops[0].start, 0.54, 1e-12);
  EXPECT_NEAR(m.stops[0].end, 0.90, 1e-12);
  EXPECT_NEAR(m.stop_time, 0.36, 1e-12);
}

TEST(Stops, ExactlyTenPercentIsNotUnderTenPercent) {
  // 0.05 / 0.5 = 0.1 and 0.05 / 0.5 rad/s = 0.1 (exact in binary division): no stop; 0.049 / 0.5
  // = 0.098 is under
  const auto run = [](Twist cmd, Twist lim) {
    return twists_run(
        20, [&](int) { return cmd; }, [&](int) { return lim; });
  };
  EXPECT_EQ(run({0.5, 0}, {0.05, 0}).stop_count(), 0);
  EXPECT_EQ(run({0, 0.5}, {0, 0.05}).stop_count(), 0);
  EXPECT_EQ(run({0.5, 0}, {0.049, 0}).stop_count(), 1);
  EXPECT_EQ(run({0, -0.5}, {0, -0.049}).stop_count(), 1);
}

TEST(Stops, InsignificantCommandsNeverMakeAStop) {
  // |v| < 0.05 and |w| < 0.1 with v' = w' = 0 for 40 cycles (1.2 s): no stop, though it is a
  // stall and a slow-down (those count any non-zero command)
  const RunMetrics m = twists_run(
      40,
      [](int) {
        return Twist{0.049, -0.099};
      },
      [](int) {
        return Twist{0, 0};
      });
  EXPECT_EQ(m.stop_count(), 0);
  EXPECT_EQ(m.stop_time, 0.0);
  EXPECT_TRUE(m.stops.empty());
  EXPECT_EQ(m.slowdowns.size(), 1u);
  // a cycle of an insignificant command ends a stop: 8 + 8 stopped cycles around it, neither
  // 0.3 s long, are no stop
  const RunMetrics split = twists_run(
      30,
      [](int k) {
        return k == 8 ? Twist{0.04, 0} : Twist{0.3, 0};
      },
      [](int k) {
        return Twist{k <= 16 ? 0.0 : 0.3, 0};
      });
  EXPECT_EQ(split.stop_count(), 0);
  // a zero command likewise
  const RunMetrics zero = twists_run(
      30,
      [](int k) {
        return k == 8 ? Twist{0, 0} : Twist{0.3, 0};
      },
      [](int k) {
        return Twist{k <= 16 ? 0.0 : 0.3, 0};
      });
  EXPECT_EQ(zero.stop_count(), 0);
}

TEST(Stops, OnlyTheSignificantComponentsOfACombinedCommandCount) {
  const auto stops = [](Twist cmd, Twist lim) {
    return twists_run(
               20, [&](int) { return cmd; }, [&](int) { return lim; })
        .stop_count();
  };
  // w = 0.05 is not significant: only v' / v = 0.02 / 0.5 = 0.04 counts, though w' = w
  EXPECT_EQ(stops({0.5, 0.05}, {0.02, 0.05}), 1);
  // v = 0.03 is not significant: only w' / w = 0.02 / 0.5 = 0.04 counts, though v' = v
  EXPECT_EQ(stops({0.03, 0.5}, {0.03, 0.02}), 1);
  // both significant: the larger ratio, max(0.04, 0.4) = 0.4, is not under 10 %
  EXPECT_EQ(stops({0.5, 0.5}, {0.02, 0.2}), 0);
  // both significant and both under: max(0.04, 0.06) = 0.06
  EXPECT_EQ(stops({0.5, 0.5}, {0.02, -0.03}), 1);
}

// the metrics of rows of v' = speeds[k] under a steady command (0.3, 0)
RunMetrics speeds_run(const std::vector<double>& speeds,
                      const std::function<void(int, CycleRecord&)>& edit = {}) {
  return twists_run(
      static_cast<int>(speeds.size()),
      [](int) {
        return Twist{0.3, 0};
      },
      [&](int k) {
        return Twist{speeds[k], 0};
      },
      edit);
}

// base for rows 0 to rise - 1, top for rows rise to rise + high - 1, then after to row n - 1
std::vector<double> pulse(int n, int rise, int high, double base, double top, double after) {
  std::vector<double> v(n, base);
  for (int k = rise; k < n; ++k) v[k] = k < rise + high ? top : after;
  return v;
}

TEST(Spikes, ARiseAndFallOfFifteenCentimetresPerSecondWithinTheWindowCountsOnce) {
  // 0.1 m/s, then 0.25 in rows 10-17 (8 cycles), then 0.1 again: from the last row before the
  // rise (row 9, t = 0.30 s) to the first row after the fall (row 18, t = 0.57 s) is 0.27 s.
  // FR is at its movable limit in row 18: the fall is its.
  const RunMetrics m = speeds_run(pulse(30, 10, 8, 0.1, 0.25, 0.1), [](int k, CycleRecord& r) {
    if (k == 18) r.out.legs[1].normalized_position = 1.0;
  });
  ASSERT_EQ(m.spike_count(), 1);
  ASSERT_EQ(m.spikes.size(), 1u);
  const SpeedSpike& s = m.spikes[0];
  EXPECT_NEAR(s.start, 0.30, 1e-12);
  EXPECT_NEAR(s.t, 0.33, 1e-12);  // a plateau peaks at its first row
  EXPECT_NEAR(s.end, 0.57, 1e-12);
  EXPECT_NEAR(s.before, 0.1, 1e-12);
  EXPECT_NEAR(s.peak, 0.25, 1e-12);
  EXPECT_NEAR(s.after, 0.1, 1e-12);
  EXPECT_EQ(s.leg, 1);
  EXPECT_NE(s.reason.find("FR"), std::string::npos) << s.reason;
  EXPECT_EQ(m.stop_count(), 0);  // 0.1 / 0.3 is a third of the command
}

TEST(Spikes, BackwardsCountsByTheSpeed) {
  // the same shape at v' = -0.1, -0.25, -0.1 under a command of -0.3: |v'| rises and falls
  const RunMetrics m = twists_run(
      30,
      [](int) {
        return Twist{-0.3, 0};
      },
      [](int k) {
        return Twist{-pulse(30, 10, 8, 0.1, 0.25, 0.1)[k], 0};
      });
  ASSERT_EQ(m.spike_count(), 1);
  EXPECT_NEAR(m.spikes[0].peak, 0.25, 1e-12);
}

TEST(Spikes, ACommandChangedBetweenThePeakAndTheFallIsNoSpike) {
  // as above, but the command steps to 0.35 in row 14, on the plateau: the fall may answer it
  const auto speeds = pulse(30, 10, 8, 0.1, 0.25, 0.1);
  const RunMetrics m = twists_run(
      30,
      [](int k) {
        return Twist{k >= 14 ? 0.35 : 0.3, 0};
      },
      [&](int k) {
        return Twist{speeds[k], 0};
      });
  EXPECT_EQ(m.spike_count(), 0);
  EXPECT_TRUE(m.spikes.empty());
  // a change of w only, likewise
  const RunMetrics w = twists_run(
      30,
      [](int k) {
        return Twist{0.3, k == 18 ? 0.2 : 0.0};
      },
      [&](int k) {
        return Twist{speeds[k], 0};
      });
  EXPECT_EQ(w.spike_count(), 0);
  // a change at the peak's own row (before it, the rise) does not matter
  const RunMetrics at_peak = twists_run(
      30,
      [](int k) {
        return Twist{k >= 10 ? 0.35 : 0.3, 0};
      },
      [&](int k) {
        return Twist{speeds[k], 0};
      });
  EXPECT_EQ(at_peak.spike_count(), 1);
}

TEST(Spikes, AFallOfNineCentimetresPerSecondIsNoSpike) {
  // up 0.15 from 0.1 to 0.25, down only 0.09 to 0.16
  EXPECT_EQ(speeds_run(pulse(30, 10, 4, 0.1, 0.25, 0.16)).spike_count(), 0);
  // and a rise and fall of exactly 0.1 (0.1 -> 0.2 -> 0.1) is not more than 0.1
  EXPECT_EQ(speeds_run(pulse(30, 10, 4, 0.1, 0.2, 0.1)).spike_count(), 0);
}

TEST(Spikes, ARiseAndFallSpanningMoreThanThreeTenthsOfASecondIsNoSpike) {
  // 9 rows on the plateau: rows 9 to 19 span 0.30 s, a spike; 10 rows: 0.33 s, none
  EXPECT_EQ(speeds_run(pulse(30, 10, 9, 0.1, 0.25, 0.1)).spike_count(), 1);
  EXPECT_EQ(speeds_run(pulse(30, 10, 10, 0.1, 0.25, 0.1)).spike_count(), 0);
  // a slow rise: 0.1, 0.15, 0.2, ... one step of 0.05 per cycle to 0.35 (5 rows), 4 rows at
  // 0.35, then 0.1: from 0.2 (the last row more than 0.1 below 0.35) to the fall is 0.18 s
  std::vector<double> ramp(30, 0.1);
  for (int k = 10; k < 15; ++k) ramp[k] = 0.1 + 0.05 * (k - 9);
  for (int k = 15; k < 18; ++k) ramp[k] = 0.35;
  EXPECT_EQ(speeds_run(ramp).spike_count(), 1);
}

TEST(Spikes, TwoSpikesBackToBackAreTwo) {
  // 0.1, 0.25 x 3, 0.1, 0.25 x 3, 0.1: the trough row ends the first and starts the second
  std::vector<double> v(20, 0.1);
  for (int k : {5, 6, 7, 9, 10, 11}) v[k] = 0.25;
  const RunMetrics m = speeds_run(v);
  ASSERT_EQ(m.spike_count(), 2);
  EXPECT_NEAR(m.spikes[0].end, m.spikes[1].start, 1e-12);
  EXPECT_NEAR(m.spikes[1].t, 0.30, 1e-12);
}

// The spike rule of metrics.hpp applied over all rows at once, written from its statement
// (peak, rise, fall, window, steady command, no overlap): the reference for the one-pass finder,
// which keeps only a window of rows.
std::vector<std::pair<int, int>> spikes_by_the_rule(const std::vector<double>& s,
                                                    const std::vector<double>& cmd, double dt) {
  constexpr double kR = 1e-9;
  std::vector<std::pair<int, int>> out;  // (peak row, fall row)
  const int n = static_cast<int>(s.size());
  const auto t = [&](int k) { return (k + 1) * dt; };
  int free_from = 0;
  for (int p = 1; p < n; ++p) {
    if (!(s[p - 1] < s[p] - kR)) continue;
    int r = -1;
    for (int j = p - 1; j >= free_from; --j) {
      if (t(p) - t(j) > kSpikeWindow + kR || s[j] > s[p] + kR) break;
      if (s[p] - s[j] > kSpikeStep + kR) {
        r = j;
        break;
      }
    }
    if (r < 0) continue;
    int f = -1;
    for (int j = p + 1; j < n; ++j) {
      if (t(j) - t(r) > kSpikeWindow + kR || s[j] > s[p] + kR) break;
      if (s[p] - s[j] > kSpikeStep + kR) {
        f = j;
        break;
      }
    }
    if (f < 0) continue;
    bool steady = true;
    for (int j = p + 1; j <= f; ++j) steady = steady && cmd[j] == cmd[p];
    if (!steady) continue;
    out.emplace_back(p, f);
    free_from = f;
    p = f;
  }
  return out;
}

TEST(Spikes, TheOnePassFinderAgreesWithTheRuleOverAllRowsOnRandomSpeeds) {
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<double> level(0.0, 0.4);
  std::uniform_int_distribution<int> hold(1, 12), change(0, 9);
  int spikes = 0;
  for (int run = 0; run < 300; ++run) {
    // piecewise-constant speeds with plateaus of 1 to 12 cycles, and a command that changes now
    // and then: every shape of rise, plateau, fall and overlap
    const int n = 40 + run;
    std::vector<double> speeds, commands;
    double cmd = 0.3;
    while (static_cast<int>(speeds.size()) < n) {
      const double v = level(rng);
      if (change(rng) == 0) cmd = 0.3 + 0.01 * change(rng);
      for (int k = hold(rng); k-- > 0 && static_cast<int>(speeds.size()) < n;) {
        speeds.push_back(v);
        commands.push_back(cmd);
      }
    }
    const RunMetrics m = twists_run(
        n,
        [&](int k) {
          return Twist{commands[k], 0};
        },
        [&](int k) {
          return Twist{speeds[k], 0};
        });
    const auto expected = spikes_by_the_rule(speeds, commands, kCycle);
    ASSERT_EQ(m.spikes.size(), expected.size()) << "run " << run;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_NEAR(m.spikes[i].t, (expected[i].first + 1) * kCycle, 1e-12) << "run " << run;
      EXPECT_NEAR(m.spikes[i].end, (expected[i].second + 1) * kCycle, 1e-12) << "run " << run;
    }
    spikes += static_cast<int>(expected.size());
  }
  EXPECT_GT(spikes, 100);  // the shapes do make spikes
}

TEST(StopsAndSpikes, ASpinThenAStepForwardThatEndsAtAMovableLimit) {
  // the shape of a trot run after a sudden change from spinning to straight (algorithm.md §7):
  // spinning (0, -0.5) limited to (0, -0.37) in rows 0-9; the command steps to (0.5, 0) in row
  // 10 and the body follows for 7 cycles while HR is being put down; HR touches down at its
  // movable limit in row 17 and the body stops (0, then 0.026) until row 73, then moves on.
  //  - spike: 0 -> 0.5 from row 9 (t = 0.30) to row 17 (t = 0.54), 0.24 s; HR's fall
  //  - stop: rows 17-73, from 17 dt = 0.51 s to 74 dt = 2.22 s, 1.71 s; HR's stop
  const RunMetrics m = twists_run(
      90,
      [](int k) {
        return k < 10 ? Twist{0, -0.5} : Twist{0.5, 0};
      },
      [](int k) {
        if (k < 10) return Twist{0, -0.37};
        if (k < 17) return Twist{0.5, 0};
        if (k == 17) return Twist{0, 0};
        return Twist{k < 74 ? 0.026 : 0.5, 0};
      },
      [](int k, CycleRecord& r) {
        LegOutput& hr = r.out.legs[3];
        if (k >= 10 && k < 17) hr.phase = Phase::kPlacing;
        if (k >= 17) hr.normalized_position = 1.0;
      });
  ASSERT_EQ(m.spike_count(), 1);
  EXPECT_NEAR(m.spikes[0].start, 0.30, 1e-12);
  EXPECT_NEAR(m.spikes[0].t, 0.33, 1e-12);
  EXPECT_NEAR(m.spikes[0].end, 0.54, 1e-12);
  EXPECT_NEAR(m.spikes[0].before, 0.0, 1e-12);
  EXPECT_NEAR(m.spikes[0].peak, 0.5, 1e-12);
  EXPECT_NEAR(m.spikes[0].after, 0.0, 1e-12);
  EXPECT_EQ(m.spikes[0].leg, 3);
  EXPECT_NE(m.spikes[0].reason.find("HR touched down"), std::string::npos) << m.spikes[0].reason;
  ASSERT_EQ(m.stop_count(), 1);
  EXPECT_NEAR(m.stops[0].start, 0.51, 1e-12);
  EXPECT_NEAR(m.stops[0].end, 2.22, 1e-12);
  EXPECT_NEAR(m.stop_time, 1.71, 1e-12);
  EXPECT_EQ(m.stops[0].leg, 3);
  EXPECT_EQ(m.stops[0].reason, m.spikes[0].reason);
}

// ---- integral_speed

TEST(IntegralSpeed, PartialCyclesAndAbsoluteValues) {
  // v' = -2 and w' = -0.5 on every cycle of 1/8 s up to t = 1 s; each row's twist holds over
  // (t - dt, t]
  const RunLog log = make_log(8, 0.125, [](int, CycleRecord& r) { r.out.limited = {-2, -0.5}; });
  EXPECT_NEAR(integral_speed(log, 0, 1, false), 2.0, 1e-12);
  EXPECT_NEAR(integral_speed(log, 0, 1, true), 0.5, 1e-12);
  // [0.1, 0.3] cuts two cycles: 2 * 0.2 = 0.4
  EXPECT_NEAR(integral_speed(log, 0.1, 0.3, false), 0.4, 1e-12);
  // beyond the run, and an empty window
  EXPECT_EQ(integral_speed(log, 5, 6, false), 0.0);
  EXPECT_EQ(integral_speed(log, 0.5, 0.5, false), 0.0);
  // a window larger than the run holds only the run
  EXPECT_NEAR(integral_speed(log, -1, 10, false), 2.0, 1e-12);
}

TEST(IntegralSpeed, FollowsAPiecewiseSpeed) {
  // v' = 0.1 for t in (0, 0.5], 0.4 for t in (0.5, 1]: over [0.25, 0.75]: 0.1 * 0.25 + 0.4 * 0.25
  const RunLog log = make_log(8, 0.125, [](int k, CycleRecord& r) {
    r.out.limited = {k < 4 ? 0.1 : 0.4, 0};
  });
  EXPECT_NEAR(integral_speed(log, 0.25, 0.75, false), 0.125, 1e-12);
}

// ---- compare_runs, eqs. (23), (24)

TEST(CompareRuns, ConstantSpeedsGiveTheSpeedRatio) {
  // 35 s at 1/8 s: a at (0.3, 0.45), b at (0.1, 0.15): every window's ratio is 3, and the yaw
  // weights 5/13 + 5/13 + 3/13 sum to 1, so K_s = K_r = 3
  const RunLog a = make_log(280, 0.125, [](int, CycleRecord& r) { r.out.limited = {0.3, 0.45}; });
  const RunLog b = make_log(280, 0.125, [](int, CycleRecord& r) { r.out.limited = {0.1, 0.15}; });
  const Comparison c = compare_runs(a, b);
  EXPECT_NEAR(c.k_s, 3.0, 1e-12);
  EXPECT_NEAR(c.k_r, 3.0, 1e-12);
  EXPECT_NEAR(c.mean_speed_ratio, 3.0, 1e-12);
  EXPECT_NEAR(c.mean_yaw_ratio, 3.0, 1e-12);
  // and the other way round
  EXPECT_NEAR(compare_runs(b, a).k_s, 1.0 / 3, 1e-12);
}

// Speeds near the largest double (1e308, finite, read from a log as they are): the integrals
// overflowed to inf, and K_s was inf against a normal run and "undefined" against itself. The
// ratios are those of the speeds.
TEST(CompareRuns, HugeFiniteSpeedsGiveTheirRatio) {
  const RunLog huge = make_log(280, 0.125, [](int, CycleRecord& r) { r.out.limited = {1e308, 1e308}; });
  const RunLog half = make_log(280, 0.125, [](int, CycleRecord& r) { r.out.limited = {5e307, 5e307}; });
  const Comparison self = compare_runs(huge, huge);
  EXPECT_NEAR(self.k_s, 1.0, 1e-12);
  EXPECT_NEAR(self.k_r, 1.0, 1e-12);
  EXPECT_NEAR(self.mean_speed_ratio, 1.0, 1e-12);
  EXPECT_NEAR(compare_runs(huge, half).k_s, 2.0, 1e-12);
  EXPECT_NEAR(compare_runs(half, huge).mean_yaw_ratio, 0.5, 1e-12);
}

TEST(CompareRuns, AgainstARunThatNeverMovesTheRatiosAreUndefined) {
  // b stands still for 35 s, then moves straight on: K_s and the whole run's speed ratio are
  // defined, but b never turns, so K_r and the yaw ratio are undefined (NaN), not 0; against a
  // run that never moves in the windows at all, K_s is undefined too
  const RunLog a = make_log(280, 0.125, [](int, CycleRecord& r) { r.out.limited = {0.3, 0.45}; });
  const RunLog b = make_log(280, 0.125, [](int k, CycleRecord& r) {
    r.out.limited = {k >= 40 ? 0.1 : 0.0, 0.0};
  });
  const Comparison c = compare_runs(a, b);
  EXPECT_TRUE(std::isfinite(c.k_s));
  EXPECT_TRUE(std::isfinite(c.mean_speed_ratio));
  EXPECT_TRUE(std::isnan(c.k_r));
  EXPECT_TRUE(std::isnan(c.mean_yaw_ratio));
  const RunLog still = make_log(280, 0.125, [](int, CycleRecord& r) { r.out.limited = {0, 0}; });
  EXPECT_TRUE(std::isnan(compare_runs(a, still).k_s));
  // the other way round every ratio is 0: a run that stands still against one that moves
  const Comparison back = compare_runs(still, a);
  EXPECT_EQ(back.k_s, 0.0);
  EXPECT_EQ(back.k_r, 0.0);
}

// Runs of different lengths: the whole run's ratios are of the means over each run's own length
// (a ratio of the integrals gave a run half as long as the other at the same speed 0.5, not 1)
TEST(CompareRuns, TheWholeRunsRatiosAreOfMeansOverEachRunsLength) {
  // a: 35 s at (0.3, 0.6); b: 70 s at (0.1, 0.3): means 0.3 / 0.1 = 3 and 0.6 / 0.3 = 2
  const RunLog a = make_log(280, 0.125, [](int, CycleRecord& r) { r.out.limited = {0.3, 0.6}; });
  const RunLog b = make_log(560, 0.125, [](int, CycleRecord& r) { r.out.limited = {0.1, 0.3}; });
  const Comparison c = compare_runs(a, b);
  EXPECT_NEAR(c.mean_speed_ratio, 3.0, 1e-12);
  EXPECT_NEAR(c.mean_yaw_ratio, 2.0, 1e-12);
  EXPECT_NEAR(compare_runs(b, a).mean_speed_ratio, 1.0 / 3, 1e-12);
}

TEST(CompareRuns, OnlyThePapersWindowsCount) {
  // dt = 1/8 s, 280 cycles (35 s); row k (1-based) holds over ((k-1)/8, k/8].
  // a: v' = 0.3, w' = 0.6 throughout.
  // b: v' = 0.1 in the straight windows [0, 10] and [15, 33] (rows 1-80, 121-264), 1.0 outside;
  //    w' = 0.2 in [10, 15] (rows 81-120), 0.4 in [20, 25] (161-200), 0.1 in [30, 33] (241-264),
  //    0.5 elsewhere.
  // K_s = (0.3 * 10 + 0.3 * 18) / (0.1 * 10 + 0.1 * 18) = 3
  // K_r = 5/13 * 0.6/0.2 + 5/13 * 0.6/0.4 + 3/13 * 0.6/0.1 = (15 + 7.5 + 18) / 13 = 3.115385
  // whole run: |v'| a 0.3 * 35 = 10.5, b 0.1 * 28 + 1.0 * 7 = 9.8 -> 1.071429;
  //            |w'| a 0.6 * 35 = 21, b 0.2 * 5 + 0.4 * 5 + 0.1 * 3 + 0.5 * 22 = 14.3 -> 1.468531
  const RunLog a = make_log(280, 0.125, [](int, CycleRecord& r) { r.out.limited = {0.3, 0.6}; });
  const RunLog b = make_log(280, 0.125, [](int k0, CycleRecord& r) {
    const int k = k0 + 1;
    const bool straight = k <= 80 || (k >= 121 && k <= 264);
    double w = 0.5;
    if (k >= 81 && k <= 120) w = 0.2;
    if (k >= 161 && k <= 200) w = 0.4;
    if (k >= 241 && k <= 264) w = 0.1;
    r.out.limited = {straight ? 0.1 : 1.0, w};
  });
  const Comparison c = compare_runs(a, b);
  EXPECT_NEAR(c.k_s, 3.0, 1e-12);
  EXPECT_NEAR(c.k_r, 40.5 / 13, 1e-12);
  EXPECT_NEAR(c.mean_speed_ratio, 10.5 / 9.8, 1e-12);
  EXPECT_NEAR(c.mean_yaw_ratio, 21 / 14.3, 1e-12);
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// A hand-made run of 12 cycles (dt = 0.03 s): FL off the ground in rows 2-6 (5 cycles, its
// swing ended at the swing bound in row 4, landing 0.1 m short of its target), HR off the ground
// in rows 4-5 (2 cycles, put down early, landing on its target). Longest return 5 x 0.03 =
// 0.15 s (FL, touched down in row 7, which ends at t = 0.21 s); a group in the air in rows 2-6:
// 0.15 s; one incomplete return, at the swing bound.
TEST(RunMetrics, LongestReturnAirTimeAndTheReasonOfAnIncompleteReturn) {
  RunLog log;
  log.robot = chariot3();
  for (int k = 0; k < 12; ++k) {
    CycleRecord r = slow_row_at_reference(k);
    if (k >= 1 && k <= 5) {
      LegOutput& fl = r.out.legs[0];
      fl.phase = k == 1 ? Phase::kLifting : k <= 3 ? Phase::kSwinging : Phase::kPlacing;
      fl.target_landing_point = {kRef[0].x + 0.1, kRef[0].y};
      if (k == 1) fl.events = kEventLift;
      if (k == 3) fl.events = kEventSwingTimeout;
    }
    if (k == 6) r.out.legs[0].events = kEventTouchdown;
    if (k >= 3 && k <= 4) {
      LegOutput& hr = r.out.legs[3];
      hr.phase = k == 3 ? Phase::kLifting : Phase::kPlacing;
      hr.target_landing_point = kRef[3];
      if (k == 3) hr.events = kEventLift;
      if (k == 4) hr.events = kEventForcedPlacing;
    }
    log.rows.push_back(r);
  }
  const RunMetrics m = compute_metrics(log);
  EXPECT_NEAR(m.longest_return, 0.15, 1e-12);
  EXPECT_EQ(m.longest_return_leg, 0);
  EXPECT_NEAR(m.longest_return_end, 0.21, 1e-12);
  EXPECT_NEAR(m.air_time, 0.15, 1e-12);
  EXPECT_EQ(m.incomplete_returns, 1);
  EXPECT_EQ(m.incomplete_swing_bound, 1);
  EXPECT_EQ(m.incomplete_forced, 0);
  EXPECT_EQ(m.incomplete_target_moved, 0);
  EXPECT_EQ(m.forced_placings, 1);
  EXPECT_EQ(m.lifts_again, 0);
}

// A foot of the free gait that goes back up from placing (algorithm.md §16): FL lifts in row 1,
// places in rows 2-3, is lifting again in row 4 and swinging in row 5 (a lift again in a log is
// placing followed by lifting), places in row 6 and lands in row 7; HR places in row 3 and is
// swinging in row 4 (it got up within the cycle). Two feet lifted again, one lift per leg, one
// return each (FL: rows 1-6, 6 cycles off the ground, the longest).
TEST(RunMetrics, FeetLiftedAgainFromPlacingAreCounted) {
  RunLog log;
  log.robot = chariot3();
  const Phase fl[] = {Phase::kSupport, Phase::kLifting, Phase::kPlacing,
                      Phase::kPlacing, Phase::kLifting, Phase::kSwinging,
                      Phase::kPlacing, Phase::kSupport, Phase::kSupport};
  const Phase hr[] = {Phase::kSupport, Phase::kLifting,  Phase::kSwinging,
                      Phase::kPlacing, Phase::kSwinging, Phase::kPlacing,
                      Phase::kSupport, Phase::kSupport,  Phase::kSupport};
  for (int k = 0; k < 9; ++k) {
    CycleRecord r = slow_row_at_reference(k);
    r.out.legs[0].phase = fl[k];
    r.out.legs[3].phase = hr[k];
    for (const int i : {0, 3}) r.out.legs[i].target_landing_point = kRef[i];
    log.rows.push_back(r);
  }
  const RunMetrics m = compute_metrics(log);
  EXPECT_EQ(m.lifts_again, 2);
  EXPECT_EQ(m.lifts[0], 1);
  EXPECT_EQ(m.lifts[3], 1);
  EXPECT_NEAR(m.longest_return, 6 * 0.03, 1e-12);
  EXPECT_EQ(m.longest_return_leg, 0);
}

}  // namespace
}  // namespace pedgait
