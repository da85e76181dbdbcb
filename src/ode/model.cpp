#include "pedgait/sim_ode/model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "pedgait/workspace.hpp"
#include "vec3_ops.hpp"

namespace pedgait::ode {

double ModelSpec::total_mass() const {
  double m = chassis_mass;
  for (const WheelModel& w : wheels) m += w.mass;
  for (const LegModel& leg : legs) {
    for (const LinkModel& l : leg.links) m += l.mass;
  }
  return m;
}

std::array<double, 3> joint_torque_bounds(const Robot& robot, const OdeModelParams& params) {
  // rated power at the nominal joint speed: torque = power / speed (algorithm.md §1)
  const ActuatorSpec& a = robot.actuators;
  const double w = params.nominal_joint_speed;
  return {a.hip_yaw_power / w, a.hip_pitch_power / w, a.knee_power / w};
}

double nominal_wheel_speed(const Robot& robot, const OdeModelParams& params) {
  const double radius = robot.wheels.diameter / 2;
  return params.nominal_wheel_speed > 0 ? params.nominal_wheel_speed : robot.max_speed / radius;
}

double wheel_torque_bound(const Robot& robot, const OdeModelParams& params) {
  return robot.actuators.wheel_power / nominal_wheel_speed(robot, params);
}

JointAngles foot_joint_angles(const Robot& robot, const OdeModelParams& params, int leg,
                              Vec3 foot) {
  // the kinematic chain ends at the sphere's centre, one radius above the foot point
  JointAngles q =
      leg_inverse_kinematics(robot, leg, {foot.x, foot.y, foot.z + params.foot_radius}).q;
  for (int j = 0; j < 3; ++j) {
    q[j] = std::clamp(q[j], robot.joint_limits.min[j], robot.joint_limits.max[j]);
  }
  return q;
}

Vec3 foot_point(const Robot& robot, const OdeModelParams& params, int leg, const JointAngles& q) {
  Vec3 c = leg_forward_kinematics(robot, leg, q);
  c.z -= params.foot_radius;
  return c;
}

LegArray<Vec3> reference_stance(const Robot& robot) {
  LegArray<Vec3> stance{};
  for (int i = 0; i < robot.leg_count(); ++i) {
    const Vec2 c = Sector(robot.legs[i]).reference_point();
    stance[i] = {c.x, c.y, 0.0};
  }
  return stance;
}

// the links and joints of leg i for joint angles q, following kinematics.hpp
LegModel leg_model(const Robot& robot, const OdeModelParams& params, int i, const JointAngles& q) {
  const LegSpec& spec = robot.legs[i];
  const LegLinks& k = robot.links;
  const std::array<double, 3> torque = joint_torque_bounds(robot, params);
  LegModel leg;
  // horizontal direction of the leg's plane, and the pitch/knee axis d x z
  const Vec3 d{spec.end_sign * std::sin(q[0]), spec.lateral_sign * std::cos(q[0]), 0.0};
  const Vec3 up{0, 0, 1};
  const Vec3 pitch_axis = cross3(d, up);
  const Vec3 hip{spec.base.x, spec.base.y, robot.hip_height};
  const Vec3 pitch = hip + d * k.hip_offset;
  const Vec3 knee = pitch + (d * std::cos(q[1]) + up * std::sin(q[1])) * k.thigh;
  const Vec3 foot = knee + (d * std::cos(q[1] + q[2]) + up * std::sin(q[1] + q[2])) * k.shank;
  // q0 grows with a rotation about -z for lateral_sign * end_sign = +1 (FL, HR), about +z else
  const Vec3 yaw_axis{0, 0, -spec.lateral_sign * spec.end_sign};
  const std::array<Vec3, 3> anchors = {hip, pitch, knee};
  const std::array<Vec3, 3> axes = {yaw_axis, pitch_axis, pitch_axis};
  const std::array<double, 3> masses = {params.hip_yaw_link_mass, params.thigh_mass,
                                        params.shank_mass};
  const std::array<Vec3, 4> ends = {hip, pitch, knee, foot};
  for (int j = 0; j < 3; ++j) {
    leg.links[j] = {masses[j], ends[j], ends[j + 1]};
    // gains scaled with the torque bound (exactly the given gains at gains_torque)
    const double scale = torque[j] / params.gains_torque[j];
    const ServoGains gains{params.gains[j].kp * scale, params.gains[j].kd * scale};
    leg.joints[j] = {
        anchors[j], axes[j], q[j], robot.joint_limits.min[j], robot.joint_limits.max[j],
        torque[j],  gains};
  }
  leg.foot_centre = foot;
  return leg;
}



void check_physics_reach(const Robot& robot) {
  const auto text = [](double x) {
    std::ostringstream out;
    out << x;
    return out.str();
  };
  double reach = 0;
  for (const LegSpec& leg : robot.legs) {
    reach = std::max({reach, std::abs(leg.base.x), std::abs(leg.base.y)});
  }
  if (reach > kMaxPhysicsReach) {
    throw ConfigError("legs", "a hip lies " + text(reach) +
                                  " m from the body's centre along x or y: the physics "
                                  "simulation models robots whose hips lie within " +
                                  text(kMaxPhysicsReach) + " m of it");
  }
  if (robot.wheels.present &&
      std::max({std::abs(robot.wheels.axle_x) + robot.wheels.diameter / 2,
                robot.wheels.tread / 2 + robot.wheels.diameter / 2}) > kMaxPhysicsReach) {
    throw ConfigError("wheels", "the wheels reach farther than " + text(kMaxPhysicsReach) +
                                    " m from the body's centre: the physics simulation models "
                                    "robots within that reach");
  }
}

ModelSpec build_model_spec(const Robot& robot, const OdeModelParams& params,
                           const LegArray<Vec3>& stance) {
  ModelSpec m;
  // without wheels the legs alone carry the body: no axle
  const double radius = robot.wheels.present ? robot.wheels.diameter / 2 : 0.0;
  m.axle_height = radius;
  m.origin_height = robot.wheels.present ? radius : robot.hip_height;
  m.foot_radius = params.foot_radius;
  m.link_radius = params.link_radius;

  // wheels on the axle, at the wheel contacts (algorithm.md §1.1)
  const std::array<Vec2, 2> contacts = robot.wheel_contacts();
  m.wheels.resize(static_cast<std::size_t>(robot.wheel_count()));
  for (int s = 0; s < robot.wheel_count(); ++s) {
    WheelModel& w = m.wheels[s];
    w = {params.wheel_mass, radius, params.wheel_width, Vec3{contacts[s].x, contacts[s].y, radius},
         wheel_torque_bound(robot, params)};
    // linear torque-speed curve through (nominal speed, max_torque)
    if (params.wheel_no_load_factor > 1) {
      w.no_load_speed = params.wheel_no_load_factor * nominal_wheel_speed(robot, params);
      w.stall_torque = w.max_torque / (1 - 1 / params.wheel_no_load_factor);
    }
  }

  // legs in the stance
  for (int i = 0; i < robot.leg_count(); ++i) {
    m.legs.push_back(leg_model(robot, params, i, foot_joint_angles(robot, params, i, stance[i])));
  }

  // the chassis takes the rest of the mass, its centre placed so that the whole robot's centre
  // of mass projects on robot.center_of_mass
  double parts = 0;
  Vec3 moment{};
  for (const WheelModel& w : m.wheels) {
    parts += w.mass;
    moment = moment + w.centre * w.mass;
  }
  for (const LegModel& leg : m.legs) {
    for (const LinkModel& l : leg.links) {
      parts += l.mass;
      moment = moment + (l.from + l.to) * (0.5 * l.mass);
    }
  }
  m.chassis_mass = robot.mass - parts;
  if (!(m.chassis_mass > 0)) {
    throw ConfigError("mass", "the wheels and legs of the physics model (" + std::to_string(parts) +
                                  " kg) leave no mass for the chassis");
  }
  // its height: at the axle, or without wheels at the hips (plus chassis_com_height)
  m.chassis_com = {(robot.mass * robot.center_of_mass.x - moment.x) / m.chassis_mass,
                   (robot.mass * robot.center_of_mass.y - moment.y) / m.chassis_mass,
                   m.origin_height + params.chassis_com_height};

  // the chassis box spans the hips
  double reach_x = 0, reach_y = 0;
  for (const LegSpec& leg : robot.legs) {
    reach_x = std::max(reach_x, std::abs(leg.base.x));
    reach_y = std::max(reach_y, std::abs(leg.base.y));
  }
  m.chassis_size = {2 * (reach_x + params.chassis_margin), 2 * (reach_y + params.chassis_margin),
                    params.chassis_height};
  m.chassis_centre = {0, 0, robot.hip_height};
  return m;
}

}  // namespace pedgait::ode
