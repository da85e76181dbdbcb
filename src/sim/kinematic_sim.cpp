#include "pedgait/sim/kinematic_sim.hpp"

#include <cmath>

namespace pedgait {

KinematicSimulator::KinematicSimulator(const Robot& robot) : cycle_time_(robot.cycle_time) {}

void KinematicSimulator::step(const PlannerOutput& out, CycleRecord& at_end) {
  const double dt = cycle_time_;
  // the body executes the limited twist exactly
  pose_ = advance_pose(pose_, out.limited, dt);
  ++cycle_;
  // time as a whole number of microseconds over 1e6 where the cycle allows, so that it prints
  // as 15.15 rather than 15.149999999999999
  const double dt_us = std::round(dt * 1e6);
  t_ = std::abs(dt_us - dt * 1e6) < 1e-6 ? static_cast<double>(cycle_) * dt_us / 1e6
                                         : static_cast<double>(cycle_) * dt;
  at_end.t = t_;
  at_end.pose = pose_;
  for (int i = 0; i < out.leg_count; ++i) {
    const LegOutput& leg = out.legs[i];
    at_end.foot_world[i] = body_to_world(pose_, {leg.foot.x, leg.foot.y});
    // touchdown from geometry, reported in the next cycle
    touched_[i] = leg.phase == Phase::kPlacing && leg.foot.z <= 0.0;
  }
  at_end.extra.clear();
}

RunLog run_kinematic(GaitPlanner& planner, const Scenario& scenario, const std::string& gait_name,
                     const ProgressFn& progress) {
  KinematicSimulator sim(planner.robot());
  return run_simulation(planner, sim, scenario, gait_name, progress);
}

}  // namespace pedgait
