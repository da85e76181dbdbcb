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

// The planner's targets are, for every leg, the landing points of command u hedged by `hedge`
// (0: x_d itself).
bool targets_are(const Planner& p, const PlannerOutput& out, Twist u, double hedge) {
  for (int i = 0; i < p.robot().leg_count(); ++i) {
    const Sector& s = p.model().sector(i);
    const Vec2 want = hedge > 0 ? hedged_landing_point(s, foot_motion(u), hedge)
                                : target_landing_point(s, foot_motion(u));
    if (out.legs[i].target_landing_point != want) return false;
  }
  return true;
}

// Rule 3 (algorithm.md §15): for hedge_window after the command's direction changes, the targets
// are the hedged landing points of the new direction; before any change and once the window has
// passed, x_d. Never with the paper's rules or with hedge_fraction 0. The free gait hedges as the
// gaits of groups in the air by turns do (its returns at speed are pairs, algorithm.md §16).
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
                        Case{"free", PlannerRules::kImproved, 0.25, true}}) {
    PlannerConfig c{chariot3(), *builtin_gait(k.gait, chariot3()), k.rules};
    c.hedge_fraction = c.hedge_fraction_by_turns = k.hedge;
    c.hedge_window = 6.0;
    Planner p(c);
    PlannerOutput out;
    const std::string what = std::string(k.gait) + " " + rules_name(k.rules);
    // straight ahead from the start: the direction the planner starts in, no change
    const Twist ahead{0.2, 0}, spin{0, 0.5};
    for (int n = 0; n < 100; ++n) {
      p.update({ahead}, out);
      ASSERT_TRUE(targets_are(p, out, ahead, 0)) << what << " cycle " << n;
    }
    // a spin: hedged for 6 s (200 cycles), then x_d again
    for (int n = 0; n < 260; ++n) {
      p.update({spin}, out);
      if (n <= 195) {
        ASSERT_TRUE(targets_are(p, out, spin, k.hedges ? k.hedge : 0)) << what << " cycle " << n;
      }
      if (n >= 205) {
        ASSERT_TRUE(targets_are(p, out, spin, 0)) << what << " cycle " << n;
      }
    }
  }
}

// The hedge follows the gait in force: a change inside the window to creep (one leg at a time:
// hedge_fraction, 0.25) moves the targets at once, and a change to the free gait or back to trot
// (hedge_fraction_by_turns, 0.15) moves them back.
TEST(HedgedLandings, FollowTheGaitInForce) {
  const Robot robot = chariot3();
  Planner p(PlannerConfig{robot, *builtin_gait("trot", robot)});
  PlannerOutput out;
  const Twist spin{0, 0.5};
  const auto targets_are_hedged = [&](double hedge) { return targets_are(p, out, spin, hedge); };
  p.update({{0.2, 0}}, out);
  p.update({spin}, out);  // the direction changes: the window starts
  ASSERT_TRUE(targets_are_hedged(0.15));
  const auto change_to = [&](const char* gait) {
    p.request_gait(*builtin_gait(gait, robot));
    for (int n = 0; n < 100; ++n) {
      p.update({spin}, out);
      if (out.gait_changed) return true;
    }
    return false;
  };
  ASSERT_TRUE(change_to("creep"));
  ASSERT_GT(p.state().hedge_left, 0.0);
  EXPECT_TRUE(targets_are_hedged(0.25)) << "creep inside the window: hedge_fraction";
  ASSERT_TRUE(change_to("free"));
  ASSERT_GT(p.state().hedge_left, 0.0);
  EXPECT_TRUE(targets_are_hedged(0.15)) << "the free gait: hedge_fraction_by_turns";
  ASSERT_TRUE(change_to("trot"));
  ASSERT_GT(p.state().hedge_left, 0.0);
  EXPECT_TRUE(targets_are_hedged(0.15)) << "trot inside the window is hedged";
}

