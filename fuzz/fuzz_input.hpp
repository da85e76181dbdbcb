// Shared by the fuzz targets: what every reader must do with any input.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "pedgait/errors.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait::fuzz {

// The only way out of a reader besides success is InputError; anything else (another exception,
// a crash, a sanitizer report) is a bug. libFuzzer reports an uncaught exception as a crash.
template <typename Read>
void accept_or_input_error(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

// a value that must be finite: abort (a crash for libFuzzer) otherwise
inline void require_finite(double x, const char* what) {
  if (!std::isfinite(x)) {
    std::fprintf(stderr, "not finite: %s\n", what);
    std::abort();
  }
}

// What a scenario that loads (YAML or CSV) must give: a finite command at 65 times from 0 to its
// duration, and a run length at 30 ms that is counted or refused with an InputError.
inline void check_scenario(const Scenario& s) {
  for (int k = 0; k <= 64; ++k) {
    const Twist c = command_at(s, s.duration * k / 64);
    require_finite(c.v, "command v");
    require_finite(c.w, "command w");
  }
  run_cycles(s, 0.03);
}

}  // namespace pedgait::fuzz
