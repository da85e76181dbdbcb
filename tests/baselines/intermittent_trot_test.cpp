// The intermittent trot: a four-leg support phase between the returns of the two pairs, and the
// command taken only just before a pair lifts.
#include "pedgait/baselines/intermittent_trot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "chariot_legs.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/metrics.hpp"

namespace pedgait::baselines {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

IntermittentTrotConfig default_config() {
  IntermittentTrotConfig c;
  c.robot = chariot3();
  c.min_four_leg_time = c.robot.ret.margin_time;
  return c;
}

bool all_in_support(const PlannerOutput& out) {
  for (const LegOutput& leg : out.legs) {
    if (leg.phase != Phase::kSupport) return false;
  }
  return true;
}

TEST(IntermittentTrot, FourLegSupportBetweenTheReturnsOfThePairs) {
  IntermittentTrot planner(default_config());
  const double dt = chariot3().cycle_time;
  const long min_four = std::lround(std::ceil(planner.config().min_four_leg_time / dt - 1e-9));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    planner.reset();
    RandomCommandOptions o;
    o.seed = seed;
    o.duration = 40;
    const RunLog log = run_kinematic(planner, random_scenario(o), "intermittent-trot");
    long four = 0;  // cycles of four-leg support since the last touchdown
    int last_pair = -1, lifts = 0;
    for (std::size_t k = 0; k < log.rows.size(); ++k) {
      const PlannerOutput& out = log.rows[k].out;
      int pair = -1, air = 0;
      for (int i = 0; i < kChariotLegs; ++i) {
        if (out.legs[i].events & kEventLift) pair = trot_gait().group_of_leg[i];
        if (out.legs[i].phase != Phase::kSupport) ++air;
      }
      if (pair >= 0) {
        ++lifts;
        // a whole pair lifts, the other stays down, and the pairs alternate
        EXPECT_EQ(air, 2) << "seed " << seed << " t " << log.rows[k].t;
        EXPECT_NE(pair, last_pair) << "seed " << seed << " t " << log.rows[k].t;
        // after the first lift, the four-leg phase before it lasted at least the minimum
        if (last_pair >= 0) {
          EXPECT_GE(four, min_four) << "seed " << seed << " t " << log.rows[k].t;
        }
        last_pair = pair;
        four = 0;
      } else if (all_in_support(out)) {
        ++four;
      }
    }
    EXPECT_GT(lifts, 10) << "seed " << seed;
  }
}

TEST(IntermittentTrot, CommandIsTakenOnlyJustBeforeALift) {
  IntermittentTrot planner(default_config());
  PlannerInput in;
  PlannerOutput out;
  // three returns at a constant command: past the start from the reference points
  in.command = {0.2, 0};
  int lifts = 0, cycles = 0;
  for (; lifts < 6 && cycles < 2000; ++cycles) {
    planner.update(in, out);
    for (const LegOutput& leg : out.legs) lifts += (leg.events & kEventLift) ? 1 : 0;
  }
  ASSERT_EQ(lifts, 6);  // three pairs
  // the pair returns and lands; then, in the four-leg phase, the command changes
  while (!all_in_support(out) && cycles < 4000) {
    planner.update(in, out);
    ++cycles;
  }
  ASSERT_TRUE(all_in_support(out));
  EXPECT_EQ(out.limited, (Twist{0.2, 0}));
  in.command = {0.1, 0.2};
  bool lifted = false;
  for (int k = 0; k < 400 && !lifted; ++k) {
    planner.update(in, out);
    for (const LegOutput& leg : out.legs) lifted = lifted || (leg.events & kEventLift);
    if (!lifted) {
      // the body keeps the old twist until the next lift
      ASSERT_EQ(out.limited, (Twist{0.2, 0})) << "cycle " << k;
    }
  }
  ASSERT_TRUE(lifted);
  // from the lift on, the new command (within the foot-speed cap)
  EXPECT_NEAR(out.limited.v / out.limited.w, 0.1 / 0.2, 1e-12);
  EXPECT_EQ(planner.held_command(), out.limited);
}

TEST(IntermittentTrot, StandsStillWithoutLiftingUnderAZeroCommand) {
  IntermittentTrot planner(default_config());
  PlannerInput in;
  PlannerOutput out;
  for (int k = 0; k < 200; ++k) {
    planner.update(in, out);
    ASSERT_TRUE(all_in_support(out));
  }
  // and answers a new command at once
  in.command = {0.1, 0};
  planner.update(in, out);
  EXPECT_EQ(out.limited, (Twist{0.1, 0}));
}

TEST(IntermittentTrot, TheFastestFootIsCapped) {
  IntermittentTrot planner(default_config());
  const IntermittentTrotConfig& c = planner.config();
  // S / (T_r + 2 T_4): T_r = 0.3 + S / 0.5 + 0.3
  EXPECT_NEAR(planner.return_time(), 0.6 + c.stride / 0.5, 1e-12);
  EXPECT_NEAR(planner.max_foot_speed(), c.stride / (planner.return_time() + 0.12), 1e-12);
  PlannerInput in;
  PlannerOutput out;
  in.command = {0.8, 0};
  planner.update(in, out);
  EXPECT_NEAR(out.limited.v, planner.max_foot_speed(), 1e-12);
}

TEST(IntermittentTrot, NoSupportFootLeavesItsSector) {
  IntermittentTrot planner(default_config());
  RandomCommandOptions o;
  o.seed = 5;
  o.duration = 60;
  const RunLog log = run_kinematic(planner, random_scenario(o), "intermittent-trot");
  const RunMetrics m = compute_metrics(log);
  EXPECT_EQ(m.workspace_violations, 0);
  EXPECT_LE(m.max_violation, 1e-9);
}

TEST(IntermittentTrot, NonFiniteCommandIsRejectedAndChangesNothing) {
  IntermittentTrot planner(default_config());
  PlannerInput in;
  PlannerOutput out;
  in.command = {0.2, 0};
  for (int k = 0; k < 20; ++k) planner.update(in, out);  // under way, a pair in the air
  const PlannerOutput before = out;
  in.command = {0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(planner.update(in, out), Result::kNonFiniteCommand);
  EXPECT_EQ(out.limited, Twist{});
  for (int i = 0; i < kChariotLegs; ++i) {
    EXPECT_EQ(out.legs[i].foot, before.legs[i].foot);
    EXPECT_EQ(out.legs[i].phase, before.legs[i].phase);
  }
  // the next finite command goes on from the same state
  in.command = {0.2, 0};
  EXPECT_EQ(planner.update(in, out), Result::kOk);
}

TEST(IntermittentTrot, ValidateNamesTheField) {
  IntermittentTrotConfig c = default_config();
  c.max_half_cycle = 1.0;  // shorter than a return
  try {
    IntermittentTrot p(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "max_half_cycle");
  }
  c = default_config();
  c.stride = -0.1;
  EXPECT_THROW(IntermittentTrot p(c), ConfigError);
}

}  // namespace
}  // namespace pedgait::baselines
