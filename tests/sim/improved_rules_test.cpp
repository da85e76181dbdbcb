// The improved rules (algorithm.md §15) against the paper's on the same commands: paper-fig12,
// where the paper's rules stop trot after the spin-to-straight step at 15 s and pace after the
// straight-to-spin step at 10 s, and the steady straight top speed, which the improved rules must
// keep. The stops and spikes are those of summary.json (compute_metrics).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/metrics.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {
namespace {

RunLog run(const std::string& gait, const std::string& scenario, PlannerRules rules) {
  Planner p(PlannerConfig{chariot3(), *gait_by_name(gait), rules});
  return run_kinematic(p, load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/" + scenario),
                       gait);
}

double mean_speed_after(const RunLog& log, double from) {
  const double end = log.rows.back().t;
  return integral_speed(log, from, end, false) / (end - from);
}

TEST(Rules, NamesRoundTrip) {
  PlannerRules r = PlannerRules::kPaper;
  ASSERT_TRUE(parse_rules("improved", r));
  EXPECT_EQ(r, PlannerRules::kImproved);
  ASSERT_TRUE(parse_rules("paper", r));
  EXPECT_EQ(r, PlannerRules::kPaper);
  EXPECT_FALSE(parse_rules("Paper", r));
  EXPECT_FALSE(parse_rules("", r));
  EXPECT_EQ(r, PlannerRules::kPaper);  // unchanged by a refused name
  EXPECT_STREQ(rules_name(PlannerRules::kImproved), "improved");
  EXPECT_STREQ(rules_name(PlannerRules::kPaper), "paper");
  EXPECT_EQ(PlannerConfig{}.rules, PlannerRules::kImproved);  // the default
}

// The paper's rules stop on paper-fig12 where the text of algorithm.md §15 says: trot after the
// step from the spin to straight at 15 s (HR lands at its movable limit for the new command), pace
// after the step from straight to the spin at 10 s.
TEST(PaperFig12, PaperRulesStopAfterTheSteps) {
  const RunMetrics trot = compute_metrics(run("trot", "paper-fig12.yaml", PlannerRules::kPaper));
  ASSERT_EQ(trot.stop_count(), 1);
  EXPECT_NEAR(trot.stops[0].start, 15.2, 0.1);
  EXPECT_GT(trot.stops[0].end - trot.stops[0].start, 1.0);
  EXPECT_GE(trot.spike_count(), 1);  // the body ran at 0.5 m/s before HR landed
  const RunMetrics pace = compute_metrics(run("pace", "paper-fig12.yaml", PlannerRules::kPaper));
  ASSERT_EQ(pace.stop_count(), 1);
  EXPECT_NEAR(pace.stops[0].start, 10.0, 0.1);
  EXPECT_GT(pace.stops[0].end - pace.stops[0].start, 1.0);
}

// With the improved rules creep, trot and pace neither stop nor spike on paper-fig12, and no foot
// leaves its sector.
TEST(PaperFig12, ImprovedRulesKeepMoving) {
  for (const char* gait : {"creep", "trot", "pace"}) {
    const RunMetrics m = compute_metrics(run(gait, "paper-fig12.yaml", PlannerRules::kImproved));
    EXPECT_EQ(m.workspace_violations, 0) << gait;
    EXPECT_EQ(m.spike_count(), 0) << gait;
    EXPECT_EQ(m.stop_count(), 0) << gait;
    EXPECT_EQ(m.slow_time, 0.0) << gait;  // never under 10 % of a non-zero command
  }
}

// Under a steady command the improved rules keep the paper's top speed (at least 99 % of it):
// 0.6 m/s straight, above every limit, mean limited speed after 10 s.
TEST(StraightFast, ImprovedRulesKeepTheTopSpeed) {
  for (const char* gait : {"trot", "pace", "creep"}) {
    const double paper =
        mean_speed_after(run(gait, "straight-fast.yaml", PlannerRules::kPaper), 10);
    const double improved =
        mean_speed_after(run(gait, "straight-fast.yaml", PlannerRules::kImproved), 10);
    EXPECT_GE(improved, 0.99 * paper) << gait;
  }
}

// Rule 3 (algorithm.md §15): for hedge_window after the command's direction changes, the targets
// are the hedged landing points of the new direction; before any change and once the window has
// passed, x_d. Never with the paper's rules, with hedge_fraction 0, or in the free gait.
TEST(HedgedLandings, ForTheWindowAfterAChangeOfDirection) {
  struct Case {
    const char* gait;
    PlannerRules rules;
    double hedge;
    bool hedges;
  };
  for (const Case& k : {Case{"trot", PlannerRules::kImproved, 0.25, true},
                        Case{"creep", PlannerRules::kImproved, 0.4, true},
                        Case{"trot", PlannerRules::kPaper, 0.25, false},
                        Case{"pace", PlannerRules::kImproved, 0.0, false},
                        Case{"free", PlannerRules::kImproved, 0.25, false}}) {
    PlannerConfig c{chariot3(), *builtin_gait(k.gait, chariot3()), k.rules};
    c.hedge_fraction = k.hedge;
    c.hedge_window = 6.0;
    Planner p(c);
    PlannerOutput out;
    const auto targets_are = [&](Twist u, bool hedged) {
      for (int i = 0; i < p.robot().leg_count(); ++i) {
        const Sector& s = p.model().sector(i);
        const Vec2 want = hedged ? hedged_landing_point(s, foot_motion(u), k.hedge)
                                 : target_landing_point(s, foot_motion(u));
        if (out.legs[i].target_landing_point != want) return false;
      }
      return true;
    };
    const std::string what = std::string(k.gait) + " " + rules_name(k.rules);
    // straight ahead from the start: the direction the planner starts in, no change
    const Twist ahead{0.2, 0}, spin{0, 0.5};
    for (int n = 0; n < 100; ++n) {
      p.update({ahead}, out);
      ASSERT_TRUE(targets_are(ahead, false)) << what << " cycle " << n;
    }
    // a spin: hedged for 6 s (200 cycles), then x_d again
    for (int n = 0; n < 260; ++n) {
      p.update({spin}, out);
      if (n <= 195) ASSERT_TRUE(targets_are(spin, k.hedges)) << what << " cycle " << n;
      if (n >= 205) ASSERT_TRUE(targets_are(spin, false)) << what << " cycle " << n;
    }
  }
}

// A hedge must be a fraction below 1 and a window of finite seconds; a state's hedge in force
// within the window.
TEST(HedgedLandings, BadSettingsAreRefusedNamingTheField) {
  const auto refused = [](auto change, const char* field) {
    PlannerConfig c{chariot3(), *gait_by_name("trot")};
    change(c);
    try {
      validate(c);
      ADD_FAILURE() << field << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused([](PlannerConfig& c) { c.hedge_fraction = 1.0; }, "hedge_fraction");
  refused([](PlannerConfig& c) { c.hedge_fraction = -0.1; }, "hedge_fraction");
  refused([](PlannerConfig& c) { c.hedge_fraction = std::nan(""); }, "hedge_fraction");
  refused([](PlannerConfig& c) { c.hedge_window = -1; }, "hedge_window");
  refused([](PlannerConfig& c) { c.hedge_window = INFINITY; }, "hedge_window");
  Planner p(PlannerConfig{chariot3(), *gait_by_name("trot")});
  for (const double bad : {-0.5, 6.5, std::nan("")}) {
    PlannerState s = p.state();
    s.hedge_left = bad;
    EXPECT_THROW(p.set_state(s), ConfigError) << bad;
  }
  PlannerState s = p.state();
  s.hedge_left = 3.0;
  p.set_state(s);
  EXPECT_EQ(p.state().hedge_left, 3.0);
}

// The command steps from 0.003 to 0.766 m/s straight ahead while a group of the walker's tripod
// is being put down at its target (random sequence 63, 56.16 s). The paper's limit holds the
// support group only against the present return and lets the body take the whole step; when the
// next group lifts, the group just down must hold the body for that whole return, and the speed
// falls by 0.38 m/s: a spike. The improved rules hold such a rise to the chain over every group
// (plus half a spike's step): the speed still rises, and falls by less than a spike's step.
TEST(Spikes, AStepWhileAGroupIsPutDownAtItsTarget) {
  const Robot walker = load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/hexapod-walker.yaml");
  RandomCommandOptions rc;
  rc.seed = 63;
  rc.duration = 60;
  Planner p(PlannerConfig{walker, *builtin_gait("tripod", walker)});
  const RunLog log = run_kinematic(p, random_scenario(rc), "tripod");
  double before = 1e9, peak = 0, after = 1e9;
  bool placing = false;
  for (const CycleRecord& r : log.rows) {
    if (r.t > 56.12 && r.t < 56.14) {
      before = r.out.limited.v;
      for (int i = 0; i < walker.leg_count(); ++i) placing |= r.out.legs[i].phase == Phase::kPlacing;
    }
    if (r.t > 56.15 && r.t < 56.38) {
      EXPECT_NEAR(r.command.v, 0.766, 1e-12);
      peak = std::max(peak, r.out.limited.v);
    }
    if (r.t > 56.38 && r.t < 56.6) after = std::min(after, r.out.limited.v);
  }
  ASSERT_LT(before, 0.01);  // the command had come down to 0.003 m/s
  ASSERT_TRUE(placing);     // with a group being put down
  EXPECT_GT(peak, 0.3);     // the body still speeds up, not to the whole step
  EXPECT_LT(peak, 0.6);
  EXPECT_LT(peak - after, 0.1);  // and it does not fall back by a spike's step
  EXPECT_EQ(compute_metrics(log).spike_count(), 0);
}

}  // namespace
}  // namespace pedgait
