#include "pedgait/sim/simulator.hpp"

namespace pedgait {

RunLoop::RunLoop(GaitPlanner& planner, Simulator& simulator)
    : planner_(planner), simulator_(simulator) {
  record_.pose = simulator.start_pose();
}

const CycleRecord& RunLoop::step(Twist u) {
  // touchdown input: what the simulator sensed at the end of the last cycle
  input_.contact = simulator_.contacts();
  return cycle(u);
}

const CycleRecord& RunLoop::step(Twist u, const ContactFlags& contact) {
  input_.contact = contact;
  return cycle(u);
}

const CycleRecord& RunLoop::cycle(Twist u) {
  // the planner's cycle, then the simulator executes it; a rejected command leaves the limited
  // twist zero and the simulator runs on
  input_.command = u;
  planner_.update(input_, record_.out);
  record_.command = u;
  simulator_.step(record_.out, record_);
  return record_;
}

RunLog run_simulation(GaitPlanner& planner, Simulator& simulator, const Scenario& scenario,
                      const std::string& gait_name, const ProgressFn& progress) {
  RunLog log;
  log.gait = gait_name;
  log.scenario = scenario.name;
  log.simulator = simulator.name();
  log.robot = planner.robot();
  log.extra_columns = simulator.extra_columns();
  const double dt = planner.cycle_time();
  // at most kMaxRunCycles (an InputError naming the scenario's duration otherwise)
  const long cycles = run_cycles(scenario, dt);
  log.rows.reserve(static_cast<std::size_t>(cycles));
  RunLoop loop(planner, simulator);
  for (long k = 0; k < cycles; ++k) {
    // the command of the cycle is the one at its start
    const double t0 = static_cast<double>(k) * dt;
    log.rows.push_back(loop.step(command_at(scenario, t0)));
    if (progress && (k % 64 == 0 || k + 1 == cycles)) {
      progress(static_cast<double>(k + 1) / static_cast<double>(cycles));
    }
  }
  simulator.check_run(log);
  return log;
}

}  // namespace pedgait
