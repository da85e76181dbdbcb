// The free gait (algorithm.md §16): which sets of legs it allows on Chariot III and the hexapods
// (from the geometry of the support polygons), its gait files, and its behaviour at the two ends
// of its speed range: one leg at a time where creep holds the command, pairs at top speed.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "pedgait/errors.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/metrics.hpp"
#include "pedgait/sim/scenario.hpp"
#include "pedgait/support.hpp"

namespace pedgait {
namespace {

constexpr int FL = 0, FR = 1, HL = 2, HR = 3;  // Chariot III's leg order

LegMask legs(std::initializer_list<int> l) {
  LegMask m = 0;
  for (const int i : l) m |= leg_bit(i);
  return m;
}

Robot hexapod(const char* file) {
  return load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/" + file);
}

// Chariot III's wheels stand on the lateral axis through the centre of mass: lifting both fore
// (or both hind) legs leaves it on the edge of the support (margin 0), every other set of one or
// two legs keeps three or more points around it.
TEST(FreeGait, ChariotAllowsSinglesAndFrontHindPairs) {
  const Robot robot = chariot3();
  const GaitSpec g = *builtin_gait("free", robot);
  EXPECT_TRUE(g.free);
  EXPECT_EQ(g.max_returning, 2);  // half the legs
  EXPECT_DOUBLE_EQ(g.min_stability_margin, 0.05);
  EXPECT_EQ(g.group_count, 4);
  for (const int i : {FL, FR, HL, HR}) EXPECT_TRUE(g.may_lift(leg_bit(i))) << i;
  for (const LegMask pair : {legs({FL, HL}), legs({FL, HR}), legs({FR, HL}), legs({FR, HR})}) {
    EXPECT_TRUE(g.may_lift(pair)) << pair;
  }
  EXPECT_FALSE(g.may_lift(legs({FL, FR})));
  EXPECT_FALSE(g.may_lift(legs({HL, HR})));
  EXPECT_NEAR(stability_margin(robot, legs({FL, FR})), 0.0, 1e-12);
  for (LegMask m = 1; m < 16; ++m) {
    if (std::popcount(m) > 2) {
      EXPECT_FALSE(g.may_lift(m)) << m;  // more than max_returning
    }
  }
  EXPECT_FALSE(g.may_lift(0x10));  // no fifth leg
  EXPECT_NO_THROW(validate(g, robot));
}

TEST(FreeGait, HexapodsAllowUpToThreeLegsThatLeaveTheMargin) {
  for (const char* file : {"hexapod-walker.yaml", "hexapod-wheeled.yaml"}) {
    const Robot robot = hexapod(file);
    const GaitSpec g = *builtin_gait("free", robot);
    EXPECT_EQ(g.max_returning, 3) << file;
    int allowed = 0;
    for (LegMask m = 1; m < 64; ++m) {
      const double margin = stability_margin(robot, m);
      const bool expect = std::popcount(m) <= 3 && margin > 0 && margin >= 0.05;
      EXPECT_EQ(g.may_lift(m), expect) << file << " set " << m;
      allowed += g.may_lift(m);
    }
    // every single leg, and the tripods of the built-in tripod gait
    for (int i = 0; i < 6; ++i) EXPECT_TRUE(g.may_lift(leg_bit(i))) << file;
    const GaitSpec tripod = *builtin_gait("tripod", robot);
    EXPECT_TRUE(g.may_lift(tripod.group_legs(0))) << file;
    EXPECT_TRUE(g.may_lift(tripod.group_legs(1))) << file;
    EXPECT_GT(allowed, 6 + 2) << file;
  }
}

TEST(FreeGait, ValidateRefusesBadSettings) {
  const Robot robot = chariot3();
  GaitSpec g = *builtin_gait("free", robot);
  g.max_returning = 4;  // all legs
  EXPECT_THROW(validate(g, robot), ConfigError);
  g = *builtin_gait("free", robot);
  g.allowed[0] |= 1ull << legs({FL, FR});  // a set that tips the robot
  EXPECT_THROW(validate(g, robot), ConfigError);
}

std::string error_of(const std::string& text) {
  try {
    parse_gait_yaml(text, "g.yaml", chariot3());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FreeGait, GaitFiles) {
  const GaitSpec g =
      parse_gait_yaml("name: loose\nkind: free\nmax_returning: 1\nmin_stability_margin: 0.1\n",
                      "g.yaml", chariot3());
  EXPECT_TRUE(g.free);
  EXPECT_EQ(g.name, "loose");
  EXPECT_EQ(g.max_returning, 1);
  EXPECT_DOUBLE_EQ(g.min_stability_margin, 0.1);
  EXPECT_TRUE(g.may_lift(leg_bit(HR)));
  EXPECT_FALSE(g.may_lift(legs({FL, HR})));  // one leg at a time
  // defaults
  const GaitSpec d = parse_gait_yaml("name: f\nkind: free\n", "g.yaml", chariot3());
  EXPECT_EQ(d.max_returning, 2);
  EXPECT_DOUBLE_EQ(d.min_stability_margin, 0.05);

  const std::string too_many = error_of("name: f\nkind: free\nmax_returning: 4\n");
  EXPECT_NE(too_many.find("g.yaml"), std::string::npos) << too_many;
  EXPECT_NE(too_many.find(":3"), std::string::npos) << too_many;
  EXPECT_NE(too_many.find("max_returning"), std::string::npos) << too_many;
  const std::string groups = error_of("name: f\nkind: free\ngroups: [[FL], [FR, HL, HR]]\n");
  EXPECT_NE(groups.find("groups"), std::string::npos) << groups;
  EXPECT_NE(error_of("name: f\nkind: loose\n").find("kind"), std::string::npos);
  EXPECT_NE(error_of("name: f\ngroups: [[FL, HR], [FR, HL]]\nlimiter: while-returning\n"
                     "max_returning: 2\n")
                .find("max_returning"),
            std::string::npos);
  // a margin no single leg can keep
  const std::string margin = error_of("name: f\nkind: free\nmin_stability_margin: 0.5\n");
  EXPECT_NE(margin.find("min_stability_margin"), std::string::npos) << margin;
}

RunLog run_free(const Scenario& sc) {
  Planner p(PlannerConfig{chariot3(), *builtin_gait("free", chariot3())});
  return run_kinematic(p, sc, "free");
}

// seeded random command sequence `seed`, 60 s (the random set of bench-gaits)
Scenario random_sequence(std::uint64_t seed) {
  RandomCommandOptions rc;
  rc.seed = seed;
  rc.duration = 60;
  return random_scenario(rc);
}

Scenario straight(double v, double duration) {
  Scenario sc;
  sc.name = "straight";
  sc.duration = duration;
  sc.table = {{0, v, 0}, {duration, v, 0}};
  return sc;
}

// Cycles after `from` with exactly `n` legs off the ground.
int cycles_with_in_air(const RunLog& log, int n, double from) {
  int count = 0;
  for (const CycleRecord& r : log.rows) {
    if (r.t < from) continue;
    int k = 0;
    for (int i = 0; i < 4; ++i) k += r.out.legs[i].phase != Phase::kSupport;
    count += k == n;
  }
  return count;
}

int most_in_air(const RunLog& log) {
  int most = 0;
  for (const CycleRecord& r : log.rows) {
    int n = 0;
    for (int i = 0; i < 4; ++i) n += r.out.legs[i].phase != Phase::kSupport;
    most = std::max(most, n);
  }
  return most;
}

// At trot's top speed the free gait returns pairs and runs within 1 % of trot's steady speed.
TEST(FreeGait, FastStraightReturnsPairs) {
  const Scenario sc =
      load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/straight-fast.yaml");
  const RunLog free = run_free(sc);
  EXPECT_EQ(most_in_air(free), 2);
  Planner trot(PlannerConfig{chariot3(), *gait_by_name("trot")});
  const RunLog t = run_kinematic(trot, sc, "trot");
  const double end = free.rows.back().t;
  const double v_free = integral_speed(free, 10, end, false) / (end - 10);
  const double v_trot = integral_speed(t, 10, end, false) / (end - 10);
  EXPECT_GE(v_free, 0.99 * v_trot) << v_free << " against " << v_trot;
}

// Under creep's top speed (0.108 m/s on a straight, docs/algorithm.md §15) one leg after another
// holds the command: once the legs have fallen out of step from the start (all four at their
// reference points), the free gait is creep, never two legs in the air, at full speed.
TEST(FreeGait, SlowStraightReturnsOneLegAtATime) {
  const RunLog log = run_free(straight(0.05, 40));
  EXPECT_EQ(cycles_with_in_air(log, 2, 10), 0);
  EXPECT_GT(cycles_with_in_air(log, 1, 10), 0);
  const RunMetrics m = compute_metrics(log);
  EXPECT_NEAR(m.distance, 0.05 * 40, 0.02);
}

// Above creep's top speed one leg at a time cannot hold 0.15 m/s: the returns overlap, and the
// robot stands on three legs while one leg returns for part of the time, on two while two do,
// nearly at the command's speed (the limiter holds it a little while two legs land), and no
// support foot is ever driven to its limit: each leg lifts while it can still wait no longer.
TEST(FreeGait, MediumStraightTakesThreeLegSupport) {
  const RunLog log = run_free(straight(0.15, 30));
  const int one = cycles_with_in_air(log, 1, 10), two = cycles_with_in_air(log, 2, 10);
  EXPECT_GT(one, 100) << one << " cycles with one leg in the air, " << two << " with two";
  EXPECT_GT(two, 0);
  const double end = log.rows.back().t;
  EXPECT_GT(integral_speed(log, 10, end, false) / (end - 10), 0.98 * 0.15);
  EXPECT_EQ(compute_metrics(log).limit_hits, 0);
}

// Random commands (steps, reversals, spins, speeds beyond the gait's limits): the lift rule looks
// one cycle ahead, the next moment it can lift a leg, so the schedule never leaves a support foot
// driven to its movable limit while the body is commanded to move (the cycle's cap would hold
// the body there). On Chariot III and on the six-legged leg-wheel robot.
TEST(FreeGait, RandomCommandsDriveNoSupportFootToItsLimit) {
  const Robot c3 = chariot3(), hex = hexapod("hexapod-wheeled.yaml");
  for (const Robot* robot : {&c3, &hex}) {
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      Planner p(PlannerConfig{*robot, *builtin_gait("free", *robot)});
      const RunMetrics m = compute_metrics(run_kinematic(p, random_sequence(seed), "free"));
      EXPECT_EQ(m.limit_hits, 0) << robot->name << ", seed " << seed;
      EXPECT_EQ(m.workspace_violations, 0) << robot->name << ", seed " << seed;
    }
  }
}

// The six-legged walker's tripod L1, R2, L3.
constexpr int kL1 = 0, kR2 = 3, kL3 = 4;
constexpr LegMask kTripod = leg_bit(kL1) | leg_bit(kR2) | leg_bit(kL3);
// The planner in the state st with the tripod just lifted (1 cm up).
void lift_tripod(Planner& p, PlannerState st) {
  for (const int i : {kL1, kR2, kL3}) {
    st.legs[i].phase = Phase::kLifting;
    st.legs[i].height = 0.01;
  }
  st.returning = kTripod;
  p.set_state(st);
}
// The free gait with its minimum stability margin at m_min.
GaitSpec free_with_margin(const Robot& robot, double m_min) {
  GaitSpec g = *builtin_gait("free", robot);
  g.min_stability_margin = m_min;
  set_allowed_sets(g, robot);
  return g;
}

// The support left while legs are in the air must hold the centre of mass by the gait's margin in
// every cycle, not only where the feet are when they lift: the body moves the support feet under
// it. The six-legged walker (no wheels) lifts a tripod with the other tripod's feet at their
// reference points, its minimum margin 4 mm under the margin they give, and walks forward: the
// feet move back by v s dt per cycle, so the distance from the centre of mass to each edge of the
// support triangle changes by n_x v s dt (n the edge's inward normal), and the cycle's speed is
// held where the nearest edge comes to the minimum. Then the body waits for the tripod to land.
TEST(FreeGait, TheSupportHoldsTheMarginWhileLegsAreInTheAir) {
  const Robot robot = hexapod("hexapod-walker.yaml");
  const int R1 = 1, L2 = 2, R3 = 5;  // the tripod that stands
  Planner probe(PlannerConfig{robot, *builtin_gait("free", robot)});
  PlannerState st = probe.state();
  const Vec2 tri[3] = {st.legs[R3].foot, st.legs[R1].foot, st.legs[L2].foot};  // counter-clockwise
  const Vec2 com = robot.center_of_mass;
  const double v = 0.3, dt = robot.cycle_time;
  double d0 = 1e9;
  Vec2 normal[3];
  double dist[3];
  for (int e = 0; e < 3; ++e) {
    const Vec2 a = tri[e], b = tri[(e + 1) % 3];
    const Vec2 dir = (b - a) * (1.0 / norm(b - a));
    normal[e] = {-dir.y, dir.x};  // inward: the triangle is counter-clockwise
    dist[e] = dot(normal[e], com - a);
    ASSERT_GT(dist[e], 0.0);
    d0 = std::min(d0, dist[e]);
  }
  const double m_min = d0 - 0.004;
  double expected = 1.0;  // the largest s at which every edge keeps m_min after the cycle
  for (int e = 0; e < 3; ++e) {
    if (normal[e].x < 0) expected = std::min(expected, (dist[e] - m_min) / (-normal[e].x * v * dt));
  }
  ASSERT_LT(expected, 0.9);
  ASSERT_GT(expected, 0.1);

  const GaitSpec g = free_with_margin(robot, m_min);
  ASSERT_TRUE(g.may_lift(kTripod));
  Planner p(PlannerConfig{robot, g});
  lift_tripod(p, st);
  PlannerInput in;
  in.command = {v, 0};
  PlannerOutput out;
  p.update(in, out);
  EXPECT_EQ(out.limit_reason, LimitReason::kStability);
  EXPECT_NEAR(out.scale, expected, 1e-6);
  EXPECT_NEAR(stability_margin(robot, out), m_min, 1e-9);
  // the body waits with the tripod in the air, the margin at its minimum, until the tripod has
  // landed at its targets (not put down early for the hold: it would lift again at once), and
  // walks on. A hold of the cap lasts no longer than a return (the legs in the air are down
  // within the return time bound), and over 30 s the robot keeps walking, every later lift
  // leaving the margin too (so that, the minimum this close to what a tripod at its reference
  // points gives, legs lift only where the feet stand about those points).
  const int bound = static_cast<int>(std::ceil(p.return_time_bound() / dt)) + 1;
  bool landed = false;
  int held = 0, longest_hold = 0, lifts_after = 0;
  double distance = out.limited.v * dt;
  for (int k = 0; k < 1000; ++k) {
    p.update(in, out);
    distance += out.limited.v * dt;
    bool in_air = false;
    for (const int i : {kL1, kR2, kL3}) {
      in_air = in_air || out.legs[i].phase != Phase::kSupport;
      if (!landed) {
        EXPECT_FALSE(out.legs[i].events & kEventEarlyPlacing) << "cycle " << k;
      }
    }
    if (in_air && !landed) {
      EXPECT_LT(out.scale, 1e-6) << "cycle " << k;
    }
    bool any_in_air = false;
    for (int i = 0; i < 6; ++i) any_in_air = any_in_air || out.legs[i].phase != Phase::kSupport;
    if (any_in_air) {
      EXPECT_GE(stability_margin(robot, out), m_min - 1e-9) << "cycle " << k;
    }
    if (landed && out.lift_trigger >= 0) ++lifts_after;
    if (!in_air && !landed) {
      for (const int i : {kL1, kR2, kL3}) {
        EXPECT_LT(norm(Vec2{out.legs[i].foot.x, out.legs[i].foot.y} -
                       out.legs[i].target_landing_point), 1e-9);
      }
    }
    landed = landed || !in_air;
    held = out.limit_reason == LimitReason::kStability && out.scale < 1e-6 ? held + 1 : 0;
    longest_hold = std::max(longest_hold, held);
  }
  EXPECT_TRUE(landed);
  EXPECT_LE(longest_hold, bound);
  EXPECT_GE(lifts_after, 4);
  EXPECT_GT(distance, 0.3);
}

// The same tripod under turning commands and backward: wherever the cap holds the body, the
// support's margin at the end of the cycle is the minimum (the largest scale at which it holds:
// the margin is continuous in the scale), and while the tripod is in the air it never falls
// under the minimum.
TEST(FreeGait, TheStabilityCapHoldsUnderTurningCommands) {
  const Robot robot = hexapod("hexapod-walker.yaml");
  Planner probe(PlannerConfig{robot, *builtin_gait("free", robot)});
  const PlannerState st = probe.state();
  LegArray<Vec2> feet{};
  for (int i = 0; i < 6; ++i) feet[i] = st.legs[i].foot;
  const double m_min = support_margin(robot, feet, 63 & ~kTripod) - 0.004;
  const GaitSpec g = free_with_margin(robot, m_min);
  int capped = 0;
  for (const Twist u : {Twist{0.3, 0.4}, Twist{0.3, -0.4}, Twist{0.1, 0.8}, Twist{0, -0.8},
                        Twist{-0.3, 0.2}, Twist{0.45, 0}}) {
    Planner p(PlannerConfig{robot, g});
    lift_tripod(p, st);
    PlannerInput in;
    in.command = u;
    PlannerOutput out;
    for (int k = 0; k < 60; ++k) {
      p.update(in, out);
      bool in_air = false;
      for (const int i : {kL1, kR2, kL3}) in_air = in_air || out.legs[i].phase != Phase::kSupport;
      if (!in_air) break;
      const double m = stability_margin(robot, out);
      EXPECT_GE(m, m_min - 1e-9) << u.v << ", " << u.w << " cycle " << k;
      if (out.limit_reason == LimitReason::kStability && out.scale > 0) {
        EXPECT_NEAR(m, m_min, 1e-7) << u.v << ", " << u.w << " cycle " << k;
        ++capped;
      }
    }
  }
  EXPECT_GT(capped, 2);  // the cap bound under several of the commands
}

// With max_returning 1 the free gait returns one leg at a time like the wave gait, and must keep
// its pace: with every leg on the ground while the schedule limits the body, the first in line
// goes at once. Before, the lift rule waited for t_m to come down to the chain's time while the
// limit slowed the body and t_m grew: 18.6 s at 0.03 of the command, 2.35 m in 60 s against the
// wave gait's 3.66 m, on the six-legged walker.
TEST(FreeGait, OneLegAtATimeKeepsThePaceOfTheWave) {
  for (const char* file : {"hexapod-walker.yaml", "hexapod-wheeled.yaml"}) {
    const Robot robot = hexapod(file);
    GaitSpec one = *builtin_gait("free", robot);
    one.max_returning = 1;
    set_allowed_sets(one, robot);
    const Scenario sc = straight(0.3, 60);
    Planner pf(PlannerConfig{robot, one}), pw(PlannerConfig{robot, *builtin_gait("wave", robot)});
    const RunLog free = run_kinematic(pf, sc, "free"), wave = run_kinematic(pw, sc, "wave");
    const RunMetrics mf = compute_metrics(free), mw = compute_metrics(wave);
    EXPECT_EQ(mf.stop_count(), 0) << file;
    EXPECT_GE(mf.distance, 0.98 * mw.distance) << file;
    for (const CycleRecord& r : free.rows) {
      int n = 0;
      for (int i = 0; i < 6; ++i) n += r.out.legs[i].phase != Phase::kSupport;
      ASSERT_LE(n, 1) << file << " t " << r.t;
    }
  }
}

// The margin is the gait's rule at every lift, a single leg lifted with every leg on the ground
// too: with a margin above the default the feet standing near the ends of their strokes would let
// a lift leave less (Chariot III at 0.1 m reached 0.097 m, the wheeled hexapod at 0.3 m 0.29 m,
// before the rule held for single lifts). Every cycle with a leg off the ground keeps the
// minimum; where the leg that must go cannot, another leg first returns to its target
// (LiftReason::kMakeRoom), and the robot keeps walking.
TEST(FreeGait, EveryLiftLeavesTheMarginWhereTheFeetStand) {
  const Robot c3 = chariot3(), hex = hexapod("hexapod-wheeled.yaml");
  struct Case {
    const Robot* robot;
    double margin;
  };
  int made_room = 0, off_ground = 0;
  for (const Case c : {Case{&c3, 0.1}, Case{&hex, 0.2}, Case{&hex, 0.3}}) {
    const GaitSpec g = free_with_margin(*c.robot, c.margin);
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      Planner p(PlannerConfig{*c.robot, g});
      const Scenario sc = random_sequence(seed);
      PlannerInput in;
      PlannerOutput out;
      double distance = 0;
      const int n = c.robot->leg_count();
      for (int k = 0; k * c.robot->cycle_time < sc.duration; ++k) {
        in.command = command_at(sc, k * c.robot->cycle_time);
        p.update(in, out);
        distance += std::abs(out.limited.v) * c.robot->cycle_time;
        if (out.lift_reason == LiftReason::kMakeRoom) ++made_room;
        bool air = false;
        for (int i = 0; i < n; ++i) air = air || out.legs[i].phase != Phase::kSupport;
        if (!air) continue;
        ++off_ground;
        ASSERT_GE(stability_margin(*c.robot, out), c.margin - 1e-9)
            << c.robot->name << ", margin " << c.margin << ", seed " << seed << ", t "
            << k * c.robot->cycle_time;
      }
      EXPECT_GT(distance, 1.0) << c.robot->name << ", margin " << c.margin << ", seed " << seed;
    }
  }
  EXPECT_GT(off_ground, 10000);
  EXPECT_GT(made_room, 0);  // the way out was taken
}

// While legs are in the air the limit runs at most half a spike's step above the full schedule's
// (algorithm.md §16), so that the body does not speed up while a pair swings and fall back when
// it lands: no spike on 30 seeded random sequences (15 without that bound).
TEST(FreeGait, RandomCommandsMakeNoSpikes) {
  int spikes = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    spikes += compute_metrics(run_free(random_sequence(seed))).spike_count();
  }
  EXPECT_EQ(spikes, 0);
}

