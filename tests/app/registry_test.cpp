// Tests of the planner options that go with a simulator (app/registry.cpp) and of the run
// command's check of them (app/commands.cpp).
#include "registry.hpp"

#include <gtest/gtest.h>

namespace pedgait::cli {
namespace {

TEST(SimulatorDefaults, TheKinematicSimulatorRunsThePapersPlanner) {
  RunOptions o;
  apply_simulator_defaults(o, "kinematic");
  EXPECT_FALSE(o.touchdown_from_contact);
  EXPECT_EQ(o.max_acceleration, 0.0);
  EXPECT_EQ(o.max_yaw_acceleration, 0.0);
}

#ifdef HAVE_PEDGAIT_SIM_ODE
// docs/physics.md: 1 m/s^2 and 2 rad/s^2, what the drives follow without unloading a foot
TEST(SimulatorDefaults, ThePhysicsSimulationSensesContactAndBoundsAccelerations) {
  RunOptions o;
  apply_simulator_defaults(o, "ode");
  EXPECT_TRUE(o.touchdown_from_contact);
  EXPECT_EQ(o.max_acceleration, 1.0);
  EXPECT_EQ(o.max_yaw_acceleration, 2.0);
}

TEST(SimulatorDefaults, BoundsSetByTheUserAreKept) {
  RunOptions o;
  o.max_acceleration = 0;  // the yaw rate's bound alone paces the ramp
  apply_simulator_defaults(o, "ode");
  EXPECT_EQ(o.max_acceleration, 0.0);
  EXPECT_EQ(o.max_yaw_acceleration, 2.0);
}
#endif

TEST(RunCommand, AccelerationBoundsAreRefusedForABaselineGait) {
  CLI::App app;
  add_all_commands(app);
  try {
    app.parse("run --gait simple-trot --scenario none.yaml --out none --max-acceleration 1", false);
    FAIL() << "accepted --max-acceleration for a baseline gait";
  } catch (const CLI::ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("PEDM gaits"), std::string::npos) << e.what();
  }
}

TEST(RunCommand, NegativeBoundsAreRefused) {
  CLI::App app;
  add_all_commands(app);
  EXPECT_THROW(
      app.parse("run --gait trot --scenario none.yaml --out none --max-acceleration -1", false),
      CLI::ValidationError);
}

TEST(RunCommand, ANonFiniteBoundIsAnErrorNamingTheField) {
  CLI::App app;
  add_all_commands(app);
  const std::string scenario = std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/paper-fig12.yaml";
  const std::string out = ::testing::TempDir() + "pedgait_registry_test_nan";
  // the run reports the error on stderr and exits non-zero
  ::testing::internal::CaptureStderr();
  try {
    app.parse("run --gait trot --no-figures --scenario " + scenario + " --out " + out +
                  " --max-acceleration nan",
              false);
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
