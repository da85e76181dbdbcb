#include "pedgait/sim_ode/urdf.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "pedgait/sim/run_log.hpp"
#include "vec3_ops.hpp"

namespace pedgait::ode {

namespace {

constexpr const char* kLinkSuffix[3] = {"_hip", "_thigh", "_shank"};

std::string num(double x) {
  return format_number(x == 0 ? 0.0 : x);
}
std::string vec(Vec3 v) {
  return num(v.x) + " " + num(v.y) + " " + num(v.z);
}
std::string xml_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// text for an XML comment: XML allows no "--" in one, nor a '-' just before its end
std::string xml_comment_text(const std::string& s) {
  std::string out;
  for (const char c : xml_text(s)) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

// inertia tensor entries ixx iyy izz ixy ixz iyz
using Inertia = std::array<double, 6>;

// a solid rod of radius r along unit u (the physics model's, world.cpp)
Inertia rod_inertia(double m, double len, double r, Vec3 u) {
  const double across = m * (len * len / 12 + r * r / 4);
  const double along = m * r * r / 2;
  const auto e = [&](double ui, double uj, bool diagonal) {
    return across * ((diagonal ? 1.0 : 0.0) - ui * uj) + along * ui * uj;
  };
  return {e(u.x, u.x, true),   e(u.y, u.y, true),   e(u.z, u.z, true),
          e(u.x, u.y, false), e(u.x, u.z, false), e(u.y, u.z, false)};
}

void inertial(std::ostream& o, double mass, Vec3 at, const Inertia& i) {
  o << "    <inertial>\n      <origin xyz=\"" << vec(at) << "\" rpy=\"0 0 0\"/>\n"
    << "      <mass value=\"" << num(mass) << "\"/>\n"
    << "      <inertia ixx=\"" << num(i[0]) << "\" iyy=\"" << num(i[1]) << "\" izz=\""
    << num(i[2]) << "\" ixy=\"" << num(i[3]) << "\" ixz=\"" << num(i[4]) << "\" iyz=\""
    << num(i[5]) << "\"/>\n    </inertial>\n";
}

// a cylinder from a to b (relative to the link frame) as visual and collision
void rod_geometry(std::ostream& o, Vec3 a, Vec3 b, double r) {
  const Vec3 d = b - a;
  const double len = norm3(d);
  if (len <= 0) return;
  // URDF cylinders lie along z: pitch then yaw bring z onto d
  const double yaw = std::atan2(d.y, d.x);
  const double pitch = std::atan2(std::hypot(d.x, d.y), d.z);
  const Vec3 mid = (a + b) * 0.5;
  for (const char* tag : {"visual", "collision"}) {
    o << "    <" << tag << ">\n      <origin xyz=\"" << vec(mid) << "\" rpy=\"0 " << num(pitch)
      << " " << num(yaw) << "\"/>\n      <geometry><cylinder radius=\"" << num(r)
      << "\" length=\"" << num(len) << "\"/></geometry>\n    </" << tag << ">\n";
  }
}

}  // namespace

std::string robot_urdf(const Robot& robot, const OdeModelParams& params) {
  // the chassis, wheels and masses of the model at the planner's initial stance, and each leg's
  // geometry at zero joint angles (its URDF zero)
  const ModelSpec spec = build_model_spec(robot, params, reference_stance(robot));
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- " << xml_comment_text(robot.name)
    << ": written by `pedgait urdf` from the physics model (docs/tools.md). base_link is the "
       "body frame on the ground under the body's centre; a joint's position is the planner's "
       "joint angle (log.csv's joint columns have the joints' names). -->\n"
    << "<robot name=\"" << xml_text(robot.name) << "\">\n";
  // the chassis: a box, its inertia about its centre of mass
  {
    const Vec3 b = spec.chassis_size;
    const double m = spec.chassis_mass;
    o << "  <link name=\"base_link\">\n";
    inertial(o, m, spec.chassis_com,
             {m * (b.y * b.y + b.z * b.z) / 12, m * (b.x * b.x + b.z * b.z) / 12,
              m * (b.x * b.x + b.y * b.y) / 12, 0, 0, 0});
    for (const char* tag : {"visual", "collision"}) {
      o << "    <" << tag << ">\n      <origin xyz=\"" << vec(spec.chassis_centre)
        << "\" rpy=\"0 0 0\"/>\n      <geometry><box size=\"" << vec(b) << "\"/></geometry>\n    </"
        << tag << ">\n";
    }
    o << "  </link>\n";
  }
  // the wheels on a continuous hinge about y (left +y first)
  for (std::size_t s = 0; s < spec.wheels.size(); ++s) {
    const WheelModel& w = spec.wheels[s];
    const std::string name = s == 0 ? "wheel_left" : "wheel_right";
    const double across = w.mass * (3 * w.radius * w.radius + w.width * w.width) / 12;
    o << "  <link name=\"" << name << "\">\n";
    inertial(o, w.mass, {0, 0, 0}, {across, w.mass * w.radius * w.radius / 2, across, 0, 0, 0});
    for (const char* tag : {"visual", "collision"}) {
      o << "    <" << tag << ">\n      <origin xyz=\"0 0 0\" rpy=\"" << num(std::acos(-1.0) / 2)
        << " 0 0\"/>\n      <geometry><cylinder radius=\"" << num(w.radius) << "\" length=\""
        << num(w.width) << "\"/></geometry>\n    </" << tag << ">\n";
    }
    o << "  </link>\n  <joint name=\"" << name << "_joint\" type=\"continuous\">\n"
      << "    <parent link=\"base_link\"/>\n    <child link=\"" << name << "\"/>\n"
      << "    <origin xyz=\"" << vec(w.centre) << "\" rpy=\"0 0 0\"/>\n"
      << "    <axis xyz=\"0 1 0\"/>\n    <limit effort=\"" << num(w.max_torque)
      << "\" velocity=\"" << num(nominal_wheel_speed(robot, params)) << "\"/>\n  </joint>\n";
  }
  // the legs: hip yaw link, thigh, shank and foot, each frame on its joint's axis
  for (int i = 0; i < robot.leg_count(); ++i) {
    const LegModel leg = leg_model(robot, params, i, {0, 0, 0});
    const std::string& n = robot.legs[static_cast<std::size_t>(i)].name;
    std::string parent = "base_link";
    Vec3 parent_at{0, 0, 0};
    for (int j = 0; j < 3; ++j) {
      const JointModel& jm = leg.joints[static_cast<std::size_t>(j)];
      const LinkModel& lm = leg.links[static_cast<std::size_t>(j)];
      const std::string link = n + kLinkSuffix[j];
      const Vec3 a = lm.from - jm.anchor, b = lm.to - jm.anchor;
      const double len = norm3(b - a);
      const Vec3 u = len > 0 ? (b - a) * (1 / len) : Vec3{0, 0, 1};
      o << "  <link name=\"" << link << "\">\n";
      inertial(o, lm.mass, (a + b) * 0.5, rod_inertia(lm.mass, len, spec.link_radius, u));
      rod_geometry(o, a, b, spec.link_radius);
      o << "  </link>\n  <joint name=\"" << joint_name(robot, i, j) << "\" type=\"revolute\">\n"
        << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << link << "\"/>\n"
        << "    <origin xyz=\"" << vec(jm.anchor - parent_at) << "\" rpy=\"0 0 0\"/>\n"
        << "    <axis xyz=\"" << vec(jm.axis) << "\"/>\n"
        << "    <limit lower=\"" << num(jm.min) << "\" upper=\"" << num(jm.max) << "\" effort=\""
        << num(jm.max_torque) << "\" velocity=\"" << num(params.nominal_joint_speed)
        << "\"/>\n  </joint>\n";
      parent = link;
      parent_at = jm.anchor;
    }
    // the foot: a sphere at the shank's end (its mass is the shank's)
    const std::string foot = n + "_foot";
    o << "  <link name=\"" << foot << "\">\n";
    for (const char* tag : {"visual", "collision"}) {
      o << "    <" << tag << ">\n      <geometry><sphere radius=\"" << num(spec.foot_radius)
        << "\"/></geometry>\n    </" << tag << ">\n";
    }
    o << "  </link>\n  <joint name=\"" << n << "_foot_fixed\" type=\"fixed\">\n"
      << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << foot << "\"/>\n"
      << "    <origin xyz=\"" << vec(leg.foot_centre - parent_at) << "\" rpy=\"0 0 0\"/>\n"
      << "  </joint>\n";
  }
  o << "</robot>\n";
  return o.str();
}

}  // namespace pedgait::ode
