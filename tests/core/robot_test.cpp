// Tests of src/core/robot.cpp: the Chariot III values (algorithm.md §1) and validate().
#include "pedgait/robot.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "chariot_legs.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// legs_in counts the legs of a set as std::popcount does: every set of up to 16 legs, and sets
// with the high bits of the mask.
TEST(LegMasks, LegsInCountsTheBitsOfEveryMask) {
  for (LegMask m = 0; m < (1u << 16); ++m) ASSERT_EQ(legs_in(m), std::popcount(m)) << m;
  for (const LegMask m : {0x80000000u, 0xFFFFFFFFu, 0xAAAAAAAAu, 0x12345678u, 0xFFFF0000u}) {
    EXPECT_EQ(legs_in(m), std::popcount(m)) << m;
  }
  static_assert(legs_in(leg_bit(0) | leg_bit(3) | leg_bit(7)) == 3);
}

TEST(Chariot3, LegBasesAndSignsFollowSpecSection1) {
  // bases (+-0.46, +-0.20): front-back 0.92, left-right 0.40; order FL, FR, HL, HR
  const Robot r = chariot3();
  const Vec2 bases[kChariotLegs] = {{0.46, 0.20}, {0.46, -0.20}, {-0.46, 0.20}, {-0.46, -0.20}};
  const double lat[kChariotLegs] = {+1, -1, +1, -1}, end[kChariotLegs] = {+1, +1, -1, -1};
  for (int i = 0; i < kChariotLegs; ++i) {
    SCOPED_TRACE(kChariotLegNames[i]);
    EXPECT_DOUBLE_EQ(r.legs[i].base.x, bases[i].x);
    EXPECT_DOUBLE_EQ(r.legs[i].base.y, bases[i].y);
    EXPECT_EQ(r.legs[i].lateral_sign, lat[i]);
    EXPECT_EQ(r.legs[i].end_sign, end[i]);
    // workspace: radii 0.30 / 0.60, angles -20 .. 60 deg
    EXPECT_DOUBLE_EQ(r.legs[i].workspace.inner_radius, 0.30);
    EXPECT_DOUBLE_EQ(r.legs[i].workspace.outer_radius, 0.60);
    EXPECT_DOUBLE_EQ(r.legs[i].workspace.angle_min, -20 * kDeg);
    EXPECT_DOUBLE_EQ(r.legs[i].workspace.angle_max, 60 * kDeg);
  }
  EXPECT_EQ(std::string(kChariotLegNames[0]) + kChariotLegNames[1] + kChariotLegNames[2] +
                kChariotLegNames[3],
            "FLFRHLHR");
}

TEST(Chariot3, ScalarValuesFollowSpecSection1) {
  const Robot r = chariot3();
  EXPECT_EQ(r.name, "Chariot III");
  EXPECT_DOUBLE_EQ(r.links.hip_offset, 0.08);
  EXPECT_DOUBLE_EQ(r.links.thigh, 0.30);
  EXPECT_DOUBLE_EQ(r.links.shank, 0.38);
  EXPECT_DOUBLE_EQ(r.wheels.diameter, 0.6);
  EXPECT_DOUBLE_EQ(r.wheels.tread, 0.58);
  EXPECT_DOUBLE_EQ(r.ret.lift_height, 0.15);
  EXPECT_DOUBLE_EQ(r.ret.lift_speed, 0.5);
  EXPECT_DOUBLE_EQ(r.ret.swing_speed, 0.5);
  EXPECT_DOUBLE_EQ(r.ret.place_speed, 0.5);
  EXPECT_DOUBLE_EQ(r.ret.margin_time, 0.06);  // [convention] two cycles
  EXPECT_DOUBLE_EQ(r.cycle_time, 0.030);
  EXPECT_DOUBLE_EQ(r.hardware_cycle, 0.005);
  EXPECT_DOUBLE_EQ(r.hip_height, 0.30);  // [convention] the wheel axle height
  EXPECT_DOUBLE_EQ(r.mass, 65.0);
  EXPECT_DOUBLE_EQ(r.actuators.hip_yaw_power, 40.0);
  EXPECT_DOUBLE_EQ(r.actuators.hip_pitch_power, 60.0);
  EXPECT_DOUBLE_EQ(r.actuators.knee_power, 60.0);
  EXPECT_DOUBLE_EQ(r.actuators.wheel_power, 40.0);
  // wheel contacts at (0, +-tread/2) = (0, +-0.29) (algorithm.md §1.1)
  const auto w = r.wheel_contacts();
  EXPECT_DOUBLE_EQ(w[0].x, 0.0);
  EXPECT_DOUBLE_EQ(w[0].y, 0.29);
  EXPECT_DOUBLE_EQ(w[1].x, 0.0);
  EXPECT_DOUBLE_EQ(w[1].y, -0.29);
}

