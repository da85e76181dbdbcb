// Tests of src/ode/urdf.cpp against the physics model it describes: the mass of every link, the
// joints' limits and torque bounds, and the joint axes after the planner's joint angles, which
// must agree with the ODE model built at those angles (model.cpp).
#include "pedgait/sim_ode/urdf.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "hexapods.hpp"
#include "pedgait/robot_yaml.hpp"

namespace pedgait::ode {
namespace {

// the text of the element `<tag name="NAME"...` up to its closing tag
std::string element(const std::string& urdf, const std::string& tag, const std::string& name) {
  const std::string open = "<" + tag + " name=\"" + name + "\"";
  const std::size_t a = urdf.find(open);
  if (a == std::string::npos) return "";
  const std::size_t b = urdf.find("</" + tag + ">", a);
  return urdf.substr(a, b - a);
}

// the numbers of attribute `attr` of the first `<child` in `text`
std::vector<double> numbers(const std::string& text, const std::string& child,
                            const std::string& attr) {
  const std::size_t at = text.find("<" + child);
  if (at == std::string::npos) return {};
  const std::size_t a = text.find(attr + "=\"", at);
  if (a == std::string::npos) return {};
  const std::size_t start = a + attr.size() + 2;
  const std::string value = text.substr(start, text.find('"', start) - start);
  std::vector<double> out;
  std::size_t pos = 0;
  while (pos < value.size()) {
    std::size_t used = 0;
    out.push_back(std::stod(value.substr(pos), &used));
    pos += used;
    while (pos < value.size() && value[pos] == ' ') ++pos;
  }
  return out;
}

void expect_matches_model(const Robot& robot) {
  SCOPED_TRACE(robot.name);
  const OdeModelParams params;
  const std::string urdf = robot_urdf(robot, params);
  const ModelSpec spec = build_model_spec(robot, params, reference_stance(robot));
  // masses: the chassis, the wheels and every link of every leg
  EXPECT_DOUBLE_EQ(numbers(element(urdf, "link", "base_link"), "mass", "value").at(0),
                   spec.chassis_mass);
  for (std::size_t s = 0; s < spec.wheels.size(); ++s) {
    const std::string w = s == 0 ? "wheel_left" : "wheel_right";
    EXPECT_DOUBLE_EQ(numbers(element(urdf, "link", w), "mass", "value").at(0), spec.wheels[s].mass);
    EXPECT_EQ(numbers(element(urdf, "joint", w + "_joint"), "origin", "xyz"),
              (std::vector<double>{spec.wheels[s].centre.x, spec.wheels[s].centre.y,
                                   spec.wheels[s].centre.z}));
  }
  EXPECT_EQ(element(urdf, "link", "wheel_left").empty(), robot.wheel_count() == 0);
  const std::array<double, 3> torque = joint_torque_bounds(robot, params);
  const char* links[3] = {"_hip", "_thigh", "_shank"};
  for (int i = 0; i < robot.leg_count(); ++i) {
    const std::string& n = robot.legs[static_cast<std::size_t>(i)].name;
    const LegModel& at_stance = spec.legs[static_cast<std::size_t>(i)];
    for (int j = 0; j < 3; ++j) {
      EXPECT_DOUBLE_EQ(numbers(element(urdf, "link", n + links[j]), "mass", "value").at(0),
                       at_stance.links[static_cast<std::size_t>(j)].mass);
      const std::string joint = element(urdf, "joint", joint_name(robot, i, j));
      ASSERT_FALSE(joint.empty()) << joint_name(robot, i, j);
      EXPECT_DOUBLE_EQ(numbers(joint, "limit", "lower").at(0), robot.joint_limits.min[j]);
      EXPECT_DOUBLE_EQ(numbers(joint, "limit", "upper").at(0), robot.joint_limits.max[j]);
      EXPECT_DOUBLE_EQ(numbers(joint, "limit", "effort").at(0), torque[j]);
    }
    // the URDF at the stance's joint angles: the hip yaw turns the pitch and knee axes with the
    // leg; they must be the model's axes at the stance, and the anchors its anchors
    const JointAngles q = {at_stance.joints[0].q0, at_stance.joints[1].q0, at_stance.joints[2].q0};
    Vec3 p{0, 0, 0};
    std::array<std::array<double, 3>, 3> R = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const auto apply = [&](Vec3 v) {
      return Vec3{R[0][0] * v.x + R[0][1] * v.y + R[0][2] * v.z,
                  R[1][0] * v.x + R[1][1] * v.y + R[1][2] * v.z,
                  R[2][0] * v.x + R[2][1] * v.y + R[2][2] * v.z};
    };
    for (int j = 0; j < 3; ++j) {
      const std::string joint = element(urdf, "joint", joint_name(robot, i, j));
      const auto o = numbers(joint, "origin", "xyz");
      const auto a = numbers(joint, "axis", "xyz");
      const Vec3 d = apply({o[0], o[1], o[2]});
      p = {p.x + d.x, p.y + d.y, p.z + d.z};
      const Vec3 axis = apply({a[0], a[1], a[2]});
      const JointModel& m = at_stance.joints[static_cast<std::size_t>(j)];
      EXPECT_NEAR(p.x, m.anchor.x, 1e-12) << n << " joint " << j;
      EXPECT_NEAR(p.y, m.anchor.y, 1e-12);
      EXPECT_NEAR(p.z, m.anchor.z, 1e-12);
      EXPECT_NEAR(axis.x, m.axis.x, 1e-12) << n << " joint " << j;
      EXPECT_NEAR(axis.y, m.axis.y, 1e-12);
      EXPECT_NEAR(axis.z, m.axis.z, 1e-12);
      // R <- R * rotation(a, q_j) (Rodrigues)
      const double c = std::cos(q[j]), s = std::sin(q[j]);
      const double x = a[0], y = a[1], z = a[2];
      const std::array<std::array<double, 3>, 3> r = {
          {{c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s},
           {y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s},
           {z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)}}};
      std::array<std::array<double, 3>, 3> next{};
      for (int u = 0; u < 3; ++u)
        for (int v = 0; v < 3; ++v)
          for (int w = 0; w < 3; ++w) next[u][v] += R[u][w] * r[w][v];
      R = next;
    }
    const auto f = numbers(element(urdf, "joint", n + "_foot_fixed"), "origin", "xyz");
    const Vec3 d = apply({f[0], f[1], f[2]});
    EXPECT_NEAR(p.x + d.x, at_stance.foot_centre.x, 1e-12) << n << " foot";
    EXPECT_NEAR(p.y + d.y, at_stance.foot_centre.y, 1e-12);
    EXPECT_NEAR(p.z + d.z, at_stance.foot_centre.z, 1e-12);
  }
}

TEST(Urdf, MatchesThePhysicsModelOfChariot3) { expect_matches_model(chariot3()); }

TEST(Urdf, MatchesThePhysicsModelOfTheHexapods) {
  for (const char* f : {"hexapod-walker.yaml", "hexapod-wheeled.yaml"}) {
    expect_matches_model(load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/" + f));
  }
}

// A robot named "Mk--2-" gave a comment with "--" in it, which XML forbids (xmllint and Python's
// parser refused the file): the comment spaces the hyphens, the robot's name attribute keeps
// them.
TEST(Urdf, ANameWithHyphensGivesAWellFormedComment) {
  Robot r = chariot3();
  r.name = "Mk--2-";
  const std::string urdf = robot_urdf(r, OdeModelParams{});
  const std::size_t open = urdf.find("<!--");
  ASSERT_NE(open, std::string::npos);
  const std::size_t close = urdf.find("-->", open + 4);
  ASSERT_NE(close, std::string::npos);
  const std::string inside = urdf.substr(open + 4, close - open - 4);
  EXPECT_EQ(inside.find("--"), std::string::npos) << inside;
  EXPECT_NE(inside.back(), '-');
  EXPECT_EQ(inside.rfind(" Mk- -2- :", 0), 0u) << inside;
  EXPECT_NE(urdf.find("<robot name=\"Mk--2-\">"), std::string::npos);
}

TEST(Urdf, JointNamesAreStable) {
  const Robot r = chariot3();
  EXPECT_EQ(joint_name(r, 0, 0), "FL_hip_yaw");
  EXPECT_EQ(joint_name(r, 3, 1), "HR_hip_pitch");
  EXPECT_EQ(joint_name(r, 2, 2), "HL_knee");
}

}  // namespace
}  // namespace pedgait::ode
