// The command line's errors in the tool's own words: one line naming the flag, like every other
// error of the tool, instead of the parser library's phrasing.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace pedgait::cli {

// "pedgait: --terrain: 'hilly' is not one of flat, rough (see --help)"
std::string command_line_message(const CLI::Error& e);

}  // namespace pedgait::cli
