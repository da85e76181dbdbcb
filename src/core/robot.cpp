#include "pedgait/robot.hpp"

#include <cmath>
#include <numbers>

#include "pedgait/kinematics.hpp"
#include "pedgait/workspace.hpp"

namespace pedgait {

std::array<LegSpec, kLegCount> symmetric_legs(double front_back, double left_right,
                                              const SectorSpec& workspace) {
  const double hx = front_back / 2, hy = left_right / 2;
  return {LegSpec{{hx, hy}, workspace, +1, +1}, LegSpec{{hx, -hy}, workspace, -1, +1},
          LegSpec{{-hx, hy}, workspace, +1, -1}, LegSpec{{-hx, -hy}, workspace, -1, -1}};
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
void require_positive(double x, const std::string& field) {
  require(std::isfinite(x) && x > 0, field, "must be a positive finite number");
}

std::string leg_field(int i, const char* what) {
  return std::string("legs.") + kLegNames[i] + "." + what;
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

}  // namespace

void validate(const Robot& robot) {
  require(!robot.name.empty(), "name", "must not be empty");
  // scalar parameters: one table, one check
  const std::pair<double, const char*> positives[] = {
      {robot.links.hip_offset, "links.hip_offset"},
      {robot.links.thigh, "links.thigh"},
      {robot.links.shank, "links.shank"},
      {robot.wheels.diameter, "wheels.diameter"},
      {robot.wheels.tread, "wheels.tread"},
      {robot.ret.lift_height, "return.lift_height"},
      {robot.ret.lift_speed, "return.lift_speed"},
      {robot.ret.swing_speed, "return.swing_speed"},
      {robot.ret.place_speed, "return.place_speed"},
      {robot.hip_height, "hip_height"},
      {robot.cycle_time, "cycle_time"},
      {robot.hardware_cycle, "hardware_cycle"},
      {robot.max_speed, "limits.max_speed"},
      {robot.max_yaw_rate, "limits.max_yaw_rate"},
      {robot.mass, "mass"},
      {robot.actuators.hip_yaw_power, "actuators.hip_yaw_power"},
      {robot.actuators.hip_pitch_power, "actuators.hip_pitch_power"},
      {robot.actuators.knee_power, "actuators.knee_power"},
      {robot.actuators.wheel_power, "actuators.wheel_power"},
  };
  for (const auto& [value, field] : positives) require_positive(value, field);
  require(std::isfinite(robot.ret.margin_time) && robot.ret.margin_time >= 0, "return.margin_time",
          "must be a finite number >= 0");
  require(robot.hardware_cycle <= robot.cycle_time, "hardware_cycle", "must not exceed cycle_time");
  require(robot.ret.lift_height < robot.hip_height, "return.lift_height",
          "must be below hip_height");
  require(std::isfinite(robot.center_of_mass.x) && std::isfinite(robot.center_of_mass.y),
          "center_of_mass", "must be finite");
  for (int j = 0; j < 3; ++j) {
    static const char* names[3] = {"joint_limits.hip_yaw", "joint_limits.hip_pitch",
                                   "joint_limits.knee"};
    require(std::isfinite(robot.joint_limits.min[j]) && std::isfinite(robot.joint_limits.max[j]) &&
                robot.joint_limits.min[j] < robot.joint_limits.max[j],
            names[j], "needs finite limits with min < max");
  }

  // each leg's workspace
  std::array<Sector, kLegCount> sectors;
  for (int i = 0; i < kLegCount; ++i) {
    const LegSpec& leg = robot.legs[i];
    const SectorSpec& w = leg.workspace;
    require(std::isfinite(leg.base.x) && std::isfinite(leg.base.y), leg_field(i, "base"),
            "must be finite");
    require(std::abs(leg.lateral_sign) == 1, leg_field(i, "lateral_sign"), "must be +1 or -1");
    require(std::abs(leg.end_sign) == 1, leg_field(i, "end_sign"), "must be +1 or -1");
    require(std::isfinite(w.inner_radius) && w.inner_radius >= 0,
            leg_field(i, "workspace.inner_radius"), "must be a finite number >= 0");
    require(std::isfinite(w.outer_radius) && w.outer_radius > w.inner_radius,
            leg_field(i, "workspace.outer_radius"),
            "must be greater than the inner radius (inner radius >= outer radius)");
    require(std::isfinite(w.angle_min) && std::isfinite(w.angle_max) && w.angle_max > w.angle_min,
            leg_field(i, "workspace.angle_max"), "must exceed angle_min (empty angle range)");
    require(w.angle_max - w.angle_min <= std::numbers::pi, leg_field(i, "workspace.angle_max"),
            "the angle range may span at most 180 degrees");
    sectors[i] = Sector(leg);
  }

  // legs must not share ground: sample each sector against the others (with a 1 mm tolerance)
  for (int i = 0; i < kLegCount; ++i) {
    for (int j = 0; j < kLegCount; ++j) {
      if (i == j) continue;
      bool overlap = false;
      for_sector_samples(sectors[i], robot.legs[i].workspace, [&](Vec2 p) {
        if (sectors[j].contains(p, -1e-3)) overlap = true;
        return !overlap;
      });
      require(!overlap, leg_field(i, "workspace"),
              std::string("overlaps the workspace of leg ") + kLegNames[j] + " (overlapping legs)");
    }
  }

  // the whole workspace must be reachable on the ground and at the lift height
  for (int i = 0; i < kLegCount; ++i) {
    bool ok = true;
    Vec2 bad;
    for (double z : {0.0, robot.ret.lift_height}) {
      for_sector_samples(sectors[i], robot.legs[i].workspace, [&](Vec2 p) {
        if (!leg_inverse_kinematics(robot, i, {p.x, p.y, z}).reachable) {
          ok = false;
          bad = p;
        }
        return ok;
      });
    }
    require(ok, leg_field(i, "workspace"),
            "not reachable by the leg (links and joint limits) at (" + std::to_string(bad.x) +
                ", " + std::to_string(bad.y) + ")");
  }
}

}  // namespace pedgait