// The free gait, trot and pace at a slow command (algorithm.md §16, "Slow commands"): the slower
// the fastest foot moves at its c_i, the nearer c_i the targets, by 1 - speed / slow_hedge_speed
// of the way from x_d. On a straight line every foot moves at the command's speed and the
// trajectory through c_i is the line through it: the target lies on the segment from x_d to c_i,
// at (speed / slow_hedge_speed) of x_d's distance from c_i. Not for creep (one leg at a time),
// nor with a speed of 0; on the six-legged walker, for the tripod and not for the wave.
TEST(HedgedLandings, AtASlowCommandTheLandingsAreNearerTheCentre) {
  const Robot walker =
      load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/hexapod-walker.yaml");
  for (const auto& [gait, hedged] : {std::pair{"tripod", true}, std::pair{"wave", false}}) {
    Planner p(PlannerConfig{walker, *builtin_gait(gait, walker), PlannerRules::kImproved});
    PlannerOutput out;
    for (int n = 0; n < 20; ++n) p.update({{0.03, 0}}, out);
    for (int i = 0; i < walker.leg_count(); ++i) {
      const Sector s(walker.legs[i]);
      const Vec2 c = s.reference_point(), xd = target_landing_point(s, foot_motion({0.03, 0}));
      ASSERT_GT(norm(xd - c), 0.01) << gait << " leg " << i;
      const Vec2 at = out.legs[i].target_landing_point;
      EXPECT_NEAR(norm(at - c), (hedged ? 0.2 : 1.0) * norm(xd - c), 1e-12) << gait << " leg " << i;
    }
  }
  const Robot robot = chariot3();
  const auto targets_after = [&](const char* gait, double slow, Twist u) {
    PlannerConfig c{robot, *builtin_gait(gait, robot), PlannerRules::kImproved};
    c.slow_hedge_speed = slow;
    Planner p(c);
    PlannerOutput out;
    for (int n = 0; n < 20; ++n) p.update({u}, out);  // straight ahead: no change of direction
    LegArray<Vec2> at{};
    for (int i = 0; i < robot.leg_count(); ++i) at[i] = out.legs[i].target_landing_point;
    return at;
  };
  for (const double v : {0.2, 0.15, 0.12, 0.03, 1e-4}) {
    const Twist u{v, 0};
    const LegArray<Vec2> off = targets_after("free", 0.0, u);
    const LegArray<Vec2> creep = targets_after("creep", 0.15, u);
    const double share = std::min(1.0, v / 0.15);  // of x_d's distance from c_i
    for (const char* gait : {"free", "trot", "pace"}) {
      const LegArray<Vec2> at = targets_after(gait, 0.15, u);
      for (int i = 0; i < robot.leg_count(); ++i) {
        const Sector s(robot.legs[i]);
        const Vec2 c = s.reference_point(), xd = target_landing_point(s, foot_motion(u));
        ASSERT_GT(norm(xd - c), 0.01) << i;  // the case: x_d is not c_i
        EXPECT_EQ(off[i], xd) << "v " << v << " leg " << i << ": slow_hedge_speed 0";
        EXPECT_EQ(creep[i], xd) << "v " << v << " leg " << i << ": creep";
        EXPECT_NEAR(norm(at[i] - c), share * norm(xd - c), 1e-12)
            << gait << " v " << v << " leg " << i;
        EXPECT_NEAR(norm(at[i] - xd) + norm(at[i] - c), norm(xd - c), 1e-12)
            << gait << " v " << v << " leg " << i << ": on the segment from x_d to c_i";
      }
    }
  }
  // the paper's rules: x_d
  {
    PlannerConfig c{robot, *builtin_gait("free", robot), PlannerRules::kPaper};
    Planner p(c);
    PlannerOutput out;
    for (int n = 0; n < 20; ++n) p.update({{0.03, 0}}, out);
    for (int i = 0; i < robot.leg_count(); ++i) {
      const Sector s(robot.legs[i]);
      EXPECT_EQ(out.legs[i].target_landing_point, target_landing_point(s, foot_motion({0.03, 0})))
          << "paper rules, leg " << i;
    }
  }
}

// On a curve the feet move at different speeds, |w| times their distance from the turning
// centre: the fraction is set by the fastest foot's speed at its c_i, found here from the
// geometry. Rule 3's window after a change of direction keeps its own fraction where that is more.
TEST(HedgedLandings, AtASlowCurveTheFastestFootSetsTheFraction) {
  const Robot robot = chariot3();
  const Twist curve{0.01, 0.1};  // turning about (0, 0.1)
  double fastest = 0;
  for (int i = 0; i < robot.leg_count(); ++i) {
    fastest = std::max(fastest, 0.1 * norm(Sector(robot.legs[i]).reference_point() - Vec2{0, 0.1}));
  }
  ASSERT_LT(fastest, 0.15);  // the case: a slow command
  PlannerConfig c{robot, *builtin_gait("free", robot), PlannerRules::kImproved};
  c.hedge_window = 0;  // rule 3 off
  {
    Planner p(c);
    PlannerOutput out;
    p.update({curve}, out);
    EXPECT_TRUE(targets_are(p, out, curve, 1 - fastest / 0.15)) << fastest;
  }
  // rule 3 after a reversal: 0.15 where the slow hedge is less, the slow hedge where it is more
  c.hedge_window = 6;
  for (const double v : {-0.14, -0.10}) {
    Planner p(c);
    PlannerOutput out;
    p.update({{0.3, 0}}, out);
    p.update({{v, 0}}, out);  // the direction reverses: rule 3's window starts
    ASSERT_GT(p.state().hedge_left, 0.0);
    const double slow = 1 - std::abs(v) / 0.15;
    const double want = std::max(0.15, slow);
    EXPECT_TRUE(targets_are(p, out, {v, 0}, want)) << v << ": " << want;
    EXPECT_FALSE(targets_are(p, out, {v, 0}, std::min(0.15, slow))) << v;
  }
}

