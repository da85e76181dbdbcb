// Tests of src/core/gait.cpp: the groups of creep, trot and pace (Table 2 of the paper,
// algorithm.md §5 rule 1), gait_by_name and validate().
#include "pedgait/gait.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "chariot_legs.hpp"
#include "pedgait/robot_yaml.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

// the legs of every group, as sets
std::vector<std::set<int>> groups(const GaitSpec& g) {
  std::vector<std::set<int>> out(g.group_count);
  for (int i = 0; i < kChariotLegs; ++i) out.at(g.group_of_leg[i]).insert(i);
  return out;
}

TEST(Gait, CreepReturnsOneLegAtATime) {
  const GaitSpec g = creep_gait();
  EXPECT_EQ(g.name, "creep");
  EXPECT_EQ(g.group_count, 4);
  // four groups of one leg each
  for (const auto& s : groups(g)) EXPECT_EQ(s.size(), 1u);
  // eqs. (8)-(13): every support leg is limited, always
  EXPECT_EQ(g.limiter, LimiterPolicy::kEverySupportGroup);
  EXPECT_NO_THROW(validate(g));
}

TEST(Gait, TrotPairsTheDiagonalLegs) {
  // Table 2: A = {FL, HR}, B = {FR, HL}
  const GaitSpec g = trot_gait();
  EXPECT_EQ(g.name, "trot");
  ASSERT_EQ(g.group_count, 2);
  EXPECT_EQ(g.group_of_leg[FL], g.group_of_leg[HR]);
  EXPECT_EQ(g.group_of_leg[FR], g.group_of_leg[HL]);
  EXPECT_NE(g.group_of_leg[FL], g.group_of_leg[FR]);
  const auto gs = groups(g);
  EXPECT_EQ(gs[g.group_of_leg[FL]], (std::set<int>{FL, HR}));
  EXPECT_EQ(gs[g.group_of_leg[FR]], (std::set<int>{FR, HL}));
  // eqs. (18)-(21): limited only while a group returns
  EXPECT_EQ(g.limiter, LimiterPolicy::kWhileReturning);
  EXPECT_NO_THROW(validate(g));
}

TEST(Gait, PacePairsTheLegsOfOneSide) {
  // Table 2: A = {FL, HL}, B = {FR, HR}
  const GaitSpec g = pace_gait();
  EXPECT_EQ(g.name, "pace");
  ASSERT_EQ(g.group_count, 2);
  const auto gs = groups(g);
  EXPECT_EQ(gs[g.group_of_leg[FL]], (std::set<int>{FL, HL}));
  EXPECT_EQ(gs[g.group_of_leg[FR]], (std::set<int>{FR, HR}));
  EXPECT_NE(g.group_of_leg[FL], g.group_of_leg[FR]);
  // the only difference between trot and pace is the grouping (algorithm.md §5 rule 1)
  EXPECT_EQ(g.limiter, trot_gait().limiter);
  EXPECT_NO_THROW(validate(g));
}

TEST(Gait, ByName) {
  for (const char* name : {"creep", "trot", "pace"}) {
    const auto g = gait_by_name(name);
    ASSERT_TRUE(g.has_value()) << name;
    EXPECT_EQ(g->name, name);
  }
  EXPECT_EQ(gait_by_name("trot")->group_of_leg, trot_gait().group_of_leg);
  EXPECT_EQ(gait_by_name("pace")->group_of_leg, pace_gait().group_of_leg);
  EXPECT_EQ(gait_by_name("creep")->group_of_leg, creep_gait().group_of_leg);
  for (const char* name : {"", "Trot", "gallop", "trot ", "pac"}) {
    EXPECT_FALSE(gait_by_name(name).has_value()) << "'" << name << "'";
  }
}

TEST(Gait, ValidateAcceptsOtherPartitions) {
  // three groups: {FL}, {FR}, {HL, HR}
  GaitSpec g{"three", 4, 3, {0, 1, 2, 2}, LimiterPolicy::kEverySupportGroup};
  EXPECT_NO_THROW(validate(g));
}

struct BadGait {
  const char* what;
  GaitSpec gait;
  const char* field;
};

class GaitValidateRejects : public ::testing::TestWithParam<BadGait> {};

