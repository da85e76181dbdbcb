// The planner's promise under commands that attack it (docs/algorithm.md, "The guarantee in
// every mode" and "Bounded returns"): the case that carried a foot out of its sector with
// touchdown from contact, command reversals that kept a pair in the air, commands that
// oscillate at every period from 1 to 60 cycles, and a new random command every cycle; each in
// every gait, with touchdown from geometry and from contact, with and without acceleration
// bounds. The invariants are those of invariant_checker.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "chariot_legs.hpp"
#include "contact_sensors.hpp"
#include "invariant_checker.hpp"
#include "pedgait/sim/kinematic_sim.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

using testing_support::ContactSensors;
using testing_support::InvariantChecker;

struct Mode {
  bool contact;
  bool accel;
};

PlannerConfig config_for(const std::string& gait, Mode mode) {
  PlannerConfig c{chariot3(), *gait_by_name(gait)};
  c.touchdown_from_contact = mode.contact;
  if (mode.accel) {
    c.max_acceleration = 1;
    c.max_yaw_acceleration = 2;
  }
  return c;
}

std::string describe(const std::string& gait, Mode m) {
  return gait + (m.contact ? ", touchdown from contact" : ", touchdown from geometry") +
         (m.accel ? ", acceleration bounds" : "");
}

constexpr Mode kModes[] = {{false, false}, {false, true}, {true, false}, {true, true}};
const char* const kGaits[] = {"creep", "trot", "pace"};

// The attack's minimal case: trot, contact reported on every leg in every cycle (a sensor stuck
// on, or ground higher than expected); spin left and right, then straight back. The foot being
// put down lands at once, at its target for the spin, which is at its movable limit for the
// straight command.
TEST(Guarantee, StuckOnContactAfterSpinsKeepsEveryFootInItsSector) {
  for (bool accel : {false, true}) {
    PlannerConfig config = config_for("trot", {true, accel});
    Planner planner(config);
    InvariantChecker check(planner);
    KinematicSimulator kinematic(planner.robot());
    RunLoop sim(planner, kinematic);
    LegArray<bool> on{};
    on.fill(true);
    const auto run = [&](int cycles, Twist u) {
      for (int k = 0; k < cycles; ++k) check.check(u, sim.step(u, on));
    };
    run(4, {0, 1.5});
    run(1, {0, -1.5});
    run(2, {0, 1.5});
    run(23, {0, -1.5});
    run(400, {-0.624, 0});
    for (const std::string& f : check.failures()) ADD_FAILURE() << f;
    EXPECT_GT(check.lifts(), 5);
    // the robot went on: it covered ground after the spins
    EXPECT_LT(sim.last().pose.x, -0.5);
  }
}

// Reversals of +-0.3 m/s every 0.48 s (16 cycles): the targets jump from one end of the sectors
// to the other before a swing can reach them. Every return ends within the bound (the paper's
// rules still lift a pair again soon after it lands at one end: where the feet stand after such
// a reversal is the matter of the planner's improved rules, not of this bound). With the hedged
// landings of the improved rules (rule 3) the feet land nearer their centres, and with
// acceleration bounds the body rocks within their strokes and lifts far less often; without them
// the returns come every few reversals, as before.
TEST(Guarantee, ReversalsEvery16CyclesEndEveryReturnWithinTheBound) {
  for (const double hedge : {0.25, 0.0}) {
    for (const char* gait : kGaits) {
      for (Mode mode : kModes) {
        PlannerConfig config = config_for(gait, mode);
        config.hedge_fraction = config.hedge_fraction_by_turns = hedge;
        Planner planner(config);
        InvariantChecker check(planner);
        KinematicSimulator kinematic(planner.robot());
        RunLoop sim(planner, kinematic);
        for (long k = 0; k < 2000; ++k) {
          const Twist u{(k / 16) % 2 == 0 ? 0.3 : -0.3, 0};
          check.check(u, sim.step(u));
        }
        const std::string what = describe(gait, mode) + ", hedge " + std::to_string(hedge);
        for (const std::string& f : check.failures()) ADD_FAILURE() << what << ": " << f;
        EXPECT_LE(check.longest_return(), planner.return_time_bound()) << what;
        EXPECT_GT(check.lifts(), hedge > 0 && mode.accel ? 3 : 20) << what;
      }
    }
  }
}