// On a curve the feet of one side lie at nearly the same distance from the turning centre and move
// at nearly the same speed, so pace's lateral pairs use their strokes together, while a diagonal
// pair joins a fast foot of the outer side to a slow one of the inner side. The free gait's
// partners follow the steady speed of the pairing (algorithm.md §16): after the first returns
// only lateral pairs are ever in the air together, and it keeps pace's yaw rate after 10 s (at
// least 97 %; measured 100.7 %, 99.9 % and 98.1 % on the three curves), well above trot's.
TEST(FreeGait, OnACurveItReturnsTheLegsOfEachSideTogether) {
  for (const Twist curve : {Twist{-0.752, 0.402}, Twist{0.3, 0.3}, Twist{-0.3, 0.5}}) {
    Scenario sc;
    sc.name = "curve";
    sc.duration = 30;
    sc.table = {{0, curve.v, curve.w}, {sc.duration, curve.v, curve.w}};
    const RunLog log = run_free(sc);
    int pairs = 0;
    for (const CycleRecord& r : log.rows) {
      if (r.t < 10) continue;
      LegMask lifted = 0, air = 0;
      for (int i = 0; i < 4; ++i) {
        if (r.out.legs[i].events & kEventLift) lifted |= leg_bit(i);
        if (r.out.legs[i].phase != Phase::kSupport) air |= leg_bit(i);
      }
      pairs += std::popcount(lifted) == 2;
      if (std::popcount(air) < 2) continue;
      EXPECT_TRUE(air == legs({FL, HL}) || air == legs({FR, HR}))
          << curve.v << ", " << curve.w << " at " << r.t << ": in the air " << int(air);
    }
    EXPECT_GT(pairs, 5) << curve.v << ", " << curve.w;
    const auto speed = [&](const RunLog& l) { return integral_speed(l, 10, 30, true) / 20; };
    Planner pace(PlannerConfig{chariot3(), *gait_by_name("pace")});
    Planner trot(PlannerConfig{chariot3(), *gait_by_name("trot")});
    const double v_free = speed(log), v_pace = speed(run_kinematic(pace, sc, "pace")),
                 v_trot = speed(run_kinematic(trot, sc, "trot"));
    EXPECT_GE(v_free, 0.97 * v_pace) << curve.v << ", " << curve.w << ": free " << v_free
                                     << " rad/s, pace " << v_pace;
    EXPECT_GT(v_pace, 1.1 * v_trot) << "a curve on which the pairing matters";
  }
}

