// Tests of src/core/gait.cpp: the groups of creep, trot and pace (Table 2 of the paper,
// algorithm.md §5 rule 1), gait_by_name and validate().
#include "pedgait/gait.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "chariot_legs.hpp"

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
                "gait.groups.2"}),
    [](const ::testing::TestParamInfo<BadGait>& info) {
      std::string name;
      for (const char* c = info.param.what; *c; ++c) name += (*c == ' ') ? '_' : *c;
      return name;
    });

}  // namespace
}  // namespace pedgait
