// A run: one record per planner cycle, and the log.csv writer (interfaces.md, "Run log").
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pedgait/planner.hpp"

namespace pedgait {

struct CycleRecord {
  double t = 0;                 // end of the cycle [s]
  Twist command;                // the operator's command of the cycle
  PlannerOutput out;            // the planner's output (limited twist, legs, events)
  Pose2 pose;                   // body pose in the world at t
  LegArray<Vec2> foot_world{};  // horizontal foot target in the world at t (the robot's legs)
  std::vector<double> extra;    // further columns (simulator-specific), see RunLog::extra_columns
  int gait = 0;                 // the gait in force in the cycle: an index into RunLog::gaits
};

struct RunLog {
  std::string gait;
  std::string scenario;
  std::string simulator = "kinematic";
  Robot robot;
  std::vector<std::string> extra_columns;  // names of CycleRecord::extra, appended to log.csv
  // The gaits of the run in the order they came into force; log.csv's last column, `gait`,
  // names each cycle's (no column when empty).
  std::vector<std::string> gaits;
  std::vector<CycleRecord> rows;
  // what the simulator measured of its own trust (name, value; e.g. slip per stance in the
  // physics simulation) and each limit the run broke, in words (summary.json)
  std::vector<std::pair<std::string, double>> simulator_checks;
  std::vector<std::string> problems;
};

// The index in log.gaits of the gait named, added at the end when it is new; `last` is the index
// of the previous cycle's gait, checked first (a run changes gait rarely).
int gait_index(RunLog& log, std::string_view name, int last);

// The exact header line of log.csv (without the newline), then the extra columns.
std::string log_header(const RunLog& log);
// Writes log.csv: header, then one row per cycle, numbers in shortest round-trip form.
void write_log_csv(std::ostream& out, const RunLog& log);
// Appends one row of log.csv for `record` (its line, with the newline) to `line`: the row that
// write_log_csv writes for it; `log` gives the robot, the extra columns and the gaits' names (its
// rows are not read: a streaming run passes the run without them). With decimals >= 0 the
// numbers are rounded to so many places (a compact copy for display; log.csv is exact).
void append_log_row(std::string& line, const RunLog& log, const CycleRecord& record,
                    int decimals = -1);
// Reads a log.csv back (the standard columns; extra columns are kept in CycleRecord::extra). The
// legs are those of the columns; RunLog::robot is Chariot III when they are its legs, else a
// robot known only by its legs' names.
// Throws InputError naming the file, line and column for malformed input.
RunLog read_log_csv(const std::string& path);
// read_log_csv's checks without keeping the rows, so that a log of any length is checked in
// constant memory; returns the number of rows.
std::size_t check_log_csv(const std::string& path);
// Shortest round-trip text of a double ("inf", "-inf", "nan" for the special values).
std::string format_number(double x);
// x rounded to `decimals` places in fixed notation without trailing zeros ("0" for a rounded
// zero); format_number's text when decimals < 0, x is not finite, or x is too large for it.
std::string format_rounded(double x, int decimals);
// A log.csv line (without its newline) with every number rounded as format_rounded does and
// every other cell as it is: the compact copy of a written log (append_log_row's rounded rows).
std::string round_csv_line(std::string_view line, int decimals);

}  // namespace pedgait
