// Randomised test of the planner in the kinematic simulator: seeded random command sequences
// (steps, ramps, reversals, spins, values beyond the limits, now and then a NaN), with the
// invariants of the gait checked every cycle; each gait as in the paper and with the optional
// acceleration bounds (PlannerConfig::max_acceleration). Count and seed: PEDGAIT_RANDOM_CYCLES
// (default 1000000 per case) and PEDGAIT_RANDOM_SEED (default 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <string>

#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/scenario.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait {
namespace {

long env_long(const char* name, long fallback) {
  const char* s = std::getenv(name);
  return s ? std::strtol(s, nullptr, 10) : fallback;
}

struct Failure {
  long cycle;
  std::string what;
};

struct Case {
  const char* gait;
  double accel, yaw_accel;  // PlannerConfig bounds, 0: none
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.gait << " (accelerations " << c.accel << " m/s^2, " << c.yaw_accel << " rad/s^2)";
}

class RandomCommands : public ::testing::TestWithParam<Case> {};

TEST_P(RandomCommands, InvariantsHoldEveryCycle) {
  const long cycles = env_long("PEDGAIT_RANDOM_CYCLES", 1000000);
  const auto seed0 = static_cast<std::uint64_t>(env_long("PEDGAIT_RANDOM_SEED", 1));
  const Case tc = GetParam();
  const GaitSpec gait = *gait_by_name(tc.gait);
  PlannerConfig config{chariot3(), gait};
  config.max_acceleration = tc.accel;
  config.max_yaw_acceleration = tc.yaw_accel;
  const bool bounded = tc.accel > 0 || tc.yaw_accel > 0;
  const double dt = config.robot.cycle_time;
  Planner planner(config);
  std::array<Sector, kLegCount> sectors;
  for (int i = 0; i < kLegCount; ++i) sectors[i] = planner.sector(i);

  long done = 0, lifts = 0, rejected = 0;
  std::uint64_t seq = 0;
  std::vector<Failure> failures;
  const auto fail = [&](const std::string& what) {
    if (failures.size() < 10) failures.push_back({done, what});
  };
  while (done < cycles) {
    // a new 60 s sequence from a fresh robot
    RandomCommandOptions opt;
    opt.seed = seed0 * 1000003 + seq++;
    opt.duration = 60;
    const Scenario sc = random_scenario(opt);
    planner.reset();
    KinematicSimulator sim(planner);
    Twist last{};  // u' of the cycle before (zero after a rejected command: the robot held still)
    std::array<Phase, kLegCount> phase{};
    std::array<Vec2, kLegCount> anchor{};
    for (int i = 0; i < kLegCount; ++i) {
      anchor[i] = planner.sector(i).reference_point();
    }
    for (long k = 0; k < 2000 && done < cycles; ++k, ++done) {
      Twist u = command_at(sc, k * 0.03);
      const bool inject_nan = (done % 10007) == 5000;
      if (inject_nan) u.v = NAN;
      const Pose2 pose_before = sim.pose();
      const CycleRecord& r = sim.step(u);
      const PlannerOutput& o = r.out;
      if (inject_nan) {
        ++rejected;
        if (o.result != Result::kNonFiniteCommand) fail("NaN command not rejected");
        if (sim.pose().x != pose_before.x || sim.pose().yaw != pose_before.yaw) {
          fail("body moved on a rejected command");
        }
        last = {};
        continue;
      }
      if (o.result != Result::kOk) fail("result not ok");
      const Twist ul = o.limited;
      if (!std::isfinite(ul.v) || !std::isfinite(ul.w)) fail("non-finite limited twist");
      if (bounded) {
        // the (absolutely bounded) command the planner ramps toward
        const Robot& rb = config.robot;
        const double s_abs =
            std::min({1.0, rb.max_speed / std::abs(u.v), rb.max_yaw_rate / std::abs(u.w)});
        const Twist wanted{u.v * s_abs, u.w * s_abs};
        // step of u' from the last cycle in units of bound x dt, the larger bounded component
        // (a bound of 0 leaves its component free)
        const auto units = [&](double change, double rate) {
          return rate > 0 ? std::abs(change) / (rate * dt) : 0.0;
        };
        const double step =
            std::max(units(ul.v - last.v, tc.accel), units(ul.w - last.w, tc.yaw_accel));
        // u' grows by at most the bound in a cycle, and keeps its sign unless it passes through
        // the band the bound allows around zero; it may fall at once, for the workspace only
        const auto within = [&](double now, double before, double rate) {
          return rate <= 0 || (now <= std::max(0.0, before + rate * dt) + 1e-12 &&
                               now >= std::min(0.0, before - rate * dt) - 1e-12);
        };
        if (!within(ul.v, last.v, tc.accel) || !within(ul.w, last.w, tc.yaw_accel)) {
          fail("limited twist left the band the acceleration bounds allow");
        }
        if (o.limit_reason != LimitReason::kWorkspace && step > 1 + 1e-9) {
          fail("limited twist jumped without a workspace limit");
        }
        if (o.limit_reason == LimitReason::kAcceleration) {
          // ramping: a whole step each cycle (never held back), straight toward the command
          if (step < 1 - 1e-9) fail("ramp slower than the acceleration bounds");
          const Twist d{ul.v - last.v, ul.w - last.w}, e{wanted.v - last.v, wanted.w - last.w};
          const double size = std::hypot(d.v, d.w) * std::hypot(e.v, e.w);
          if (std::abs(d.v * e.w - d.w * e.v) > 1e-9 * size || d.v * e.v + d.w * e.w < 0) {
            fail("ramp not on the line toward the command");
          }
        }
        // not ramping and not limited: exactly the (absolutely bounded) command
        if ((o.limit_reason == LimitReason::kNone ||
             o.limit_reason == LimitReason::kAbsoluteBound) &&
            (ul.v != wanted.v || ul.w != wanted.w)) {
          fail("limited twist differs from the command without a reason");
        }
        last = ul;
      } else {
        // |v'| <= |v|, |w'| <= |w|, same signs, same turning centre
        if (std::abs(ul.v) > std::abs(u.v) + 1e-12 || std::abs(ul.w) > std::abs(u.w) + 1e-12) {
          fail("limited twist above the command");
        }
        if (ul.v * u.v < 0 || ul.w * u.w < 0) fail("limited twist changed sign");
        if (std::abs(ul.v * u.w - ul.w * u.v) > 1e-9 * (1 + std::abs(u.v) + std::abs(u.w))) {
          fail("turning centre changed");
        }
      }
      // at most one group off the ground, and a group's legs lift in the same cycle
      std::array<int, kLegCount> air{}, lifted{}, members{};
      for (int i = 0; i < kLegCount; ++i) {
        const LegOutput& leg = o.legs[i];
        const int g = gait.group_of_leg[i];
        ++members[g];
        if (leg.phase != Phase::kSupport) ++air[g];
        if (leg.events & kEventLift) ++lifted[g];
        if (!std::isfinite(leg.foot.x) || !std::isfinite(leg.foot.y) ||
            !std::isfinite(leg.foot.z) || std::isnan(leg.time_to_limit) ||
            !std::isfinite(leg.normalized_position) || !std::isfinite(leg.swing_speed_factor)) {
          fail("NaN in the output of leg " + std::string(kLegNames[i]));
        }
        for (double q : leg.joints) {
          if (!std::isfinite(q)) fail("NaN joint angle");
        }
        if (!leg.joints_reachable) fail("unreachable foot target");
        // no support foot outside its sector; support feet fixed in the world
        if (leg.phase == Phase::kSupport) {
          const double out_by = sectors[i].distance_outside({leg.foot.x, leg.foot.y});
          if (out_by > 1e-9) {
            fail(std::string("support foot ") + kLegNames[i] + " outside by " +
                 std::to_string(out_by));
          }
          if (phase[i] != Phase::kSupport) {
            anchor[i] = r.foot_world[i];  // touched down in this cycle
          } else if (norm(r.foot_world[i] - anchor[i]) > 1e-9) {
            fail(std::string("support foot ") + kLegNames[i] + " slid in the world");
          }
        }
        phase[i] = leg.phase;
      }
      int groups_in_air = 0;
      for (int g = 0; g < gait.group_count; ++g) {
        groups_in_air += air[g] > 0;
        if (lifted[g] != 0 && lifted[g] != members[g]) fail("a group lifted partly");
        lifts += lifted[g] > 0;
      }
      if (groups_in_air > 1) fail("two groups off the ground");
    }
  }
  for (const Failure& f : failures) ADD_FAILURE() << "cycle " << f.cycle << ": " << f.what;
  EXPECT_TRUE(failures.empty());
  // the test exercised the gait: it walked and saw rejected commands
  EXPECT_EQ(done, cycles);
  EXPECT_GT(lifts, cycles / 2000);
  EXPECT_GT(rejected, 0);
  std::printf("%s%s: %ld cycles, %ld group lifts, %ld rejected commands\n", tc.gait,
              bounded ? " (acceleration bounds)" : "", done, lifts, rejected);
}

INSTANTIATE_TEST_SUITE_P(Gaits, RandomCommands,
                         ::testing::Values(Case{"creep", 0, 0}, Case{"trot", 0, 0},
                                           Case{"pace", 0, 0}, Case{"creep", 1, 2},
                                           Case{"trot", 1, 2}, Case{"pace", 0.5, 1},
                                           Case{"trot", 0, 2}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           const Case& c = info.param;
                           return std::string(c.gait) + (c.accel > 0 && c.yaw_accel > 0
                                                             ? "_accel_bounded"
                                                         : c.yaw_accel > 0 ? "_yaw_accel_bounded"
                                                                           : "");
                         });

}  // namespace
}  // namespace pedgait
