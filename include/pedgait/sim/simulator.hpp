// A simulated robot behind one interface, and the run loop written once for every simulator:
// each planner cycle the simulator's sensed contacts go to the planner, the planner's output to
// the simulator, and both into the cycle's record (one row of log.csv).
//
//   KinematicSimulator sim(planner.robot());   // or ode::OdeSimulator, or a test's fake
//   RunLoop loop(planner, sim);
//   while (running) drive(loop.step(command)); // contacts -> update -> simulator -> record
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pedgait/gait.hpp"
#include "pedgait/planner.hpp"
#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {

// The per-leg touchdown flags of PlannerInput::contact.
using ContactFlags = decltype(PlannerInput::contact);

// A simulated robot, stepped once per planner cycle with the planner's output. It keeps its own
// world, clock and sensors; it never calls the planner (the run loop does).
class Simulator {
 public:
  virtual ~Simulator() = default;

  // The name in RunLog::simulator and summary.json ("kinematic", "ode").
  virtual std::string name() const = 0;
  // Names of the columns it appends to log.csv (CycleRecord::extra), in order; empty: none.
  virtual std::vector<std::string> extra_columns() const = 0;
  // The body pose in the world before the first cycle [m, m, rad].
  virtual Pose2 start_pose() const = 0;
  // The touchdown flags for the coming planner cycle: what the simulated sensors report at the
  // end of the last step (PlannerConfig::touchdown_from_contact); none before the first step.
  virtual ContactFlags contacts() const = 0;
  // Executes one planner cycle of `out`: the body under the limited twist out.limited, the feet
  // toward out.legs. Then writes the state at the cycle's end into `at_end`: t [s] (its own
  // clock), pose, foot_world and extra (one value per extra column). The run loop has set
  // at_end.command and at_end.out (`out` is at_end.out); the simulator leaves them as they are.
  virtual void step(const PlannerOutput& out, CycleRecord& at_end) = 0;
  // After a whole run: what the simulator measured of its own trust (RunLog::simulator_checks)
  // and each limit the run broke (RunLog::problems). None by default.
  virtual void check_run(RunLog& /*log*/) const {}
  // Whether check_run reads the run's rows (the physics simulation's checks do): a streaming run
  // (run_simulation with a RunSink) then keeps them for it.
  virtual bool checks_need_rows() const { return false; }
};

// Receives a run's records as they are made, so that a run of any length can be written out as it
// goes (log.csv, the metrics, view.html) without holding its rows.
class RunSink {
 public:
  virtual ~RunSink() = default;
  // One cycle's record. `run` is the run so far without its rows: the robot, the extra columns,
  // and the gaits that came into force up to this cycle (record.gait indexes them).
  virtual void add(const RunLog& run, const CycleRecord& record) = 0;
};

// One planner and one simulator stepped together (neither owned; both outlive the loop).
class RunLoop {
 public:
  RunLoop(GaitPlanner& planner, Simulator& simulator);

  // One planner cycle under command u, with the touchdown flags the simulator sensed; the
  // record of the cycle (valid until the next step).
  const CycleRecord& step(Twist u);
  // The same with the touchdown flags given (a sensor model of the caller's: late, early, stuck
  // or noisy reports; they matter only with PlannerConfig::touchdown_from_contact).
  const CycleRecord& step(Twist u, const ContactFlags& contact);
  // The record of the last cycle; before the first, t = 0 at the simulator's start pose.
  const CycleRecord& last() const { return record_; }

 private:
  const CycleRecord& cycle(Twist u);

  GaitPlanner& planner_;
  Simulator& simulator_;
  PlannerInput input_;
  CycleRecord record_;
};

// Called now and then during a run with the fraction done (0..1).
using ProgressFn = std::function<void(double fraction)>;

// The gait changes of a scenario resolved for the robot (built-in names and gait files), in time
// order. Throws InputError naming where a change was written when its gait is unknown or does
// not fit the robot.
struct TimedGait {
  double t = 0;
  GaitSpec gait;
};
std::vector<TimedGait> resolve_gait_changes(const Scenario& scenario, const Robot& robot);

// Runs a scenario from t = 0 to its duration, one record per cycle, the command of each cycle
// the scenario's at its start, each of its gait changes requested at the first cycle that starts
// at or after its time; then the simulator's checks of the run. Throws InputError when the
// scenario is longer than kMaxRunCycles or a gait change does not resolve, and ConfigError when
// the planner cannot change its gait.
RunLog run_simulation(GaitPlanner& planner, Simulator& simulator, const Scenario& scenario,
                      const std::string& gait_name, const ProgressFn& progress = {});
// The same run streamed: each record goes to `sink` as it is made and is not kept (memory does
// not grow with the run), unless `keep_rows` or the simulator's checks need the rows
// (checks_need_rows). The log returned has the simulator's checks, and the rows only if kept.
RunLog run_simulation(GaitPlanner& planner, Simulator& simulator, const Scenario& scenario,
                      const std::string& gait_name, RunSink& sink, const ProgressFn& progress = {},
                      bool keep_rows = false);

}  // namespace pedgait
