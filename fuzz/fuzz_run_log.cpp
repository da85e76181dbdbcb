// libFuzzer target: a run log (read_log_csv, which reads a path: the input is written to a file
// of this process first).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "fuzz_input.hpp"
#include "pedgait/sim/run_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/pedgait-fuzz-log-" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  pedgait::fuzz::accept_or_input_error([&] {
    const pedgait::RunLog log = pedgait::read_log_csv(path);
    // what the reader promises: times finite and increasing
    for (std::size_t k = 0; k < log.rows.size(); ++k) {
      pedgait::fuzz::require_finite(log.rows[k].t, "t");
      if (k > 0 && !(log.rows[k].t > log.rows[k - 1].t)) __builtin_trap();
    }
  });
  return 0;
}
