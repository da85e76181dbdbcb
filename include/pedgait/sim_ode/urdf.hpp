// The robot as URDF (`pedgait urdf`, docs/tools.md): the physics model's body, wheels and legs
// with their joints, axes, limits and masses, so that a robot of the engine loads into the tools
// that robotics teams use (RViz, Foxglove, MuJoCo, Drake, ...).
#pragma once

#include <string>

#include "pedgait/robot.hpp"
#include "pedgait/sim_ode/model.hpp"

namespace pedgait::ode {

// URDF text of the robot's physics model. Frames: base_link is the body frame B (on the ground
// under the body's centre, x forward, z up); each leg link's frame sits on its joint's axis, its
// axes parallel to B's when every joint angle is 0 (kinematics.hpp: the leg straight out
// laterally and horizontal), so that a joint's URDF position is the planner's joint angle.
std::string robot_urdf(const Robot& robot, const OdeModelParams& params = {});

}  // namespace pedgait::ode
