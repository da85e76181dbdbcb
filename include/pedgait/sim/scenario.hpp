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

struct Scenario {
  std::string name;
  double duration = 0;                    // [s]; the run lasts this long
  std::vector<CommandBreakpoint> table;   // times non-decreasing; linear between rows
  std::optional<std::string> gait;        // optional default gait of the scenario
  std::optional<std::string> robot_file;  // optional robot file (relative to the scenario)
};

// The command at time t: linear between rows, a step where two rows share t (the later row
// holds from t on), the first row before it, the last row after it.
Twist command_at(const Scenario& s, double t);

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
Scenario random_scenario(const RandomCommandOptions& options);

}  // namespace pedgait
