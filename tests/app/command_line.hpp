// Helpers of the tests of app/: a command run in process as the command line runs it, and a
// short run to work on.
#pragma once

#include <filesystem>
#include <string>

#include "registry.hpp"
#include "run_support.hpp"
#include "temp_file.hpp"

namespace pedgait::cli {

// `pedgait ARGS` in process: its exit code (0: done); its messages go to stdout and stderr
inline int run_command(const std::string& args) {
  CLI::App app;
  app.require_subcommand(1);
  add_all_commands(app);
  try {
    app.parse(args, false);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code();
  }
  return 0;
}

// A trot of 0.6 s in `dir`/run, without figures: its folder
inline std::filesystem::path short_run(const TempDir& dir) {
  RunRequest rq;
  rq.gait = "trot";
  rq.scenario = dir.write("a.yaml", "commands: [[0, 0.1, 0], [0.6, 0.1, 0]]\n");
  rq.out = dir.path() / "run";
  rq.figures = false;
  rq.quiet = true;
  (void)execute_run(rq);
  return rq.out;
}

}  // namespace pedgait::cli
