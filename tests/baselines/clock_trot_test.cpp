// The phase-clock trots: fixed lift times whatever the command, duty factor, landing points,
// the stop-at-edge rule.
#include "pedgait/baselines/clock_trot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "chariot_legs.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/metrics.hpp"

namespace pedgait::baselines {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

// (cycle index, leg) of every lift-off in a run
std::vector<std::pair<long, int>> lifts_of(const RunLog& log) {
  std::vector<std::pair<long, int>> lifts;
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    for (int i = 0; i < kChariotLegs; ++i) {
      if (log.rows[k].out.legs[i].events & kEventLift) lifts.emplace_back(static_cast<long>(k), i);
    }
  }
  return lifts;
}

Scenario random_commands(std::uint64_t seed) {
  RandomCommandOptions o;
  o.seed = seed;
  o.duration = 30;
  return random_scenario(o);
}

Scenario constant(Twist u, double duration) {
  Scenario s;
  s.name = "constant";
  s.duration = duration;
  s.table = {{0, u.v, u.w}};
  return s;
}

TEST(ClockTrot, LiftTimesAreEquallySpacedWhateverTheCommand) {
  for (const ClockTrotConfig& config :
       {simple_trot_config(chariot3()), fixed_period_config(chariot3(), 1.5, 0.9)}) {
    ClockTrot planner(config);
    const long half = planner.period_cycles() / 2;
    const auto a = lifts_of(run_kinematic(planner, random_commands(1), config.name));
    planner.reset();
    const auto b = lifts_of(run_kinematic(planner, random_commands(2), config.name));
    planner.reset();
    const auto still = lifts_of(run_kinematic(planner, constant({0, 0}, 30), config.name));
    ASSERT_GT(a.size(), 20u);
    EXPECT_EQ(a, b) << config.name;
    EXPECT_EQ(a, still) << config.name;
    // pair A = {FL, HR} at even multiples of half a period, pair B = {FR, HL} at odd ones
    for (const auto& [cycle, leg] : a) {
      ASSERT_EQ(cycle % half, 0) << config.name;
      EXPECT_EQ((cycle / half) % 2, trot_gait().group_of_leg[leg]) << config.name;
    }
  }
}

TEST(ClockTrot, SimpleTrotHasDutyFactorOneHalf) {
  ClockTrot planner(simple_trot_config(chariot3(), 3.0));
  EXPECT_EQ(planner.air_cycles() * 2, planner.period_cycles());
  const RunMetrics m = compute_metrics(run_kinematic(planner, constant({0.1, 0}, 30), "simple"));
  for (int i = 0; i < kChariotLegs; ++i) EXPECT_NEAR(m.duty_factor[i], 0.5, 0.02) << i;
}

TEST(ClockTrot, FixedPeriodLandsHalfTheStanceAheadOfTheReferencePoint) {
  const ClockTrotConfig config = fixed_period_config(chariot3(), 1.5, 1.2);
  ClockTrot planner(config);
  const Twist u{0.1, 0.05};  // the outer feet move 0.2 m per stance, the swing covers 0.3 m
  const RunLog log = run_kinematic(planner, constant(u, 20), "fixed-period");
  const double stance =
      static_cast<double>(planner.period_cycles() - planner.air_cycles()) * chariot3().cycle_time;
  // after the first stances from the reference points (the start lands short), every
  // touchdown is at the Raibert point
  const double settled = 2 * static_cast<double>(planner.period_cycles()) * chariot3().cycle_time;
  int touchdowns = 0;
  for (std::size_t k = 1; k < log.rows.size(); ++k) {
    for (int i = 0; i < kChariotLegs; ++i) {
      if (!(log.rows[k].out.legs[i].events & kEventTouchdown) || log.rows[k].t < settled) continue;
      const Vec2 c = Sector(chariot3().legs[i]).reference_point();
      const Vec2 expected = stance_landing_point(c, u, stance);
      const Vec3 f = log.rows[k].out.legs[i].foot;
      EXPECT_NEAR(norm(Vec2{f.x, f.y} - expected), 0.0, 1e-9)
          << "leg " << i << " t " << log.rows[k].t;
      ++touchdowns;
    }
  }
  EXPECT_GT(touchdowns, 8);
  // the executed twist is the command (below the caps) whenever no foot is at its edge
  EXPECT_EQ(log.rows.back().out.limited, u);
}

TEST(ClockTrot, SimpleTrotFixesTheLandingPointAtLiftOffFixedPeriodFollowsTheCommand) {
  for (const bool simple : {true, false}) {
    const ClockTrotConfig config =
        simple ? simple_trot_config(chariot3(), 3.0) : fixed_period_config(chariot3(), 1.5, 1.5);
    ClockTrot planner(config);
    PlannerInput in;
    PlannerOutput out;
    in.command = {0.2, 0};
    planner.update(in, out);  // pair A lifts with this command
    const Vec2 at_lift = out.legs[0].target_landing_point;
    in.command = {0.05, 0.2};
    planner.update(in, out);
    const Vec2 later = out.legs[0].target_landing_point;
    if (simple) {
      EXPECT_EQ(later, at_lift);
    } else {
      EXPECT_GT(norm(later - at_lift), 0.01);
    }
  }
}

// spins and fast turns that the simple trot does not cap: the body stops at the edge
TEST(ClockTrot, NoSupportFootLeavesItsSector) {
  const Robot robot = chariot3();
  for (const ClockTrotConfig& config : {simple_trot_config(robot), fixed_period_config(robot)}) {
    ClockTrot planner(config);
    int hits = 0;
    double stall = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const RunLog log = run_kinematic(planner, random_commands(seed), config.name);
      for (const CycleRecord& r : log.rows) {
        for (int i = 0; i < kChariotLegs; ++i) {
          if (r.out.legs[i].phase != Phase::kSupport) continue;
          const Vec3 f = r.out.legs[i].foot;
          ASSERT_LE(Sector(robot.legs[i]).distance_outside({f.x, f.y}), 1e-9)
              << config.name << " seed " << seed << " t " << r.t << " leg " << i;
        }
      }
      const RunMetrics m = compute_metrics(log);
      EXPECT_EQ(m.workspace_violations, 0);
      hits += m.limit_hits;
      stall += m.stall_time;
    }
    // the rule was exercised: the body did stop at an edge
    EXPECT_GT(hits, 0) << config.name;
    EXPECT_GT(stall, 0) << config.name;
  }
}

TEST(ClockTrot, NonFiniteCommandIsRejectedAndChangesNothing) {
  ClockTrot planner(fixed_period_config(chariot3()));
  PlannerInput in;
  PlannerOutput out;
  in.command = {0.2, 0};
  planner.update(in, out);
  const PlannerOutput before = out;
  in.command = {std::nan(""), 0};
  EXPECT_EQ(planner.update(in, out), Result::kNonFiniteCommand);
  EXPECT_EQ(out.limited, Twist{});
  for (int i = 0; i < kChariotLegs; ++i) EXPECT_EQ(out.legs[i].foot, before.legs[i].foot);
}

TEST(ClockTrot, ValidateNamesTheField) {
  ClockTrotConfig c = fixed_period_config(chariot3());
  c.swing_time = 0.5;  // shorter than T_up + T_down = 0.6 s
  try {
    ClockTrot p(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "swing_time");
  }
  c = fixed_period_config(chariot3());
  c.stance_time = c.swing_time - 0.1;
  try {
    ClockTrot p(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "stance_time");
  }
}

}  // namespace
}  // namespace pedgait::baselines