// Seeded sequence 54 holds the gentle curve (0.37, -0.15) from 33 s, reached in trot's rhythm
// (diagonal pairs) from the commands before it. When every leg is down the lateral partner of the
// trigger has just landed, so lifting that pace pair at once would slow the returns to come; the
// trigger goes alone and the returns after it leave trot's rhythm (algorithm.md §16). Over the
// held curve from 36 s to 42 s the free gait keeps at least 95 % of pace's distance (measured
// 98 %; 70 % when it stayed in trot's rhythm; trot: 83 %).
TEST(FreeGait, OnAHeldCurveItLeavesTrotsRhythm) {
  const Scenario sc = random_sequence(54);
  ASSERT_NEAR(command_at(sc, 36).v, 0.37, 0.01);  // the held curve
  ASSERT_NEAR(command_at(sc, 41.9).w, -0.15, 0.01);
  Planner pace(PlannerConfig{chariot3(), *gait_by_name("pace")});
  const double d_free = integral_speed(run_free(sc), 36, 42, false);
  const double d_pace = integral_speed(run_kinematic(pace, sc, "pace"), 36, 42, false);
  EXPECT_GE(d_free, 0.95 * d_pace) << d_free << " m against pace's " << d_pace;
}

// A leg lifted for the steady gait it starts is not put down again in the next cycle while the
// command holds (algorithm.md §16): with every leg down it would lift again, and the pair went up
// and down cycle after cycle (in seeds 1-20, 82 returns were back on the ground within three
// cycles of their lift). A return that short is one the command's change cut.
TEST(FreeGait, ALiftIsNotUndoneWhileTheCommandHolds) {
  int short_returns = 0, lifts = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const RunLog log = run_free(random_sequence(seed));
    for (std::size_t k = 1; k + 3 < log.rows.size(); ++k) {
      for (int i = 0; i < 4; ++i) {
        if (!(log.rows[k].out.legs[i].events & kEventLift)) continue;
        ++lifts;
        bool held = true, down = false;
        for (std::size_t j = k + 1; j <= k + 3; ++j) {
          held = held && log.rows[j].command == log.rows[k].command;
          down = down || log.rows[j].out.legs[i].phase == Phase::kSupport;
        }
        if (held && down) ++short_returns;
      }
    }
  }
  EXPECT_GT(lifts, 1000);
  EXPECT_EQ(short_returns, 0);
}

