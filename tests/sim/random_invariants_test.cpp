// Randomised test of the planner in the kinematic simulator: seeded random command sequences
// (steps, ramps, reversals, spins, values beyond the limits, now and then a NaN), with the
// invariants of the gait checked every cycle (invariant_checker.hpp), in every mode the planner
// has: each gait, touchdown from geometry or from contact (with sensors that report early, on
// time, late, never, always or at random: contact_sensors.hpp), with and without the optional
// acceleration bounds. Count and seed: PEDGAIT_RANDOM_CYCLES (default 1000000 per case) and
// PEDGAIT_RANDOM_SEED (default 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <random>
#include <string>

#include "contact_sensors.hpp"
#include "invariant_checker.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {
namespace {

using testing_support::ContactSensors;
using testing_support::InvariantChecker;

long env_long(const char* name, long fallback) {
  const char* s = std::getenv(name);
  return s ? std::strtol(s, nullptr, 10) : fallback;
}

struct Case {
  const char* gait;
  bool contact;             // touchdown from contact (random sensors), else from geometry
  double accel, yaw_accel;  // PlannerConfig bounds, 0: none
  // a request for a random built-in gait of the robot (the gait in force included) every 0.3 to
  // 6 s, at any phase of the return
  bool switches = false;
  const char* robot = nullptr;  // a file of robots/, else Chariot III
  PlannerRules rules = PlannerRules::kImproved;
  double margin = -1;      // the free gait's min_stability_margin [m], -1: its default
  double slow_hedge = -1;  // PlannerConfig::slow_hedge_speed [m/s], -1: its default
};

Robot robot_of(const Case& c) {
  if (!c.robot) return chariot3();
  return load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/" + c.robot);
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.gait << (c.contact ? ", touchdown from contact" : ", touchdown from geometry")
      << " (accelerations " << c.accel << " m/s^2, " << c.yaw_accel << " rad/s^2)"
      << (c.switches ? ", random gait changes" : "") << (c.robot ? ", robot " : "")
      << (c.robot ? c.robot : "") << ", " << rules_name(c.rules) << " rules";
  if (c.margin >= 0) *os << ", stability margin " << c.margin << " m";
  if (c.slow_hedge >= 0) *os << ", slow_hedge_speed " << c.slow_hedge << " m/s";
}

class RandomCommands : public ::testing::TestWithParam<Case> {};

TEST_P(RandomCommands, InvariantsHoldEveryCycle) {
  const long cycles = env_long("PEDGAIT_RANDOM_CYCLES", 1000000);
  const auto seed0 = static_cast<std::uint64_t>(env_long("PEDGAIT_RANDOM_SEED", 1));
  const Case tc = GetParam();
  const Robot robot = robot_of(tc);
  GaitSpec gait = *builtin_gait(tc.gait, robot);
  if (tc.margin >= 0) {
    gait.min_stability_margin = tc.margin;
    set_allowed_sets(gait, robot);
  }
  PlannerConfig config{robot, gait, tc.rules};
  config.touchdown_from_contact = tc.contact;
  config.max_acceleration = tc.accel;
  config.max_yaw_acceleration = tc.yaw_accel;
  if (tc.slow_hedge >= 0) config.slow_hedge_speed = tc.slow_hedge;
  Planner planner(config);
  InvariantChecker check(planner);
  std::mt19937_64 rng(seed0 * 7919 + (tc.contact ? 1 : 0));
  ContactSensors sensors(config.robot.leg_count());
  const std::vector<std::string> gaits = builtin_gait_names(config.robot);
  std::uniform_int_distribution<std::size_t> pick(0, gaits.size() - 1);
  std::uniform_int_distribution<long> hold(10, 200);  // cycles between requests
  std::mt19937_64 gait_rng(seed0 * 31 + 7);           // its own stream: the other cases keep theirs
  long next_request = hold(gait_rng), requests = 0, changes = 0, waited = 0, longest_wait = 0;
  // a requested gait takes over within one return time of the gait in force (counted in
  // executed cycles)
  const auto wait_bound = [&] {
    return static_cast<long>(std::ceil(planner.return_time_bound() / config.robot.cycle_time)) + 1;
  };
  long longest_bound = wait_bound();

  long done = 0;
  std::uint64_t seq = 0;
  while (done < cycles) {
    // a new 60 s sequence from a fresh robot, with new sensors
    RandomCommandOptions opt;
    opt.seed = seed0 * 1000003 + seq++;
    opt.duration = 60;
    const Scenario sc = random_scenario(opt);
    planner.reset();
    check.restart(planner);
    waited = 0;
    sensors.draw(rng, config.robot.ret.lift_height, config.touchdown_depth);
    KinematicSimulator kinematic(planner.robot());
    RunLoop sim(planner, kinematic);
    for (long k = 0; k < 2000 && done < cycles; ++k, ++done) {
      Twist u = command_at(sc, static_cast<double>(k) * 0.03);
      if ((done % 10007) == 5000) u.v = NAN;
      if (tc.switches && done == next_request) {
        planner.request_gait(*builtin_gait(gaits[pick(gait_rng)], config.robot));
        next_request = done + hold(gait_rng);
        ++requests;
      }
      const bool pending = planner.gait_change_pending();
      const CycleRecord& r =
          tc.contact ? sim.step(u, sensors.flags(sim.last().out, rng)) : sim.step(u);
      check.check(u, r);
      // a requested gait takes over within one return time (counted in executed cycles)
      if (pending && r.out.result == Result::kOk) ++waited;
      if (r.out.gait_changed) {
        ++changes;
        longest_wait = std::max(longest_wait, waited);
        waited = 0;
      }
      longest_bound = std::max(longest_bound, wait_bound());
      if (planner.gait_change_pending() && waited > wait_bound()) {
        ADD_FAILURE() << "gait change still pending after " << waited << " cycles";
        waited = 0;
      }
    }
  }
  for (const std::string& f : check.failures()) ADD_FAILURE() << f;
  EXPECT_TRUE(check.failures().empty());
  // the test exercised the gait: it walked and saw rejected commands
  EXPECT_EQ(check.cycles(), cycles);
  EXPECT_GT(check.lifts(), cycles / 2000);
  EXPECT_GT(check.rejected(), 0);
  if (tc.switches) {
    EXPECT_GT(changes, requests / 2) << requests << " requests";
    std::printf("%ld gait requests, %ld changes, longest wait %ld cycles (bound %ld)\n", requests,
                changes, longest_wait, longest_bound);
  }
  if (std::string(tc.gait) == "free") {
    const auto& why = check.free_lift_reasons();
    std::printf(
        "free gait lifts: %ld at the limit, %ld may not wait, %ld idle, %ld making room\n",
        why[static_cast<int>(LiftReason::kAtLimit)], why[static_cast<int>(LiftReason::kMayNotWait)],
        why[static_cast<int>(LiftReason::kIdle)], why[static_cast<int>(LiftReason::kMakeRoom)]);
    std::printf("free gait feet lifted again from placing: %ld\n", check.lifts_again());
    // both of the free gait's main rules were exercised, and with the improved rules its feet
    // went back up from placing
    if (!tc.switches) {
      EXPECT_GT(why[static_cast<int>(LiftReason::kMayNotWait)], 0);
      EXPECT_GT(why[static_cast<int>(LiftReason::kIdle)], 0);
      if (tc.rules == PlannerRules::kImproved) {
        EXPECT_GT(check.lifts_again(), 0);
      }
    }
  }
  std::printf(
      "%s%s%s: %ld cycles, %ld group lifts, %ld rejected commands, %ld swing time-outs, "
      "longest return %.2f s (bound %.3f s)\n",
      tc.gait, tc.contact ? " (contact)" : "",
      tc.accel > 0 || tc.yaw_accel > 0 ? " (acceleration bounds)" : "", check.cycles(),
      check.lifts(), check.rejected(), check.swing_timeouts(), check.longest_return(),
      check.return_bound());
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  std::string robot;
  if (c.robot) {
    robot = std::string(c.robot).substr(0, std::string(c.robot).find('.')) + "_";
    for (char& ch : robot) ch = ch == '-' ? '_' : ch;
  }
  const std::string margin =
      c.margin >= 0 ? "_margin_" + std::to_string(static_cast<int>(c.margin * 100)) + "cm" : "";
  const std::string slow =
      c.slow_hedge >= 0
          ? "_slow_hedge_" + std::to_string(static_cast<int>(c.slow_hedge * 100)) + "cm_s"
          : "";
  return robot + c.gait + margin + slow + (c.rules == PlannerRules::kPaper ? "_paper_rules" : "") +
         (c.switches ? "_switching" : "") + (c.contact ? "_contact" : "") +
         (c.accel > 0 && c.yaw_accel > 0 ? "_accel_bounded"
          : c.yaw_accel > 0              ? "_yaw_accel_bounded"
                                         : "");
}

INSTANTIATE_TEST_SUITE_P(
    Gaits, RandomCommands,
    ::testing::Values(Case{"creep", false, 0, 0}, Case{"trot", false, 0, 0},
                      Case{"pace", false, 0, 0}, Case{"creep", false, 1, 2},
                      Case{"trot", false, 1, 2}, Case{"pace", false, 0.5, 1},
                      Case{"trot", false, 0, 2}, Case{"creep", true, 0, 0},
                      Case{"trot", true, 0, 0}, Case{"pace", true, 0, 0}, Case{"creep", true, 1, 2},
                      Case{"trot", true, 1, 2}, Case{"pace", true, 0.5, 1},
                      Case{"creep", false, 0, 0, true}, Case{"trot", true, 0, 0, true},
                      Case{"pace", false, 1, 2, true}, Case{"trot", true, 0.5, 1, true},
                      // landings at slow commands (algorithm.md §16) hedged below 10 m/s
                      Case{"trot", false, 1, 2, false, nullptr, PlannerRules::kImproved, -1, 10.0}),
    case_name);

// The paper's rules (the cases above run the improved rules, the default): every gait, touchdown
// from geometry and from contact, with and without acceleration bounds.
constexpr PlannerRules kPaper = PlannerRules::kPaper;
INSTANTIATE_TEST_SUITE_P(PaperRules, RandomCommands,
                         ::testing::Values(Case{"creep", false, 0, 0, false, nullptr, kPaper},
                                           Case{"trot", false, 0, 0, false, nullptr, kPaper},
                                           Case{"pace", true, 0, 0, false, nullptr, kPaper},
                                           Case{"trot", true, 1, 2, true, nullptr, kPaper},
                                           Case{"tripod", false, 0, 0, false, "hexapod-walker.yaml",
                                                kPaper}),
                         case_name);

// Six legs: the hexapods with and without wheels, tripod and wave, touchdown from geometry and
// from contact, and changes between the two gaits.
INSTANTIATE_TEST_SUITE_P(
    SixLegs, RandomCommands,
    ::testing::Values(Case{"tripod", false, 0, 0, false, "hexapod-wheeled.yaml"},
                      Case{"wave", false, 0, 0, false, "hexapod-wheeled.yaml"},
                      Case{"tripod", true, 1, 2, false, "hexapod-wheeled.yaml"},
                      Case{"tripod", false, 0, 0, false, "hexapod-walker.yaml"},
                      Case{"wave", false, 0, 0, false, "hexapod-walker.yaml"},
                      Case{"wave", true, 0, 0, false, "hexapod-walker.yaml"},
                      Case{"tripod", true, 0, 0, true, "hexapod-walker.yaml"},
                      Case{"wave", false, 0.5, 1, true, "hexapod-wheeled.yaml"},
                      // landings at slow commands (algorithm.md §16) hedged below 10 m/s
                      Case{"tripod", true, 0, 0, false, "hexapod-walker.yaml",
                           PlannerRules::kImproved, -1, 10.0}),
    case_name);

// The free gait (algorithm.md §16) on Chariot III and both hexapods, in every mode.
INSTANTIATE_TEST_SUITE_P(
    FreeGait, RandomCommands,
    ::testing::Values(
        Case{"free", false, 0, 0}, Case{"free", true, 0, 0}, Case{"free", false, 1, 2, true},
        Case{"free", true, 0.5, 1, true}, Case{"free", false, 0, 0, false, nullptr, kPaper},
        Case{"free", false, 0, 0, false, "hexapod-walker.yaml"},
        Case{"free", true, 1, 2, false, "hexapod-walker.yaml"},
        Case{"free", false, 0, 0, true, "hexapod-wheeled.yaml"},
        // a margin above the default: lifts that must wait for the feet, and returns that make room
        Case{"free", true, 0, 0, false, nullptr, PlannerRules::kImproved, 0.1},
        Case{"free", false, 1, 2, false, "hexapod-wheeled.yaml", PlannerRules::kImproved, 0.2},
        // landings at slow commands (algorithm.md §16): hedged toward c_i below 10 m/s, and never
        Case{"free", true, 1, 2, false, nullptr, PlannerRules::kImproved, -1, 10.0},
        Case{"free", false, 0, 0, true, "hexapod-wheeled.yaml", PlannerRules::kImproved, -1, 0.0}),
    case_name);

}  // namespace
}  // namespace pedgait
