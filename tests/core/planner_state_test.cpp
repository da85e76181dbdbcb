// Tests of Planner::state and Planner::set_state (src/core/planner_state.cpp): a planner started
// from another's state goes on as that one does; states the planner cannot be in are refused,
// naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <utility>

#include "chariot_legs.hpp"
#include "pedgait/planner.hpp"
#include "pedgait/robot_yaml.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

// The same output, bit for bit: a restored planner is the planner it came from.
void expect_same(const PlannerOutput& a, const PlannerOutput& b, int n, int k) {
  ASSERT_EQ(a.result, b.result) << "cycle " << k;
  EXPECT_EQ(a.limited.v, b.limited.v) << "cycle " << k;
  EXPECT_EQ(a.limited.w, b.limited.w) << "cycle " << k;
  EXPECT_EQ(a.scale, b.scale) << "cycle " << k;
  EXPECT_EQ(a.limiting_leg, b.limiting_leg) << "cycle " << k;
  EXPECT_EQ(a.lift_trigger, b.lift_trigger) << "cycle " << k;
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(a.legs[i].phase, b.legs[i].phase) << "cycle " << k << " leg " << i;
    EXPECT_EQ(a.legs[i].events, b.legs[i].events) << "cycle " << k << " leg " << i;
    EXPECT_EQ(a.legs[i].foot.x, b.legs[i].foot.x) << "cycle " << k << " leg " << i;
    EXPECT_EQ(a.legs[i].foot.y, b.legs[i].foot.y) << "cycle " << k << " leg " << i;
    EXPECT_EQ(a.legs[i].foot.z, b.legs[i].foot.z) << "cycle " << k << " leg " << i;
    EXPECT_EQ(a.legs[i].time_to_limit, b.legs[i].time_to_limit) << "cycle " << k << " leg " << i;
  }
}

Robot robot_file(const std::string& name) {
  return load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/" + name);
}

// Run a planner on random commands (held for 30 cycles, and for 250: beyond the window of rule
// 3's hedge; stops and reversals among them), copy its state into a fresh planner every 197th
// cycle (in any phase), and run both on under the same inputs: they agree bit for bit on every
// later cycle, for every robot, gait (the free gait's choices part at the slightest difference),
// rules and mode. The support feet's trajectories are part of the state: found anew from the
// foot they differ in the last bits, and the free gait's restored planners once lifted other
// legs within a few cycles.
TEST(PlannerState, APlannerStartedFromAStateGoesOnAsTheOriginalBitForBit) {
  for (const Robot& robot :
       {chariot3(), robot_file("hexapod-walker.yaml"), robot_file("hexapod-wheeled.yaml")}) {
    const int n = robot.leg_count();
    for (const std::string& gait : builtin_gait_names(robot)) {
      for (const PlannerRules rules : {PlannerRules::kPaper, PlannerRules::kImproved}) {
        for (const bool contact : {false, true}) {
          for (const int hold : {30, 250}) {
            SCOPED_TRACE(robot.name + " " + gait + (rules == PlannerRules::kPaper ? " paper" : "") +
                         (contact ? " contact" : "") + " hold " + std::to_string(hold));
            PlannerConfig c{robot, *builtin_gait(gait, robot)};
            c.rules = rules;
            c.touchdown_from_contact = contact;
            c.max_acceleration = contact ? 1.0 : 0.0;
            c.max_yaw_acceleration = contact ? 2.0 : 0.0;
            Planner a(c);
            std::mt19937_64 rng(21);
            std::uniform_real_distribution<double> v(-0.6, 0.6), w(-1.2, 1.2), unit(0, 1);
            const auto command = [&](std::mt19937_64& r) {
              const double pick = unit(r);
              // a stop now and then: l, l_max at rest come from the last direction
              return pick < 0.1 ? Twist{0, 0} : Twist{v(r), w(r)};
            };
            PlannerInput in;
            PlannerOutput oa, ob;
            Twist u{0.3, 0};
            for (int k = 0; k < 1000; ++k) {
              if (k % hold == 0) u = command(rng);
              in.command = u;
              for (int i = 0; i < n; ++i) in.contact[i] = unit(rng) < 0.3;
              a.update(in, oa);
              if (k % 197 != 73) continue;
              Planner b(c);
              b.set_state(a.state());
              Planner a2 = a;
              std::mt19937_64 rng2(k);
              Twist u2 = u;
              for (int j = 0; j < 600; ++j) {
                // the command of the restore held on for a while: a change of direction finds
                // every trajectory anew
                if ((j + hold / 2) % hold == 0) u2 = command(rng2);
                in.command = u2;
                for (int i = 0; i < n; ++i) in.contact[i] = unit(rng2) < 0.3;
                a2.update(in, oa);
                b.update(in, ob);
                expect_same(oa, ob, n, j);
                if (::testing::Test::HasFailure()) return;
              }
            }
          }
        }
      }
    }
  }
}

