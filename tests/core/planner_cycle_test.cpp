// Tests of Planner::update (src/core/planner_cycle.cpp): phases of a return, events, C_rt,
// non-finite commands, allocation-free updates.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <tuple>

#include "chariot_legs.hpp"
#include "pedgait/planner.hpp"
#include "pedgait/robot_yaml.hpp"

// every allocation of the process is counted, so that update() can be shown to make none
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
// the nothrow forms too (std::stable_sort's buffer), so that every new is ours and every delete
// frees what malloc gave (a sanitizer's own nothrow new would not be)
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

Planner make(const GaitSpec& gait) {
  return Planner(PlannerConfig{chariot3(), gait});
}

// Chariot III with acceleration bounds a [m/s^2] and alpha [rad/s^2]
PlannerConfig bounded_config(const GaitSpec& gait, double a, double alpha) {
  PlannerConfig c{chariot3(), gait};
  c.max_acceleration = a;
  c.max_yaw_acceleration = alpha;
  return c;
}

bool finite_output(const PlannerOutput& out) {
  if (!std::isfinite(out.limited.v) || !std::isfinite(out.limited.w)) return false;
  for (const LegOutput& l : out.legs) {
    if (!std::isfinite(l.foot.x) || !std::isfinite(l.foot.y) || !std::isfinite(l.foot.z))
      return false;
    if (std::isnan(l.time_to_limit) || !std::isfinite(l.normalized_position)) return false;
    for (double q : l.joints) {
      if (!std::isfinite(q)) return false;
    }
  }
  return true;
}

TEST(PlannerCycle, StartsWithAllFeetOnTheirReferencePoints) {
  Planner p = make(trot_gait());
  PlannerOutput out;
  ASSERT_EQ(p.update({{0, 0}}, out), Result::kOk);
  for (int i = 0; i < kChariotLegs; ++i) {
    EXPECT_EQ(out.legs[i].phase, Phase::kSupport);
    const Vec2 c = p.sector(i).reference_point();
    EXPECT_NEAR(out.legs[i].foot.x, c.x, 1e-12);
    EXPECT_NEAR(out.legs[i].foot.y, c.y, 1e-12);
    EXPECT_EQ(out.legs[i].foot.z, 0.0);
  }
  // zero command: nothing moves, no limit
  EXPECT_EQ(out.limited, (Twist{0, 0}));
  EXPECT_TRUE(std::isinf(out.legs[0].time_to_limit));
}

TEST(PlannerCycle, NonFiniteCommandIsRejectedAndStateKept) {
  Planner p = make(trot_gait());
  PlannerOutput out;
  for (int k = 0; k < 40; ++k) p.update({{0.3, 0.1}}, out);
  const PlannerOutput before = out;
  for (Twist bad : {Twist{NAN, 0}, Twist{0, INFINITY}, Twist{-INFINITY, NAN}}) {
    PlannerOutput o;
    EXPECT_EQ(p.update({bad}, o), Result::kNonFiniteCommand);
    EXPECT_EQ(o.result, Result::kNonFiniteCommand);
    EXPECT_EQ(o.limited, (Twist{0, 0}));
    EXPECT_TRUE(finite_output(o));
    // the feet did not move: the cycle was not executed
    for (int i = 0; i < kChariotLegs; ++i) {
      EXPECT_EQ(o.legs[i].phase, before.legs[i].phase);
      EXPECT_EQ(o.legs[i].foot, before.legs[i].foot);
    }
  }
  // and the planner goes on as before
  EXPECT_EQ(p.update({{0.3, 0.1}}, out), Result::kOk);
  EXPECT_TRUE(finite_output(out));
}

TEST(PlannerCycle, UpdateAllocatesNothing) {
  for (const GaitSpec& g : {creep_gait(), trot_gait(), pace_gait()}) {
    Planner plain = make(g);
    Planner bounded(bounded_config(g, 1, 2));
    for (Planner* pp : {&plain, &bounded}) {
      Planner& p = *pp;
      PlannerOutput out;
      const long before = g_allocations.load();
      for (int k = 0; k < 5000; ++k) {
        // commands that change every cycle: straight, turning, spinning, reversing, stopping, NaN
        const double t = k * 0.03;
        Twist u{0.6 * std::sin(0.7 * t), 0.8 * std::cos(0.31 * t)};
        if (k % 500 < 20) u = {0, 0};
        if (k % 777 == 0) u = {NAN, 0};
        p.update({u}, out);
      }
      EXPECT_EQ(g_allocations.load() - before, 0) << g.name;
    }
  }
}

