// Tests of app/serve.cpp's start, in process (the server under load and attack is
// tests/app/serve_test.mjs): what it says when it cannot start.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "command_line.hpp"
#include "temp_file.hpp"

namespace pedgait::cli {
namespace {

// A robot whose default gait does not fit it (the free gait on three legs, none of which may
// lift alone): the message names the robot file that chose the gait, or the flag that did
TEST(ServeStart, AGaitThatDoesNotFitTheRobotIsNamedWithWhatChoseIt) {
  const TempDir dir;
  std::ifstream in(std::string(PEDGAIT_SOURCE_DIR) + "/robots/chariot3-leg-list.yaml");
  std::ostringstream three;
  for (std::string line; std::getline(in, line);) {
    if (line.find("name: HR") == std::string::npos) three << line << '\n';
  }
  const std::string robot = dir.write("three.yaml", three.str());
  ::testing::internal::CaptureStderr();
  EXPECT_NE(run_command("serve --robot " + robot + " --duration 0.001"), 0);
  std::string err = ::testing::internal::GetCapturedStderr();
  if (err.find("built without cpp-httplib") != std::string::npos) GTEST_SKIP() << err;
  EXPECT_EQ(err.rfind("pedgait: the default gait free of --robot " + robot + ": gait.", 0), 0u)
      << err;
  ::testing::internal::CaptureStderr();
  EXPECT_NE(run_command("serve --robot " + robot + " --gait free --duration 0.001"), 0);
  err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.rfind("pedgait: --gait free: gait.", 0), 0u) << err;
}

}  // namespace
}  // namespace pedgait::cli
