// pedgait: plan, simulate and compare gaits of leg-wheel robots (interfaces.md).
#include <CLI/CLI.hpp>

#include "registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pedgait: predictive event-driven gait planning for leg-wheel robots"};
  app.require_subcommand(1);
  pedgait::cli::add_all_commands(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
