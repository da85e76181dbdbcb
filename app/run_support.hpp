// Shared by the commands: one run from files to a folder of outputs.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "pedgait/sim/metrics.hpp"
#include "pedgait/sim/run_log.hpp"
#include "registry.hpp"

namespace pedgait::cli {

struct RunRequest {
  std::string gait = "trot";
  std::string scenario;  // YAML or CSV file
  std::string robot;     // YAML file; empty: built-in Chariot III
  std::string simulator = "kinematic";
  std::filesystem::path out;  // output folder
  RunOptions options;
  bool figures = true;
  bool quiet = false;  // no summary on stdout
};

struct RunOutcome {
  RunLog log;
  RunMetrics metrics;
  std::filesystem::path dir;
};

// Loads, simulates and writes log.csv, summary.json, the figures and view.html. Throws
// InputError / ConfigError for bad input and std::runtime_error for other failures.
RunOutcome execute_run(const RunRequest& request);

// The robot of a request: the file, or the built-in Chariot III.
Robot load_robot_or_default(const std::string& path);

nlohmann::json robot_json(const Robot& robot);
nlohmann::json metrics_json(const RunMetrics& m);
nlohmann::json summary_json(const RunLog& log, const RunMetrics& m);

// The root of the source tree (for scenarios/ and viewer/), from PEDGAIT_SOURCE_DIR.
std::filesystem::path source_dir();

// Prints "pedgait: <message>" on stderr for any exception and returns the exit code.
int report_error(const std::exception& e);

}  // namespace pedgait::cli
