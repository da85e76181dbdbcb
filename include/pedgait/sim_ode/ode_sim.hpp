// Physics simulation of a gait in ODE (issue 3), controlled like the real robot: the planner every
// gait cycle (30 ms), joint servo targets from the inverse kinematics of the planner's foot targets
// interpolated every hardware cycle (5 ms), a PD joint servo with bounded torque, the wheels'
// velocity motors from the limited twist (a robot without wheels walks on its legs alone),
// physics at a fixed step. Any robot of 2 to kMaxLegs legs. Touchdown from contact: a
// placing foot whose ground reaction exceeds a threshold is reported to the planner through
// Simulator::contacts() (PlannerInput::contact). Build the planner with physics_planner_config()
// (touchdown from contact and the drives' acceleration bounds) and step both with a RunLoop.
//
// Deterministic: single thread, fixed steps, no time-dependent state; the same options and
// scenario give the same log.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "pedgait/planner.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/scenario.hpp"
#include "pedgait/sim/simulator.hpp"
#include "pedgait/sim_ode/model.hpp"
#include "pedgait/sim_ode/terrain.hpp"
#include "pedgait/sim_ode/world.hpp"

namespace pedgait::ode {

struct OdeOptions {
  OdeModelParams model;
  TerrainOptions terrain;
  WorldOptions world;
  double contact_threshold = 15.0;  // ground reaction that counts as touchdown [N]
  double settle_time = 0.5;         // standing still before t = 0 [s]
  // With wheels, support feet are set this far below the ground found at touchdown, so that the
  // legs carry part of the weight and their feet grip [m]. (Without wheels the legs carry the
  // whole weight and hold the body at the hip height: support feet at the planner's ground, no
  // press and no load regulation, docs/physics.md.)
  double stance_press = 0.01;
  // load regulation of the support feet (with wheels): every hardware cycle a support foot's
  // set-point moves up by stance_force_gain x (its ground reaction - the target) x the cycle,
  // at most stance_trim_max either way from the pressed height, so that a foot the body unloads
  // is pressed down again and a foot that would lift a wheel gives way (docs/physics.md). The
  // target is stance_force for four legs, stance_force x 4 / n for n legs (the legs together
  // carry the same share of the weight); stance_force 0: fixed press
  double stance_force = 80.0;       // [N]
  double stance_force_gain = 1e-3;  // [m/(N s)]
  double stance_trim_max = 0.01;    // [m]
  // the wheel drives track the integrated command: set-point speed plus this gain times the
  // angle lagging behind [1/s] (encoder feedback of a real wheel drive)
  double wheel_position_gain = 20.0;
  // Without wheels the legs carry the whole weight, 3 to 6 times the load of a leg-wheel robot's
  // legs, and a PD servo gives under it, which splays a gripping foot outward: friction then
  // holds a third of the load sideways, and a foot that carries less than its share slides. So
  // the support legs of a walker hold the load their foot sensors measure: its vertical ground
  // reaction, filtered with this time constant, moves the servo's set-point by the give it would
  // cause (docs/physics.md) [s]; 0: off. (A robot with wheels does without.)
  double load_feedforward_time = 0.04;
};

// The acceleration bounds the planner gets in the physics simulation: what the drives of a 65 kg
// leg-wheel robot can follow without unloading a support foot (docs/physics.md).
inline constexpr double kDriveAcceleration = 1.0;     // [m/s^2]
inline constexpr double kDriveYawAcceleration = 2.0;  // [rad/s^2]

// A planner configuration for the physics simulation: touchdown from contact (margin depth d =
// touchdown_depth) and the drives' acceleration bounds.
PlannerConfig physics_planner_config(const Robot& robot, const GaitSpec& gait);

class OdeSimulator final : public Simulator {
 public:
  // Builds the world for the robot (2 to kMaxLegs legs, with or without wheels) with the feet at
  // the planner's reset stance and lets it settle. Throws ConfigError naming the robot's field
  // when the physics step does not divide its hardware_cycle or the hardware cycle its
  // cycle_time, and std::invalid_argument for other options out of range.
  OdeSimulator(const Robot& robot, const OdeOptions& options);
  ~OdeSimulator() override;
  OdeSimulator(const OdeSimulator&) = delete;
  OdeSimulator& operator=(const OdeSimulator&) = delete;

