// The leg-wheel robot model: leg bases, workspaces, wheels, return parameters (algorithm.md §1).
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "pedgait/errors.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait {

// A robot has 2 to kMaxLegs legs, numbered in the order of its file. Everything per leg on the
// real-time path is held in fixed-capacity arrays of kMaxLegs, so that a planner for any robot
// allocates nothing after construction.
inline constexpr int kMinLegs = 2;
inline constexpr int kMaxLegs = 8;
template <class T>
using LegArray = std::array<T, kMaxLegs>;
// A set of legs: bit i is leg i.
using LegMask = std::uint32_t;
inline constexpr bool has_leg(LegMask m, int leg) {
  return (m >> leg) & 1u;
}
inline constexpr LegMask leg_bit(int leg) {
  return LegMask{1} << leg;
}
// The number of legs in a set, inline (std::popcount is a library call on the x86-64 baseline,
// which has no popcount instruction; the free gait's schedule asks it in its inner loop).
inline constexpr int legs_in(LegMask m) {
  m = m - ((m >> 1) & 0x55555555u);
  m = (m & 0x33333333u) + ((m >> 2) & 0x33333333u);
  return static_cast<int>((((m + (m >> 4)) & 0x0F0F0F0Fu) * 0x01010101u) >> 24);
}
// The first n legs.
inline constexpr LegMask first_legs(int n) {
  return (LegMask{1} << n) - 1;
}

// Fan-shaped leg workspace A_i (algorithm.md §1.2). Angles are measured from the hip's lateral
// outward direction, positive toward the leg's own end of the body.
struct SectorSpec {
  double inner_radius = 0.30;              // r_in [m]
  double outer_radius = 0.60;              // r_out [m]
  double angle_min = -0.3490658503988659;  // phi_min [rad] (-20 deg)
  double angle_max = 1.0471975511965976;   // phi_max [rad] (60 deg)
};

// Lengths of the 3-link leg: hip-yaw offset, thigh, shank [m].
struct LegLinks {
  double hip_offset = 0.08;
  double thigh = 0.30;
  double shank = 0.38;
};

// Joint limits [rad] of hip yaw, hip pitch, knee (conventions in kinematics.hpp).
struct JointLimits {
  std::array<double, 3> min = {-1.9198621771937625, -1.5707963267948966, -2.9670597283903604};
  std::array<double, 3> max = {1.9198621771937625, 1.5707963267948966, -0.08726646259971647};
};

struct LegSpec {
  std::string name;         // names the leg everywhere downstream (log columns, messages)
  Vec2 base;                // b_i: hip position in the body frame [m]
  SectorSpec workspace;     // A_i around b_i
  double lateral_sign = 1;  // +1 left leg (outward is +y), -1 right leg
  double end_sign = 1;      // +1 fore leg (its end is +x), -1 hind leg
};

// Return motion of a leg (algorithm.md §3, Fig. 6).
struct ReturnSpec {
  double lift_height = 0.15;  // h_lift [m]
  double lift_speed = 0.5;    // v_up [m/s]
  double swing_speed = 0.5;   // v_r [m/s]
  double place_speed = 0.5;   // v_down [m/s]
  double margin_time = 0.06;  // T_cr [s]
};

// Two driven wheels on one axle across the body, or none (a walker).
struct WheelSpec {
  bool present = true;
  double diameter = 0.6;  // [m]
  double tread = 0.58;    // distance between the wheels [m]
  double axle_x = 0.0;    // x of the axle in the body frame [m]
};

// Actuator powers [W] (algorithm.md §1), used by the physics simulation to bound joint torques.
struct ActuatorSpec {
  double hip_yaw_power = 40.0;
  double hip_pitch_power = 60.0;
  double knee_power = 60.0;
  double wheel_power = 40.0;
};

// The largest length of a robot file (a link, a hip's coordinate) [m] (validate).
inline constexpr double kMaxRobotLength = 1e3;

struct Robot {
  std::string name = "Chariot III";
  std::vector<LegSpec> legs;  // 2 to kMaxLegs legs
  LegLinks links;
  JointLimits joint_limits;
  WheelSpec wheels;
  ReturnSpec ret;
  ActuatorSpec actuators;
  double hip_height = 0.30;       // hip above the ground [m]
  double cycle_time = 0.030;      // gait processing cycle [s]
  double hardware_cycle = 0.005;  // joint servo cycle [s]
  double max_speed = 1.0;         // absolute bound on |v| [m/s]
  double max_yaw_rate = 1.5;      // absolute bound on |w| [rad/s]
  double mass = 65.0;             // total mass [kg]
  Vec2 center_of_mass;            // projection of the centre of mass, body frame [m]

  int leg_count() const { return static_cast<int>(legs.size()); }
  std::vector<std::string> leg_names() const;
  // The leg of that name, or -1.
  int leg_index(std::string_view leg_name) const;
  int wheel_count() const { return wheels.present ? 2 : 0; }
  // Wheel contact points in the body frame [m] (algorithm.md §1.1); the first wheel_count() count.
  std::array<Vec2, 2> wheel_contacts() const {
    return {Vec2{wheels.axle_x, wheels.tread / 2}, Vec2{wheels.axle_x, -wheels.tread / 2}};
  }
};

// Chariot III, the robot of the paper; the same values as robots/chariot3.yaml.
Robot chariot3();

// Symmetric four-leg layout FL, FR, HL, HR: bases at (+-front_back/2, +-left_right/2), one
// workspace for all legs.
std::vector<LegSpec> symmetric_legs(double front_back, double left_right,
                                    const SectorSpec& workspace);

// A leg given as the leg-list form of a robot file gives it: the hip b_i and an annular sector
// whose angles [degrees] are measured counter-clockwise from the body's +x axis, running
// counter-clockwise from `from` to `to`. The sector is stored in the convention of SectorSpec
// (about the hip's lateral outward direction), with the signs chosen from the hip and the sector
// (algorithm.md §1.2).
LegSpec leg_from_absolute_sector(std::string name, Vec2 hip, double inner_radius,
                                 double outer_radius, double from, double to);

// Checks every value; throws ConfigError naming the first wrong field. Every number must lie
// within bounds far outside any leg-wheel robot that keep all derived geometry finite: lengths
// 1 mm to 1 km (coordinates and the centre of mass within +-1 km, the inner radius may be 0),
// speeds and yaw rates 0.001 to 1000 (m/s, rad/s), cycle_time 0.1 ms to 10 s, hardware_cycle
// 0.01 ms to cycle_time, margin_time 0 to 1000 s, mass 1 g to 1000 t, powers 1 mW to 10 MW,
// joint limits and sector angles within +-360 degrees. The name must be valid UTF-8 without
// control characters.
void validate(const Robot& robot);

// Empty when `text` is valid UTF-8 without control characters; else what is wrong with it
// ("is not valid UTF-8"). For names that end up in logs, JSON and one-line messages.
std::string text_problem(const std::string& text);

}  // namespace pedgait