// Commands that flip every h cycles, h = 1 ... 60, in four shapes (straight, spin, and two
// curves), in every gait and mode.
TEST(Guarantee, CommandsOscillatingAtEveryPeriodKeepEveryInvariant) {
  const Twist shapes[][2] = {{{0.3, 0}, {-0.3, 0}},
                             {{0, 1.0}, {0, -1.0}},
                             {{0.3, 0.8}, {0.3, -0.8}},
                             {{0.4, 0.5}, {-0.4, 0.5}}};
  for (const char* gait : kGaits) {
    for (Mode mode : kModes) {
      PlannerConfig config = config_for(gait, mode);
      Planner planner(config);
      InvariantChecker check(planner);
      long lifts = 0;
      for (const auto& shape : shapes) {
        for (int h = 1; h <= 60; ++h) {
          planner.reset();
          check.restart(planner);
          KinematicSimulator kinematic(planner.robot());
          RunLoop sim(planner, kinematic);
          const long before = check.lifts();
          for (long k = 0; k < 1000; ++k) {
            const Twist u = shape[(k / h) % 2];
            check.check(u, sim.step(u));
          }
          lifts += check.lifts() > before;
        }
      }
      const std::string what = describe(gait, mode);
      for (const std::string& f : check.failures()) ADD_FAILURE() << what << ": " << f;
      EXPECT_LE(check.longest_return(), planner.return_time_bound()) << what;
      EXPECT_EQ(lifts, 4 * 60) << what << ": every run walked";
    }
  }
}

// A new random command every cycle (noise over the whole range, beyond the absolute bounds),
// with random contact sensors in the contact mode.
TEST(Guarantee, ANewRandomCommandEveryCycleKeepsEveryInvariant) {
  for (const char* gait : kGaits) {
    for (Mode mode : kModes) {
      PlannerConfig config = config_for(gait, mode);
      Planner planner(config);
      InvariantChecker check(planner);
      std::mt19937_64 rng(11);
      std::uniform_real_distribution<double> v(-1.2, 1.2), w(-2.0, 2.0);
      ContactSensors sensors(kChariotLegs);
      for (int run = 0; run < 50; ++run) {
        planner.reset();
        check.restart(planner);
        sensors.draw(rng, config.robot.ret.lift_height, config.touchdown_depth);
        KinematicSimulator kinematic(planner.robot());
        RunLoop sim(planner, kinematic);
        for (long k = 0; k < 2000; ++k) {
          const Twist u{v(rng), w(rng)};
          check.check(u,
                      mode.contact ? sim.step(u, sensors.flags(sim.last().out, rng)) : sim.step(u));
        }
      }
      const std::string what = describe(gait, mode);
      for (const std::string& f : check.failures()) ADD_FAILURE() << what << ": " << f;
      EXPECT_LE(check.longest_return(), planner.return_time_bound()) << what;
      EXPECT_GT(check.lifts(), 200) << what;
    }
  }
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// A margin T_cr of zero (allowed: the robot file may say so) leaves the gait's rules no time
// between a return and the limit; the cycle's cap alone then keeps the feet inside.
TEST(Guarantee, ZeroMarginTimeKeepsEveryInvariant) {
  for (const char* gait : {"creep", "trot", "pace"}) {
    for (bool contact : {false, true}) {
      PlannerConfig config{chariot3(), *gait_by_name(gait)};
      config.robot.ret.margin_time = 0;
      config.touchdown_from_contact = contact;
      Planner planner(config);
      testing_support::InvariantChecker check(planner);
      std::mt19937_64 rng(3);
      std::uniform_real_distribution<double> v(-0.8, 0.8), w(-1.6, 1.6);
      testing_support::ContactSensors sensors(kChariotLegs);
      for (int run = 0; run < 20; ++run) {
        planner.reset();
        check.restart(planner);
        sensors.draw(rng, config.robot.ret.lift_height, config.touchdown_depth);
        KinematicSimulator kinematic(planner.robot());
        RunLoop sim(planner, kinematic);
        Twist u{v(rng), w(rng)};
        for (long k = 0; k < 2000; ++k) {
          if (k % 40 == 0) u = {v(rng), w(rng)};  // a new command every 1.2 s
          check.check(u, contact ? sim.step(u, sensors.flags(sim.last().out, rng)) : sim.step(u));
        }
      }
      for (const std::string& f : check.failures()) {
        ADD_FAILURE() << gait << (contact ? " contact" : "") << ": " << f;
      }
      EXPECT_GT(check.lifts(), 100) << gait;
    }
  }
}

}  // namespace
}  // namespace pedgait
