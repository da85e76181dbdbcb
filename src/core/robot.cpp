#include "pedgait/robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

#include "pedgait/kinematics.hpp"
#include "pedgait/support.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait {

std::vector<LegSpec> symmetric_legs(double front_back, double left_right,
                                    const SectorSpec& workspace) {
  const double hx = front_back / 2, hy = left_right / 2;
  return {LegSpec{"FL", {hx, hy}, workspace, +1, +1}, LegSpec{"FR", {hx, -hy}, workspace, -1, +1},
          LegSpec{"HL", {-hx, hy}, workspace, +1, -1},
          LegSpec{"HR", {-hx, -hy}, workspace, -1, -1}};
}

// In the sector's own convention a direction at angle phi from the hip's lateral outward axis
// is (end sin phi, lat cos phi); the body-frame angle theta of that direction is, in degrees,
// 90 - phi (lat = end = +1), phi - 90 (lat = -1, end = +1) ... in short phi = lat*90 - theta when
// lat * end = +1 (phi falls as theta rises) and theta - lat*90 else. Working in degrees keeps a
// file's whole degrees exact, so a robot written in either form has the same sectors.
LegSpec leg_from_absolute_sector(std::string name, Vec2 hip, double inner_radius,
                                 double outer_radius, double from, double to) {
  LegSpec leg;
  leg.name = std::move(name);
  leg.base = hip;
  leg.workspace.inner_radius = inner_radius;
  leg.workspace.outer_radius = outer_radius;
  double span = to - from;  // counter-clockwise from `from` to `to`, in (0, 360]
  while (span <= 0) span += 360;
  while (span > 360) span -= 360;
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double mid = (from + span / 2) * kDeg;
  const double side = std::sin(mid);
  leg.lateral_sign = std::abs(side) > 1e-9 ? (side > 0 ? 1.0 : -1.0) : (hip.y >= 0 ? 1.0 : -1.0);
  leg.end_sign = hip.x >= 0 ? 1.0 : -1.0;
  const bool falling = leg.lateral_sign * leg.end_sign > 0;
  double phi = falling ? leg.lateral_sign * 90 - from : from - leg.lateral_sign * 90;
  // phi of `from`, and the sector's far end, placed about the lateral axis (phi = 0)
  const double lo0 = falling ? phi - span : phi;
  const double centre = lo0 + span / 2;
  const double shift = 360 * std::round(centre / 360);
  const double lo = lo0 - shift;
  leg.workspace.angle_min = lo * kDeg;
  leg.workspace.angle_max = (lo + span) * kDeg;
  return leg;
}

std::vector<std::string> Robot::leg_names() const {
  std::vector<std::string> names;
  for (const LegSpec& leg : legs) names.push_back(leg.name);
  return names;
}

int Robot::leg_index(std::string_view leg_name) const {
  for (int i = 0; i < leg_count(); ++i) {
    if (legs[i].name == leg_name) return i;
  }
  return -1;
}

Robot chariot3() {
  Robot r;
  r.legs = symmetric_legs(0.92, 0.40, SectorSpec{});
  return r;
}

namespace {

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw ConfigError(field, message);
}

std::string leg_field(const Robot& r, int i, const char* what) {
  return "legs." + r.legs[i].name + "." + what;
}

// grid of points covering a sector, for the overlap and reach checks
template <class F>
void for_sector_samples(const Sector& s, const SectorSpec& w, F&& f) {
  constexpr int n = 24;
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) {
      const double r = w.inner_radius + (w.outer_radius - w.inner_radius) * a / n;
      const double phi = w.angle_min + (w.angle_max - w.angle_min) * b / n;
      if (!f(s.point_at(r, phi))) return;
    }
  }
}

