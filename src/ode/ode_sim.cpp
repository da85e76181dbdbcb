#include "pedgait/sim_ode/ode_sim.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pedgait/errors.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim_ode/checks.hpp"
#include "vec3_ops.hpp"

namespace pedgait::ode {

namespace {

// n such that n * small = large, or a ConfigError naming the robot's `field` (the larger one)
int whole_ratio(double large, double small, const char* field, const char* of_what) {
  const double r = large / small;
  const long n = std::lround(r);
  if (n < 1 || std::abs(r - static_cast<double>(n)) > 1e-6) {
    throw ConfigError(field, "must be a whole number of " + std::string(of_what) + " (" +
                                 format_number(small) + " s) for the physics simulation, not " +
                                 format_number(large) + " s");
  }
  return static_cast<int>(n);
}

Vec3 lerp(Vec3 a, Vec3 b, double f) {
  return {a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f, a.z + (b.z - a.z) * f};
}

// the angle a in (-pi, pi] nearest to a continuation of prev
double unwrap(double prev_continuous, double prev_raw, double raw) {
  double d = raw - prev_raw;
  while (d > std::numbers::pi) d -= 2 * std::numbers::pi;
  while (d < -std::numbers::pi) d += 2 * std::numbers::pi;
  return prev_continuous + d;
}

}  // namespace

PlannerConfig physics_planner_config(const Robot& robot, const GaitSpec& gait) {
  PlannerConfig c{robot, gait};
  c.touchdown_from_contact = true;
  c.max_acceleration = kDriveAcceleration;
  c.max_yaw_acceleration = kDriveYawAcceleration;
  return c;
}

std::vector<std::string> OdeSimulator::columns(const Robot& robot) {
  std::vector<std::string> c = {"roll", "pitch"};
  for (const LegSpec& leg : robot.legs) c.push_back(leg.name + "_force");
  if (robot.wheels.present) {
    for (const char* w :
         {"wheel_left_speed", "wheel_right_speed", "wheel_left_force", "wheel_right_force"}) {
      c.emplace_back(w);
    }
  }
  for (const char* p : {"plan_x", "plan_y", "plan_yaw"}) c.emplace_back(p);
  // measured foot points: forward kinematics of the measured joint angles (body frame), and
  // the foot sphere's centre in the world; then the sensed contact, and how far the foot has
  // slid on the ground since its stance began
  for (const char* suffix : {"_mx", "_my", "_mz", "_wx", "_wy", "_wz", "_contact", "_slip"}) {
    for (const LegSpec& leg : robot.legs) c.push_back(leg.name + suffix);
  }
  // how deep the foot sphere is in the ground under its centre [m]
  for (const LegSpec& leg : robot.legs) c.push_back(leg.name + "_pen");
  return c;
}

OdeSimulator::OdeSimulator(const Robot& robot, const OdeOptions& options)
    : options_(options),
      robot_(robot),
      legs_(robot_.leg_count()),
      wheels_(robot_.wheels.present),
      holds_load_(!wheels_ && options.load_feedforward_time > 0),
      stance_force_(options.stance_force * (4.0 / legs_)) {
  check_physics_reach(robot_);
  if (!(options.stance_force >= 0) || !(options.stance_force_gain >= 0) ||
      !(options.stance_trim_max >= 0) ||
      !std::isfinite(options.stance_force + options.stance_force_gain + options.stance_trim_max)) {
    throw std::invalid_argument(
        "stance_force, stance_force_gain and stance_trim_max must be finite and >= 0");
  }
  if (!(options.load_feedforward_time >= 0) || !std::isfinite(options.load_feedforward_time)) {
    throw std::invalid_argument("load_feedforward_time must be finite and >= 0");
  }
  hardware_cycles_ =
      whole_ratio(robot_.cycle_time, robot_.hardware_cycle, "cycle_time", "hardware cycles");
  physics_steps_ =
      whole_ratio(robot_.hardware_cycle, options.world.step, "hardware_cycle", "physics steps");
  const LegArray<Vec3> stance = reference_stance(robot_);
  spec_ = build_model_spec(robot_, options.model, stance);
  world_ = std::make_unique<OdeWorld>(robot_, spec_, options.terrain, options.world);
  for (int i = 0; i < legs_; ++i) {
    phase_[i] = Phase::kSupport;
    planned_foot_[i] = stance[i];
    commanded_[i] = stance[i];
    q_set_[i] = foot_joint_angles(robot_, options.model, i, stance[i]);
  }

  // stand still with the servos holding the stance
  const long settle = std::lround(options.settle_time / options.world.step);
  const JointAngles rest{};
  for (long k = 0; k < settle; ++k) {
    for (int i = 0; i < legs_; ++i) world_->set_leg_servo(i, q_set_[i], rest);
    world_->step();
  }
  const ChassisState c = world_->chassis();
  for (int i = 0; i < legs_; ++i) {
    ground_[i] = level_height(i);
    commanded_[i].z = height_rule(i, Phase::kSupport, 0.0);
  }
  for (int s = 0; s < world_->wheel_count(); ++s) wheel_target_[s] = world_->wheel_angle(s);
  last_raw_yaw_ = c.yaw;
  start_ = {c.origin.x, c.origin.y, c.yaw};
  pose_ = start_;
  planned_ = start_;
}

OdeSimulator::~OdeSimulator() = default;

// Height above the body frame's origin, in the level frame, of a leg's measured foot point:
// the world's up direction in chassis axes dotted with the point (B).
double OdeSimulator::level_height(int leg) const {
  const Vec3 p = foot_point(robot_, options_.model, leg, world_->joint_angles(leg));
  const Vec3 up = world_->chassis().up;
  return up.x * p.x + up.y * p.y + up.z * p.z;
}

// Height of a leg's set-point (B) for the planner's foot height planner_z [m]:
// - support, with wheels: the level-frame height of the ground found at touchdown, set in B (so
//   that a tilted chassis is pushed back upright), pressed by stance_press and trimmed by the load
//   regulation; the wheels hold the body at its height;
// - support, without wheels: the planner's ground. The legs alone hold the body up, and each
//   one gives a little under its load: a set-point at the height where the foot touched would
//   let the body sink by that give at every step;
// - lifting: from the support height, blended into the planner's rectangle by the lift height;
// - placing after a sensed contact: held at the height of the contact;
// - else the planner's height.
double OdeSimulator::height_rule(int leg, Phase phase, double planner_z) const {
  switch (phase) {
    case Phase::kSupport:
      return wheels_ ? ground_[leg] - options_.stance_press + trim_[leg] : planner_z;
    case Phase::kLifting:
      return planner_z + lift_base_[leg] * (1 - std::min(1.0, planner_z / robot_.ret.lift_height));
    case Phase::kPlacing:
      return touched_[leg] ? touch_height_[leg] : planner_z;
    case Phase::kSwinging:
      break;
  }
  return planner_z;
}

// Without wheels: moves a support leg's joint set-point q by the servo's give under the load its
// foot carries, so that the PD servo holds that load at q: a vertical ground reaction f on the
// foot point p(q) loads joint j with f dp_z/dq_j, which a servo of stiffness kp_j resists only
// f (dp_z/dq_j) / kp_j away from its set-point (B's z taken for the vertical: the body stays
// within a few degrees of level). The torque bound of the joint is unchanged.
void OdeSimulator::hold_load(int leg, JointAngles& q) const {
  if (!holds_load_ || !(load_[leg] > 0)) return;
  constexpr double kDelta = 1e-6;  // [rad], for dp_z/dq by differences
  const double z0 = foot_point(robot_, options_.model, leg, q).z;
  JointAngles give{};
  for (int j = 0; j < 3; ++j) {
    JointAngles turned = q;
    turned[j] += kDelta;
    const double dz_dq = (foot_point(robot_, options_.model, leg, turned).z - z0) / kDelta;
    give[j] = load_[leg] * dz_dq / spec_.legs[leg].joints[j].gains.kp;
  }
  for (int j = 0; j < 3; ++j) q[j] -= give[j];
}

ContactFlags OdeSimulator::contacts() const {
  // touchdown input: a placing foot whose contact the servo loop sensed
  ContactFlags contact{};
  for (int i = 0; i < legs_; ++i) contact[i] = phase_[i] == Phase::kPlacing && touched_[i];
  return contact;
}

void OdeSimulator::step(const PlannerOutput& out, CycleRecord& at_end) {
  // phase changes: a touchdown fixes the ground under the foot, a lift its starting height
  LegArray<double> offset{};
  for (int i = 0; i < legs_; ++i) {
    const Phase now = out.legs[i].phase;
    if (now == Phase::kSupport && phase_[i] != Phase::kSupport) {
      ground_[i] = touched_[i] ? touch_ground_[i] : level_height(i);
      slid_[i] = {};
      trim_[i] = 0;
      load_[i] = 0;
    }
    if (now != Phase::kSupport && phase_[i] == Phase::kSupport) lift_base_[i] = commanded_[i].z;
    if (now != Phase::kPlacing) touched_[i] = false;
    phase_[i] = now;
    // the set-point starts where the last cycle left it: the rule's jump is faded out
    offset[i] = commanded_[i].z - height_rule(i, now, planned_foot_[i].z);
  }

  // wheels: v -+ w tread/2 over the wheel radius (the forward speed of the body at the wheel,
  // wherever the axle is along x)
  std::array<double, 2> wheel{};
  if (wheels_) {
    const double radius = robot_.wheels.diameter / 2;
    const double half_tread = robot_.wheels.tread / 2;
    wheel = {(out.limited.v - out.limited.w * half_tread) / radius,
             (out.limited.v + out.limited.w * half_tread) / radius};
  }

  // hardware cycles: set-points interpolated toward the cycle's targets, ramped per step
  const double hw_dt = robot_.hardware_cycle;
  const double h = options_.world.step;
  LegArray<JointAngles> q_next{}, qd{};
  LegArray<double> force_sum{}, vertical_sum{};
  for (int k = 1; k <= hardware_cycles_; ++k) {
    const double f = static_cast<double>(k) / hardware_cycles_;
    for (int i = 0; i < legs_; ++i) {
      Vec3 p = lerp(planned_foot_[i], out.legs[i].foot, f);
      p.z = height_rule(i, phase_[i], p.z) + offset[i] * (1 - f);
      commanded_[i] = p;
      q_next[i] = foot_joint_angles(robot_, options_.model, i, p);
      if (phase_[i] == Phase::kSupport) hold_load(i, q_next[i]);
      for (int j = 0; j < 3; ++j) qd[i][j] = (q_next[i][j] - q_set_[i][j]) / hw_dt;
    }
    force_sum.fill(0.0);
    vertical_sum.fill(0.0);
    for (int s = 1; s <= physics_steps_; ++s) {
      const double g = static_cast<double>(s) / physics_steps_;
      for (int i = 0; i < legs_; ++i) {
        JointAngles q;
        for (int j = 0; j < 3; ++j) q[j] = q_set_[i][j] + (q_next[i][j] - q_set_[i][j]) * g;
        world_->set_leg_servo(i, q, qd[i]);
      }
      // the wheel drives follow the integrated command
      if (wheels_) {
        for (int w = 0; w < 2; ++w) wheel_target_[w] += wheel[w] * h;
        world_->set_wheel_speeds(
            wheel[0] + options_.wheel_position_gain * (wheel_target_[0] - world_->wheel_angle(0)),
            wheel[1] + options_.wheel_position_gain * (wheel_target_[1] - world_->wheel_angle(1)));
      }
      world_->step();
      for (int i = 0; i < legs_; ++i) {
        force_sum[i] += world_->foot_force(i);
        vertical_sum[i] += world_->foot_reaction(i).z;
        if (phase_[i] == Phase::kSupport) slid_[i] = slid_[i] + world_->foot_slip_velocity(i) * h;
      }
    }
    q_set_ = q_next;
    // contact sensing at the hardware rate: the mean ground reaction of the hardware cycle
    for (int i = 0; i < legs_; ++i) {
      force_[i] = force_sum[i] / physics_steps_;
      // the load a support foot carries, filtered, for hold_load
      if (holds_load_ && phase_[i] == Phase::kSupport) {
        const double a = std::min(1.0, hw_dt / options_.load_feedforward_time);
        load_[i] += (vertical_sum[i] / physics_steps_ - load_[i]) * a;
      }
      // load regulation of a support foot (its set-point for the next hardware cycle)
      if (wheels_ && stance_force_ > 0 && phase_[i] == Phase::kSupport) {
        const double up = options_.stance_force_gain * (force_[i] - stance_force_) * hw_dt;
        trim_[i] = std::clamp(trim_[i] + up, -options_.stance_trim_max, options_.stance_trim_max);
      }
      if (phase_[i] == Phase::kPlacing && !touched_[i] && force_[i] > options_.contact_threshold) {
        touched_[i] = true;
        touch_height_[i] = foot_point(robot_, options_.model, i, world_->joint_angles(i)).z;
        touch_ground_[i] = level_height(i);
      }
    }
  }
  for (int i = 0; i < legs_; ++i) planned_foot_[i] = out.legs[i].foot;

  ++cycle_;
  t_ = static_cast<double>(cycle_) * robot_.cycle_time;
  planned_ = advance_pose(planned_, out.limited, robot_.cycle_time);
  write_record(at_end);
}

void OdeSimulator::write_record(CycleRecord& at_end) {
  const ChassisState c = world_->chassis();
  const double yaw = unwrap(pose_.yaw, last_raw_yaw_, c.yaw);
  last_raw_yaw_ = c.yaw;
  pose_ = {c.origin.x, c.origin.y, yaw};
  at_end.t = t_;
  at_end.pose = pose_;
  LegArray<Vec3> measured{}, centre{};
  for (int i = 0; i < legs_; ++i) {
    measured[i] = foot_point(robot_, options_.model, i, world_->joint_angles(i));
    centre[i] = world_->foot_centre(i);
    at_end.foot_world[i] = {centre[i].x, centre[i].y};
  }
  // in the order of columns(robot)
  std::vector<double>& e = at_end.extra;
  e.clear();
  e.insert(e.end(), {c.roll, c.pitch});
  for (int i = 0; i < legs_; ++i) e.push_back(force_[i]);
  if (wheels_) {
    const double radius = robot_.wheels.diameter / 2;
    e.insert(e.end(), {world_->wheel_speed(0) * radius, world_->wheel_speed(1) * radius,
                       world_->wheel_force(0), world_->wheel_force(1)});
  }
  e.insert(e.end(), {planned_.x, planned_.y, planned_.yaw});
  for (int i = 0; i < legs_; ++i) e.push_back(measured[i].x);
  for (int i = 0; i < legs_; ++i) e.push_back(measured[i].y);
  for (int i = 0; i < legs_; ++i) e.push_back(measured[i].z);
  for (int i = 0; i < legs_; ++i) e.push_back(centre[i].x);
  for (int i = 0; i < legs_; ++i) e.push_back(centre[i].y);
  for (int i = 0; i < legs_; ++i) e.push_back(centre[i].z);
  for (int i = 0; i < legs_; ++i) {
    e.push_back(force_[i] > options_.contact_threshold ? 1.0 : 0.0);
  }
  for (int i = 0; i < legs_; ++i) e.push_back(norm3(slid_[i]));
  for (int i = 0; i < legs_; ++i) {
    const double bottom = centre[i].z - options_.model.foot_radius;
    e.push_back(std::max(0.0, world_->ground_height(centre[i].x, centre[i].y) - bottom));
  }
}

void OdeSimulator::check_run(RunLog& log) const {
  // what the run must show to be trusted, and what it broke (docs/physics.md)
  const PhysicsChecks c = check_physics_run(log);
  log.simulator_checks = {{"max_tilt", c.max_tilt},
                          {"end_error", c.end_error},
                          {"max_path_error", c.max_path_error},
                          {"path_length", c.path_length},
                          {"stuck_at", c.stuck_at},
                          {"max_slip", c.max_slip},
                          {"max_drift", c.max_drift},
                          {"max_penetration", c.max_penetration},
                          {"max_outside", c.max_outside},
                          {"stances", static_cast<double>(c.slips.size())},
                          {"touchdowns_without_contact", c.touchdowns_without_contact}};
  log.problems = physics_problems(c);
}

RunLog run_ode(GaitPlanner& planner, const Scenario& scenario, const std::string& gait_name,
               const OdeOptions& options, const ProgressFn& progress) {
  OdeSimulator sim(planner.robot(), options);
  return run_simulation(planner, sim, scenario, gait_name, progress);
}

}  // namespace pedgait::ode
