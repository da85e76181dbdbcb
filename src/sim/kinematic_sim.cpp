#include "pedgait/sim/kinematic_sim.hpp"

#include <cmath>

namespace pedgait {

KinematicSimulator::KinematicSimulator(GaitPlanner& planner) : planner_(planner) {}

const CycleRecord& KinematicSimulator::step(Twist u) {
  // touchdown from geometry: a placing foot at or below the flat ground has touched it
  LegArray<bool> contact{};
  for (int i = 0; i < planner_.robot().leg_count(); ++i) {
    const LegOutput& leg = record_.out.legs[i];
    contact[i] = cycle_ > 0 && leg.phase == Phase::kPlacing && leg.foot.z <= 0.0;
  }
  return step(u, contact);
}

const CycleRecord& KinematicSimulator::step(Twist u, const LegArray<bool>& contact) {
  const double dt = planner_.cycle_time();
  input_.contact = contact;
  input_.command = u;
  planner_.update(input_, record_.out);
  // the body executes the limited twist exactly
  pose_ = advance_pose(pose_, record_.out.limited, dt);
  ++cycle_;
  // time as a whole number of microseconds over 1e6 where the cycle allows, so that it prints
  // as 15.15 rather than 15.149999999999999
  const double dt_us = std::round(dt * 1e6);
  t_ = std::abs(dt_us - dt * 1e6) < 1e-6 ? static_cast<double>(cycle_) * dt_us / 1e6
                                         : static_cast<double>(cycle_) * dt;
  record_.t = t_;
  record_.command = u;
  record_.pose = pose_;
  for (int i = 0; i < record_.out.leg_count; ++i) {
    const Vec3& f = record_.out.legs[i].foot;
    record_.foot_world[i] = body_to_world(pose_, {f.x, f.y});
  }
  return record_;
}

RunLog run_kinematic(GaitPlanner& planner, const Scenario& scenario, const std::string& gait_name,
                     const ProgressFn& progress) {
  RunLog log;
  log.gait = gait_name;
  log.scenario = scenario.name;
  log.robot = planner.robot();
  const double dt = planner.cycle_time();
  // at most kMaxRunCycles (an InputError naming the scenario's duration otherwise)
  const long cycles = run_cycles(scenario, dt);
  log.rows.reserve(static_cast<std::size_t>(cycles));
  KinematicSimulator sim(planner);
  for (long k = 0; k < cycles; ++k) {
    // the command of the cycle is the one at its start
    const double t0 = static_cast<double>(k) * dt;
    log.rows.push_back(sim.step(command_at(scenario, t0)));
    if (progress && (k % 256 == 0 || k + 1 == cycles)) {
      progress(static_cast<double>(k + 1) / static_cast<double>(cycles));
    }
  }
  return log;
}

}  // namespace pedgait