// Bounds on every number of a robot. They are far outside any leg-wheel robot and keep every
// quantity derived from them finite: products and squares of lengths stay below 1e6 m^2, a
// length over a speed below 1e6 s, and the reach, sector and return computations cannot
// overflow or divide by a number near zero (a thigh of 1e200 m would make the inverse
// kinematics NaN and pass every comparison).
constexpr double kMinLength = 1e-3, kMaxLength = kMaxRobotLength;  // [m]
constexpr double kMinSpeed = 1e-3, kMaxSpeed = 1e3;    // [m/s], [rad/s]
constexpr double kMinCycle = 1e-4, kMaxCycle = 10;     // cycle times [s]
constexpr double kMaxMarginTime = 1e3;                 // [s]
constexpr double kMinMass = 1e-3, kMaxMass = 1e6;      // [kg]
constexpr double kMinPower = 1e-3, kMaxPower = 1e7;    // [W]
constexpr double kMaxAngle = 2 * std::numbers::pi;     // joint limits and sector angles [rad]

struct Bounded {
  double value;
  const char* field;
  double min, max;  // closed range
  const char* unit;
};

void require_within(const Bounded& b) {
  if (std::isfinite(b.value) && b.value >= b.min && b.value <= b.max) return;
  std::ostringstream msg;
  msg << "must be a number from " << b.min << " to " << b.max << " " << b.unit;
  if (std::isfinite(b.value)) msg << " (is " << b.value << ")";
  throw ConfigError(b.field, msg.str());
}

bool is_valid_utf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    unsigned lowest = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1, lowest = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2, lowest = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3, lowest = 0x10000;
    } else {
      return false;
    }
    if (i + extra >= s.size()) return false;  // cut short
    unsigned code = c & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      code = (code << 6) | (d & 0x3F);
    }
    // no overlong forms, no surrogates, nothing beyond U+10FFFF
    if (code < lowest || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return false;
    i += extra + 1;
  }
  return true;
}

}  // namespace

std::string text_problem(const std::string& text) {
  if (!is_valid_utf8(text)) return "is not valid UTF-8";
  for (const char ch : text) {
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7F) return "contains a control character";
  }
  return "";
}