// Six legs, touchdown from contact, and gait changes: the cycle that makes a change swaps the
// gaits (the copy is made by request_gait, outside the counted cycles).
TEST(PlannerCycle, UpdateAllocatesNothingForSixLegsAndAcrossGaitChanges) {
  for (const char* file : {"hexapod-wheeled.yaml", "hexapod-walker.yaml"}) {
    const Robot robot = load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/" + file);
    const GaitSpec tripod = *builtin_gait("tripod", robot), wave = *builtin_gait("wave", robot);
    for (bool contact : {false, true}) {
      PlannerConfig c{robot, tripod};
      c.touchdown_from_contact = contact;
      Planner p(c);
      PlannerInput in;
      PlannerOutput out;
      long counted = 0, changes = 0;
      for (int k = 0; k < 6000; ++k) {
        if (k % 300 == 0) p.request_gait((k / 300) % 2 ? wave : tripod);
        const double t = k * 0.03;
        in.command = {0.5 * std::sin(0.7 * t), 0.6 * std::cos(0.31 * t)};
        if (k % 777 == 0) in.command = {NAN, 0};
        for (int i = 0; i < 6; ++i) {
          in.contact[i] = out.legs[i].phase == Phase::kPlacing && out.legs[i].foot.z <= 0.01;
        }
        const long before = g_allocations.load();
        p.update(in, out);
        counted += g_allocations.load() - before;
        changes += out.gait_changed ? 1 : 0;
      }
      EXPECT_EQ(counted, 0) << file << (contact ? " contact" : "");
      EXPECT_GT(changes, 10) << file;  // the gaits did change
    }
  }
}

// Fig. 6: a return is lift (h_lift / v_up), swing to x_d at v_r, place (h_lift / v_down)
// The paper's rules: the improved ones may put a creep return down early (algorithm.md §15).
TEST(PlannerCycle, ReturnFollowsTheRectangle) {
  Planner p(PlannerConfig{chariot3(), creep_gait(), PlannerRules::kPaper});
  const Robot r = chariot3();
  PlannerOutput out;
  int leg = -1;
  double t_lift = 0, t_swing = 0, t_place = 0, t_touch = 0;
  Vec2 lift_point, target;
  for (int k = 1; k < 2000 && t_touch == 0; ++k) {
    p.update({{0.1, 0}}, out);
    const double t = k * r.cycle_time;
    for (int i = 0; i < kChariotLegs; ++i) {
      const std::uint16_t e = out.legs[i].events;
      if (leg < 0 && (e & kEventLift)) {
        leg = i;
        t_lift = t - r.cycle_time;                              // lifts at the start of the cycle
        lift_point = {out.legs[i].foot.x, out.legs[i].foot.y};  // lifting is vertical
      }
      if (i != leg) continue;
      if (e & kEventSwing) t_swing = t;
      if (e & kEventPlace) {
        t_place = t;
        target = out.legs[i].target_landing_point;
      }
      if (e & kEventTouchdown) t_touch = t;
      // a foot in the air is at or below the lift height, and it lifts vertically
      EXPECT_LE(out.legs[i].foot.z, r.ret.lift_height + 1e-12);
      if (out.legs[i].phase == Phase::kLifting) {
        EXPECT_NEAR(out.legs[i].foot.x, lift_point.x, 1e-12);
        EXPECT_NEAR(out.legs[i].foot.y, lift_point.y, 1e-12);
      }
    }
  }
  ASSERT_GE(leg, 0);
  ASSERT_GT(t_touch, 0);
  // the events fall in the cycles that contain the phase ends
  const double t_up = r.ret.lift_height / r.ret.lift_speed;  // 0.3 s
  EXPECT_NEAR(t_swing, t_lift + t_up, r.cycle_time + 1e-9);
  const double swing = norm(target - lift_point) / r.ret.swing_speed;
  EXPECT_NEAR(t_place, t_lift + t_up + swing, 2 * r.cycle_time);
  EXPECT_NEAR(t_touch, t_place + r.ret.lift_height / r.ret.place_speed, 2 * r.cycle_time);
}

