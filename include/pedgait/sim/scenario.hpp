// Scenarios: the operator's command as a table of breakpoints (interfaces.md, "Command table").
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "pedgait/vec2.hpp"

namespace pedgait {

struct CommandBreakpoint {
  double t = 0;  // [s]
  double v = 0;  // [m/s]
  double w = 0;  // [rad/s]
};

// The longest run a scenario may ask for [s] (a day): a duration, a row's time or a random
// table beyond it is an input error, not an allocation that fails.
inline constexpr double kMaxScenarioDuration = 86400;
// The most planner cycles one run may have (about 8 h at 30 ms): a run's log is kept in memory,
// 664 bytes per cycle (sizeof(CycleRecord) on x86-64), so 1e6 cycles take about 0.7 GB.
inline constexpr long kMaxRunCycles = 1'000'000;

// Where a value of a scenario was written, for errors found after reading (line 0: unknown).
struct SourceLine {
  std::string file;
  int line = 0;
  std::string field;
};

// A change of gait during a run (a command table's fourth column, a scenario command's `gait`):
// from time t on the gait named, a built-in name or a gait file (relative to the scenario's
// folder). The planner makes it once no leg is in the air (algorithm.md §14).
struct GaitChange {
  double t = 0;  // [s]
  std::string gait;
  SourceLine source;  // where it was written
};

struct Scenario {
  std::string name;
  double duration = 0;                    // [s]; the run lasts this long
  std::vector<CommandBreakpoint> table;   // times non-decreasing; linear between rows
  std::optional<std::string> gait;        // optional default gait of the scenario
  std::optional<std::string> robot_file;  // optional robot file (relative to the scenario)
  std::string file;                       // the file it was read from (empty: made in code)
  std::string table_file;                 // the CSV command table a YAML scenario's `table:` names
  SourceLine duration_source;             // where the duration comes from
  SourceLine gait_source, robot_source;   // where gait and robot_file were written
  std::vector<GaitChange> gait_changes;   // in time order
};

// The number of planner cycles of a run of the scenario at this cycle time; throws InputError
// naming where the duration was written when it exceeds kMaxRunCycles.
long run_cycles(const Scenario& s, double cycle_time);

// The robot file of a scenario resolved against the scenario file's folder (absolute paths as
// they are); empty when the scenario names none.
std::string scenario_robot_path(const Scenario& s);

// The command at time t: linear between rows, a step where two rows share t (the later row
// holds from t on), the first row before it, the last row after it.
Twist command_at(const Scenario& s, double t);

// A gait file named by a scenario (its `gait:` or a change), resolved against the scenario's
// folder; a built-in name or an absolute path as it is.
std::string scenario_gait_path(const Scenario& s, const std::string& gait);

// Reads a YAML scenario (.yaml/.yml) or a CSV command table (anything else). Throws InputError
// naming the file, the line and the field.
Scenario load_scenario(const std::string& path);
Scenario parse_command_table(std::istream& in, const std::string& file_name);
Scenario parse_scenario_yaml(const std::string& text, const std::string& file_name);

// Writes the CSV command table (header t,v,w) in shortest round-trip form.
void write_command_table(std::ostream& out, const Scenario& s);

// A seeded random command sequence: steps and ramps, reversals, spins, values beyond the
// limits. The same options give the same scenario on every machine.
struct RandomCommandOptions {
  std::uint64_t seed = 1;
  double duration = 60;       // [s]
  double max_speed = 0.8;     // |v| drawn up to this [m/s] (beyond the gaits' limits)
  double max_yaw_rate = 1.0;  // |w| drawn up to this [rad/s]
  double min_segment = 0.5;   // shortest hold or ramp [s]
  double max_segment = 6.0;   // longest [s]
};
// Bounds of the options: |v| and |w| drawn up to at most 1000 (m/s, rad/s); the duration at
// most kMaxScenarioDuration; at most this many segments (duration / min_segment).
inline constexpr double kMaxRandomCommand = 1000;
inline constexpr double kMaxRandomSegments = 1e6;
Scenario random_scenario(const RandomCommandOptions& options);

}  // namespace pedgait