void validate(const Robot& robot) {
  require(!robot.name.empty(), "name", "must not be empty");
  if (const std::string problem = text_problem(robot.name); !problem.empty()) {
    throw ConfigError("name", problem);
  }
  // scalar parameters: one table, one check
  const Bounded scalars[] = {
      {robot.links.hip_offset, "links.hip_offset", kMinLength, kMaxLength, "m"},
      {robot.links.thigh, "links.thigh", kMinLength, kMaxLength, "m"},
      {robot.links.shank, "links.shank", kMinLength, kMaxLength, "m"},
      {robot.ret.lift_height, "return.lift_height", kMinLength, kMaxLength, "m"},
      {robot.ret.lift_speed, "return.lift_speed", kMinSpeed, kMaxSpeed, "m/s"},
      {robot.ret.swing_speed, "return.swing_speed", kMinSpeed, kMaxSpeed, "m/s"},
      {robot.ret.place_speed, "return.place_speed", kMinSpeed, kMaxSpeed, "m/s"},
      {robot.ret.margin_time, "return.margin_time", 0, kMaxMarginTime, "s"},
      {robot.hip_height, "hip_height", kMinLength, kMaxLength, "m"},
      {robot.cycle_time, "cycle_time", kMinCycle, kMaxCycle, "s"},
      {robot.hardware_cycle, "hardware_cycle", kMinCycle / 10, kMaxCycle, "s"},
      {robot.max_speed, "limits.max_speed", kMinSpeed, kMaxSpeed, "m/s"},
      {robot.max_yaw_rate, "limits.max_yaw_rate", kMinSpeed, kMaxSpeed, "rad/s"},
      {robot.mass, "mass", kMinMass, kMaxMass, "kg"},
      {robot.actuators.hip_yaw_power, "actuators.hip_yaw_power", kMinPower, kMaxPower, "W"},
      {robot.actuators.hip_pitch_power, "actuators.hip_pitch_power", kMinPower, kMaxPower, "W"},
      {robot.actuators.knee_power, "actuators.knee_power", kMinPower, kMaxPower, "W"},
      {robot.actuators.wheel_power, "actuators.wheel_power", kMinPower, kMaxPower, "W"},
      {robot.center_of_mass.x, "center_of_mass", -kMaxLength, kMaxLength, "m"},
      {robot.center_of_mass.y, "center_of_mass", -kMaxLength, kMaxLength, "m"},
  };
  for (const Bounded& b : scalars) require_within(b);
  if (robot.wheels.present) {
    const Bounded wheels[] = {
        {robot.wheels.diameter, "wheels.diameter", kMinLength, kMaxLength, "m"},
        {robot.wheels.tread, "wheels.tread", kMinLength, kMaxLength, "m"},
        {robot.wheels.axle_x, "wheels.axle_x", -kMaxLength, kMaxLength, "m"},
    };
    for (const Bounded& b : wheels) require_within(b);
  }
  require(robot.hardware_cycle <= robot.cycle_time, "hardware_cycle", "must not exceed cycle_time");
  require(robot.ret.lift_height < robot.hip_height, "return.lift_height",
          "must be below hip_height");
  for (int j = 0; j < 3; ++j) {
    static const char* names[3] = {"joint_limits.hip_yaw", "joint_limits.hip_pitch",
                                   "joint_limits.knee"};
    require_within({robot.joint_limits.min[j], names[j], -kMaxAngle, kMaxAngle, "rad"});
    require_within({robot.joint_limits.max[j], names[j], -kMaxAngle, kMaxAngle, "rad"});
    require(robot.joint_limits.min[j] < robot.joint_limits.max[j], names[j],
            "needs limits with min < max");
  }

  const int n = robot.leg_count();
  require(n >= kMinLegs && n <= kMaxLegs, "legs",
          "a robot has " + std::to_string(kMinLegs) + " to " + std::to_string(kMaxLegs) +
              " legs, not " + std::to_string(n));
  // names: they become log columns (NAME_x) and JSON keys
  for (int i = 0; i < n; ++i) {
    const std::string& name = robot.legs[i].name;
    const std::string field = "legs." + std::to_string(i + 1) + ".name";
    require(!name.empty() && name.size() <= 16, field, "must have 1 to 16 characters");
    for (const char c : name) {
      const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
      require(ok, field,
              "'" + (text_problem(name).empty() ? name : std::string("?")) +
                  "' may hold only letters, digits, '_' and '-' (it names log columns)");
    }
    for (int j = 0; j < i; ++j) {
      require(robot.legs[j].name != name, field,
              "'" + name + "' is the name of leg " + std::to_string(j + 1) + " too (duplicate)");
    }
  }

  // each leg's workspace
  std::vector<Sector> sectors(n);
  for (int i = 0; i < n; ++i) {
    const LegSpec& leg = robot.legs[i];
    const SectorSpec& w = leg.workspace;
    for (const double c : {leg.base.x, leg.base.y}) {
      require_within({c, leg_field(robot, i, "base").c_str(), -kMaxLength, kMaxLength, "m"});
    }
    require(std::abs(leg.lateral_sign) == 1, leg_field(robot, i, "lateral_sign"),
            "must be +1 or -1");
    require(std::abs(leg.end_sign) == 1, leg_field(robot, i, "end_sign"), "must be +1 or -1");
    require_within({w.inner_radius, leg_field(robot, i, "workspace.inner_radius").c_str(), 0,
                    kMaxLength, "m"});
    require_within({w.outer_radius, leg_field(robot, i, "workspace.outer_radius").c_str(), 0,
                    kMaxLength, "m"});
    require(w.outer_radius > w.inner_radius, leg_field(robot, i, "workspace.outer_radius"),
            "must be greater than the inner radius (inner radius >= outer radius)");
    require_within({w.angle_min, leg_field(robot, i, "workspace.angle_min").c_str(), -kMaxAngle,
                    kMaxAngle, "rad"});
    require_within({w.angle_max, leg_field(robot, i, "workspace.angle_max").c_str(), -kMaxAngle,
                    kMaxAngle, "rad"});
    require(w.angle_max > w.angle_min, leg_field(robot, i, "workspace.angle_max"),
            "must exceed angle_min (empty angle range)");
    require(w.angle_max - w.angle_min <= std::numbers::pi,
            leg_field(robot, i, "workspace.angle_max"),
            "the angle range may span at most 180 degrees");
    sectors[i] = Sector(leg);
  }

  // legs must not share ground: sample each sector against the others (with a 1 mm tolerance)
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      bool overlap = false;
      for_sector_samples(sectors[i], robot.legs[i].workspace, [&](Vec2 p) {
        if (sectors[j].contains(p, -1e-3)) overlap = true;
        return !overlap;
      });
      require(!overlap, leg_field(robot, i, "workspace"),
              "overlaps the workspace of leg " + robot.legs[j].name + " (overlapping legs)");
    }
  }

  // the whole workspace must be reachable on the ground and at the lift height
  for (int i = 0; i < n; ++i) {
    bool ok = true;
    Vec2 bad;
    for (double z : {0.0, robot.ret.lift_height}) {
      for_sector_samples(sectors[i], robot.legs[i].workspace, [&](Vec2 p) {
        // a joint angle that is not finite is not reachable, whatever the comparisons said
        const IkResult ik = leg_inverse_kinematics(robot, i, {p.x, p.y, z});
        const bool finite = std::isfinite(ik.q[0]) && std::isfinite(ik.q[1]) &&
                            std::isfinite(ik.q[2]) && std::isfinite(p.x) && std::isfinite(p.y);
        if (!ik.reachable || !finite) {
          ok = false;
          bad = p;
        }
        return ok;
      });
    }
    require(ok, leg_field(robot, i, "workspace"),
            "not reachable by the leg (links and joint limits) at (" + std::to_string(bad.x) +
                ", " + std::to_string(bad.y) + ")");
  }

  // the wheels are on the body: their axle lies within the reach of the legs along it (each hip's
  // x give or take its sector's outer radius), and so does their tread across it
  if (robot.wheels.present) {
    double lo = robot.legs[0].base.x, hi = lo, wide = 0;
    for (int i = 0; i < n; ++i) {
      const LegSpec& leg = robot.legs[i];
      lo = std::min(lo, leg.base.x - leg.workspace.outer_radius);
      hi = std::max(hi, leg.base.x + leg.workspace.outer_radius);
      wide = std::max(wide, 2 * (std::abs(leg.base.y) + leg.workspace.outer_radius));
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "must lie within the legs' reach along the body (%.3f to %.3f m)",
                  lo, hi);
    require(robot.wheels.axle_x >= lo && robot.wheels.axle_x <= hi, "wheels.axle_x", buf);
    std::snprintf(buf, sizeof buf, "must be at most the legs' reach across the body (%.3f m)", wide);
    require(robot.wheels.tread <= wide, "wheels.tread", buf);
  }

  // standing on every foot at its reference point and on the wheels, the centre of mass lies
  // inside the support polygon: a robot that tips over standing still has no gait
  LegArray<Vec2> feet{};
  for (int i = 0; i < n; ++i) feet[i] = sectors[i].reference_point();
  const double margin = support_margin(robot, feet, first_legs(n));
  require(margin > -std::numeric_limits<double>::infinity(), "legs",
          "the feet and the wheels give fewer than three points of support");
  if (!(margin > 0)) {
    char where[40] = "on the edge of";
    if (margin < 0) std::snprintf(where, sizeof where, "%.3f m outside", -margin);
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "(%.3f, %.3f) m lies %s the support polygon of every foot at its reference "
                  "point%s: the robot tips over standing still",
                  robot.center_of_mass.x, robot.center_of_mass.y, where,
                  robot.wheel_count() > 0 ? " and the wheels" : "");
    require(false, "center_of_mass", buf);
  }
}

}  // namespace pedgait
