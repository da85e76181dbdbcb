// Kinematic simulator: the body executes the limited twist exactly, support feet stay fixed in
// the world, the ground is flat. Deterministic.
#pragma once

#include <functional>

#include "pedgait/planner.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {

class KinematicSimulator {
 public:
  explicit KinematicSimulator(GaitPlanner& planner);

  // One planner cycle under command u; the record of the cycle (valid until the next step).
  // Touchdown flags from geometry: a placing foot at or below the flat ground.
  const CycleRecord& step(Twist u);
  // The same with the per-leg contact flags given (a sensor model of the caller's: late, early,
  // stuck or noisy reports; they matter only with PlannerConfig::touchdown_from_contact).
  const CycleRecord& step(Twist u, const LegArray<bool>& contact);
  const CycleRecord& last() const { return record_; }
  Pose2 pose() const { return pose_; }
  double time() const { return t_; }

 private:
  GaitPlanner& planner_;
  PlannerInput input_;
  CycleRecord record_;
  Pose2 pose_;
  double t_ = 0;
  long cycle_ = 0;
};

// Called now and then during a run with the fraction done (0..1).
using ProgressFn = std::function<void(double fraction)>;

// Runs a scenario from t = 0 to its duration, one record per cycle.
RunLog run_kinematic(GaitPlanner& planner, const Scenario& scenario, const std::string& gait_name,
                     const ProgressFn& progress = {});

}  // namespace pedgait
