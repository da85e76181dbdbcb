// Kinematic simulator: the body executes the limited twist exactly, support feet stay fixed in
// the world, the ground is flat. Deterministic.
#pragma once

#include "pedgait/planner.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/scenario.hpp"
#include "pedgait/sim/simulator.hpp"

namespace pedgait {

class KinematicSimulator final : public Simulator {
 public:
  explicit KinematicSimulator(const Robot& robot);

  std::string name() const override { return "kinematic"; }
  std::vector<std::string> extra_columns() const override { return {}; }
  Pose2 start_pose() const override { return {}; }
  // Touchdown from geometry: a placing foot at or below the flat ground has touched it.
  ContactFlags contacts() const override { return touched_; }
  void step(const PlannerOutput& out, CycleRecord& at_end) override;

  Pose2 pose() const { return pose_; }
  double time() const { return t_; }

 private:
  double cycle_time_;  // [s]
  ContactFlags touched_{};
  Pose2 pose_;
  double t_ = 0;
  long cycle_ = 0;
};

// Runs a scenario in the kinematic simulator (run_simulation with a KinematicSimulator).
RunLog run_kinematic(GaitPlanner& planner, const Scenario& scenario, const std::string& gait_name,
                     const ProgressFn& progress = {});

}  // namespace pedgait
