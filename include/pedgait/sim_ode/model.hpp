// The physical model of the leg-wheel robot, built from the Robot (issue 3): a chassis, two wheels
// on hinges or none, the robot's 2 to kMaxLegs legs of three hinges (hip yaw, hip pitch, knee)
// ending in spherical feet. Pure data, no ODE types: the world (world.hpp) instantiates it.
//
// Frames: the model is described in the body frame B at the initial stance (algorithm.md §1.1:
// origin on the ground under the body's centre, the wheel axle at x = robot.wheels.axle_x, x
// forward, y left, z up), which is also the world frame at t = 0.
#pragma once

#include <array>
#include <vector>

#include "pedgait/kinematics.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait::ode {

// Gains of one PD joint servo: torque = kp (q_target - q) + kd (qd_target - qd), bounded.
struct ServoGains {
  double kp = 0;  // [N m/rad]
  double kd = 0;  // [N m s/rad]
};

// Physical parameters that the robot file does not give. Defaults are for Chariot III.
struct OdeModelParams {
  double wheel_mass = 4.0;         // each wheel [kg]
  double hip_yaw_link_mass = 0.6;  // hip-yaw offset link of one leg [kg]
  double thigh_mass = 1.8;         // [kg]
  double shank_mass = 1.0;         // including the foot [kg]
  double foot_radius = 0.02;       // [m]; the foot point of the kinematics is the sphere's bottom
  double wheel_width = 0.06;       // [m]
  double link_radius = 0.03;       // radius of the links for their inertia [m]
  double chassis_height = 0.12;    // [m]
  double chassis_margin = 0.06;    // chassis box reaches this far beyond the hips [m]
  // chassis centre of mass above the wheel axle, or without wheels above the hip height [m]
  double chassis_com_height = 0;
  // joint speed at which an actuator gives its rated power: the torque bound is power / speed
  // (algorithm.md §1); 1 rad/s is about the fastest joint rate of a swing (v_r / leg reach)
  double nominal_joint_speed = 1.0;  // [rad/s]
  // wheel speed at which a wheel motor gives its rated power; 0: robot.max_speed / wheel radius
  double nominal_wheel_speed = 0;  // [rad/s]
  // wheel drive = DC motor and gear: torque falls linearly from the stall torque to zero at the
  // no-load speed; the gear puts the motor's peak power (at half its no-load speed) at the
  // nominal wheel speed, so no-load speed = this factor x nominal speed (2: peak power there);
  // 0: a constant bound of power / nominal speed
  double wheel_no_load_factor = 2.0;
  std::array<ServoGains, 3> gains = {ServoGains{750, 18}, ServoGains{1350, 22.5},
                                     ServoGains{1050, 15}};
  // the joint torque bounds [N m] the gains are for (Chariot III's: hip yaw, hip pitch, knee); a
  // joint of another torque bound gets the gains scaled by its bound over this one, so that every
  // servo saturates at the same angle error (a stronger drive holds its larger load as stiffly)
  std::array<double, 3> gains_torque = {40, 60, 60};
};

// One hinge of a leg in the initial stance.
struct JointModel {
  Vec3 anchor;              // [m], B
  Vec3 axis;                // unit, B; a positive rotation about it increases the joint angle
  double q0 = 0;            // joint angle in the initial stance [rad] (kinematics.hpp conventions)
  double min = 0, max = 0;  // limits [rad]
  double max_torque = 0;    // [N m]
  ServoGains gains;
};

// A rigid link as a rod from `from` to `to`.
struct LinkModel {
  double mass = 0;  // [kg]
  Vec3 from, to;    // [m], B
};

// Links and joints of one leg, from the chassis outward: hip yaw, hip pitch, knee.
struct LegModel {
  std::array<LinkModel, 3> links;    // hip-yaw offset link, thigh, shank (with the foot)
  std::array<JointModel, 3> joints;  // hip yaw, hip pitch, knee
  Vec3 foot_centre;                  // centre of the foot sphere [m], B
};