TEST(SymmetricLegs, PlacesTheBasesAtHalfTheDistances) {
  SectorSpec w;
  w.inner_radius = 0.2;
  const auto legs = symmetric_legs(1.0, 0.5, w);
  EXPECT_EQ(legs[0].base, (Vec2{0.5, 0.25}));
  EXPECT_EQ(legs[1].base, (Vec2{0.5, -0.25}));
  EXPECT_EQ(legs[2].base, (Vec2{-0.5, 0.25}));
  EXPECT_EQ(legs[3].base, (Vec2{-0.5, -0.25}));
  for (const LegSpec& l : legs) EXPECT_EQ(l.workspace.inner_radius, 0.2);
}

TEST(Validate, AcceptsChariot3) {
  EXPECT_NO_THROW(validate(chariot3()));
}

struct BadValue {
  const char* what;
  std::function<void(Robot&)> change;
  const char* field;  // the field the ConfigError must name
};

class ValidateRejects : public ::testing::TestWithParam<BadValue> {};

TEST_P(ValidateRejects, NamesTheField) {
  Robot r = chariot3();
  GetParam().change(r);
  try {
    validate(r);
    FAIL() << GetParam().what << ": accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), GetParam().field) << GetParam().what << ": " << e.what();
    // the message starts with the field
    EXPECT_EQ(std::string(e.what()).rfind(GetParam().field, 0), 0u) << e.what();
  }
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(
    Table, ValidateRejects,
    ::testing::Values(
        BadValue{"inner radius == outer", [](Robot& r) { r.legs[0].workspace.inner_radius = 0.60; },
                 "legs.FL.workspace.outer_radius"},
        BadValue{"inner radius > outer (HR)",
                 [](Robot& r) { r.legs[3].workspace.inner_radius = 0.70; },
                 "legs.HR.workspace.outer_radius"},
        BadValue{"negative inner radius", [](Robot& r) { r.legs[1].workspace.inner_radius = -0.1; },
                 "legs.FR.workspace.inner_radius"},
        BadValue{"empty angle range",
                 [](Robot& r) { r.legs[2].workspace.angle_max = r.legs[2].workspace.angle_min; },
                 "legs.HL.workspace.angle_max"},
        BadValue{"reversed angle range",
                 [](Robot& r) {
                   r.legs[0].workspace.angle_min = 60 * kDeg;
                   r.legs[0].workspace.angle_max = -20 * kDeg;
                 },
                 "legs.FL.workspace.angle_max"},
        BadValue{"zero swing speed", [](Robot& r) { r.ret.swing_speed = 0; }, "return.swing_speed"},
        BadValue{"negative lift speed", [](Robot& r) { r.ret.lift_speed = -0.5; },
                 "return.lift_speed"},
        BadValue{"zero place speed", [](Robot& r) { r.ret.place_speed = 0; }, "return.place_speed"},
        BadValue{"NaN max speed", [](Robot& r) { r.max_speed = kNaN; }, "limits.max_speed"},
        BadValue{"zero max yaw rate", [](Robot& r) { r.max_yaw_rate = 0; }, "limits.max_yaw_rate"},
        BadValue{"zero cycle time", [](Robot& r) { r.cycle_time = 0; }, "cycle_time"},
        BadValue{"hardware cycle longer than the gait cycle",
                 [](Robot& r) { r.hardware_cycle = 0.05; }, "hardware_cycle"},
        BadValue{"negative margin time", [](Robot& r) { r.ret.margin_time = -0.01; },
                 "return.margin_time"},
        BadValue{"lift height above the hip", [](Robot& r) { r.ret.lift_height = 0.35; },
                 "return.lift_height"},
        BadValue{"zero thigh", [](Robot& r) { r.links.thigh = 0; }, "links.thigh"},
        BadValue{"zero tread", [](Robot& r) { r.wheels.tread = 0; }, "wheels.tread"},
        BadValue{"zero mass", [](Robot& r) { r.mass = 0; }, "mass"},
        BadValue{"infinite base", [](Robot& r) { r.legs[1].base.x = INFINITY; }, "legs.FR.base"},
        // issue 9: numbers that pass every comparison but make the geometry non-finite. A thigh
        // and shank of 1e200 m square to infinity in the reach (d^2 = r^2 + z^2 is finite, but
        // thigh^2 + d^2 - shank^2 is inf - inf = NaN), so the joint angles are NaN.
        BadValue{"thigh and shank 1e200",
                 [](Robot& r) { r.links.thigh = r.links.shank = 1e200; }, "links.thigh"},
        // 2e154 squared is 4e308, above the largest double (1.8e308)
        BadValue{"shank whose square overflows", [](Robot& r) { r.links.shank = 2e154; },
                 "links.shank"},
        BadValue{"hip offset beyond 1 km", [](Robot& r) { r.links.hip_offset = 1000.5; },
                 "links.hip_offset"},
        // 0.15 m over 1e-320 m/s overflows the lift time to infinity
        BadValue{"subnormal lift speed", [](Robot& r) { r.ret.lift_speed = 1e-320; },
                 "return.lift_speed"},
        BadValue{"swing speed beyond 1000 m/s", [](Robot& r) { r.ret.swing_speed = 1e300; },
                 "return.swing_speed"},
        BadValue{"huge max speed", [](Robot& r) { r.max_speed = 1e308; }, "limits.max_speed"},
        BadValue{"huge margin time", [](Robot& r) { r.ret.margin_time = 1e300; },
                 "return.margin_time"},
        // 1e-7 s cycles: 3e8 cycles for a 30 s run
        BadValue{"cycle time below 0.1 ms",
                 [](Robot& r) { r.cycle_time = r.hardware_cycle = 1e-7; }, "cycle_time"},
        BadValue{"cycle time above 10 s", [](Robot& r) { r.cycle_time = 11; }, "cycle_time"},
        BadValue{"huge mass", [](Robot& r) { r.mass = 1e200; }, "mass"},
        BadValue{"huge centre of mass", [](Robot& r) { r.center_of_mass.y = -1e200; },
                 "center_of_mass"},
        BadValue{"huge base", [](Robot& r) { r.legs[3].base.y = 1e200; }, "legs.HR.base"},
        BadValue{"huge outer radius", [](Robot& r) { r.legs[2].workspace.outer_radius = 1e200; },
                 "legs.HL.workspace.outer_radius"},
        BadValue{"huge angle", [](Robot& r) { r.legs[1].workspace.angle_min = -1e200; },
                 "legs.FR.workspace.angle_min"},
        BadValue{"huge joint limit", [](Robot& r) { r.joint_limits.max[1] = 1e200; },
                 "joint_limits.hip_pitch"},
        BadValue{"huge actuator power", [](Robot& r) { r.actuators.knee_power = 1e200; },
                 "actuators.knee_power"},
        BadValue{"name with a byte that is not UTF-8", [](Robot& r) { r.name = "bad\xff"; },
                 "name"},
        // 0xC3 0xA9 is a valid e-acute; 0xC3 alone is cut short
        BadValue{"name cut short in a UTF-8 sequence", [](Robot& r) { r.name = "caf\xc3"; },
                 "name"},
        // an overlong form of '/' (0xC0 0xAF) is not valid UTF-8
        BadValue{"name with an overlong UTF-8 form", [](Robot& r) { r.name = "a\xc0\xaf" "b"; },
                 "name"},
        BadValue{"name with a newline", [](Robot& r) { r.name = "two\nlines"; }, "name"},
        BadValue{"lateral sign 0", [](Robot& r) { r.legs[2].lateral_sign = 0; },
                 "legs.HL.lateral_sign"},
        BadValue{"joint limits min > max",
                 [](Robot& r) { r.joint_limits.min[2] = r.joint_limits.max[2] + 0.1; },
                 "joint_limits.knee"},
        // FL's base moved onto FR's, facing the same way as FR: the two sectors coincide
        BadValue{"overlapping legs: FL onto FR",
                 [](Robot& r) {
                   r.legs[0] = r.legs[1];
                   r.legs[0].name = "FL";
                 },
                 "legs.FL.workspace"},
        // FL's hip moved back to (-0.20, 0.20): its phi = -20 deg corner at r = 0.6,
        // (-0.405, 0.764), lies inside HL's sector (r = 0.567, phi = -5.6 deg about HL's hip)
        BadValue{"overlapping legs: FL next to HL",
                 [](Robot& r) {
                   r.legs[0].base = {-0.20, 0.20};
                 },
                 "legs.FL.workspace"},
        // shank 0.20: thigh + shank = 0.50 < the reach to the outer radius,
        // sqrt((0.60 - 0.08)^2 + 0.30^2) = 0.600
        BadValue{"unreachable workspace: short shank", [](Robot& r) { r.links.shank = 0.20; },
                 "legs.FL.workspace"},
        // hip-yaw limit +-10 deg: the sector's phi = 60 deg edge is beyond it
        BadValue{"unreachable workspace: hip yaw limit",
                 [](Robot& r) {
                   r.joint_limits.min[0] = -10 * kDeg;
                   r.joint_limits.max[0] = 10 * kDeg;
                 },
                 "legs.FL.workspace"}),
    [](const ::testing::TestParamInfo<BadValue>& info) {
      std::string name;
      for (const char* c = info.param.what; *c; ++c) {
        name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
      }
      return name;
    });

TEST(Validate, MovingFLsHipOntoFRsKeepingItsOwnOrientationIsNoOverlap) {
  // FL at (0.46, -0.20) still opens toward +y (lateral sign +1): directions 30..110 deg from +x,
  // while FR opens toward -y (-110..-30 deg); they share only the hip point, which neither
  // sector contains (r >= 0.30). So validate() must not report an overlap.
  Robot r = chariot3();
  r.legs[0].base = {0.46, -0.20};
  EXPECT_NO_THROW(validate(r));
}

TEST(Validate, AcceptsValuesAtTheBounds) {
  // the ends of the ranges stated in robot.hpp are inside them
  Robot r = chariot3();
  r.max_speed = 1000;
  r.max_yaw_rate = 0.001;
  r.ret.margin_time = 0;
  r.ret.swing_speed = 1000;
  r.cycle_time = 1e-4;
  r.hardware_cycle = 1e-5;
  r.mass = 1e6;
  r.name = "Chariot III \xc3\xa9t\xc3\xa9 \xf0\x9f\xa6\xbf";  // UTF-8 of 2 and 4 bytes
  EXPECT_NO_THROW(validate(r));
}

// The ConfigError that validate(r) throws ("" and a failure when it accepts r).
ConfigError refusal(const Robot& r, const char* what) {
  try {
    validate(r);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << what;
  return ConfigError("", "");
}

// The wheels are on the body: their axle within the legs' reach along it (the hips at x = +-0.46 m
// and the sectors' outer radius), their tread within the reach across it.
TEST(Validate, TheWheelsLieWithinTheLegsReach) {
  Robot r = chariot3();
  r.wheels.axle_x = 0.1;
  EXPECT_NO_THROW(validate(r));
  r.wheels.axle_x = 500;
  EXPECT_EQ(refusal(r, "an axle 500 m ahead").field(), "wheels.axle_x");
  r.wheels.axle_x = 0;
  r.wheels.tread = 500;
  EXPECT_EQ(refusal(r, "a tread of 500 m").field(), "wheels.tread");
}

// The centre of mass must lie inside the support polygon of every foot at its reference point
// and the wheels: standing still, a robot with it outside tips over. Chariot III stands on its
// four feet (reference points at x = +-0.614 m, y = +-0.623 m) and two wheels on the
// lateral axis: a centre of mass 5 m ahead lies outside, one 0.1 m ahead inside.
TEST(Validate, TheCentreOfMassLiesInsideTheSupport) {
  Robot r = chariot3();
  r.center_of_mass = {0.1, 0.05};
  EXPECT_NO_THROW(validate(r));
  r.center_of_mass = {5.0, 0.0};
  const ConfigError e = refusal(r, "a centre of mass 5 m ahead");
  EXPECT_EQ(e.field(), "center_of_mass");
  EXPECT_NE(std::string(e.what()).find("tips over"), std::string::npos) << e.what();
}

TEST(Validate, TheMessageStatesTheRangeAndTheValue) {
  Robot r = chariot3();
  r.links.thigh = 1e200;
  try {
    validate(r);
    FAIL() << "accepted a thigh of 1e200 m";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "links.thigh: must be a number from 0.001 to 1000 m (is 1e+200)");
  }
}

TEST(TextProblem, NamesWhatIsWrong) {
  EXPECT_EQ(text_problem("Chariot III"), "");
  EXPECT_EQ(text_problem("\xe2\x82\xac"), "");                        // the euro sign
  EXPECT_EQ(text_problem("\xed\xa0\x80"), "is not valid UTF-8");      // a surrogate, U+D800
  EXPECT_EQ(text_problem("\xf4\x90\x80\x80"), "is not valid UTF-8");  // U+110000
  EXPECT_EQ(text_problem("\x80"), "is not valid UTF-8");              // a continuation byte alone
  EXPECT_EQ(text_problem("tab\there"), "contains a control character");
}

TEST(Validate, AcceptsAnotherConsistentRobot) {
  // a larger, slower robot: everything positive, legs apart, workspace reachable
  Robot r = chariot3();
  r.name = "big";
  r.legs = symmetric_legs(1.2, 0.5, SectorSpec{});
  r.ret.swing_speed = 0.2;
  r.cycle_time = 0.05;
  EXPECT_NO_THROW(validate(r));
}

}  // namespace
}  // namespace pedgait