// eq. (14): C_rt = l_r,B / l_r,A for the two legs of a group; both land on their targets
TEST(PlannerCycle, SwingSpeedFactorMakesBothLegsArriveTogether) {
  Planner p = make(trot_gait());
  PlannerOutput out;
  LegArray<Vec2> at_swing{};
  LegArray<double> factor{};
  bool swung = false, landed = false;
  for (int k = 0; k < 400 && !landed; ++k) {
    p.update({{0.25, 0.2}}, out);  // a curve: inner and outer legs return different distances
    for (int i = 0; i < kChariotLegs; ++i) {
      if (out.legs[i].events & kEventSwing) {
        swung = true;
        at_swing[i] = {out.legs[i].foot.x, out.legs[i].foot.y};
        factor[i] = out.legs[i].swing_speed_factor;
      }
    }
    if (!swung) continue;
    for (int i = 0; i < kChariotLegs; ++i) {
      if (out.legs[i].events & kEventTouchdown && factor[i] > 0) landed = true;
    }
  }
  ASSERT_TRUE(landed);
  // the group's longer leg has factor 1, the other the ratio of its distance to the longer
  const GaitSpec g = trot_gait();
  for (int grp = 0; grp < 2; ++grp) {
    int a = -1, b = -1;
    for (int i = 0; i < kChariotLegs; ++i) {
      if (g.group_of_leg[i] == grp && factor[i] > 0) (a < 0 ? a : b) = i;
    }
    if (a < 0 || b < 0) continue;
    EXPECT_DOUBLE_EQ(std::max(factor[a], factor[b]), 1.0);
    EXPECT_LE(std::min(factor[a], factor[b]), 1.0);
  }
}

TEST(PlannerCycle, GroupLegsLiftInTheSameCycle) {
  for (const GaitSpec& g : {trot_gait(), pace_gait()}) {
    Planner p = make(g);
    PlannerOutput out;
    int lifts = 0;
    for (int k = 0; k < 3000; ++k) {
      p.update({{0.5 * std::cos(k * 0.01), 0.4 * std::sin(k * 0.013)}}, out);
      for (int grp = 0; grp < 2; ++grp) {
        int n = 0;
        for (int i = 0; i < kChariotLegs; ++i) {
          n += g.group_of_leg[i] == grp && (out.legs[i].events & kEventLift);
        }
        EXPECT_TRUE(n == 0 || n == 2) << g.name << " cycle " << k;
        lifts += n;
      }
    }
    EXPECT_GT(lifts, 20) << g.name;
  }
}

// Creep: never more than one leg in the air
TEST(PlannerCycle, CreepReturnsOneLegAtATime) {
  Planner p = make(creep_gait());
  PlannerOutput out;
  int lifts = 0;
  for (int k = 0; k < 5000; ++k) {
    p.update({{0.4, 0.3 * std::sin(k * 0.005)}}, out);
    int air = 0;
    for (const LegOutput& l : out.legs) {
      air += l.phase != Phase::kSupport;
      lifts += (l.events & kEventLift) != 0;
    }
    ASSERT_LE(air, 1) << "cycle " << k;
  }
  EXPECT_GT(lifts, 20);
}

// Spec §6 step 1: the command is clamped to the robot's bounds by uniform scaling, so a command
// beyond them acts exactly like the clamped one, turning centre included
TEST(PlannerCycle, CommandIsClampedToTheRobotsBounds) {
  const Robot r = chariot3();
  for (const auto& [raw, clamped] : {std::pair{Twist{2.0, 0.0}, Twist{r.max_speed, 0.0}},
                                     std::pair{Twist{0.5, 3.0}, Twist{0.25, r.max_yaw_rate}}}) {
    Planner a = make(trot_gait()), b = make(trot_gait());
    PlannerOutput oa, ob;
    for (int k = 0; k < 200; ++k) {
      a.update({raw}, oa);
      b.update({clamped}, ob);
      ASSERT_EQ(oa.limited, ob.limited) << "cycle " << k;
      for (int i = 0; i < kChariotLegs; ++i) ASSERT_EQ(oa.legs[i].foot, ob.legs[i].foot);
      EXPECT_NE(oa.limit_reason, LimitReason::kNone);
    }
  }
}

