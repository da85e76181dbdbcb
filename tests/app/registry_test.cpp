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

TEST(RunCommand, ANonFiniteBoundIsAnErrorNamingTheField) {
  const std::string scenario = std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/paper-fig12.yaml";
  const std::string out = ::testing::TempDir() + "pedgait_registry_test_nan";
  // the run reports the error on stderr and exits non-zero
  ::testing::internal::CaptureStderr();
  try {
    parse("run --gait trot --no-figures --scenario " + scenario + " --out " + out +
          " --max-acceleration nan");
    ::testing::internal::GetCapturedStderr();
    FAIL() << "accepted a NaN acceleration bound";
  } catch (const CLI::Error& e) {
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(e.get_exit_code(), 0);
    EXPECT_NE(err.find("max_acceleration"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace pedgait::cli
