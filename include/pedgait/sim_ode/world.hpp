// The robot model and the ground in one ODE world, stepped at a fixed step. Holds the actuators
// (PD joint servos with bounded torque, wheel velocity motors when the robot has wheels) and the
// sensors (joint angles, contact forces, chassis pose). ODE stays behind this interface. Legs are
// numbered as in the robot, 0 .. leg_count() - 1.
#pragma once

#include <array>
#include <memory>

#include "pedgait/kinematics.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/sim_ode/model.hpp"
#include "pedgait/sim_ode/terrain.hpp"
#include "pedgait/vec2.hpp"

namespace pedgait::ode {

// How the constraints are solved at each step (docs/physics.md, "Solver").
enum class WorldSolver {
  // QuickStep for a robot with wheels, the direct solver for a robot the legs alone carry
  kAuto,
  kQuickStep,  // ODE's iterative dWorldQuickStep, WorldOptions::solver_iterations iterations
  // ODE's direct dWorldStep: the exact solution of each step's constraints. Iterations from zero
  // cannot carry a walker's loaded legs (QuickStep's 10 leave its feet creeping at cm/s).
  kDirect,
};

// Contact and solver settings of the world.
struct WorldOptions {
  double step = 0.001;  // physics step [s]
  WorldSolver solver = WorldSolver::kAuto;
  int solver_iterations = 10;      // iterations of ODE's QuickStep (docs/physics.md: convergence)
  double solver_sor = 1.3;         // QuickStep's successive over-relaxation factor (ODE's default)
  double friction = 1.0;           // Coulomb friction coefficient, feet and wheels
  double contact_stiffness = 5e5;  // ground contact spring [N/m]
  double contact_damping = 4e3;    // ground contact damper [N s/m]
  double gravity = 9.81;           // [m/s^2]
};

// Pose of the chassis: the body-frame origin (on the ground under the body's centre, algorithm.md
// §1.1) in the world, and the chassis orientation.
struct ChassisState {
  Vec3 origin;       // `point` projected vertically by ModelSpec::origin_height [m]
  Vec3 point;        // the chassis point above the origin: the axle midpoint, or the hips' centre
                     // without wheels (ModelSpec::origin_height) [m]
  double roll = 0;   // [rad], about body x
  double pitch = 0;  // [rad], about body y, positive nose down
  double yaw = 0;    // [rad] in (-pi, pi]
  Vec3 velocity;     // of `point` [m/s]
  Vec3 up;           // the world's up direction in chassis axes (unit)
};

class OdeWorld {
 public:
  // Builds the world: the ground, then the model in its initial stance, at rest.
  OdeWorld(const Robot& robot, const ModelSpec& spec, const TerrainOptions& terrain,
           const WorldOptions& options);
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  // PD servo of a leg for the next step: targets q [rad] and their rates qd [rad/s], clamped to
  // the joint limits; the torque is bounded by the joint's max_torque.
  void set_leg_servo(int leg, const JointAngles& q, const JointAngles& qd);
  // Wheel motor speeds [rad/s], left and right; positive drives forward. No effect without wheels.
  void set_wheel_speeds(double left, double right);
  // One physics step of options().step.
  void step();

  // sensors, after the last step
  JointAngles joint_angles(int leg) const;  // [rad], kinematics.hpp conventions
  JointAngles joint_rates(int leg) const;   // [rad/s]
  // the wheels, side 0 left, 1 right (side < wheel_count())
  double wheel_speed(int side) const;  // [rad/s]
  double wheel_angle(int side) const;  // turned since the start, continuous [rad]
  double wheel_force(int side) const;  // ground reaction on a wheel [N]
  double foot_force(int leg) const;    // ground reaction on the foot [N]
  Vec3 foot_reaction(int leg) const;   // the same as a vector, world [N]
  Vec3 foot_centre(int leg) const;     // centre of the foot sphere, world [m]
  // Sliding velocity of a foot on the ground: the velocity of the foot's material point at its
  // contact (the sphere's point along the ground normal) minus its normal part, world [m/s];
  // zero when the foot did not touch the ground in the last step. A sphere that rolls without
  // sliding moves its centre but has none.
  Vec3 foot_slip_velocity(int leg) const;
  ChassisState chassis() const;
  // a joint's anchor and axis in the world, and the total mass of the bodies (for tests)
  Vec3 joint_anchor(int leg, int joint) const;
  Vec3 joint_axis(int leg, int joint) const;
  double body_mass() const;                        // [kg]
  int body_count() const;                          // chassis, wheels and links
  double ground_height(double x, double y) const;  // [m]
  int leg_count() const;
  int wheel_count() const;  // 2, or 0 for a walker

  const WorldOptions& options() const { return options_; }
  bool direct_solver() const { return direct_; }  // the solver in use (WorldSolver::kAuto decided)
  long steps() const { return steps_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  WorldOptions options_;
  bool direct_ = false;
  long steps_ = 0;
};

}  // namespace pedgait::ode
