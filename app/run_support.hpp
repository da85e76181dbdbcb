// Shared by the commands: one run from files to a folder of outputs.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "pedgait/sim/metrics.hpp"
#include "pedgait/sim/run_log.hpp"
#include "registry.hpp"

namespace pedgait::cli {

struct RunRequest {
  std::string gait;      // empty: the scenario's gait
  std::string scenario;  // YAML or CSV file
  std::string robot;     // YAML file; empty: the scenario's robot file, else Chariot III
  std::string simulator = "kinematic";
  std::filesystem::path out;  // output folder
  RunOptions options;         // the simulator's planner options are applied to these
  bool figures = true;
  bool quiet = false;                      // no summary on stdout
  bool acceleration_bounds_given = false;  // --max-acceleration or --max-yaw-acceleration set
  bool strict = false;  // --strict: a run that breaks its simulator's checks is an error
  bool mcap = false;    // --mcap: also DIR/run.mcap (docs/tools.md)
  // execute_run: keep the rows in RunOutcome::log (the command line does not: its outputs are
  // written as the run goes, and memory does not grow with the run)
  bool keep_rows = true;
  // given every cycle as well, as the run goes (the Python module's columns); not owned
  RunSink* also = nullptr;
};

struct RunOutcome {
  RunLog log;  // without its rows when the run was streamed (RunRequest::keep_rows false)
  RunMetrics metrics;
  std::size_t cycles = 0;  // rows of the run
  int rejected = 0;        // cycles whose command the planner rejected
  nlohmann::json summary;  // summary.json
  std::filesystem::path dir;
};

// Loads and simulates, in memory: the log, its metrics and summary.json's content. With
// `check_out`, request.out is checked (a folder, writable) before the run. Throws InputError /
// ConfigError for bad input and std::runtime_error for other failures.
RunOutcome simulate_run(const RunRequest& request, bool check_out = false);

// Loads, simulates and writes log.csv, summary.json, the figures and view.html, each as the run
// goes (log.csv, view.html and the figure data are streamed; the metrics computed on the fly),
// and complete or absent. Throws InputError / ConfigError for bad input and std::runtime_error
// for other failures.
RunOutcome execute_run(const RunRequest& request);

// A run folder's log.csv read back for the commands that take a finished run (view,
// export-mcap): a regular file, the reader's checks (read_log_csv: InputError naming the file,
// line and column: an empty file, a row cut short) and at least one row (a run writes one per
// cycle; a header alone is no run). A missing log.csv: a runtime_error naming the folder.
RunLog read_run_log(const std::filesystem::path& run_dir);
// The same checks without keeping the rows (constant memory, for `view` of a run of any length).
void check_run_log(const std::filesystem::path& run_dir);

// A run folder's summary.json parsed, for the commands that take a finished run. Empty when it
// cannot be read, nests deeper than kMaxJsonDepth (parsing it could overflow the stack) or is not
// JSON; `problem` then says which, naming the file ("DIR/summary.json: not valid JSON at byte 7").
std::optional<nlohmann::json> read_summary_json(const std::filesystem::path& run_dir,
                                                std::string& problem);

// The robot of a request: the file, or the built-in Chariot III.
Robot load_robot_or_default(const std::string& path);

nlohmann::json robot_json(const Robot& robot);
nlohmann::json metrics_json(const RunMetrics& m, const Robot& robot);
nlohmann::json summary_json(const RunLog& log, const RunMetrics& m);
// The same for a run without its rows: their number and the rejected ones given.
nlohmann::json summary_json(const RunLog& run, const RunMetrics& m, std::size_t cycles,
                            int rejected);

// The root of the source tree (for scenarios/ and viewer/), from PEDGAIT_SOURCE_DIR.
std::filesystem::path source_dir();

// Prints "pedgait: <message>" on stderr and returns the exit code: the project's own messages
// (runtime errors: InputError, ConfigError, ...) as they are, a library's exception text never
// (a message of our own instead: "out of memory", "internal error ...").
int report_error(const std::exception& e);

// Cycles of the run whose command the planner rejected (not finite).
int count_rejected_cycles(const RunLog& log);

// JSON text that cannot fail half-way: bytes that are not UTF-8 become U+FFFD.
std::string dump_json(const nlohmann::json& j);

// "a, b, c"
std::string known_names(const std::vector<std::string>& names);

}  // namespace pedgait::cli
