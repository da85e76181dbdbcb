// Checks of command-line numbers: each error names the flag (CLI11 puts it first) and says what
// the number must be. CLI11's own Range and PositiveNumber let NaN through (every comparison with
// NaN is false), these do not.
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "pedgait/planner.hpp"

namespace pedgait::cli {

// a finite number in [lo, hi]
inline CLI::Validator finite_range(double lo, double hi, const std::string& unit) {
  std::ostringstream what;
  what << "a number from " << lo << " to " << hi << (unit.empty() ? "" : " " + unit);
  const std::string description = what.str();
  return CLI::Validator(
      [lo, hi, description](std::string& text) -> std::string {
        double x = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, x);
        if (ec != std::errc() || ptr != end || !std::isfinite(x) || x < lo || x > hi) {
          return "must be " + description + ", not '" + text + "'";
        }
        return {};
      },
      description);
}

// a value that is not empty (`--robot ""` would have meant the default robot without a word)
inline CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return text.empty() ? "must not be empty (leave the flag out for the default)" : "";
      },
      "");
}

// a whole number 0 .. 2^64 - 1 written in decimal digits (no sign: "-1" is not 2^64 - 1)
inline CLI::Validator unsigned_decimal() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t x = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, x);
        if (text.empty() || ec != std::errc() || ptr != end) {
          return "must be a whole number from 0 to 18446744073709551615, not '" + text + "'";
        }
        return {};
      },
      "UINT64");
}

// --rules paper|improved: the PEDM gaits' rules (algorithm.md §15)
inline CLI::Option* add_rules_option(CLI::App& app, PlannerRules& rules) {
  return app
      .add_option_function<std::string>(
          "--rules",
          [&rules](const std::string& text) {
            if (!parse_rules(text, rules)) {
              throw CLI::ValidationError("--rules",
                                         "must be paper or improved, not '" + text + "'");
            }
          },
          "rules of the PEDM gaits: improved (default: keeps moving after a sudden change of "
          "command, docs/algorithm.md §15) or paper (the paper's, exactly)")
      ->type_name("paper|improved");
}

}  // namespace pedgait::cli
