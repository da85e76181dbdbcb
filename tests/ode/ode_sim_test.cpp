// Tests of src/ode/ode_sim.cpp: touchdown from contact, a short flat-ground trot with the checks
// of issue 3, determinism, short rough-ground runs, the log's extra columns.
#include "pedgait/sim_ode/ode_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <span>
#include <sstream>
#include <stdexcept>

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
  EXPECT_EQ(log.extra_columns, OdeSimulator::extra_columns(log.robot));
  for (const CycleRecord& r : log.rows) ASSERT_EQ(r.extra.size(), log.extra_columns.size());
  const std::vector<std::string> first = {
      "roll",     "pitch",    "FL_force",         "FR_force",
      "HL_force", "HR_force", "wheel_left_speed", "wheel_right_speed"};
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(log.extra_columns[k], first[k]);
  const std::string header = log_header(log);
  std::string tail;
  for (const std::string& name : log.extra_columns) tail += "," + name;
  ASSERT_GT(header.size(), tail.size());
  EXPECT_EQ(header.substr(header.size() - tail.size()), tail);
  // straight at the start: both wheels at the limited speed
  const CycleRecord& r = log.rows[60];
  EXPECT_NEAR(r.extra[testing::column(log, "wheel_left_speed")], r.out.limited.v, 0.02);
  EXPECT_NEAR(r.extra[testing::column(log, "wheel_right_speed")], r.out.limited.v, 0.02);
}

TEST(OdeSim, StepsThatDoNotDivideTheCyclesAreRejected) {
  Planner p = contact_planner("trot");
  OdeOptions o;
  o.world.step = 0.0007;
  EXPECT_THROW(OdeSimulator(p, o), std::invalid_argument);
}

}  // namespace
}  // namespace pedgait::ode
