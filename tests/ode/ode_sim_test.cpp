// Tests of src/ode/ode_sim.cpp: touchdown from contact, a short flat-ground trot with the checks
// of issue 3, determinism, short rough-ground runs, the log's extra columns; six-legged robots with
// and without wheels walking and turning in tripod and wave.
#include "pedgait/sim_ode/ode_sim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <span>
#include <sstream>
#include <stdexcept>

#include "hexapods.hpp"
#include "run_checks.hpp"

namespace pedgait::ode {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Scenario fig12(double duration) {
  Scenario s =
      load_scenario((std::filesystem::path(PEDGAIT_SOURCE_DIR) / "scenarios/paper-fig12.yaml"));
  s.duration = duration;
  return s;
}

Planner contact_planner(const std::string& gait) {
  return Planner(physics_planner_config(chariot3(), *gait_by_name(gait)));
}

RunLog run(const std::string& gait, double duration, const OdeOptions& options = {}) {
  Planner p = contact_planner(gait);
  return run_ode(p, fig12(duration), gait, options);
}

std::string csv(const RunLog& log) {
  std::ostringstream out;
  write_log_csv(out, log);
  return out.str();
}

// the first 9 s of paper-fig12 with trot (straight at 0.5 m/s, limited), shared by the checks
const RunLog& flat_trot() {
  static const RunLog log = run("trot", 9.0);
  return log;
}

TEST(OdeSim, FlatTrotStaysUprightAndOnItsPath) {
  const testing::RunChecks c = testing::check_run(flat_trot());
  EXPECT_TRUE(c.finite);
  EXPECT_LT(c.max_tilt, 10 * kDeg);
  EXPECT_GT(c.path_length, 2.0);
  EXPECT_LT(c.end_error, 0.05 * c.path_length);
}

TEST(OdeSim, FlatTrotFeetHoldAndStayInTheirSectors) {
  const testing::RunChecks c = testing::check_run(flat_trot());
  EXPECT_GE(c.slips.size(), 10u);
  EXPECT_LT(c.max_slip, 0.02);
  EXPECT_LT(c.max_outside, 0.01);
}

TEST(OdeSim, EveryReturnEndsWithATouchdownFromContact) {
  const RunLog& log = flat_trot();
  const testing::RunChecks c = testing::check_run(log);
  EXPECT_GE(c.lifts, 8);
  EXPECT_EQ(c.touchdowns + c.in_the_air_at_end, c.lifts);
  EXPECT_EQ(c.touchdowns_without_contact, 0);
  // at each touchdown the foot is on the ground, and it came down before the margin depth
  const int wz = testing::column(log, "FL_wz");
  for (std::size_t k = 1; k < log.rows.size(); ++k) {
    for (int i = 0; i < log.robot.leg_count(); ++i) {
      if (!(log.rows[k].out.legs[i].events & kEventTouchdown)) continue;
      const LegOutput& before = log.rows[k - 1].out.legs[i];
      EXPECT_EQ(before.phase, Phase::kPlacing);
      EXPECT_GT(before.foot.z, -0.03);
      const double foot_bottom = log.rows[k].extra[wz + i] - OdeModelParams{}.foot_radius;
      EXPECT_NEAR(foot_bottom, 0.0, 0.005) << log.robot.legs[i].name << " at " << log.rows[k].t;
    }
  }
}

TEST(OdeSim, WithoutContactTheFootGoesDownToTheMarginDepth) {
  // a threshold no contact reaches: the planner ends each placing at -d by itself
  OdeOptions o;
  o.contact_threshold = 1e9;
  const RunLog log = run("trot", 2.5, o);
  const testing::RunChecks c = testing::check_run(log);
  ASSERT_GE(c.touchdowns, 2);
  EXPECT_EQ(c.touchdowns_without_contact, c.touchdowns);
  double lowest = 0;
  for (const CycleRecord& r : log.rows) {
    for (const LegOutput& leg : std::span(r.out.legs.data(), r.out.leg_count)) {
      if (leg.phase == Phase::kPlacing) lowest = std::min(lowest, leg.foot.z);
    }
  }
  // the last placing cycle ends within one cycle's descent (0.5 m/s x 30 ms) above -d = -3 cm
  const Robot r = chariot3();
  EXPECT_LE(lowest, -0.03 + r.ret.place_speed * r.cycle_time + 1e-9);
}

TEST(OdeSim, SameScenarioGivesTheSameLog) {
  const RunLog a = run("trot", 2.0), b = run("trot", 2.0);
  EXPECT_EQ(csv(a), csv(b));
  OdeOptions rough;
  rough.terrain.kind = TerrainKind::kRough;
  rough.terrain.seed = 4;
  rough.terrain.extent = 12;
  EXPECT_EQ(csv(run("creep", 2.0, rough)), csv(run("creep", 2.0, rough)));
  // the walker, stepped by the direct solver
  const Robot walker = testing::walker_hexapod();
  const auto walk = [&] {
    Planner p(physics_planner_config(walker, *builtin_gait("tripod", walker)));
    return csv(run_ode(p, fig12(2.0), "tripod", OdeOptions{}));
  };
  EXPECT_EQ(walk(), walk());
}

TEST(OdeSim, RoughGroundShortRunsStayUp) {
  for (const char* gait : {"trot", "creep"}) {
    for (std::uint64_t seed : {1u, 2u}) {
      OdeOptions o;
      o.terrain.kind = TerrainKind::kRough;
      o.terrain.seed = seed;
      o.terrain.bump_height = 0.03;
      o.terrain.extent = 16;
      const RunLog log = run(gait, 7.0, o);
      const testing::RunChecks c = testing::check_run(log);
      EXPECT_TRUE(c.finite) << gait << " seed " << seed;
      EXPECT_LT(c.max_tilt, 10 * kDeg) << gait << " seed " << seed;
      EXPECT_GE(c.touchdowns, 2) << gait << " seed " << seed;
      // the start pad is flat, so the first steps reach the bumps
      EXPECT_GT(c.path_length, 0.5) << gait << " seed " << seed;
    }
  }
}

TEST(OdeSim, LogCarriesTheExtraColumns) {
  const RunLog& log = flat_trot();
  EXPECT_EQ(log.simulator, "ode");
  ASSERT_FALSE(log.rows.empty());
  EXPECT_EQ(log.extra_columns, OdeSimulator::columns(log.robot));
  for (const CycleRecord& r : log.rows) ASSERT_EQ(r.extra.size(), log.extra_columns.size());
  const std::vector<std::string> first = {
      "roll",     "pitch",    "FL_force",         "FR_force",
      "HL_force", "HR_force", "wheel_left_speed", "wheel_right_speed"};
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(log.extra_columns[k], first[k]);
  // the extra columns end the header, before the gait of the cycle
  const std::string header = log_header(log);
  std::string tail;
  for (const std::string& name : log.extra_columns) tail += "," + name;
  tail += ",gait";
  ASSERT_GT(header.size(), tail.size());
  EXPECT_EQ(header.substr(header.size() - tail.size()), tail);
  // straight at the start: both wheels at the limited speed
  const CycleRecord& r = log.rows[60];
  EXPECT_NEAR(r.extra[testing::column(log, "wheel_left_speed")], r.out.limited.v, 0.02);
  EXPECT_NEAR(r.extra[testing::column(log, "wheel_right_speed")], r.out.limited.v, 0.02);
}

// The columns follow the robot: its legs' names, and no wheel columns without wheels.
TEST(OdeSim, ExtraColumnsFollowTheRobot) {
  const std::vector<std::string> walker = OdeSimulator::columns(testing::walker_hexapod());
  const std::vector<std::string> first = {"roll",     "pitch",    "L1_force", "R1_force",
                                          "L2_force", "R2_force", "L3_force", "R3_force",
                                          "plan_x",   "plan_y",   "plan_yaw", "L1_mx"};
  ASSERT_GT(walker.size(), first.size());
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(walker[k], first[k]);
  EXPECT_EQ(walker.size(), 2 + 6 + 3 + 9 * 6u);
  EXPECT_EQ(walker.back(), "R3_pen");
  const std::vector<std::string> wheeled = OdeSimulator::columns(testing::wheeled_hexapod());
  EXPECT_EQ(wheeled.size(), walker.size() + 4);
  EXPECT_EQ(wheeled[8], "wheel_left_speed");
  EXPECT_EQ(OdeSimulator::columns(chariot3()).size(), 2 + 4 + 4 + 3 + 9 * 4u);
  // a simulator's columns are those of its own robot
  const OdeSimulator sim(testing::walker_hexapod(), OdeOptions{});
  EXPECT_EQ(sim.name(), "ode");
  EXPECT_EQ(sim.extra_columns(), walker);
}

// The walker standing still for 1.2 s: its support legs hold the load their feet measure, so
// the measured feet stay at their set-points (0.4 mm measured; 2.1 mm of give without) and the
// feet grip without pushing sideways (a sideways reaction of 0.04 of the load; 0.34 without:
// the servos' give splays the gripping feet outward).
TEST(OdeSim, TheWalkersLegsHoldTheirLoad) {
  const Robot r = testing::walker_hexapod();
  for (const double filter : {OdeOptions{}.load_feedforward_time, 0.0}) {
    Planner p(physics_planner_config(r, *builtin_gait("tripod", r)));
    OdeOptions o;
    o.load_feedforward_time = filter;
    OdeSimulator sim(r, o);
    RunLoop loop(p, sim);
    for (int k = 0; k < 40; ++k) loop.step({0, 0});
    double give = 0, sideways = 0;
    for (int i = 0; i < r.leg_count(); ++i) {
      const Vec3 m = foot_point(r, o.model, i, sim.world().joint_angles(i));
      give = std::max(give, std::abs(m.z - loop.last().out.legs[i].foot.z));
      const Vec3 f = sim.world().foot_reaction(i);
      sideways = std::max(sideways, std::hypot(f.x, f.y) / f.z);
    }
    if (filter > 0) {
      EXPECT_LT(give, 1e-3);
      EXPECT_LT(sideways, 0.1);
    } else {
      EXPECT_GT(give, 1.5e-3);
      EXPECT_GT(sideways, 0.25);
    }
  }
}

// 18 s on flat ground: straight at 0.3 m/s for 8 s, a curve to the left (0.3 m/s, 0.3 rad/s) for
// 5 s, a spin to the right (-0.3 rad/s) for 5 s, with the planner of the physics simulation.
Scenario walk_and_turn() {
  Scenario s;
  s.name = "walk-and-turn";
  s.duration = 18;
  s.table = {{0, 0.3, 0}, {8, 0.3, 0}, {8, 0.3, 0.3}, {13, 0.3, 0.3}, {13, 0, -0.3}, {18, 0, -0.3}};
  return s;
}

struct HexapodCase {
  bool wheels;
  const char* gait;
  // the fraction of the commanded 2.4 m of the straight that the planner's limited twist covers:
  // tripod returns half the legs at once (0.92 measured), wave one leg in six (0.15)
  double straight_fraction;
};

class HexapodWalk : public ::testing::TestWithParam<HexapodCase> {};

// Upright (the tilt bound of a trusted run), on the planned path, no support foot sliding beyond
// the slip bound, every return ending in a touchdown from contact, no NaN. Measured: tilt at most
// 1.6 deg with wheels and 0.9 deg without; on the straight 0.92 (tripod) and 0.15 (wave) of the
// commanded distance, within 1.5 % of the planned; heading 0.02 rad or less from the plan's at the
// end; the largest slip of a stance 1.4 cm (wheeled) and 0.9 cm (walker).
TEST_P(HexapodWalk, WalksAndTurnsUprightWithTheFeetInPlace) {
  const HexapodCase& param = GetParam();
  const Robot robot = testing::hexapod(param.wheels);
  Planner planner(physics_planner_config(robot, *builtin_gait(param.gait, robot)));
  const RunLog log = run_ode(planner, walk_and_turn(), param.gait, OdeOptions{});
  const testing::RunChecks c = testing::check_run(log);
  const PhysicsLimits limits;
  EXPECT_TRUE(c.finite);
  EXPECT_LT(c.max_tilt, limits.max_tilt);
  EXPECT_LT(c.max_slip, limits.max_slip);
  EXPECT_LT(c.max_outside, limits.max_outside);
  EXPECT_LT(c.max_penetration, limits.max_penetration);
  EXPECT_LT(c.stuck_at, 0);
  EXPECT_LT(c.end_error, 0.05 * c.path_length);
  EXPECT_EQ(c.touchdowns_without_contact, 0);
  EXPECT_EQ(c.touchdowns + c.in_the_air_at_end, c.lifts);
  EXPECT_GE(c.lifts, 12);
  EXPECT_TRUE(physics_problems(c).empty());
  // the straight: forward by the planner's share of the command, the body following the plan
  const CycleRecord& straight = log.rows[static_cast<std::size_t>(8.0 / robot.cycle_time) - 1];
  const double planned = straight.extra[testing::column(log, "plan_x")];
  EXPECT_GT(planned, (param.straight_fraction - 0.03) * 2.4);
  EXPECT_NEAR(straight.pose.x, planned, 0.03 * planned);
  EXPECT_NEAR(straight.pose.y, 0, 0.02);
  // the turns: the measured heading follows the planned one
  const CycleRecord& last = log.rows.back();
  EXPECT_NEAR(last.pose.yaw, last.extra[testing::column(log, "plan_yaw")], 0.05);
}

INSTANTIATE_TEST_SUITE_P(
    Hexapods, HexapodWalk,
    ::testing::Values(HexapodCase{true, "tripod", 0.92}, HexapodCase{true, "wave", 0.15},
                      HexapodCase{false, "tripod", 0.92}, HexapodCase{false, "wave", 0.15}),
    [](const ::testing::TestParamInfo<HexapodCase>& info) {
      return std::string(info.param.wheels ? "wheeled_" : "walker_") + info.param.gait;
    });

TEST(OdeSim, StepsThatDoNotDivideTheCyclesAreRejected) {
  Planner p = contact_planner("trot");
  OdeOptions o;
  o.world.step = 0.0007;
  // Chariot III's hardware cycle is 5 ms: 7.14 steps of 0.7 ms
  try {
    OdeSimulator sim(p.robot(), o);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "hardware_cycle");
    EXPECT_NE(std::string(e.what()).find("physics steps (7e-04 s)"), std::string::npos)
        << e.what();
  }
  Robot r = p.robot();
  r.hardware_cycle = 0.007;  // 0.03 s is 4.29 hardware cycles
  o.world.step = 0.001;
  try {
    OdeSimulator sim(r, o);
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "cycle_time");
  }
}

}  // namespace
}  // namespace pedgait::ode