TEST_P(GaitValidateRejects, NamesTheField) {
  try {
    validate(GetParam().gait);
    FAIL() << GetParam().what << ": accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), GetParam().field) << GetParam().what << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, GaitValidateRejects,
    ::testing::Values(
        // all four legs in one group would lift every leg at once
        BadGait{
            "one group", {"x", 4, 1, {0, 0, 0, 0}, LimiterPolicy::kWhileReturning}, "gait.groups"},
        BadGait{
            "no groups", {"x", 4, 0, {0, 0, 0, 0}, LimiterPolicy::kWhileReturning}, "gait.groups"},
        BadGait{"five groups",
                {"x", 4, 5, {0, 1, 2, 3}, LimiterPolicy::kWhileReturning},
                "gait.groups"},
        BadGait{"negative group",
                {"x", 4, 2, {0, 1, -1, 0}, LimiterPolicy::kWhileReturning},
                "gait.group_of_leg.3"},
        BadGait{"group past the count",
                {"x", 4, 2, {0, 1, 1, 2}, LimiterPolicy::kWhileReturning},
                "gait.group_of_leg.4"},
        BadGait{"empty group",
                {"x", 4, 2, {0, 0, 0, 0}, LimiterPolicy::kWhileReturning},
                "gait.groups.2"},
        BadGait{"empty group among three",
                {"x", 4, 3, {0, 2, 0, 2}, LimiterPolicy::kEverySupportGroup},
                "gait.groups.2"},
        // the name is a cell of log.csv
        BadGait{"comma in the name",
                {"a,b", 4, 2, {0, 1, 1, 0}, LimiterPolicy::kWhileReturning},
                "gait.name"},
        BadGait{"double quote in the name",
                {"\"a", 4, 2, {0, 1, 1, 0}, LimiterPolicy::kWhileReturning},
                "gait.name"},
        // an enum from a cast: neither of the two limiters
        BadGait{"limiter out of range",
                {"x", 4, 2, {0, 1, 1, 0}, static_cast<LimiterPolicy>(7)},
                "gait.limiter"}),
    [](const ::testing::TestParamInfo<BadGait>& info) {
      std::string name;
      for (const char* c = info.param.what; *c; ++c) name += (*c == ' ') ? '_' : *c;
      return name;
    });

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

Robot robot_file(const char* name) {
  return load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/" + name);
}

Robot chariot_without_wheels() {
  Robot r = chariot3();
  r.wheels.present = false;
  return r;
}

// A free gait whose allowed sets leave out a leg alone would never return that leg (the robot
// would stand at its limit): refused, naming the leg; filled by set_allowed_sets it is taken.
TEST(FreeGait, EveryLegMayReturnAlone) {
  const Robot r = chariot3();
  GaitSpec g = free_gait(r);
  EXPECT_NO_THROW(validate(g, r));
  g.allowed.fill(0);
  try {
    validate(g, r);
    FAIL() << "a free gait that allows no set was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "gait.allowed");
    EXPECT_NE(std::string(e.what()).find("FL"), std::string::npos) << e.what();
  }
  set_allowed_sets(g, r);
  EXPECT_NO_THROW(validate(g, r));
}

// The built-in gaits come from where the legs are: Chariot III's are gait_by_name's; the
// hexapods' tripod is {L1, R2, L3} and {R1, L2, R3} (legs L1 R1 L2 R2 L3 R3), whatever the order
// of the legs in the file.
TEST(BuiltinGaits, FromTheLegsPlaces) {
  const Robot c = chariot3();
  for (const char* name : {"creep", "trot", "pace"}) {
    const GaitSpec g = *builtin_gait(name, c);
    EXPECT_EQ(g.group_of_leg, gait_by_name(name)->group_of_leg) << name;
    EXPECT_EQ(g.limiter, gait_by_name(name)->limiter) << name;
  }
  EXPECT_EQ(builtin_gait_names(c), (std::vector<std::string>{"creep", "trot", "pace", "free"}));
  const Robot h = robot_file("hexapod-walker.yaml");
  EXPECT_EQ(builtin_gait_names(h), (std::vector<std::string>{"tripod", "wave", "free"}));
  const GaitSpec tripod = *builtin_gait("tripod", h);
  EXPECT_EQ(tripod.group_count, 2);
  EXPECT_EQ(tripod.limiter, LimiterPolicy::kWhileReturning);
  EXPECT_EQ(tripod.group_legs(0), leg_bit(0) | leg_bit(3) | leg_bit(4));  // L1, R2, L3
  EXPECT_EQ(tripod.group_legs(1), leg_bit(1) | leg_bit(2) | leg_bit(5));  // R1, L2, R3
  const GaitSpec wave = *builtin_gait("wave", h);
  EXPECT_EQ(wave.group_count, 6);
  EXPECT_EQ(wave.limiter, LimiterPolicy::kEverySupportGroup);
  EXPECT_FALSE(builtin_gait("trot", h).has_value());
  EXPECT_FALSE(builtin_gait("tripod", c).has_value());
  // the legs in another order: the same legs in each group
  Robot shuffled = h;
  std::swap(shuffled.legs[0], shuffled.legs[5]);  // R3 first, L1 last
  const GaitSpec t2 = *builtin_gait("tripod", shuffled);
  EXPECT_EQ(t2.group_of_leg[5], t2.group_of_leg[3]);  // L1 with R2
  EXPECT_EQ(t2.group_of_leg[5], t2.group_of_leg[4]);  // and L3
  EXPECT_NE(t2.group_of_leg[5], t2.group_of_leg[0]);  // not with R3
}

// Stability margins by hand. The hexapod's reference points lie 0.45 m from the hips at the
// sectors' middle angles: R1 (0.6 + 0.45 cos -80, -0.25 + 0.45 sin -80) = (0.67814, -0.69316),
// L2 (0, 0.70), R3 (-0.67814, -0.69316). Lifting {L1, R2, L3} leaves that triangle: the centre
// is 0.69316 m from its base and |d x (O - R1)| / |d| = 0.47470 / 1.54944 = 0.30637 m from each
// slanted side, d = L2 - R1 = (-0.67814, 1.39316).
TEST(StabilityMargin, OfTheHexapodsTripodByHand) {
  const Robot h = robot_file("hexapod-walker.yaml");
  const GaitSpec tripod = *builtin_gait("tripod", h);
  EXPECT_NEAR(stability_margin(h, tripod.group_legs(0)), 0.306367, 1e-6);
  EXPECT_NEAR(stability_margin(h, tripod.group_legs(1)), 0.306367, 1e-6);
  EXPECT_NO_THROW(validate(tripod, h));
  EXPECT_NO_THROW(validate(*builtin_gait("wave", h), h));
  EXPECT_NO_THROW(validate(*builtin_gait("tripod", robot_file("hexapod-wheeled.yaml")),
                           robot_file("hexapod-wheeled.yaml")));
}

// Chariot III without its wheels: trot leaves FR (0.61391, -0.62286) and HL (-0.61391, 0.62286),
// a line through the centre (margin 0, no polygon); creep leaves three corners of a rectangle
// whose diagonal passes through the centre (margin 0). Both refused, naming group and margin.
TEST(StabilityMargin, AFourLeggedWalkerHasNoStableGait) {
  const Robot w = chariot_without_wheels();
  for (const char* name : {"creep", "trot", "pace"}) {
    SCOPED_TRACE(name);
    try {
      validate(*builtin_gait(name, w), w);
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), "gait.groups.1") << e.what();
      EXPECT_NE(std::string(e.what()).find("not statically stable"), std::string::npos);
    }
  }
  EXPECT_NEAR(stability_margin(w, leg_bit(FL)), 0.0, 1e-12);
  // with its wheels the same gaits are stable: (0, +-0.29) are in every polygon
  for (const char* name : {"creep", "trot", "pace"}) {
    EXPECT_NO_THROW(validate(*builtin_gait(name, chariot3()), chariot3())) << name;
  }
}

