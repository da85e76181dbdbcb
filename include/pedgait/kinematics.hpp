// Inverse and forward kinematics of the 3-link leg (hip yaw, hip pitch, knee; knee up).
//
// Joint conventions, for leg i with hip at (b_i, hip_height) in the body frame:
//  - q[0] hip yaw: the angle of the leg's vertical plane, measured like the workspace angle phi
//    (0 along the hip's lateral outward direction, positive toward the leg's own end of the body);
//  - q[1] hip pitch: elevation of the thigh above the horizontal, positive up;
//  - q[2] knee: angle of the shank relative to the thigh, negative bends the shank down.
// The hip-yaw offset link runs horizontally from the yaw axis to the pitch axis.
#pragma once

#include <array>
#include <string>

#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait {

using JointAngles = std::array<double, 3>;  // [rad]

// The joints of a leg in the order of JointAngles; leg NAME's are NAME_hip_yaw, NAME_hip_pitch,
// NAME_knee everywhere (log.csv's columns, the URDF, the MCAP, the Python module).
inline constexpr std::array<const char*, 3> kJointNames = {"hip_yaw", "hip_pitch", "knee"};
std::string joint_name(const Robot& robot, int leg, int joint);

struct IkResult {
  JointAngles q{};
  bool reachable = false;  // false: out of the leg's reach or beyond a joint limit
};

// Joint angles that put the foot at `foot` (body frame, z above ground) for leg `leg`.
IkResult leg_inverse_kinematics(const Robot& robot, int leg, Vec3 foot);

// Foot position (body frame, z above ground) for joint angles q of leg `leg`.
Vec3 leg_forward_kinematics(const Robot& robot, int leg, const JointAngles& q);

}  // namespace pedgait