struct WheelModel {
  double mass = 0;        // [kg]
  double radius = 0;      // [m]
  double width = 0;       // [m]
  Vec3 centre;            // [m], B
  double max_torque = 0;  // at the nominal wheel speed: power / speed [N m]
  // DC motor curve: |torque| <= stall_torque (1 - |speed| / no_load_speed); no_load_speed 0:
  // a constant max_torque
  double stall_torque = 0;   // [N m]
  double no_load_speed = 0;  // [rad/s]
};

struct ModelSpec {
  double chassis_mass = 0;         // [kg]
  Vec3 chassis_com;                // [m], B
  Vec3 chassis_size;               // box, length x width x height [m]
  Vec3 chassis_centre;             // centre of the box [m], B
  std::vector<WheelModel> wheels;  // left (+y), right (-y); none for a walker
  std::vector<LegModel> legs;      // one per leg of the robot, in its order
  double foot_radius = 0;          // [m]
  double link_radius = 0;          // of the rods that give the links' inertia [m]
  double axle_height = 0;  // wheel axle above the ground [m] (the wheel radius; 0 without wheels)
  // The measured pose: the chassis point (0, 0, origin_height) of B at the initial stance,
  // projected vertically by origin_height, is the body frame's origin. The axle height with
  // wheels (the axle's midpoint for an axle at x = 0), the hip height without [m].
  double origin_height = 0;

  double total_mass() const;
};

// Torque bounds [N m] of hip yaw, hip pitch, knee from the actuator powers (algorithm.md §1).
std::array<double, 3> joint_torque_bounds(const Robot& robot, const OdeModelParams& params);
// Torque bound [N m] of a wheel motor at its nominal speed (power / speed).
double wheel_torque_bound(const Robot& robot, const OdeModelParams& params);
// Nominal wheel speed [rad/s]: params.nominal_wheel_speed, else robot.max_speed / wheel radius.
double nominal_wheel_speed(const Robot& robot, const OdeModelParams& params);

// Joint angles that put the foot point (sphere bottom) at `foot` (B, z above ground), clamped to
// the joint limits.
JointAngles foot_joint_angles(const Robot& robot, const OdeModelParams& params, int leg, Vec3 foot);
// The foot point (sphere bottom, B) for joint angles q: forward kinematics of the sphere centre.
Vec3 foot_point(const Robot& robot, const OdeModelParams& params, int leg, const JointAngles& q);

// The model of `robot` with its feet at `stance` (B, z above ground). The chassis takes the mass
// that the wheels and legs leave, placed so that the whole robot's centre of mass projects on
// robot.center_of_mass. Throws ConfigError when the parts weigh more than the robot.
// `stance` holds the first robot.leg_count() feet.
ModelSpec build_model_spec(const Robot& robot, const OdeModelParams& params,
                           const LegArray<Vec3>& stance);

// How far from the body's centre (along x or y) its hips and wheels may reach in the physics
// simulation [m]. The rough ground is a 48 m square: a chassis spanning hips farther out covers
// much of it, and a hip at 100 m made its collisions with the height field take minutes a step.
inline constexpr double kMaxPhysicsReach = 5.0;
// Throws ConfigError (field "legs" or "wheels") for a robot beyond kMaxPhysicsReach; the
// simulator checks it (a URDF or an MCAP of the model is made for any robot).
void check_physics_reach(const Robot& robot);

// The links and joints of leg `leg` at joint angles q (kinematics.hpp conventions), in B.
LegModel leg_model(const Robot& robot, const OdeModelParams& params, int leg, const JointAngles& q);

// The stance of the planner after reset(): every foot at its sector's reference point (the
// first robot.leg_count() entries).
LegArray<Vec3> reference_stance(const Robot& robot);

}  // namespace pedgait::ode
