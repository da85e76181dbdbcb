// Shared by the fuzz targets: what every reader must do with any input.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "pedgait/robot_yaml.hpp"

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

}  // namespace pedgait::fuzz
