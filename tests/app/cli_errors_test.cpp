// Tests of app/cli_errors.cpp: command-line errors in the tool's words, one line naming the flag,
// none of the parser library's phrasing.
#include "cli_errors.hpp"

#include <gtest/gtest.h>

#include <string>

#include "registry.hpp"

namespace pedgait::cli {
namespace {

std::string message_of(const std::string& line) {
  CLI::App app;
  app.require_subcommand(1);
  add_all_commands(app);
  try {
    app.parse(line, false);
  } catch (const CLI::ParseError& e) {
    return command_line_message(e);
  }
  return "";
}

TEST(CommandLineMessages, NameTheFlagInTheToolsWords) {
  const std::pair<const char*, const char*> cases[] = {
      {"run --gait trot --scenario s.yaml --out o --foo", "pedgait: unknown argument: --foo"},
      {"run --gait trot --scenario s.yaml --out o --terrain hilly",
       "pedgait: --terrain: 'hilly' is not one of flat, rough"},
      {"", "pedgait: name a command: run, compare, reproduce, bench-gaits, serve, view, export-mcap or urdf"},
      {"run --gait trot --scenario", "pedgait: --scenario: needs a value"},
      {"run --gait trot --scenario s.yaml", "pedgait: --out: required"},
      {"compare a", "pedgait: runs: needs at least 2 values, got 1"},
      {"compare a b c", "pedgait: runs: takes at most 2 values, got 3"},
      {"run --gait trot --scenario s.yaml --out o --rules Paper",
       "pedgait: --rules: must be paper or improved, not 'Paper'"},
      {"serve --rules fast", "pedgait: --rules: must be paper or improved, not 'fast'"},
      {"bench-gaits --rules all", "pedgait: --rules: 'all' is not one of both, improved, paper"},
      {"bench-gaits --terrain rough",
       "pedgait: --terrain: applies to --sim ode only, not to the kinematic simulator"},
      {"bench-gaits --terrain-seeds 4",
       "pedgait: --terrain-seeds: applies to --sim ode only, not to the kinematic simulator"},
      {"bench-gaits --threads 0", "pedgait: --threads: Value 0 not in range 1 to 256"},
      // CLI11's NonNegativeNumber let NaN through (served until Ctrl-C)
      {"serve --duration inf", "pedgait: --duration: must be a number from 0 to 1e+09 s, not 'inf'"},
      {"serve --duration 1e308",
       "pedgait: --duration: must be a number from 0 to 1e+09 s, not '1e308'"},
      {"serve --command-timeout 0",
       "pedgait: --command-timeout: must be a number from 0.001 to 1e+09 s, not '0'"},
      {"serve --duration nan", "pedgait: --duration: must be a number from 0 to 1e+09 s, not 'nan'"},
  };
  for (const auto& [line, expected] : cases) {
    const std::string m = message_of(line);
    EXPECT_EQ(m, std::string(expected) + " (see --help)\n") << line;
    for (const char* library : {"The following", "is required", "required but", "not in {",
                                "Could not convert", "A subcommand"}) {
      EXPECT_EQ(m.find(library), std::string::npos) << line << ": " << m;
    }
  }
}

}  // namespace
}  // namespace pedgait::cli
