// Tests of src/core/robot_yaml.cpp: robots/chariot3.yaml, and errors naming file, line and field.
#include "pedgait/robot_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "chariot_legs.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/workspace.hpp"
#include "temp_file.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

// loads the file and returns the InputError it must throw
InputError load_error(const std::string& path) {
  try {
    load_robot_yaml(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " was accepted";
  return InputError("", -1, "", "");
}

void expect_error(const std::string& path, int line, const std::string& field) {
  const InputError e = load_error(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.field(), field) << e.what();
  // "FILE:LINE: FIELD: what is wrong"
  const std::string prefix = path + ":" + std::to_string(line) + ": " + field + ": ";
  EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
}

TEST(RobotYaml, ShippedChariot3EqualsTheBuiltInRobotFieldByField) {
  const Robot a = load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/chariot3.yaml");
  const Robot b = chariot3();
  EXPECT_EQ(a.name, b.name);
  for (int i = 0; i < kChariotLegs; ++i) {
    SCOPED_TRACE(kChariotLegNames[i]);
    EXPECT_DOUBLE_EQ(a.legs[i].base.x, b.legs[i].base.x);
    EXPECT_DOUBLE_EQ(a.legs[i].base.y, b.legs[i].base.y);
    EXPECT_EQ(a.legs[i].lateral_sign, b.legs[i].lateral_sign);
    EXPECT_EQ(a.legs[i].end_sign, b.legs[i].end_sign);
    EXPECT_DOUBLE_EQ(a.legs[i].workspace.inner_radius, b.legs[i].workspace.inner_radius);
    EXPECT_DOUBLE_EQ(a.legs[i].workspace.outer_radius, b.legs[i].workspace.outer_radius);
    // degrees in the file, radians in the model
    EXPECT_DOUBLE_EQ(a.legs[i].workspace.angle_min, b.legs[i].workspace.angle_min);
    EXPECT_DOUBLE_EQ(a.legs[i].workspace.angle_max, b.legs[i].workspace.angle_max);
  }
  EXPECT_DOUBLE_EQ(a.links.hip_offset, b.links.hip_offset);
  EXPECT_DOUBLE_EQ(a.links.thigh, b.links.thigh);
  EXPECT_DOUBLE_EQ(a.links.shank, b.links.shank);
  for (int j = 0; j < 3; ++j) {
    EXPECT_DOUBLE_EQ(a.joint_limits.min[j], b.joint_limits.min[j]) << j;
    EXPECT_DOUBLE_EQ(a.joint_limits.max[j], b.joint_limits.max[j]) << j;
  }
  EXPECT_DOUBLE_EQ(a.wheels.diameter, b.wheels.diameter);
  EXPECT_DOUBLE_EQ(a.wheels.tread, b.wheels.tread);
  EXPECT_DOUBLE_EQ(a.ret.lift_height, b.ret.lift_height);
  EXPECT_DOUBLE_EQ(a.ret.lift_speed, b.ret.lift_speed);
  EXPECT_DOUBLE_EQ(a.ret.swing_speed, b.ret.swing_speed);
  EXPECT_DOUBLE_EQ(a.ret.place_speed, b.ret.place_speed);
  EXPECT_DOUBLE_EQ(a.ret.margin_time, b.ret.margin_time);
  EXPECT_DOUBLE_EQ(a.actuators.hip_yaw_power, b.actuators.hip_yaw_power);
  EXPECT_DOUBLE_EQ(a.actuators.hip_pitch_power, b.actuators.hip_pitch_power);
  EXPECT_DOUBLE_EQ(a.actuators.knee_power, b.actuators.knee_power);
  EXPECT_DOUBLE_EQ(a.actuators.wheel_power, b.actuators.wheel_power);
  EXPECT_DOUBLE_EQ(a.hip_height, b.hip_height);
  EXPECT_DOUBLE_EQ(a.cycle_time, b.cycle_time);
  EXPECT_DOUBLE_EQ(a.hardware_cycle, b.hardware_cycle);
  EXPECT_DOUBLE_EQ(a.max_speed, b.max_speed);
  EXPECT_DOUBLE_EQ(a.max_yaw_rate, b.max_yaw_rate);
  EXPECT_DOUBLE_EQ(a.mass, b.mass);
  EXPECT_DOUBLE_EQ(a.center_of_mass.x, b.center_of_mass.x);
  EXPECT_DOUBLE_EQ(a.center_of_mass.y, b.center_of_mass.y);
}

TEST(RobotYaml, ValuesAreReadInTheirUnits) {
  const Robot r = parse_robot_yaml(
      "name: test\n"
      "mass: 70\n"
      "center_of_mass: [0.01, -0.02]\n"
      "links: {shank: 0.40}\n"
      "joint_limits_deg: {hip_yaw: [-100, 100]}\n"
      "leg_bases: {front_back: 1.0, left_right: 0.5}\n"
      "workspace: {angle_min_deg: -10, angle_max_deg: 50}\n"
      "return: {swing_speed: 0.4}\n",
      "inline.yaml");
  EXPECT_EQ(r.name, "test");
  EXPECT_DOUBLE_EQ(r.mass, 70);
  EXPECT_DOUBLE_EQ(r.center_of_mass.x, 0.01);
  EXPECT_DOUBLE_EQ(r.center_of_mass.y, -0.02);
  EXPECT_DOUBLE_EQ(r.links.shank, 0.40);
  EXPECT_DOUBLE_EQ(r.joint_limits.min[0], -100 * kDeg);
  EXPECT_DOUBLE_EQ(r.joint_limits.max[0], 100 * kDeg);
  // bases at half the distances
  EXPECT_DOUBLE_EQ(r.legs[0].base.x, 0.5);
  EXPECT_DOUBLE_EQ(r.legs[3].base.y, -0.25);
  for (const LegSpec& leg : r.legs) {
    EXPECT_DOUBLE_EQ(leg.workspace.angle_min, -10 * kDeg);
    EXPECT_DOUBLE_EQ(leg.workspace.angle_max, 50 * kDeg);
  }
  EXPECT_DOUBLE_EQ(r.ret.swing_speed, 0.4);
}

TEST(RobotYaml, PerLegOverride) {
  TempDir dir;
  const std::string path = dir.write("legs.yaml",
                                     "name: override\n"
                                     "legs:\n"
                                     "  FL:\n"
                                     "    base: [0.50, 0.22]\n"
                                     "    workspace: {inner_radius: 0.25}\n");
  const Robot r = load_robot_yaml(path);
  EXPECT_DOUBLE_EQ(r.legs[0].base.x, 0.50);
  EXPECT_DOUBLE_EQ(r.legs[0].base.y, 0.22);
  EXPECT_DOUBLE_EQ(r.legs[0].workspace.inner_radius, 0.25);
  EXPECT_DOUBLE_EQ(r.legs[0].workspace.outer_radius, 0.60);
  // the other legs keep the shared layout
  EXPECT_DOUBLE_EQ(r.legs[1].base.x, 0.46);
  EXPECT_DOUBLE_EQ(r.legs[1].base.y, -0.20);
  EXPECT_DOUBLE_EQ(r.legs[1].workspace.inner_radius, 0.30);
  EXPECT_EQ(r.legs[0].lateral_sign, 1);
  EXPECT_EQ(r.legs[1].lateral_sign, -1);
}

TEST(RobotYamlErrors, UnknownKey) {
  TempDir dir;
  expect_error(dir.write("a.yaml",
                         "name: test\n"
                         "mass: 60\n"
                         "wheels:\n"
                         "  diameter: 0.6\n"
                         "  treads: 0.58\n"),
               5, "wheels.treads");
  expect_error(dir.write("b.yaml",
                         "name: test\n"
                         "cycletime: 0.03\n"),
               2, "cycletime");
}

TEST(RobotYamlErrors, UnknownKeyInAPerLegOverride) {
  TempDir dir;
  expect_error(dir.write("a.yaml",
                         "legs:\n"
                         "  FL:\n"
                         "    bse: [0.5, 0.2]\n"),
               3, "legs.FL.bse");
  expect_error(dir.write("b.yaml",
                         "legs:\n"
                         "  FM: {base: [0.5, 0.2]}\n"),
               2, "legs.FM");
}

TEST(RobotYamlErrors, NotANumber) {
  TempDir dir;
  expect_error(dir.write("a.yaml",
                         "name: test\n"
                         "mass: heavy\n"),
               2, "mass");
  expect_error(dir.write("b.yaml",
                         "# comment\n"
                         "return:\n"
                         "  lift_height: 0.15\n"
                         "  swing_speed: fast\n"),
               4, "return.swing_speed");
  // the entry of a list is named by its index
  expect_error(dir.write("c.yaml", "center_of_mass: [0.0, abc]\n"), 1, "center_of_mass[1]");
}

TEST(RobotYamlErrors, InnerRadiusNotBelowOuterCarriesTheLineOfTheRadiusKey) {
  TempDir dir;
  // both radii in the file: the error names one of them and carries that key's line
  const std::string both = dir.write("both.yaml",
                                     "name: test\n"             // 1
                                     "workspace:\n"             // 2
                                     "  angle_min_deg: -20\n"   // 3
                                     "  inner_radius: 0.7\n"    // 4
                                     "  outer_radius: 0.6\n");  // 5
  const InputError e = load_error(both);
  EXPECT_EQ(e.file(), both);
  const std::string f = e.field();
  const bool inner = f.size() >= 12 && f.compare(f.size() - 12, 12, "inner_radius") == 0;
  const bool outer = f.size() >= 12 && f.compare(f.size() - 12, 12, "outer_radius") == 0;
  ASSERT_TRUE(inner || outer) << e.what();
  EXPECT_EQ(e.line(), inner ? 4 : 5) << e.what();
}

TEST(RobotYamlErrors, InnerRadiusAboveTheDefaultOuterCarriesTheLineOfInnerRadius) {
  // only inner_radius is in the file (0.7 > the default outer radius 0.6): the only key that can
  // be at fault is inner_radius on line 4, so the error must point there
  TempDir dir;
  const std::string path = dir.write("inner.yaml",
                                     "name: test\n"             // 1
                                     "workspace:\n"             // 2
                                     "  angle_min_deg: -20\n"   // 3
                                     "  inner_radius: 0.7\n");  // 4
  const InputError e = load_error(path);
  EXPECT_EQ(e.line(), 4) << e.what();
  EXPECT_NE(e.field().find("radius"), std::string::npos) << e.what();
}

TEST(RobotYamlErrors, PerLegOverrideThatBreaksTheWorkspace) {
  TempDir dir;
  // HR's own outer radius 0.25 below the shared inner radius 0.30: line 7, HR's field
  expect_error(dir.write("a.yaml",
                         "workspace:\n"                  // 1
                         "  inner_radius: 0.30\n"        // 2
                         "  outer_radius: 0.60\n"        // 3
                         "legs:\n"                       // 4
                         "  HR:\n"                       // 5
                         "    workspace:\n"              // 6
                         "      outer_radius: 0.25\n"),  // 7
               7, "legs.HR.workspace.outer_radius");
  // FR's own inner radius 0.65 above the shared outer radius 0.60: the field is FR's, the line
  // that of one of the two radius keys in play (2 or 6)
  const std::string b = dir.write("b.yaml",
                                  "workspace:\n"                  // 1
                                  "  outer_radius: 0.60\n"        // 2
                                  "legs:\n"                       // 3
                                  "  FR:\n"                       // 4
                                  "    workspace:\n"              // 5
                                  "      inner_radius: 0.65\n");  // 6
  const InputError e = load_error(b);
  EXPECT_EQ(e.field().rfind("legs.FR.workspace.", 0), 0u) << e.what();
  EXPECT_TRUE(e.line() == 2 || e.line() == 6) << e.what();
}

TEST(RobotYamlErrors, ValidationErrorsCarryTheLineOfTheKey) {
  TempDir dir;
  expect_error(dir.write("a.yaml",
                         "name: test\n"
                         "hip_height: 0.30\n"
                         "cycle_time: 0\n"),
               3, "cycle_time");
  expect_error(dir.write("b.yaml",
                         "return:\n"
                         "  lift_speed: 0.5\n"
                         "  place_speed: -1\n"),
               3, "return.place_speed");
  // a lift height above the hip: the error names the lift height, on its line
  expect_error(dir.write("c.yaml",
                         "hip_height: 0.30\n"
                         "return:\n"
                         "  lift_height: 0.40\n"),
               3, "return.lift_height");
}

TEST(RobotYamlErrors, AnglesAreNamedAsWrittenInDegreesOnTheirLine) {
  // the model holds radians under other names (joint_limits.knee, workspace.angle_max); the
  // error names the key of the file, on its line (joint limits were on line 0)
  TempDir dir;
  expect_error(dir.write("joints.yaml",
                         "name: test\n"              // 1
                         "joint_limits_deg:\n"       // 2
                         "  hip_yaw: [-100, 100]\n"  // 3
                         "  knee: [10, -5]\n"),      // 4
               4, "joint_limits_deg.knee");
  expect_error(dir.write("angles.yaml",
                         "workspace:\n"             // 1
                         "  angle_min_deg: 50\n"    // 2
                         "  angle_max_deg: 10\n"),  // 3
               3, "workspace.angle_max_deg");
  expect_error(dir.write("leg_angle.yaml",
                         "legs:\n"                                  // 1
                         "  FL:\n"                                  // 2
                         "    base: [0.46, 0.20]\n"                 // 3
                         "    workspace: {angle_max_deg: -30}\n"),  // 4
               4, "legs.FL.workspace.angle_max_deg");
}

TEST(RobotYamlErrors, LengthsThatMakeTheGeometryNonFiniteAreRefusedOnTheirLine) {
  // issue 9: thigh and shank of 1e200 m passed validation and gave NaN joint angles
  TempDir dir;
  expect_error(dir.write("huge.yaml",
                         "links:\n"
                         "  thigh: 1e200\n"
                         "  shank: 1e200\n"),
               2, "links.thigh");
  expect_error(dir.write("fast.yaml",
                         "name: test\n"
                         "limits:\n"
                         "  max_speed: 1e308\n"),
               3, "limits.max_speed");
  expect_error(dir.write("fine.yaml", "cycle_time: 1e-7\nhardware_cycle: 1e-7\n"), 1, "cycle_time");
}

TEST(RobotYamlErrors, KeysOfAnyNodeTypeDuplicatesAndASecondDocument) {
  // issue 11: `{a: 1}: 2` gave yaml-cpp's "bad conversion"; a duplicate key kept the first
  // value silently; a second document was ignored
  TempDir dir;
  expect_error(dir.write("map_key.yaml", "{a: 1}: 2\n"), 1, "robot");
  expect_error(dir.write("list_key.yaml", "name: x\nlinks:\n  [thigh]: 0.3\n"), 3, "links");
  expect_error(dir.write("null_key.yaml", "mass: 60\n~: 1\n"), 2, "robot");
  expect_error(dir.write("dup.yaml", "mass: 60\nhip_height: 0.3\nmass: 70\n"), 3, "mass");
  expect_error(dir.write("dup_nested.yaml", "links:\n  thigh: 0.3\n  thigh: 0.31\n"), 3,
               "links.thigh");
  // the line of the '---' that starts the second document
  expect_error(dir.write("two.yaml", "mass: 60\n---\nmass: 70\n"), 2, "yaml");
  expect_error(dir.write("two_empty.yaml", "mass: 60\nhip_height: 0.3\n---\n"), 3, "yaml");
  // found by fuzzing: the parser handed out empty documents for ever (YAML::LoadAll hung)
  expect_error(dir.write("stuck.yaml", ",ass\nma\x86\x86\x86\x1c\n"), 1, "yaml");
  const InputError e = load_error(dir.write("map_key2.yaml", "{a: 1}: 2\n"));
  EXPECT_EQ(std::string(e.what()).find("conversion"), std::string::npos) << e.what();
}

// leg_bases past the hips' range was named "base" with half the value and no line: the key as
// written, on its line
TEST(RobotYamlErrors, LegBasesPastTheHipsRangeAreNamedAsWritten) {
  TempDir dir;
  expect_error(dir.write("fb.yaml", "mass: 60\nleg_bases:\n  front_back: 2500\n"), 3,
               "leg_bases.front_back");
  expect_error(dir.write("lr.yaml", "leg_bases: {front_back: 0.9, left_right: -2001}\n"), 1,
               "leg_bases.left_right");
  const InputError e = load_error(dir.write("fb2.yaml", "leg_bases:\n  front_back: 2500\n"));
  EXPECT_NE(std::string(e.what()).find("must be <= 2000"), std::string::npos) << e.what();
}

TEST(RobotYamlErrors, ANameThatIsNotUtf8IsRefusedOnItsLine) {
  TempDir dir;
  expect_error(dir.write("name.yaml", "mass: 60\nname: Chariot\xff\n"), 2, "name");
  expect_error(dir.write("name2.yaml", "name: \"a\\tb\"\n"), 1, "name");
}

TEST(InputErrorMessage, IsOneLineWhateverTheInput) {
  // a value quoted from a file may hold a newline or a stray byte; the message stays one line
  const InputError e("dir/a\nb.csv", 2, "v", "not a number '1\n2\xff'");
  EXPECT_STREQ(e.what(), "dir/a\\nb.csv:2: v: not a number '1\\n2\\xff'");
  const InputError utf8("a.yaml", 1, "name", "caf\xc3\xa9");
  EXPECT_STREQ(utf8.what(), "a.yaml:1: name: caf\xc3\xa9");
  const InputError long_one("a.csv", 1, "t", std::string(5000, 'x'));
  EXPECT_LT(std::string(long_one.what()).size(), 420u);
  EXPECT_EQ(std::string(long_one.what()).substr(std::string(long_one.what()).size() - 3), "...");
  // no line known (0): none written
  EXPECT_STREQ(InputError("robots", 0, "file", "is a folder").what(), "robots: file: is a folder");
}

TEST(RobotYamlErrors, AFolderIsNamedAsOneWithoutALine) {
  TempDir dir;
  const std::string folder = dir.write("r.yaml/x", "");
  const InputError e = load_error((fs::path(folder).parent_path()).string());
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("r.yaml: file: is a folder, not a robot file"),
            std::string::npos)
      << e.what();
}

TEST(RobotYamlErrors, MissingFileAndBrokenYaml) {
  TempDir dir;
  const std::string missing = (fs::temp_directory_path() / "pedgait_no_such_robot.yaml").string();
  const InputError e = load_error(missing);
  EXPECT_EQ(e.file(), missing);
  EXPECT_EQ(e.line(), 0);
  // an unclosed flow sequence on line 2
  const InputError y = load_error(dir.write("broken.yaml",
                                            "name: test\n"
                                            "center_of_mass: [0.0, 0.0\n"));
  EXPECT_GE(y.line(), 2) << y.what();
  EXPECT_NE(std::string(y.what()).find("broken.yaml"), std::string::npos);
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// a robot file in the leg-list form with the given legs (and optional extra lines)
std::string leg_list_robot(const std::string& legs, const std::string& extra = "") {
  return "name: listed\n" + extra + "legs:\n" + legs;
}
const std::string kSixLegs =
    "  - {name: L1, hip: [0.60, 0.25], sector: {inner_radius: 0.3, outer_radius: 0.6, from_deg: "
    "50, to_deg: 110}}\n"
    "  - {name: R1, hip: [0.60, -0.25], sector: {inner_radius: 0.3, outer_radius: 0.6, from_deg: "
    "-110, to_deg: -50}}\n"
    "  - {name: L2, hip: [0.00, 0.25], sector: {inner_radius: 0.3, outer_radius: 0.6, from_deg: "
    "60, to_deg: 120}}\n"
    "  - {name: R2, hip: [0.00, -0.25], sector: {inner_radius: 0.3, outer_radius: 0.6, from_deg: "
    "-120, to_deg: -60}}\n"
    "  - {name: L3, hip: [-0.60, 0.25], sector: {inner_radius: 0.3, outer_radius: 0.6, from_deg: "
    "70, to_deg: 130}}\n"
    "  - {name: R3, hip: [-0.60, -0.25], sector: {inner_radius: 0.3, outer_radius: 0.6, from_deg: "
    "-130, to_deg: -70}}\n";

// Chariot III written as a leg list: FL's -20..60 degrees about +y (90 degrees) are 30..110
// degrees from +x, FR's about -y are -110..-30; the same sectors to the last bit.
TEST(RobotYamlLegList, Chariot3AsALegListIsTheBuiltInRobot) {
  const Robot a =
      load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/chariot3-leg-list.yaml");
  const Robot b = chariot3();
  ASSERT_EQ(a.leg_count(), 4);
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(kChariotLegNames[i]);
    EXPECT_EQ(a.legs[i].name, kChariotLegNames[i]);
    EXPECT_EQ(a.legs[i].base, b.legs[i].base);
    EXPECT_EQ(a.legs[i].lateral_sign, b.legs[i].lateral_sign);
    EXPECT_EQ(a.legs[i].end_sign, b.legs[i].end_sign);
    EXPECT_EQ(a.legs[i].workspace.angle_min, b.legs[i].workspace.angle_min);
    EXPECT_EQ(a.legs[i].workspace.angle_max, b.legs[i].workspace.angle_max);
    EXPECT_EQ(a.legs[i].workspace.inner_radius, b.legs[i].workspace.inner_radius);
    EXPECT_EQ(a.legs[i].workspace.outer_radius, b.legs[i].workspace.outer_radius);
  }
  EXPECT_TRUE(a.wheels.present);
  EXPECT_EQ(a.wheels.axle_x, 0.0);
}

// The sector of a leg-list leg holds the directions it was given: its edges point along
// from_deg and to_deg (measured from +x), whichever side and end of the body the hip is on.
TEST(RobotYamlLegList, SectorsRunCounterClockwiseFromFromToTo) {
  TempDir dir;
  const Robot r = load_robot_yaml(dir.write("six.yaml", leg_list_robot(kSixLegs)));
  ASSERT_EQ(r.leg_count(), 6);
  const double from[6] = {50, -110, 60, -120, 70, -130}, to[6] = {110, -50, 120, -60, 130, -70};
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(r.legs[i].name);
    const Sector s(r.legs[i]);
    const Vec2 e1{std::cos(from[i] * kDeg), std::sin(from[i] * kDeg)};
    const Vec2 e2{std::cos(to[i] * kDeg), std::sin(to[i] * kDeg)};
    // the two edges are the two given directions, in either order
    const bool same = norm(s.edge_min_dir() - e1) < 1e-12 && norm(s.edge_max_dir() - e2) < 1e-12;
    const bool swapped = norm(s.edge_min_dir() - e2) < 1e-12 && norm(s.edge_max_dir() - e1) < 1e-12;
    EXPECT_TRUE(same || swapped);
    // the middle direction is inside, its opposite is not
    const double mid = (from[i] + to[i]) / 2 * kDeg;
    const Vec2 m{std::cos(mid), std::sin(mid)};
    EXPECT_TRUE(s.contains(r.legs[i].base + m * 0.45));
    EXPECT_FALSE(s.contains(r.legs[i].base - m * 0.45));
  }
}