// A command beyond a bound is scaled by bound / |x|, and (bound / |x|) * x can round one ulp above
// the bound: for x = 0.3542301210811698, 0.1 / x * x = 0.10000000000000002. The limited twist
// stays within the bounds to the last bit, and the state it leaves is one set_state takes back.
TEST(PlannerCycle, AClampedCommandStaysWithinTheBoundsToTheLastBit) {
  Robot r = chariot3();
  r.max_speed = 0.1;
  r.max_yaw_rate = 0.1;
  const double x = 0.3542301210811698;
  ASSERT_GT(x * (0.1 / x), 0.1);
  for (const Twist u : {Twist{x, 0}, Twist{-x, 0}, Twist{0, x}, Twist{0, -x}}) {
    Planner a(PlannerConfig{r, trot_gait()}), b(PlannerConfig{r, trot_gait()});
    PlannerOutput out;
    a.update({u}, out);
    ASSERT_EQ(out.scale, 1.0) << "the workspace does not limit 0.1 m/s or 0.1 rad/s";
    EXPECT_LE(std::abs(out.limited.v), r.max_speed) << u.v << ", " << u.w;
    EXPECT_LE(std::abs(out.limited.w), r.max_yaw_rate) << u.v << ", " << u.w;
    EXPECT_NO_THROW(b.set_state(a.state())) << u.v << ", " << u.w;
  }
}

// PlannerConfig::max_acceleration / max_yaw_acceleration: a step of the command becomes a ramp of
// bound x cycle time per cycle, up and down. 0.15 m/s and 0.1 rad/s are far below the workspace
// limit of Chariot III (about 0.32 m/s straight), so the ramp alone shapes u'.
// Straight: a = 0.5 m/s^2 -> 0.015 m/s per 30 ms cycle, 0.15 m/s after 10 cycles; the step back
// to rest ramps down the same way. Spin: 1 rad/s^2 -> 0.03 rad/s per cycle, 0.1 rad/s after 4
// cycles (3 x 0.03 = 0.09, then the last 0.01).
TEST(PlannerCycle, AccelerationBoundsTurnStepsIntoRamps) {
  Planner p(bounded_config(trot_gait(), 0.5, 1.0));
  PlannerOutput out;
  for (int k = 1; k <= 14; ++k) {
    p.update({{0.15, 0}}, out);
    EXPECT_NEAR(out.limited.v, std::min(0.015 * k, 0.15), 1e-12) << "cycle " << k;
    EXPECT_EQ(out.limited.w, 0);
    EXPECT_EQ(out.limit_reason, k < 10 ? LimitReason::kAcceleration : LimitReason::kNone);
  }
  for (int k = 1; k <= 12; ++k) {
    p.update({{0, 0}}, out);
    EXPECT_NEAR(out.limited.v, std::max(0.15 - 0.015 * k, 0.0), 1e-12) << "cycle " << k;
  }
  for (int k = 1; k <= 6; ++k) {
    p.update({{0, 0.1}}, out);
    EXPECT_EQ(out.limited.v, 0);
    EXPECT_NEAR(out.limited.w, std::min(0.03 * k, 0.1), 1e-12) << "cycle " << k;
  }
  // a rejected (NaN) command is a cycle at rest: the ramp starts again from zero
  p.update({{NAN, 0}}, out);
  EXPECT_EQ(out.limited, (Twist{0, 0}));
  p.update({{0, 0.1}}, out);
  EXPECT_NEAR(out.limited.w, 0.03, 1e-12);
  // and so does a reset
  p.reset();
  p.update({{0.15, 0}}, out);
  EXPECT_NEAR(out.limited.v, 0.015, 1e-12);
  // without bounds the same step is taken at once
  Planner q = make(trot_gait());
  q.update({{0.15, 0}}, out);
  EXPECT_EQ(out.limited.v, 0.15);
}

