// The long checks of issue 3 (ctest label `long`): the whole paper-fig12 scenario with trot, pace
// and the free gait on flat ground, and trot, creep and the free gait on ten rough-ground seeds
// (3 cm bumps).
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "../run_checks.hpp"
#include "pedgait/sim_ode/ode_sim.hpp"

namespace pedgait::ode {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

RunLog run(const std::string& gait, const OdeOptions& options) {
  const Scenario s =
      load_scenario(std::filesystem::path(PEDGAIT_SOURCE_DIR) / "scenarios/paper-fig12.yaml");
  Planner p(physics_planner_config(chariot3(), *builtin_gait(gait, chariot3())));
  return run_ode(p, s, gait, options);
}

class FlatFig12 : public ::testing::TestWithParam<std::string> {};

// Issue 3's bounds on flat ground, with the planner of the physics simulation (acceleration
// bounds of the drives) and the load-regulated support feet (docs/physics.md).
TEST_P(FlatFig12, FinishesUprightOnItsPathWithFeetInPlace) {
  const testing::RunChecks c = testing::check_run(run(GetParam(), OdeOptions{}));
  EXPECT_TRUE(c.finite);
  EXPECT_LT(c.max_tilt, 10 * kDeg);
  EXPECT_LT(c.end_error, 0.05 * c.path_length);
  EXPECT_EQ(c.touchdowns_without_contact, 0);
  EXPECT_EQ(c.touchdowns + c.in_the_air_at_end, c.lifts);
  EXPECT_LT(c.max_slip, 0.02);
  EXPECT_LT(c.max_outside, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Gaits, FlatFig12, ::testing::Values("trot", "pace", "free"));

class RoughFig12 : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(RoughFig12, FinishesWithoutTippingOrNaN) {
  OdeOptions o;
  o.terrain.kind = TerrainKind::kRough;
  o.terrain.seed = static_cast<std::uint64_t>(std::get<1>(GetParam()));
  o.terrain.bump_height = 0.03;
  const RunLog log = run(std::get<0>(GetParam()), o);
  const testing::RunChecks c = testing::check_run(log);
  EXPECT_TRUE(c.finite);
  EXPECT_LT(c.max_tilt, 10 * kDeg);
  // the run reaches the scenario's end (within the last gait cycle)
  EXPECT_GT(log.rows.back().t, 40.0 - log.robot.cycle_time);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RoughFig12,
                         ::testing::Combine(::testing::Values("trot", "creep", "free"),
                                            ::testing::Range(1, 11)));

}  // namespace
}  // namespace pedgait::ode