// Legs that swing together land together (algorithm.md §16): when the first of them reaches its
// target the others are put down where they are, as the fixed gaits put a group down. A command
// that changes while a pair swings moves their targets, and the pair otherwise landed apart, the
// one last down holding up the next pair's return.
TEST(FreeGait, LegsThatSwingTogetherTouchDownTogether) {
  int pairs = 0, apart = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const RunLog log = run_free(random_sequence(seed));
    for (std::size_t k = 0; k < log.rows.size(); ++k) {
      LegMask swing = 0;
      for (int i = 0; i < 4; ++i) {
        if (log.rows[k].out.legs[i].events & kEventSwing) swing |= leg_bit(i);
      }
      if (std::popcount(swing) < 2) continue;
      ++pairs;
      // the cycle in which each of them touches down next
      LegArray<std::size_t> down{};
      for (int i = 0; i < 4; ++i) {
        if (!has_leg(swing, i)) continue;
        for (std::size_t j = k; j < log.rows.size(); ++j) {
          if (log.rows[j].out.legs[i].events & kEventTouchdown) {
            down[i] = j;
            break;
          }
        }
      }
      std::size_t first = 0;
      for (int i = 0; i < 4; ++i) {
        if (!has_leg(swing, i)) continue;
        if (first == 0) first = down[i];
        if (down[i] != first) ++apart;
      }
    }
  }
  EXPECT_GT(pairs, 100);
  EXPECT_EQ(apart, 0);
}