TEST(RobotYamlLegList, WheelsNoneAndAxle) {
  TempDir dir;
  const Robot walker =
      load_robot_yaml(dir.write("w.yaml", leg_list_robot(kSixLegs, "wheels: none\n")));
  EXPECT_FALSE(walker.wheels.present);
  EXPECT_EQ(walker.wheel_count(), 0);
  const Robot axle = load_robot_yaml(dir.write(
      "a.yaml", leg_list_robot(kSixLegs, "wheels: {diameter: 0.5, tread: 0.6, axle_x: 0.1}\n")));
  EXPECT_EQ(axle.wheel_count(), 2);
  EXPECT_EQ(axle.wheel_contacts()[0], (Vec2{0.1, 0.3}));
  EXPECT_EQ(axle.wheel_contacts()[1], (Vec2{0.1, -0.3}));
}

TEST(RobotYamlLegList, ErrorsNameTheLegsEntryAndLine) {
  TempDir dir;
  // a name used twice: the second entry's name, on its line (legs on lines 3 to 8)
  std::string twice = kSixLegs;
  twice.replace(twice.find("name: R3"), 8, "name: L1");
  expect_error(dir.write("twice.yaml", leg_list_robot(twice)), 8, "legs[5].name");
  // R1's sector turned onto L1's side of the body: it overlaps L1's
  std::string overlap = kSixLegs;
  overlap.replace(overlap.find("[0.60, -0.25]"), 13, "[0.60, 0.25]");
  overlap.replace(overlap.find("from_deg: -110, to_deg: -50"), 27, "from_deg: 60, to_deg: 100");
  expect_error(dir.write("overlap.yaml", leg_list_robot(overlap)), 3, "legs[0].sector");
  // a leg list with the symmetric layout's keys
  expect_error(dir.write("both.yaml", "workspace: {inner_radius: 0.3}\nlegs:\n" + kSixLegs), 1,
               "workspace");
  // a missing sector, an unknown key, too many legs
  expect_error(dir.write("nosector.yaml", leg_list_robot("  - {name: A, hip: [0.5, 0.3]}\n")), 3,
               "legs[0].sector");
  expect_error(dir.write("key.yaml", leg_list_robot("  - {name: A, hips: [0.5, 0.3]}\n")), 3,
               "legs[0].hips");
  expect_error(
      dir.write("one.yaml", leg_list_robot(kSixLegs.substr(0, kSixLegs.find("  - {name: R1")))), 3,
      "legs");
  // an unreachable sector: 1.2 m from the hip with 0.76 m of leg
  std::string far = kSixLegs;
  far.replace(far.find("outer_radius: 0.6, from_deg: 50"), 18, "outer_radius: 1.2,");
  expect_error(dir.write("far.yaml", leg_list_robot(far)), 3, "legs[0].sector");
  // the fields outside the legs as written in the file, on their lines: joint limits in degrees
  // (reversed), a centre of mass outside the support of the six feet (hips within 0.6 m of the
  // centre, sectors within 0.6 m of the hips: 5 m ahead is beyond every foot)
  expect_error(
      dir.write("knee.yaml", leg_list_robot(kSixLegs, "joint_limits_deg:\n  knee: [-5, -170]\n")),
      3, "joint_limits_deg.knee");
  expect_error(dir.write("com.yaml", leg_list_robot(kSixLegs, "center_of_mass: [5.0, 0.0]\n")), 2,
               "center_of_mass");
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// A robot file that never ends (/dev/zero) is refused once it is longer than any robot file, not
// read until memory runs out.
TEST(RobotYamlFile, AnEndlessFileIsRefused) {
  const TempDir dir;
  const std::filesystem::path link = dir.path() / "robot.yaml";
  std::filesystem::create_symlink("/dev/zero", link);
  try {
    (void)load_robot_yaml(link.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), link.string());
    EXPECT_EQ(e.field(), "file");
    EXPECT_NE(std::string(e.what()).find("not a robot file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pedgait
