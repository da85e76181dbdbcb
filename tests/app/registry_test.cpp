// Tests of the planner options that go with a simulator (app/registry.cpp) and of the run
// command's check of them (app/commands.cpp).
#include "registry.hpp"

#include <gtest/gtest.h>

#include <string>

namespace pedgait::cli {
namespace {

// options after apply_simulator_defaults for a simulator
RunOptions defaults_for(const std::string& simulator, RunOptions o = {}) {
  apply_simulator_defaults(o, simulator);
  return o;
}

// parses a command line of the tool (its registered commands run as they do from main)
void parse(const std::string& line) {
  CLI::App app;
  add_all_commands(app);
  app.parse(line, false);
}

TEST(SimulatorDefaults, TheKinematicSimulatorRunsThePapersPlanner) {
  const RunOptions o = defaults_for("kinematic");
  EXPECT_FALSE(o.touchdown_from_contact);
  EXPECT_EQ(o.max_acceleration, 0.0);
  EXPECT_EQ(o.max_yaw_acceleration, 0.0);
}

#ifdef HAVE_PEDGAIT_SIM_ODE
// docs/physics.md: 1 m/s^2 and 2 rad/s^2, what the drives follow without unloading a foot
TEST(SimulatorDefaults, ThePhysicsSimulationSensesContactAndBoundsAccelerations) {
  const RunOptions o = defaults_for("ode");
  EXPECT_TRUE(o.touchdown_from_contact);
  EXPECT_EQ(o.max_acceleration, 1.0);
  EXPECT_EQ(o.max_yaw_acceleration, 2.0);
}

TEST(SimulatorDefaults, BoundsSetByTheUserAreKept) {
  RunOptions set;
  set.max_acceleration = 0;  // the yaw rate's bound alone paces the ramp
  const RunOptions o = defaults_for("ode", set);
  EXPECT_EQ(o.max_acceleration, 0.0);
  EXPECT_EQ(o.max_yaw_acceleration, 2.0);
}
#endif

TEST(RunCommand, AccelerationBoundsAreRefusedForABaselineGait) {
  try {
    parse("run --gait simple-trot --scenario none.yaml --out none --max-acceleration 1");
    FAIL() << "accepted --max-acceleration for a baseline gait";
  } catch (const CLI::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("PEDM gaits"), std::string::npos) << e.what();
  }
}

TEST(RunCommand, NegativeBoundsAreRefused) {
  EXPECT_THROW(parse("run --gait trot --scenario none.yaml --out none --max-acceleration -1"),
               CLI::ValidationError);
}

TEST(RunCommand, ANonFiniteBoundIsAnErrorNamingTheFlag) {
  // CLI11's Range lets NaN through (both comparisons are false); the flag's own check does not
  for (const char* flag : {"--max-acceleration", "--max-yaw-acceleration"}) {
    try {
      parse(std::string("run --gait trot --scenario none.yaml --out none ") + flag + " nan");
      FAIL() << "accepted a NaN " << flag;
    } catch (const CLI::ValidationError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(flag, 0), 0u) << what;
      EXPECT_NE(what.find("must be a number from 0 to 100"), std::string::npos) << what;
    }
  }
}

TEST(RunCommand, FlagNumbersAreCheckedNamingTheFlag) {
  // issue 11: --seed -1 became 2^64 - 1; --bump's error named an internal field
  const std::pair<const char*, const char*> cases[] = {
      {"--seed -1", "--seed"},          {"--seed 1.5", "--seed"},
      {"--bump nan", "--bump"},         {"--bump -0.01", "--bump"},
      {"--bump 1e300", "--bump"},       {"--touchdown-depth inf", "--touchdown-depth"},
      {"--terrain hilly", "--terrain"}, {"--solver-iterations 0", "--solver-iterations"},
  };
  for (const auto& [args, flag] : cases) {
    try {
      parse(std::string("run --gait trot --scenario none.yaml --out none ") + args);
      FAIL() << "accepted " << args;
    } catch (const CLI::ValidationError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(flag, 0), 0u) << args << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace pedgait::cli
