// Tests of the planner options that go with a simulator (app/registry.cpp) and of the run
// command's check of them (app/commands.cpp).
#include "registry.hpp"

#include <gtest/gtest.h>

#include <fstream>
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

#ifdef PEDGAIT_HAVE_SIM_ODE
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

#ifdef PEDGAIT_HAVE_SIM_ODE
// issue 11: --bump 0.05 ran and a support foot slid 34 cm without a word; bumps higher than the
// touchdown depth d (0.03 m by default) are refused before the simulation, naming the flag
TEST(RunCommand, BumpsHigherThanTheTouchdownDepthAreRefused) {
  const std::string base = std::string("run --gait trot --scenario ") + PEDGAIT_SOURCE_DIR +
                           "/scenarios/paper-fig12.yaml --sim ode --terrain rough --out " +
                           ::testing::TempDir() + "pedgait-bump ";
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(parse(base + "--bump 0.05"), CLI::RuntimeError);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("--bump"), std::string::npos) << err;
  EXPECT_NE(err.find("touchdown depth d = 0.03 m"), std::string::npos) << err;
  // with a deeper touchdown the same bumps are within the limit: a short run (0.3 s) goes
  const std::string table = ::testing::TempDir() + "pedgait-bump.csv";
  std::ofstream(table) << "t,v,w\n0,0.1,0\n0.3,0.1,0\n";
  EXPECT_NO_THROW(parse("run --gait trot --scenario " + table +
                        " --sim ode --terrain rough --bump 0.05 --touchdown-depth 0.06 --strict "
                        "--no-figures --out " +
                        ::testing::TempDir() + "pedgait-bump"));
}
#endif

}  // namespace
}  // namespace pedgait::cli