  std::string name() const override { return "ode"; }
  std::vector<std::string> extra_columns() const override { return columns(robot_); }
  // where the robot settled
  Pose2 start_pose() const override { return start_; }
  // a placing foot whose contact the servo loop sensed
  ContactFlags contacts() const override;
  // One gait cycle of the planner's output: servo and wheel set-points every hardware cycle,
  // physics steps between them; at_end gets the measured pose and feet and the extra columns.
  void step(const PlannerOutput& out, CycleRecord& at_end) override;
  // the checks of docs/physics.md on the run's log (check_physics_run, physics_problems)
  void check_run(RunLog& log) const override;
  bool checks_need_rows() const override { return true; }

  // measured pose of the body frame (yaw continuous), and the planner's model pose
  Pose2 pose() const { return pose_; }
  Pose2 planned_pose() const { return planned_; }
  double time() const { return t_; }
  const OdeWorld& world() const { return *world_; }
  const ModelSpec& model() const { return spec_; }

  // Names of CycleRecord::extra, in order, for a robot's legs and wheels (extra_columns() for
  // this simulator's robot): roll, pitch, the feet's forces, the wheels' speeds and forces (none
  // without wheels), the planner's pose, then the per-leg columns (docs/physics.md, "Log
  // columns").
  static std::vector<std::string> columns(const Robot& robot);

 private:
  double height_rule(int leg, Phase phase, double planner_z) const;
  double level_height(int leg) const;
  void hold_load(int leg, JointAngles& q) const;
  void write_record(CycleRecord& at_end);

  OdeOptions options_;
  Robot robot_;
  ModelSpec spec_;
  std::unique_ptr<OdeWorld> world_;
  int hardware_cycles_ = 0;  // per gait cycle
  int physics_steps_ = 0;    // per hardware cycle
  Pose2 start_;              // measured pose after settling
  Pose2 pose_;               // measured pose at the end of the last cycle
  Pose2 planned_;
  double t_ = 0;
  long cycle_ = 0;
  double last_raw_yaw_ = 0;  // [rad], for a continuous yaw
  int legs_ = 0;             // the robot's legs: the first legs_ entries of the arrays below
  bool wheels_ = false;      // the robot has its two wheels
  bool holds_load_ = false;  // without wheels: the support legs hold their measured load
  double stance_force_ = 0;  // with wheels: the load regulation's target per support foot [N]
  // per leg: the servo loop's state
  LegArray<Phase> phase_{};          // planner phase of the present cycle
  LegArray<Vec3> planned_foot_{};    // planner's foot target of the last cycle, B
  LegArray<Vec3> commanded_{};       // foot point set-point, B [m]
  LegArray<JointAngles> q_set_{};    // joint set-point [rad]
  LegArray<bool> touched_{};         // contact sensed while placing
  LegArray<double> touch_height_{};  // foot height at that contact, B [m]
  LegArray<double> touch_ground_{};  // and its height in the level frame [m]
  // ground under a support foot: height in the level frame (B turned upright about its
  // origin: roll and pitch removed) [m]
  LegArray<double> ground_{};
  LegArray<double> trim_{};
  LegArray<double> lift_base_{};  // set-point height when the leg lifted, B [m]
  LegArray<double> force_{};      // mean ground reaction, last hardware cycle [N]
  // sliding of a support foot on the ground since its stance began: the integral of
  // OdeWorld::foot_slip_velocity, world [m]
  LegArray<Vec3> slid_{};
  std::array<double, 2> wheel_target_{};  // integrated wheel command [rad]
  // without wheels: the vertical ground reaction of a support foot, filtered [N]
  LegArray<double> load_{};
};

// Runs a scenario from t = 0 to its duration in the physics simulation (run_simulation with an
// OdeSimulator); the log's simulator is "ode", its extra columns OdeSimulator::columns(robot).
RunLog run_ode(GaitPlanner& planner, const Scenario& scenario, const std::string& gait_name,
               const OdeOptions& options, const ProgressFn& progress = {});

}  // namespace pedgait::ode