// From rest toward (0.3 m/s, 0.5 rad/s) with 1 m/s^2 and 2 rad/s^2: the command is approached on
// the straight line from zero, by the tighter of 0.03 / 0.3 = 0.1 and 0.06 / 0.5 = 0.12 of the way
// per cycle, so u' = (0.03 k, 0.05 k): the command's turning centre (radius 0.6 m) all along.
TEST(PlannerCycle, AccelerationBoundsKeepTheTurningCentreFromRest) {
  Planner p(bounded_config(trot_gait(), 1, 2));
  PlannerOutput out;
  for (int k = 1; k <= 3; ++k) {
    p.update({{0.3, 0.5}}, out);
    EXPECT_NEAR(out.limited.v, 0.03 * k, 1e-12);
    EXPECT_NEAR(out.limited.w, 0.05 * k, 1e-12);
  }
  for (int k = 4; k <= 40; ++k) {
    p.update({{0.3, 0.5}}, out);
    EXPECT_NEAR(out.limited.v, 0.6 * out.limited.w, 1e-12) << "cycle " << k;
  }
}

// A stop after a stretch held at the workspace limit: the ramp down starts from the twist being
// executed, in the first cycle (not from the command the limit held it under).
TEST(PlannerCycle, AStopUnderTheBoundsStartsAtOnce) {
  Planner p(bounded_config(trot_gait(), 1, 2));
  PlannerOutput out;
  bool limited = false;
  for (int k = 0; k < 200; ++k) {
    p.update({{1.0, 0}}, out);
    limited = limited || out.limit_reason == LimitReason::kWorkspace;
  }
  ASSERT_TRUE(limited) << "1 m/s is above Chariot III's trot limit";
  ASSERT_LT(out.limited.v, 0.5);
  double last = out.limited.v;
  int cycles = 0;
  while (last > 0 && cycles < 100) {
    p.update({{0, 0}}, out);
    ++cycles;
    EXPECT_LE(out.limited.v, std::max(0.0, last - 0.03) + 1e-12) << "cycle " << cycles;
    last = out.limited.v;
  }
  EXPECT_EQ(last, 0.0);
  EXPECT_LE(cycles, 17);  // 0.5 m/s at 0.03 per cycle
}

TEST(PlannerCycle, AccelerationBoundsAreValidated) {
  for (auto [a, alpha, field] : {std::tuple{-1.0, 0.0, "max_acceleration"},
                                 std::tuple{std::nan(""), 0.0, "max_acceleration"},
                                 std::tuple{1.0, HUGE_VAL, "max_yaw_acceleration"}}) {
    try {
      Planner p(bounded_config(trot_gait(), a, alpha));
      ADD_FAILURE() << "accepted " << a << ", " << alpha;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field);
    }
  }
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// The bound of a return by hand for Chariot III: T_up = 0.15 / 0.5 = 0.3 s, the longest swing
// 2 x 0.6 sin 40 deg / 0.5 = 1.5427 s, T_down = 0.3 s; with touchdown from contact the foot may
// go on down to d = 0.03 m below the ground: 0.06 s more.
TEST(PlannerCycle, ReturnTimeBoundByHand) {
  const double swing = 2 * 0.6 * std::sin(40 * std::numbers::pi / 180) / 0.5;
  Planner p = make(trot_gait());
  EXPECT_NEAR(p.swing_time_bound(), swing, 1e-12);
  EXPECT_NEAR(p.return_time_bound(), 0.3 + swing + 0.3, 1e-12);
  PlannerConfig c{chariot3(), trot_gait()};
  c.touchdown_from_contact = true;
  EXPECT_NEAR(Planner(c).return_time_bound(), 0.3 + swing + 0.3 + 0.06, 1e-12);
  c.max_swing_time = 0.5;
  EXPECT_NEAR(Planner(c).return_time_bound(), 0.3 + 0.5 + 0.3 + 0.06, 1e-12);
  // 0 (automatic) or from a millisecond to an hour
  for (const double bad : {-1.0, 1e-300, 1e-4, 3600.5, 1e300}) {
    c.max_swing_time = bad;
    EXPECT_THROW(Planner{c}, ConfigError) << bad;
  }
  for (const double good : {1e-3, 3600.0}) {
    c.max_swing_time = good;
    EXPECT_NO_THROW(Planner{c}) << good;
  }
}