// Under acceleration bounds the ramped command wanders by ulps from cycle to cycle while the
// limiter holds it (it starts from the last cycle's limited twist): that is no change of direction,
// so under a held curved command the window ends and the feet land at x_d again.
TEST(HedgedLandings, AHeldCurveUnderAccelerationBoundsEndsTheWindow) {
  for (const char* gait : {"creep", "trot", "pace"}) {
    PlannerConfig c{chariot3(), *gait_by_name(gait)};
    c.max_acceleration = 1;
    c.max_yaw_acceleration = 2;
    Planner p(c);
    PlannerOutput out;
    bool limited = false;
    for (int n = 0; n < 400; ++n) {  // 12 s of (0.4 m/s, 0.5 rad/s)
      p.update({{0.4, 0.5}}, out);
      limited |= n > 100 && out.scale < 1;
    }
    EXPECT_TRUE(limited) << gait;  // the case: the limiter held the command below it
    EXPECT_EQ(p.state().hedge_left, 0.0) << gait;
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
  refused([](PlannerConfig& c) { c.hedge_fraction_by_turns = 1.5; }, "hedge_fraction_by_turns");
  refused([](PlannerConfig& c) { c.hedge_window = -1; }, "hedge_window");
  refused([](PlannerConfig& c) { c.hedge_window = INFINITY; }, "hedge_window");
  refused([](PlannerConfig& c) { c.slow_hedge_speed = -0.1; }, "slow_hedge_speed");
  refused([](PlannerConfig& c) { c.slow_hedge_speed = std::nan(""); }, "slow_hedge_speed");
  refused([](PlannerConfig& c) { c.slow_hedge_speed = INFINITY; }, "slow_hedge_speed");
  refused([](PlannerConfig& c) { c.slow_hedge_speed = 1001; }, "slow_hedge_speed");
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

// A step of the command while a group of the walker's tripod is in the air (random sequence 63 has
// one from 0.003 to 0.766 m/s straight ahead at 56.16 s). The paper's limit holds the support group
// only against the present return and lets the body take the whole step; when the next group lifts,
// the group just down must hold the body for that whole return, and the speed falls: a spike. The
// improved rules hold such a rise to the chain over every group (plus half a spike's step): after
// every step up of 0.3 m/s or more with a group in the air, the speed never falls by a spike's step
// from its highest within the next 0.3 s.
TEST(Spikes, AStepWhileAGroupIsInTheAir) {
  const Robot walker =
      load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/hexapod-walker.yaml");
  int steps = 0;
  for (std::uint64_t seed = 55; seed <= 75; ++seed) {
    RandomCommandOptions rc;
    rc.seed = seed;
    rc.duration = 60;
    Planner p(PlannerConfig{walker, *builtin_gait("tripod", walker)});
    const RunLog log = run_kinematic(p, random_scenario(rc), "tripod");
    EXPECT_EQ(compute_metrics(log).spike_count(), 0) << "seed " << seed;
    for (std::size_t k = 1; k + 10 < log.rows.size(); ++k) {
      const CycleRecord& was = log.rows[k - 1];
      bool in_air = false;
      for (int i = 0; i < walker.leg_count(); ++i) {
        in_air |= was.out.legs[i].phase != Phase::kSupport;
      }
      if (!in_air || std::abs(log.rows[k].command.v) - std::abs(was.command.v) < 0.3) continue;
      ++steps;
      double peak = 0;
      for (std::size_t j = k; j <= k + 10; ++j) {  // 0.3 s, the command held
        if (log.rows[j].command.v != log.rows[k].command.v) break;
        peak = std::max(peak, std::abs(log.rows[j].out.limited.v));
        EXPECT_LT(peak - std::abs(log.rows[j].out.limited.v), 0.1)
            << "seed " << seed << " t " << log.rows[j].t;
      }
    }
  }
  EXPECT_GT(steps, 0);  // the case occurred
}

}  // namespace
}  // namespace pedgait