// The trajectory a state carries is a hint that holds only for its foot: a state whose foot was
// moved, or whose trajectory is not the foot's (NaN, another length), is taken with the
// trajectory found anew from the foot, as from a state made by hand.
TEST(PlannerState, ACarriedTrajectoryThatIsNotTheFootsIsFoundAnew) {
  const PlannerConfig c{chariot3(), *builtin_gait("trot", chariot3())};
  Planner a(c);
  PlannerInput in;
  in.command = {0.2, 0};
  PlannerOutput oa, ob;
  for (int k = 0; k < 15; ++k) a.update(in, oa);
  const PlannerState sa = a.state();
  int leg = 0;  // a support foot
  while (leg < kChariotLegs && sa.legs[leg].phase != Phase::kSupport) ++leg;
  ASSERT_LT(leg, kChariotLegs);
  ASSERT_TRUE(sa.legs[leg].has_trajectory);
  // a hand-made state without trajectories starts from the trajectories of its feet: the ones
  // carried agree with them within the tolerance
  PlannerState bare = sa;
  for (int i = 0; i < kChariotLegs; ++i) bare.legs[i].has_trajectory = false;
  Planner fresh(c);
  fresh.set_state(bare);
  const PlannerState sf = fresh.state();
  EXPECT_FALSE(sf.legs[leg].has_trajectory);  // no cycle yet: found at the next one
  for (int which = 0; which < 3; ++which) {
    PlannerState edited = sa;
    Trajectory& t = edited.legs[leg].trajectory;
    if (which == 0) t.l = std::numeric_limits<double>::quiet_NaN();
    if (which == 1) t.l += 0.01;
    if (which == 2) edited.legs[leg].foot.x += 0.001;  // the foot moved: its own trajectory
    SCOPED_TRACE(which);
    Planner b(c);
    ASSERT_NO_THROW(b.set_state(edited));
    Planner by_hand(c);
    PlannerState made = edited;
    made.legs[leg].has_trajectory = false;
    by_hand.set_state(made);
    // the edited leg's trajectory is found anew: the planner goes on as one given none for it
    for (int j = 0; j < 200; ++j) {
      by_hand.update(in, oa);
      b.update(in, ob);
      expect_same(oa, ob, kChariotLegs, j);
      ASSERT_FALSE(std::isnan(ob.legs[leg].l)) << j;
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(PlannerState, StatesThePlannerCannotBeInAreRefusedNamingTheField) {
  Planner p(PlannerConfig{chariot3(), trot_gait()});
  const PlannerState good = p.state();
  EXPECT_NO_THROW(p.set_state(good));
  const auto refused = [&](auto edit, const std::string& field) {
    PlannerState s = good;
    edit(s);
    try {
      p.set_state(s);
      ADD_FAILURE() << "accepted a state with a wrong " << field;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  // FL's sector reaches at most 0.6 m from its hip at (0.46, 0.20)
  refused([](PlannerState& s) { s.legs[0].foot = {0.46, 0.20 + 0.61}; }, "state.legs.FL.foot");
  refused([](PlannerState& s) { s.legs[1].foot.x = NAN; }, "state.legs.FR.foot");
  refused([](PlannerState& s) { s.legs[2].height = 0.01; }, "state.legs.HL.height");
  refused([](PlannerState& s) { s.legs[3].swing_speed_factor = 1.5; },
          "state.legs.HR.swing_speed_factor");
  // FL off the ground but no returning group; a returning group with every leg down; FL
  // (group A) and FR (group B) both in the air
  refused(
      [](PlannerState& s) {
        s.legs[0].phase = Phase::kSwinging;
        s.legs[0].height = 0.15;
      },
      "state.legs.FL.phase");
  // group B = {FR, HL} returning with every leg down; {FL, FR}, legs of no trot group
  refused([](PlannerState& s) { s.returning = leg_bit(FR) | leg_bit(HL); }, "state.returning");
  refused([](PlannerState& s) { s.returning = leg_bit(FL) | leg_bit(FR); }, "state.returning");
  refused(
      [](PlannerState& s) {
        s.returning = leg_bit(FL) | leg_bit(HR);
        s.legs[0].phase = Phase::kSwinging;
        s.legs[0].height = 0.15;
        s.legs[1].phase = Phase::kSwinging;
        s.legs[1].height = 0.15;
      },
      "state.legs.FR.phase");
  // a lifting group whose other leg is already swinging
  refused(
      [](PlannerState& s) {
        s.returning = leg_bit(FL) | leg_bit(HR);
        s.legs[0].phase = Phase::kLifting;
        s.legs[0].height = 0.05;
        s.legs[3].phase = Phase::kSwinging;
        s.legs[3].height = 0.15;
      },
      "state.legs");
  refused([](PlannerState& s) { s.executed = {2.0, 0}; }, "state.executed");
  refused([](PlannerState& s) { s.last_direction = {0, 0}; }, "state.last_direction");
  refused([](PlannerState& s) { s.swing_elapsed = -1; }, "state.swing_elapsed");
  refused([](PlannerState& s) { s.hedge_left = -1; }, "state.hedge_left");
  refused([](PlannerState& s) { s.since_turn = -1; }, "state.since_turn");
  refused([](PlannerState& s) { s.since_turn = std::nan(""); }, "state.since_turn");
  refused([](PlannerState& s) { s.since_turn = 3601; }, "state.since_turn");
  // only the free gait's feet go back up from placing, and only while in the air: trot's pair
  // FL+HR placing with either flag of the free gait
  const std::pair<bool PlannerLegState::*, const char*> flags[] = {
      {&PlannerLegState::lifted_again, "state.legs.FL.lifted_again"},
      {&PlannerLegState::put_down_short, "state.legs.FL.put_down_short"}};
  for (const auto& [flag, field] : flags) {
    refused(
        [flag](PlannerState& s) {
          s.returning = leg_bit(FL) | leg_bit(HR);
          for (const int i : {FL, HR}) {
            s.legs[i].phase = Phase::kPlacing;
            s.legs[i].height = 0.05;
            s.legs[i].*flag = true;
          }
        },
        field);
  }
  // a refused state leaves the planner as it was
  EXPECT_EQ(p.state().legs[0].foot, good.legs[0].foot);
}

// The free gait's flag of a return that went back up from placing: kept by state() and
// set_state(), refused on a foot standing.
TEST(PlannerState, TheFreeGaitsLiftAgainIsPartOfTheState) {
  const Robot robot = chariot3();
  Planner p(PlannerConfig{robot, *builtin_gait("free", robot)});
  PlannerState s = p.state();
  s.returning = leg_bit(FL);
  s.legs[FL].phase = Phase::kLifting;
  s.legs[FL].height = 0.1;
  s.legs[FL].swing_elapsed = 0.2;
  s.legs[FL].lifted_again = true;
  p.set_state(s);
  EXPECT_TRUE(p.state().legs[FL].lifted_again);
  s.legs[HL].lifted_again = true;  // standing
  try {
    p.set_state(s);
    ADD_FAILURE() << "accepted a standing foot lifted again";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "state.legs.HL.lifted_again") << e.what();
  }
  // the flag ends with the return: FL lands and stands
  PlannerInput in;
  in.command = {0.1, 0};
  PlannerOutput out;
  bool down = false;
  for (int k = 0; k < 200 && !down; ++k) {
    p.update(in, out);
    down = (out.legs[FL].events & kEventTouchdown) != 0;
  }
  ASSERT_TRUE(down);
  EXPECT_FALSE(p.state().legs[FL].lifted_again);
}

// A state set by hand: FL and HR swinging toward their targets from the middle of their sectors,
// with the body going straight; the pair lands, and the planner goes on from there.
TEST(PlannerState, AHandMadeStateIsWhereThePlannerStarts) {
  Planner p(PlannerConfig{chariot3(), trot_gait()});
  PlannerState s = p.state();
  s.returning = trot_gait().group_legs(trot_gait().group_of_leg[0]);
  for (int i : {0, 3}) {
    s.legs[i].phase = Phase::kSwinging;
    s.legs[i].height = 0.15;
  }
  p.set_state(s);
  PlannerOutput out;
  p.update({{0.2, 0}}, out);
  EXPECT_EQ(out.legs[0].phase, Phase::kSwinging);
  EXPECT_EQ(out.legs[0].foot.z, 0.15);
  EXPECT_EQ(out.returning_group, trot_gait().group_of_leg[0]);
  int k = 0;
  while (out.legs[0].phase != Phase::kSupport && k++ < 200) p.update({{0.2, 0}}, out);
  EXPECT_LT(k, 200);
}

// After a change from creep to pace, the groups are pace's: a lift takes both legs of a side and
// reports its group (pace_gait: FL, HL in group 0, FR, HR in group 1), and a state with one leg
// in the air, which creep allowed, is refused while a pace pair is accepted.
TEST(PlannerState, AfterAGaitChangeTheGroupsAreTheNewGaits) {
  Planner p(PlannerConfig{chariot3(), creep_gait()});
  p.request_gait(pace_gait());
  PlannerOutput out;
  int k = 0;
  bool changed = false;
  while (k++ < 400) {
    p.update({{0.15, 0}}, out);
    changed = changed || out.gait_changed;
    if (changed && out.returning_group >= 0) break;
  }
  ASSERT_TRUE(changed);
  ASSERT_GE(out.returning_group, 0) << "no lift in 400 cycles";
  const int lifted_side = out.legs[FL].phase != Phase::kSupport ? 0 : 1;
  EXPECT_EQ(out.returning_group, lifted_side);
  const int a = lifted_side == 0 ? FL : FR, b = lifted_side == 0 ? HL : HR;
  EXPECT_NE(out.legs[a].phase, Phase::kSupport);
  EXPECT_NE(out.legs[b].phase, Phase::kSupport);
  EXPECT_EQ(out.legs[lifted_side == 0 ? FR : FL].phase, Phase::kSupport);
  EXPECT_EQ(out.legs[lifted_side == 0 ? HR : HL].phase, Phase::kSupport);

  Planner q(PlannerConfig{chariot3(), creep_gait()});
  q.request_gait(pace_gait());
  q.update({{0, 0}}, out);  // every leg down: the change takes effect at once
  ASSERT_TRUE(out.gait_changed);
  PlannerState s = q.state();
  s.returning = leg_bit(FL);
  s.legs[FL].phase = Phase::kSwinging;
  s.legs[FL].height = 0.15;
  try {
    q.set_state(s);
    ADD_FAILURE() << "accepted one leg in the air in pace";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "state.returning") << e.what();
  }
  s.returning = leg_bit(FR) | leg_bit(HR);
  s.legs[FL].phase = Phase::kSupport;
  s.legs[FL].height = 0;
  for (int i : {FR, HR}) {
    s.legs[i].phase = Phase::kSwinging;
    s.legs[i].height = 0.15;
  }
  q.set_state(s);
  q.update({{0.1, 0}}, out);
  EXPECT_EQ(out.returning_group, 1);
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// The model apart from the state: derived once (Chariot III: T_up = T_down = 0.15 / 0.5 = 0.3 s,
// the swing bound the sector's diameter 2 x 0.6 sin 40 deg = 0.77135 m at 0.5 m/s, 1.54269 s),
// shared by planners that each keep their own state and gait.
TEST(PlannerModel, DerivedOnceAndSharedByPlannersWithTheirOwnState) {
  const auto model = std::make_shared<const PlannerModel>(PlannerConfig{chariot3(), trot_gait()});
  EXPECT_EQ(model->leg_count(), 4);
  EXPECT_NEAR(model->lift_time(), 0.3, 1e-15);
  EXPECT_NEAR(model->place_time(), 0.3, 1e-15);
  EXPECT_NEAR(model->swing_time_bound(), 2 * 0.6 * std::sin(40 * std::numbers::pi / 180) / 0.5,
              1e-12);
  EXPECT_NEAR(model->return_time_bound(), 0.6 + model->swing_time_bound(), 1e-12);
  Planner a(model), b(model), alone(PlannerConfig{chariot3(), trot_gait()});
  EXPECT_EQ(&a.model(), &b.model());
  b.request_gait(pace_gait());  // b's gait only
  PlannerOutput oa, ob, o;
  for (int k = 0; k < 400; ++k) {
    const Twist u{0.3, 0.2 * std::sin(0.01 * k)};
    a.update({u}, oa);
    alone.update({u}, o);
    b.update({{-u.v, u.w}}, ob);
    for (int i = 0; i < kChariotLegs; ++i) ASSERT_EQ(oa.legs[i].foot, o.legs[i].foot) << k;
  }
  EXPECT_EQ(a.gait().name, "trot");
  EXPECT_EQ(b.gait().name, "pace");
  EXPECT_EQ(model->initial_gait().name, "trot");
  EXPECT_NE(oa.legs[0].foot, ob.legs[0].foot);
}

}  // namespace
}  // namespace pedgait
