// Tests of the registry (app/registry.cpp): the simulators by name with what goes with them as
// data, the planner options they bring, and the run command's check of them (app/commands.cpp).
#include "registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef PEDGAIT_HAVE_SIM_ODE
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim_ode/ode_sim.hpp"
#endif

namespace pedgait::cli {
namespace {

// options after the planner options of a registered simulator
RunOptions defaults_for(const std::string& simulator, RunOptions o = {}) {
  apply_planner_options(o, require_simulator(simulator));
  return o;
}

// the message of require_simulator for a name
std::string refusal(const std::string& name) {
  try {
    require_simulator(name);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(accepted)";
}

bool listed(const std::string& name) {
  const std::vector<std::string> names = simulator_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(Simulators, TheKinematicOneIsFoundByNameWithItsOptionsAsData) {
  const SimulatorInfo* k = find_simulator("kinematic");
  ASSERT_NE(k, nullptr);
  EXPECT_TRUE(listed("kinematic"));
  EXPECT_TRUE(k->missing.empty());
  EXPECT_FALSE(k->touchdown_from_contact);
  EXPECT_EQ(k->max_acceleration, 0.0);
  EXPECT_EQ(k->max_yaw_acceleration, 0.0);
  EXPECT_TRUE(k->options.empty());
  ASSERT_TRUE(k->make);
  const std::unique_ptr<Simulator> sim = k->make(chariot3(), RunOptions{});
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->name(), "kinematic");
  EXPECT_TRUE(sim->extra_columns().empty());
}

#ifdef PEDGAIT_HAVE_SIM_ODE
TEST(Simulators, ThePhysicsOneIsFoundByNameWithItsOptionsAsData) {
  const SimulatorInfo* o = find_simulator("ode");
  ASSERT_NE(o, nullptr);
  EXPECT_TRUE(listed("ode"));
  EXPECT_TRUE(o->missing.empty());
  EXPECT_TRUE(o->touchdown_from_contact);
  EXPECT_EQ(o->max_acceleration, 1.0);
  EXPECT_EQ(o->max_yaw_acceleration, 2.0);
  const std::vector<std::string> flags = {"--terrain", "--seed", "--bump", "--touchdown-depth",
                                          "--solver-iterations"};
  EXPECT_EQ(o->options, flags);
  ASSERT_TRUE(o->make);
  const std::unique_ptr<Simulator> sim = o->make(chariot3(), RunOptions{});
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->name(), "ode");
  EXPECT_EQ(sim->extra_columns(), ode::OdeSimulator::columns(chariot3()));
  // the columns of the robot it was made for: a walker's legs, no wheels
  const Robot walker =
      load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/hexapod-walker.yaml");
  const std::unique_ptr<Simulator> walking = o->make(walker, RunOptions{});
  EXPECT_EQ(walking->extra_columns(), ode::OdeSimulator::columns(walker));
  EXPECT_EQ(walking->extra_columns()[2], "L1_force");
  EXPECT_EQ(refusal("warp"), "--sim: unknown simulator 'warp' (available: kinematic, ode)");
}
#else
TEST(Simulators, ThePhysicsOneSaysWhyThisBuildLacksIt) {
  const SimulatorInfo* o = find_simulator("ode");
  ASSERT_NE(o, nullptr);
  EXPECT_FALSE(listed("ode"));
  EXPECT_NE(o->missing.find("libode-dev"), std::string::npos);
  EXPECT_EQ(refusal("ode").rfind("--sim ode: this build has no physics simulator", 0), 0u);
  EXPECT_EQ(refusal("warp"), "--sim: unknown simulator 'warp' (available: kinematic)");
}
#endif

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

#ifdef PEDGAIT_HAVE_SIM_ODE
// the physics simulation's flags would be ignored by the kinematic one: refused, naming the flag
TEST(RunCommand, FlagsOfAnotherSimulatorAreRefusedNamingTheFlag) {
  for (const char* args : {"--terrain rough", "--seed 4", "--bump 0.01", "--touchdown-depth 0.02",
                           "--solver-iterations 20"}) {
    try {
      parse(std::string("run --gait trot --scenario none.yaml --out none ") + args);
      FAIL() << "accepted " << args << " with the kinematic simulator";
    } catch (const CLI::ValidationError& e) {
      const std::string what = e.what();
      const std::string flag = std::string(args).substr(0, std::string(args).find(' '));
      EXPECT_EQ(what, flag + ": applies to --sim ode only, not to the kinematic simulator") << args;
    }
  }
}
#endif

// `--robot ""` and `--gait ""` meant the default robot and the scenario's gait without a word
TEST(RunCommand, AnEmptyRobotOrGaitIsRefusedNamingTheFlag) {
  for (const std::string flag : {"--robot", "--gait"}) {
    try {
      // as the shell passes them (a command line string drops the empty argument)
      std::vector<std::string> args = {"run",  "--gait", "trot", "--scenario", "none.yaml",
                                       "--out", "none",   flag,   ""};
      std::reverse(args.begin(), args.end());  // CLI11 takes them last first
      CLI::App app;
      add_all_commands(app);
      app.parse(args);
      FAIL() << "accepted " << flag << " \"\"";
    } catch (const CLI::ValidationError& e) {
      EXPECT_NE(std::string(e.what()).find(flag + ": must not be empty"), std::string::npos)
          << e.what();
    }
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

// A number out of its option's range names the field, the range and the value, whole numbers as
// such (it read "0 to 1e+06 random sequences, not 2e+06"); the ends are in it.
TEST(OptionRanges, AValueOutsideIsAConfigErrorNamingTheRange) {
  const OptionRange count{"count", 0, 1000000, "random sequences"};
  try {
    check_range(count, 2000000);
    FAIL() << "accepted 2000000";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "count");
    EXPECT_STREQ(e.what(),
                 "count: must be a finite number from 0 to 1000000 random sequences, not 2000000");
  }
  try {
    check_range(kBumpHeightRange, 1.5);
    FAIL() << "accepted 1.5";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "bump_height: must be a finite number from 0 to 1 m, not 1.5");
  }
  EXPECT_THROW(check_range(kBumpHeightRange, std::numeric_limits<double>::quiet_NaN()),
               ConfigError);
  EXPECT_NO_THROW(check_range(count, 0));
  EXPECT_NO_THROW(check_range(count, 1000000));
}

}  // namespace
}  // namespace pedgait::cli
