// Randomised test of the planner in the kinematic simulator: seeded random command sequences
// (steps, ramps, reversals, spins, values beyond the limits, now and then a NaN), with the
// invariants of the gait checked every cycle (invariant_checker.hpp), in every mode the planner
// has: each gait, touchdown from geometry or from contact (with sensors that report early, on
// time, late, never, always or at random: contact_sensors.hpp), with and without the optional
// acceleration bounds. Count and seed: PEDGAIT_RANDOM_CYCLES (default 1000000 per case) and
// PEDGAIT_RANDOM_SEED (default 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <random>
#include <string>

#include "contact_sensors.hpp"
#include "invariant_checker.hpp"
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
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.gait << (c.contact ? ", touchdown from contact" : ", touchdown from geometry")
      << " (accelerations " << c.accel << " m/s^2, " << c.yaw_accel << " rad/s^2)";
}

class RandomCommands : public ::testing::TestWithParam<Case> {};

TEST_P(RandomCommands, InvariantsHoldEveryCycle) {
  const long cycles = env_long("PEDGAIT_RANDOM_CYCLES", 1000000);
  const auto seed0 = static_cast<std::uint64_t>(env_long("PEDGAIT_RANDOM_SEED", 1));
  const Case tc = GetParam();
  PlannerConfig config{chariot3(), *gait_by_name(tc.gait)};
  config.touchdown_from_contact = tc.contact;
  config.max_acceleration = tc.accel;
  config.max_yaw_acceleration = tc.yaw_accel;
  Planner planner(config);
  InvariantChecker check(planner);
  std::mt19937_64 rng(seed0 * 7919 + (tc.contact ? 1 : 0));
  ContactSensors sensors;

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
    sensors.draw(rng, config.robot.ret.lift_height, config.touchdown_depth);
    KinematicSimulator kinematic(planner.robot());
    RunLoop sim(planner, kinematic);
    for (long k = 0; k < 2000 && done < cycles; ++k, ++done) {
      Twist u = command_at(sc, static_cast<double>(k) * 0.03);
      if ((done % 10007) == 5000) u.v = NAN;
      const CycleRecord& r =
          tc.contact ? sim.step(u, sensors.flags(sim.last().out, rng)) : sim.step(u);
      check.check(u, r);
    }
  }
  for (const std::string& f : check.failures()) ADD_FAILURE() << f;
  EXPECT_TRUE(check.failures().empty());
  // the test exercised the gait: it walked and saw rejected commands
  EXPECT_EQ(check.cycles(), cycles);
  EXPECT_GT(check.lifts(), cycles / 2000);
  EXPECT_GT(check.rejected(), 0);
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
  return std::string(c.gait) + (c.contact ? "_contact" : "") +
         (c.accel > 0 && c.yaw_accel > 0 ? "_accel_bounded"
          : c.yaw_accel > 0              ? "_yaw_accel_bounded"
                                         : "");
}

INSTANTIATE_TEST_SUITE_P(Gaits, RandomCommands,
                         ::testing::Values(Case{"creep", false, 0, 0}, Case{"trot", false, 0, 0},
                                           Case{"pace", false, 0, 0}, Case{"creep", false, 1, 2},
                                           Case{"trot", false, 1, 2}, Case{"pace", false, 0.5, 1},
                                           Case{"trot", false, 0, 2}, Case{"creep", true, 0, 0},
                                           Case{"trot", true, 0, 0}, Case{"pace", true, 0, 0},
                                           Case{"creep", true, 1, 2}, Case{"trot", true, 1, 2},
                                           Case{"pace", true, 0.5, 1}),
                         case_name);

}  // namespace
}  // namespace pedgait
