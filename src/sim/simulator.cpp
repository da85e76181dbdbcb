#include "pedgait/sim/simulator.hpp"

#include <algorithm>

#include "pedgait/robot_yaml.hpp"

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

std::vector<TimedGait> resolve_gait_changes(const Scenario& scenario, const Robot& robot) {
  std::vector<TimedGait> out;
  for (const GaitChange& c : scenario.gait_changes) {
    try {
      out.push_back({c.t, resolve_gait(scenario_gait_path(scenario, c.gait), robot)});
    } catch (const ConfigError& e) {
      throw InputError(c.source.file, c.source.line,
                       c.source.field.empty() ? "gait" : c.source.field,
                       std::string(e.what()).substr(e.field().size() + 2));
    }
  }
  return out;
}

namespace {

// the run loop of both forms: the rows kept (keep_rows) and/or handed to the sink
RunLog run_streamed(GaitPlanner& planner, Simulator& simulator, const Scenario& scenario,
                    const std::string& gait_name, RunSink* sink, bool keep_rows,
                    const ProgressFn& progress) {
  const std::vector<TimedGait> changes = resolve_gait_changes(scenario, planner.robot());
  if (!changes.empty() && !planner.changes_gait()) {
    const SourceLine& at = scenario.gait_changes.front().source;
    throw InputError(at.file, at.line, "gait",
                     "the " + std::string(planner.gait_name()) + " planner cannot change its gait");
  }
  RunLog log;
  log.gait = gait_name;
  log.scenario = scenario.name;
  log.simulator = simulator.name();
  log.robot = planner.robot();
  log.extra_columns = simulator.extra_columns();
  const double dt = planner.cycle_time();
  // at most kMaxRunCycles (an InputError naming the scenario's duration otherwise)
  const long cycles = run_cycles(scenario, dt);
  if (keep_rows) log.rows.reserve(static_cast<std::size_t>(cycles));
  // the sink sees the run without its rows (they are kept aside and put back at the end)
  std::vector<CycleRecord> rows;
  rows.swap(log.rows);
  int current = 0;  // index of the gait in force in log.gaits
  RunLoop loop(planner, simulator);
  std::size_t next_change = 0;
  CycleRecord record;
  for (long k = 0; k < cycles; ++k) {
    // the command of the cycle is the one at its start, and so is a gait change
    const double t0 = static_cast<double>(k) * dt;
    for (; next_change < changes.size() && changes[next_change].t <= t0 + 1e-9; ++next_change) {
      planner.request_gait(changes[next_change].gait);
    }
    const CycleRecord& made = loop.step(command_at(scenario, t0));
    // the gait in force in the cycle, by name
    const std::string_view g = planner.gait_name();
    current = gait_index(log, g, current);
    if (keep_rows) {
      rows.push_back(made);
      rows.back().gait = current;
      if (sink) sink->add(log, rows.back());
    } else {
      record = made;
      record.gait = current;
      sink->add(log, record);
    }
    if (progress && (k % 64 == 0 || k + 1 == cycles)) {
      progress(static_cast<double>(k + 1) / static_cast<double>(cycles));
    }
  }
  log.rows.swap(rows);
  simulator.check_run(log);
  return log;
}

}  // namespace

RunLog run_simulation(GaitPlanner& planner, Simulator& simulator, const Scenario& scenario,
                      const std::string& gait_name, const ProgressFn& progress) {
  return run_streamed(planner, simulator, scenario, gait_name, nullptr, true, progress);
}

RunLog run_simulation(GaitPlanner& planner, Simulator& simulator, const Scenario& scenario,
                      const std::string& gait_name, RunSink& sink, const ProgressFn& progress,
                      bool keep_rows) {
  return run_streamed(planner, simulator, scenario, gait_name, &sink,
                      keep_rows || simulator.checks_need_rows(), progress);
}

}  // namespace pedgait