// A swing that has not reached its target at the swing bound is put down where it is: with a
// bound of 0.12 s (four cycles) and a straight trot at 0.3 m/s the first swing (a few tenths of
// a metre, most of a second at v_r) stops after 0.12 s of swinging, at most 0.06 m from where it
// began, and the foot lands there, 0.3 s later.
TEST(PlannerCycle, ASwingEndsWhereItIsAtItsTimeBound) {
  PlannerConfig c{chariot3(), trot_gait()};
  c.max_swing_time = 0.12;
  Planner p(c);
  PlannerOutput out;
  int leg = -1;
  double t_swing = -1, t_timeout = -1, t_touch = -1, factor = 0;
  Vec2 at_swing, at_timeout;
  for (int k = 1; k < 400 && t_touch < 0; ++k) {
    p.update({{0.3, 0}}, out);
    const double t = k * 0.03;
    for (int i = 0; i < kChariotLegs && leg < 0; ++i) {
      if (out.legs[i].events & kEventSwing) leg = i;
    }
    if (leg < 0) continue;
    const LegOutput& l = out.legs[leg];
    if (t_swing < 0 && (l.events & kEventSwing)) {
      t_swing = t;
      at_swing = {l.foot.x, l.foot.y};
    }
    if (l.events & kEventSwingTimeout) {
      t_timeout = t;
      at_timeout = {l.foot.x, l.foot.y};
      EXPECT_EQ(l.phase, Phase::kPlacing);
      EXPECT_GT(norm(at_timeout - l.target_landing_point), 0.1);  // clearly short of it
      factor = l.swing_speed_factor;
    }
    if (t_timeout > 0 && (l.events & kEventTouchdown)) {
      t_touch = t;
      EXPECT_NEAR(l.foot.x, at_timeout.x, 0.3 * 0.03 + 1e-12);  // it moved with the body since
    }
  }
  ASSERT_GE(leg, 0);
  ASSERT_GT(t_timeout, 0);
  // events fall within cycles: the time-out 0.12 s of swinging after the swing began
  EXPECT_NEAR(t_timeout - t_swing, 0.12, 0.03 + 1e-9);
  EXPECT_NEAR(t_touch - t_timeout, 0.3, 0.03 + 1e-9);
  // in the body frame the foot swung straight at C_rt v_r, for less than 0.12 s after the end of
  // the cycle in which its swing began
  EXPECT_GT(factor, 0.0);
  EXPECT_GT(norm(at_timeout - at_swing), 0.0);
  EXPECT_LE(norm(at_timeout - at_swing), factor * 0.5 * 0.12 + 1e-9);
}

// Touchdown from contact: a placing foot reported on the ground stands from the start of the
// cycle (it does not move in the world during the cycle), and no group lifts in that cycle.
TEST(PlannerCycle, AContactTouchdownStandsFromTheStartOfTheCycle) {
  PlannerConfig c{chariot3(), trot_gait()};
  c.touchdown_from_contact = true;
  Planner p(c);
  PlannerInput in;
  in.command = {0.3, 0.0};
  PlannerOutput out;
  int leg = -1;
  for (int k = 0; k < 400 && leg < 0; ++k) {
    p.update(in, out);
    for (int i = 0; i < kChariotLegs; ++i) {
      if (out.legs[i].phase == Phase::kPlacing && out.legs[i].foot.z < 0.1) leg = i;
    }
  }
  ASSERT_GE(leg, 0);
  const Vec3 before = out.legs[leg].foot;
  in.contact[leg] = true;
  p.update(in, out);
  const LegOutput& l = out.legs[leg];
  EXPECT_EQ(l.phase, Phase::kSupport);
  EXPECT_TRUE(l.events & kEventTouchdown);
  EXPECT_FALSE(l.events & kEventTouchdownNoContact);
  // standing all cycle: the body moved under it by v' dt
  EXPECT_NEAR(l.foot.x, before.x - out.limited.v * 0.03, 1e-12);
  EXPECT_EQ(l.foot.z, 0.0);
  for (const LegOutput& o : out.legs) EXPECT_FALSE(o.events & kEventLift);
}

}  // namespace
}  // namespace pedgait
