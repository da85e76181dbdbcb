// Tests of src/sim/random_commands.cpp: the seeded random command sequence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fnv1a.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {
namespace {

RandomCommandOptions with_seed(std::uint64_t seed) {
  RandomCommandOptions o;
  o.seed = seed;
  return o;
}

std::string written(const Scenario& s) {
  std::ostringstream out;
  write_command_table(out, s);
  return out.str();
}

// FNV-1a of the written text: a change anywhere in it changes it
using testing_support::fnv1a;

TEST(RandomScenario, SameOptionsSameTable) {
  for (std::uint64_t seed : {0ull, 1ull, 7ull, 123456789ull}) {
    EXPECT_EQ(written(random_scenario(with_seed(seed))), written(random_scenario(with_seed(seed))));
  }
}

// The sequence must not depend on the standard library or the machine (mt19937_64's output is
// fixed by the standard, the rest is arithmetic on it). Golden value of seed 7, 60 s, the
// defaults; regenerate only when the generator is changed on purpose.
TEST(RandomScenario, GoldenSequenceOfSeed7) {
  RandomCommandOptions o = with_seed(7);
  o.duration = 60;
  const std::string table = written(random_scenario(o));
  EXPECT_EQ(fnv1a(table), 0xab6671530e8c7fcbull) << table;
}

TEST(RandomScenario, DifferentSeedsDiffer) {
  EXPECT_NE(written(random_scenario(with_seed(1))), written(random_scenario(with_seed(2))));
  EXPECT_NE(written(random_scenario(with_seed(7))), written(random_scenario(with_seed(8))));
}

TEST(RandomScenario, NameCarriesTheSeed) {
  EXPECT_EQ(random_scenario(with_seed(42)).name, "random-42");
}

// the invariants of every generated table under the given options
void expect_within_options(const Scenario& s, const RandomCommandOptions& o) {
  SCOPED_TRACE("seed " + std::to_string(o.seed));
  ASSERT_GE(s.table.size(), 2u);
  EXPECT_EQ(s.duration, o.duration);
  EXPECT_EQ(s.table.front().t, 0);
  EXPECT_EQ(s.table.back().t, o.duration);
  double segment_start = 0;
  for (std::size_t i = 0; i < s.table.size(); ++i) {
    const CommandBreakpoint& b = s.table[i];
    EXPECT_TRUE(std::isfinite(b.v) && std::isfinite(b.w));
    EXPECT_LE(std::abs(b.v), o.max_speed);
    EXPECT_LE(std::abs(b.w), o.max_yaw_rate);
    if (i == 0 || b.t == s.table[i - 1].t) continue;
    EXPECT_GT(b.t, s.table[i - 1].t) << "row " << i;
    // a segment lasts between min_segment and max_segment (tolerance for the 10 ms grid sum)
    const double length = b.t - segment_start;
    EXPECT_GE(length, o.min_segment - 1e-9) << "row " << i;
    EXPECT_LE(length, o.max_segment + 1e-9) << "row " << i;
    segment_start = b.t;
  }
}

TEST(RandomScenario, StaysWithinTheOptions) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RandomCommandOptions o = with_seed(seed);
    expect_within_options(random_scenario(o), o);
    o.duration = 37.777;
    o.max_speed = 0.3;
    o.max_yaw_rate = 2.5;
    o.min_segment = 0.2;
    o.max_segment = 1.5;
    expect_within_options(random_scenario(o), o);
  }
}

TEST(RandomScenario, ShorterThanOneSegment) {
  RandomCommandOptions o = with_seed(3);
  o.duration = 0.2;
  const Scenario s = random_scenario(o);
  EXPECT_EQ(s.table.front().t, 0);
  EXPECT_EQ(s.table.back().t, 0.2);
  for (const CommandBreakpoint& b : s.table) EXPECT_TRUE(b.t == 0 || b.t == 0.2);
}

TEST(RandomScenario, ZeroBoundsGiveRest) {
  RandomCommandOptions o = with_seed(5);
  o.max_speed = 0;
  o.max_yaw_rate = 0;
  for (const CommandBreakpoint& b : random_scenario(o).table) {
    EXPECT_EQ(b.v, 0);
    EXPECT_EQ(b.w, 0);
  }
}

// Over 20 seeds every kind of command the planner must survive turns up.
TEST(RandomScenario, ContainsStepsSpinsReversalsStopsAndSpeedsBeyondTheLimits) {
  int steps = 0, spins = 0, reversals = 0, stops = 0, beyond = 0, curves = 0, ramps = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto& table = random_scenario(with_seed(seed)).table;
    for (std::size_t i = 1; i < table.size(); ++i) {
      const CommandBreakpoint &a = table[i - 1], &b = table[i];
      const bool changes = a.v != b.v || a.w != b.w;
      if (a.t == b.t && changes) ++steps;
      if (a.t < b.t && changes) ++ramps;
      if (a.t < b.t && a.v == 0 && b.v == 0 && a.w == b.w && b.w != 0) ++spins;
      if (a.v * b.v < 0) ++reversals;
      if (a.t < b.t && a.v == 0 && a.w == 0 && b.v == 0 && b.w == 0) ++stops;
      if (std::abs(b.v) > 0.6) ++beyond;
      if (b.v != 0 && b.w != 0) ++curves;
    }
  }
  EXPECT_GT(steps, 0);
  EXPECT_GT(ramps, 0);
  EXPECT_GT(spins, 0);
  EXPECT_GT(reversals, 0);
  EXPECT_GT(stops, 0);
  EXPECT_GT(beyond, 0);
  EXPECT_GT(curves, 0);
}

TEST(RandomScenario, RejectsInvalidOptions) {
  const auto bad = [](auto change) {
    RandomCommandOptions o;
    change(o);
    return o;
  };
  const RandomCommandOptions cases[] = {
      bad([](auto& o) { o.duration = 0; }),           bad([](auto& o) { o.duration = -1; }),
      bad([](auto& o) { o.duration = INFINITY; }),    bad([](auto& o) { o.duration = NAN; }),
      bad([](auto& o) { o.max_speed = -0.1; }),       bad([](auto& o) { o.max_yaw_rate = NAN; }),
      bad([](auto& o) { o.min_segment = 0; }),        bad([](auto& o) { o.min_segment = 7; }),
      bad([](auto& o) { o.max_segment = INFINITY; }), bad([](auto& o) { o.duration = 1e12; }),
  };
  for (const RandomCommandOptions& o : cases) {
    EXPECT_THROW(random_scenario(o), std::invalid_argument);
  }
}

}  // namespace
}  // namespace pedgait
