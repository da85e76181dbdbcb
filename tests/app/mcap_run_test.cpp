// Tests of app/mcap_run.cpp's command, `pedgait export-mcap RUN_DIR [--out FILE]`: the run it reads
// stays as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <sys/stat.h>

#include "registry.hpp"
#include "run_support.hpp"
#include "temp_file.hpp"

namespace pedgait::cli {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the command as the command line runs it: its exit code (0: done)
int export_command(const std::string& args) {
  CLI::App app;
  app.require_subcommand(1);
  add_all_commands(app);
  try {
    app.parse("export-mcap " + args, false);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code();
  }
  return 0;
}

// `export-mcap RUN --out RUN/log.csv` wrote the MCAP over the log it had read
TEST(ExportMcap, OutNamingTheRunsOwnFilesIsRefused) {
  const TempDir dir;
  RunRequest rq;
  rq.gait = "trot";
  rq.scenario = dir.write("a.yaml", "commands: [[0, 0.1, 0], [0.6, 0.1, 0]]\n");
  rq.out = dir.path() / "run";
  rq.figures = false;
  rq.quiet = true;
  execute_run(rq);
  const std::string log = read(rq.out / "log.csv");
  const std::string summary = read(rq.out / "summary.json");
  for (const fs::path& own : {rq.out / "log.csv", rq.out / "summary.json"}) {
    ::testing::internal::CaptureStderr();
    EXPECT_NE(export_command(rq.out.string() + " --out " + own.string()), 0) << own;
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(err, "pedgait: --out: '" + own.string() + "' is the run's " +
                       own.filename().string() + " (name another file)\n");
  }
  EXPECT_EQ(read(rq.out / "log.csv"), log);
  EXPECT_EQ(read(rq.out / "summary.json"), summary);
  // another file is written
  EXPECT_EQ(export_command(rq.out.string() + " --out " + (dir.path() / "x.mcap").string()), 0);
  EXPECT_TRUE(fs::exists(dir.path() / "x.mcap"));
}

// `export-mcap RUN --out /dev/stdout` (a pipe, a device): the note "wrote ..." goes to stderr, so
// that the stream holds the MCAP alone; beside a file it goes to stdout as before
TEST(ExportMcap, TheNoteStaysOutOfAStreamTheOutputGoesTo) {
  const TempDir dir;
  RunRequest rq;
  rq.gait = "trot";
  rq.scenario = dir.write("a.yaml", "commands: [[0, 0.1, 0], [0.6, 0.1, 0]]\n");
  rq.out = dir.path() / "run";
  rq.figures = false;
  rq.quiet = true;
  execute_run(rq);
  const fs::path fifo = dir.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string piped;
  std::thread reader([&] { piped = read(fifo); });
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(export_command(rq.out.string() + " --out " + fifo.string()), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  reader.join();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "wrote " + fifo.string() + "\n");
  EXPECT_EQ(piped.substr(0, 5), "\x89MCAP");
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(export_command(rq.out.string() + " --out " + (dir.path() / "x.mcap").string()), 0);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(),
            "wrote " + (dir.path() / "x.mcap").string() + "\n");
}

}  // namespace
}  // namespace pedgait::cli