// A foot being put down when the command turns lands where it is, often near its limit under the
// new command. With the improved rules the free gait sends it back up to swing to its new target
// when that lets the cycle's limit rise (algorithm.md §16, "Lifted again"). Five changes of
// command, each at every cycle of 3 s: wherever feet are placing when the direction turns, short
// of their new targets by more than a cycle's swing, the cycle's scale with them lifted again
// (the same state with them lifting, their one chance used) is compared with the scale with them
// landing (their chance used): in these changes they go back up exactly when the first is higher
// (the limit is weighed before the cycle's lift rule, which can lower the cycle's scale after
// it). Those that go back up land nearer their targets than where they stood, the return within
// its bound, T_up + T_down longer than the fixed gaits'.
TEST(FreeGait, AFootPlacingGoesBackUpWhenThatIsFaster) {
  const Robot robot = chariot3();
  const PlannerConfig config{robot, *builtin_gait("free", robot)};
  ASSERT_EQ(config.rules, PlannerRules::kImproved);
  const ReturnSpec& r = robot.ret;
  const double dt = robot.cycle_time;
  const double extra = r.lift_height / r.lift_speed + r.lift_height / r.place_speed;
  EXPECT_NEAR(
      Planner(config).return_time_bound(),
      Planner(PlannerConfig{robot, *builtin_gait("trot", robot)}).return_time_bound() + extra,
      1e-12);
  const std::pair<Twist, Twist> changes[] = {{{-0.5, -0.3}, {0.0, 0.8}},
                                             {{0.6, 0.0}, {0.7, 0.2}},
                                             {{0.4, 0.6}, {0.4, -0.6}},
                                             {{0.0, -0.8}, {-0.6, 0.0}},
                                             {{0.3, 0.0}, {0.0, 0.4}}};
  int taken = 0, refused = 0;
  for (const auto& [from, to] : changes) {
    for (int n = 200; n < 300; ++n) {
      Planner p(config);
      PlannerInput in;
      PlannerOutput out;
      LegArray<int> lifted_at{};  // the cycle of each leg's last lift
      in.command = from;
      for (int k = 0; k < n; ++k) {
        p.update(in, out);
        for (int i = 0; i < 4; ++i) {
          if (out.legs[i].events & kEventLift) lifted_at[i] = k;
        }
      }
      const PlannerState before = p.state();
      in.command = to;
      p.update(in, out);
      // the feet that could go back up: placing (not yet lifted again, with swing time left; the
      // turn frees those put down short on purpose before it), short of their new targets
      LegMask could = 0, again = 0;
      for (int i = 0; i < 4; ++i) {
        const PlannerLegState& leg = before.legs[i];
        if (leg.phase == Phase::kPlacing && leg.height > 0 && !leg.lifted_again &&
            leg.swing_elapsed < p.swing_time_bound() - 1e-9 &&
            norm(out.legs[i].target_landing_point - leg.foot) > r.swing_speed * dt) {
          could |= leg_bit(i);
        }
        if (out.legs[i].events & kEventLiftAgain) again |= leg_bit(i);
      }
      EXPECT_EQ(again & ~could, 0) << "n " << n;
      if (could == 0) continue;
      // the two plans of this cycle, each with the feet's one chance used
      PlannerState landing = before, lifting = before;
      for (int i = 0; i < 4; ++i) {
        if (!has_leg(could, i)) continue;
        landing.legs[i].lifted_again = true;
        lifting.legs[i].lifted_again = true;
        lifting.legs[i].put_down_short = false;  // (the turn frees it)
        lifting.legs[i].phase = Phase::kLifting;
      }
      PlannerOutput o_landing, o_lifting;
      Planner q(config);
      q.set_state(landing);
      q.update(in, o_landing);
      q.set_state(lifting);
      q.update(in, o_lifting);
      const bool faster = o_lifting.scale > o_landing.scale + 1e-6;
      EXPECT_EQ(again != 0, faster) << "n " << n << ": " << o_lifting.scale << " lifted again, "
                                    << o_landing.scale << " landing";
      if (again == 0) {
        ++refused;
        continue;
      }
      ++taken;
      EXPECT_EQ(again, could);
      EXPECT_NEAR(out.scale, o_lifting.scale, 1e-12);
      LegArray<Vec2> stood_at{}, first_target{};
      for (int i = 0; i < 4; ++i) {
        if (!has_leg(again, i)) continue;
        EXPECT_TRUE(p.state().legs[i].lifted_again);
        stood_at[i] = before.legs[i].foot;
        first_target[i] = out.legs[i].target_landing_point;
      }
      // the feet swing on toward their targets and land; the command is held
      LegMask down = 0;
      for (int k = n + 1; k < n + 200 && down != again; ++k) {
        const PlannerOutput last = out;
        p.update(in, out);
        for (int i = 0; i < 4; ++i) {
          if (!has_leg(again & ~down, i)) continue;
          EXPECT_FALSE(out.legs[i].events & kEventLiftAgain) << "twice in a return";
          if (!(out.legs[i].events & kEventTouchdown)) continue;
          down |= leg_bit(i);
          const Vec2 at{out.legs[i].foot.x, out.legs[i].foot.y};
          EXPECT_LT(norm(at - last.legs[i].target_landing_point),
                    norm(stood_at[i] - first_target[i]))
              << "n " << n << " leg " << i;
          // it lifted at the start of cycle lifted_at and stands from within cycle k
          EXPECT_LE((k - lifted_at[i]) * dt, p.return_time_bound() + dt) << "n " << n;
        }
      }
      EXPECT_EQ(down, again) << "n " << n;
    }
  }
  // both answers were given
  EXPECT_GE(taken, 10);
  EXPECT_GE(refused, 5);
  std::printf("feet placing at a turn: lifted again in %d cases, left to land in %d\n", taken,
              refused);
}

// paper-fig12: no stop, no spike, and at least the distance of the better of trot and pace.
TEST(FreeGait, PaperFig12KeepsMovingAndGoesFurther) {
  const Scenario sc =
      load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/paper-fig12.yaml");
  const RunMetrics m = compute_metrics(run_free(sc));
  EXPECT_EQ(m.stop_count(), 0);
  EXPECT_EQ(m.spike_count(), 0);
  EXPECT_EQ(m.workspace_violations, 0);
  double better = 0;
  for (const char* g : {"trot", "pace"}) {
    Planner p(PlannerConfig{chariot3(), *gait_by_name(g)});
    better = std::max(better, compute_metrics(run_kinematic(p, sc, g)).distance);
  }
  EXPECT_GE(m.distance, better);
}

}  // namespace
}  // namespace pedgait
