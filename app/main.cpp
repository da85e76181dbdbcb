// pedgait: plan, simulate and compare gaits of leg-wheel robots (interfaces.md).
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "cli_errors.hpp"
#include "registry.hpp"
#include "run_support.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pedgait: predictive event-driven gait planning for leg-wheel robots"};
  app.require_subcommand(1);
  // a command-line error on one line, naming the flag, like every other error of the tool
  app.failure_message(
      [](const CLI::App*, const CLI::Error& e) { return pedgait::cli::command_line_message(e); });
  try {
    pedgait::cli::add_all_commands(app);
    CLI11_PARSE(app, argc, argv);
  } catch (const std::exception& e) {
    // the commands report their own errors; this is the last resort for anything else
    return pedgait::cli::report_error(e);
  }
  // what a command wrote to standard output (urdf, compare) reaches it here at the latest: a
  // stream that could not take it (a full disk, /dev/full) is an error, not a silent exit 0 (a
  // closed pipe ends the tool by SIGPIPE before)
  errno = 0;
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout) {
    const int error = errno;
    std::cerr << "pedgait: standard output: cannot be written"
              << (error != 0 ? std::string(" (") + std::strerror(error) + ")" : std::string())
              << '\n';
    return 2;
  }
  return 0;
}