// a file of its own per process (ctest runs tests side by side) and call
std::string gait_file(const std::string& text) {
  static int n = 0;
  const std::string path = ::testing::TempDir() + "/pedgait_gait_test_" +
                           std::to_string(::getpid()) + "_" + std::to_string(n++) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

InputError gait_error(const std::string& text, const Robot& robot) {
  try {
    load_gait_yaml(gait_file(text), robot);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", -1, "", "");
}

TEST(GaitFile, ATripodByLegNames) {
  const Robot h = robot_file("hexapod-walker.yaml");
  const GaitSpec g = load_gait_yaml(gait_file("name: my-tripod\n"
                                              "groups: [[L1, R2, L3], [R1, L2, R3]]\n"
                                              "limiter: while-returning\n"),
                                    h);
  EXPECT_EQ(g.name, "my-tripod");
  EXPECT_EQ(g.group_of_leg, builtin_gait("tripod", h)->group_of_leg);
  EXPECT_EQ(g.limiter, LimiterPolicy::kWhileReturning);
  // resolve_gait: a name built in, else a file
  EXPECT_EQ(resolve_gait("wave", h).group_count, 6);
  EXPECT_THROW(resolve_gait("gallop", h), ConfigError);
}

TEST(GaitFile, ErrorsNameLineAndField) {
  const Robot h = robot_file("hexapod-walker.yaml");
  const auto expect = [&](const std::string& text, int line, const std::string& field,
                          const std::string& words, const Robot& robot) {
    const InputError e = gait_error(text, robot);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  };
  expect("name: g\ngroups: [[L1, X9, L3], [R1, L2, R3, R2]]\nlimiter: while-returning\n", 2,
         "groups[0][1]", "unknown leg 'X9'", h);
  expect("name: g\ngroups: [[L1, R2, L3], [R1, L2, L1]]\nlimiter: while-returning\n", 2,
         "groups[1][2]", "is in group 1 already", h);
  expect("name: g\ngroups: [[L1, R2, L3], [R1, L2]]\nlimiter: while-returning\n", 2, "groups",
         "leg R3 is in no group", h);
  expect("name: g\ngroups: [[L1, R2, L3], [R1, L2, R3]]\nlimiter: sometimes\n", 3, "limiter",
         "not a policy", h);
  expect("name: g\ngroups: [[L1, R2, L3], [R1, L2, R3]]\nlimiter: while-returning\nspeed: 2\n", 4,
         "speed", "unknown key", h);
  expect("name: g\nlimiter: while-returning\n", 1, "groups", "missing", h);
  // a diagonal pair of a four-legged walker: the group on its own line, its margin named
  expect("name: diag\ngroups:\n  - [FL, HR]\n  - [FR, HL]\nlimiter: while-returning\n", 3,
         "groups[0]", "not statically stable", chariot_without_wheels());
}

}  // namespace
}  // namespace pedgait
