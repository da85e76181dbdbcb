// Tests of src/ode/terrain.cpp: flat and seeded rough ground, the height field's grid.
#include "pedgait/sim_ode/terrain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pedgait::ode {
namespace {

TerrainOptions rough(std::uint64_t seed, double bump) {
  TerrainOptions o;
  o.kind = TerrainKind::kRough;
  o.seed = seed;
  o.bump_height = bump;
  o.extent = 8;
  return o;
}

TEST(OdeTerrain, KindsByName) {
  EXPECT_EQ(terrain_kind("flat"), TerrainKind::kFlat);
  EXPECT_EQ(terrain_kind("rough"), TerrainKind::kRough);
  EXPECT_THROW(terrain_kind("bumpy"), std::invalid_argument);
}

TEST(OdeTerrain, FlatIsZeroEverywhere) {
  const TerrainShape flat{TerrainOptions{}};
  for (double x : {-3.0, 0.0, 0.7, 30.0}) EXPECT_EQ(flat.height(x, -x / 2), 0.0);
}

TEST(OdeTerrain, BumpsStayBelowTheBumpHeightAndReachIt) {
  for (double bump : {0.03, 0.05}) {
    const TerrainShape t(rough(7, bump));
    double highest = 0, lowest = 1;
    for (double x = -3.9; x < 3.9; x += 0.013) {
      for (double y = -3.9; y < 3.9; y += 0.017) {
        const double h = t.height(x, y);
        highest = std::max(highest, h);
        lowest = std::min(lowest, h);
      }
    }
    EXPECT_LE(highest, bump + 1e-12);
    EXPECT_GT(highest, 0.9 * bump);
    EXPECT_EQ(lowest, 0.0);
  }
}

TEST(OdeTerrain, StartPadIsFlat) {
  const TerrainShape t(rough(3, 0.05));
  for (double a = 0; a < 6.28; a += 0.1) {
    for (double r : {0.0, 0.5, 1.19}) EXPECT_EQ(t.height(r * std::cos(a), r * std::sin(a)), 0.0);
  }
}

TEST(OdeTerrain, SeedsGiveTheirOwnGround) {
  const std::vector<double> a = TerrainShape(rough(1, 0.03)).sample_grid();
  const std::vector<double> b = TerrainShape(rough(1, 0.03)).sample_grid();
  const std::vector<double> c = TerrainShape(rough(2, 0.03)).sample_grid();
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(OdeTerrain, GridRowsRunFromPlusYAndColumnsFromMinusX) {
  const TerrainOptions o = rough(5, 0.04);
  const TerrainShape t(o);
  const std::vector<double> grid = t.sample_grid();
  const int n = t.samples();
  ASSERT_EQ(n, static_cast<int>(std::lround(o.extent / o.sample_spacing)) + 1);
  const double step = o.extent / (n - 1);
  for (int j : {0, 17, n / 2, n - 1}) {
    for (int i : {0, 33, n / 3, n - 1}) {
      EXPECT_EQ(grid[static_cast<std::size_t>(j) * n + i],
                t.height(i * step - o.extent / 2, o.extent / 2 - j * step));
    }
  }
}

TEST(OdeTerrain, BadSizesAreRejected) {
  TerrainOptions o = rough(1, 0.03);
  o.bump_height = -0.01;
  EXPECT_THROW(TerrainShape{o}, std::invalid_argument);
  o = rough(1, 0.03);
  o.sample_spacing = 0;
  EXPECT_THROW(TerrainShape{o}, std::invalid_argument);
}

}  // namespace
}  // namespace pedgait::ode
