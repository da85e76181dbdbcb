// Tests of app/serve.cpp's start, in process (the server under load and attack is
// tests/app/serve_test.mjs): what it says when it cannot start.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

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

// A port another server listens on: refused, exit code 1, with the reason. With SO_REUSEPORT on
// the other's socket (httplib's default, as the first `pedgait serve` had it) the second server
// bound the port too, and the kernel split the connections between the two robots.
TEST(ServeStart, APortInUseIsRefusedWithTheReason) {
  for (const bool shared : {false, true}) {
    const int other = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(other, 0);
    const int on = 1;
    if (shared) ::setsockopt(other, SOL_SOCKET, SO_REUSEPORT, &on, sizeof on);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    ASSERT_EQ(::bind(other, reinterpret_cast<sockaddr*>(&address), length), 0);
    ASSERT_EQ(::listen(other, 4), 0);
    ASSERT_EQ(::getsockname(other, reinterpret_cast<sockaddr*>(&address), &length), 0);
    const std::string port = std::to_string(ntohs(address.sin_port));
    ::testing::internal::CaptureStderr();
    const int code = run_command("serve --port " + port + " --duration 0.001");
    const std::string err = ::testing::internal::GetCapturedStderr();
    ::close(other);
    if (err.find("built without cpp-httplib") != std::string::npos) GTEST_SKIP() << err;
    const std::string expected =
        "pedgait serve: cannot listen on 127.0.0.1:" + port + ": the port is in use (";
    EXPECT_EQ(code, 1) << "SO_REUSEPORT on the other: " << shared;
    EXPECT_EQ(err.rfind(expected, 0), 0u) << "SO_REUSEPORT on the other: " << shared << "; " << err;
  }
}

}  // namespace
}  // namespace pedgait::cli
