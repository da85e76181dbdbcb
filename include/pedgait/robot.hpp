// The leg-wheel robot model: leg bases, workspaces, wheels, return parameters (algorithm.md §1).
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "pedgait/errors.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait {

inline constexpr int kLegCount = 4;
enum class LegId : int { FL = 0, FR = 1, HL = 2, HR = 3 };
inline constexpr std::array<const char*, kLegCount> kLegNames = {"FL", "FR", "HL", "HR"};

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
  Vec2 base;             // b_i: hip position in the body frame [m]
  SectorSpec workspace;  // A_i around b_i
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

struct WheelSpec {
  double diameter = 0.6;  // [m]
  double tread = 0.58;    // distance between the wheels [m]
};

// Actuator powers [W] (algorithm.md §1), used by the physics simulation to bound joint torques.
struct ActuatorSpec {
  double hip_yaw_power = 40.0;
  double hip_pitch_power = 60.0;
  double knee_power = 60.0;
  double wheel_power = 40.0;
};

struct Robot {
  std::string name = "Chariot III";
  std::array<LegSpec, kLegCount> legs;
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

  // Wheel contact points in the body frame [m] (algorithm.md §1.1).
  std::array<Vec2, 2> wheel_contacts() const {
    return {Vec2{0.0, wheels.tread / 2}, Vec2{0.0, -wheels.tread / 2}};
  }
};

// Chariot III, the robot of the paper; the same values as robots/chariot3.yaml.
Robot chariot3();

// Symmetric leg layout: bases at (+-front_back/2, +-left_right/2), one workspace for all legs.
std::array<LegSpec, kLegCount> symmetric_legs(double front_back, double left_right,
                                              const SectorSpec& workspace);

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
