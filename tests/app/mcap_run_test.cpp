// Tests of app/mcap_run.cpp's command, `pedgait export-mcap RUN_DIR [--out FILE]`: the run it reads
// stays as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <thread>

#include <sys/stat.h>

#include "command_line.hpp"
#include "temp_file.hpp"

namespace pedgait::cli {
namespace {

namespace fs = std::filesystem;

int export_command(const std::string& args) { return run_command("export-mcap " + args); }

// `export-mcap RUN --out RUN/log.csv` wrote the MCAP over the log it had read
TEST(ExportMcap, OutNamingTheRunsOwnFilesIsRefused) {
  const TempDir dir;
  const fs::path run = short_run(dir);
  const std::string log = read_text(run / "log.csv");
  const std::string summary = read_text(run / "summary.json");
  for (const fs::path& own : {run / "log.csv", run / "summary.json"}) {
    ::testing::internal::CaptureStderr();
    EXPECT_NE(export_command(run.string() + " --out " + own.string()), 0) << own;
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(err, "pedgait: --out: '" + own.string() + "' is the run's " +
                       own.filename().string() + " (name another file)\n");
  }
  EXPECT_EQ(read_text(run / "log.csv"), log);
  EXPECT_EQ(read_text(run / "summary.json"), summary);
  // another file is written
  EXPECT_EQ(export_command(run.string() + " --out " + (dir.path() / "x.mcap").string()), 0);
  EXPECT_TRUE(fs::exists(dir.path() / "x.mcap"));
}

// `export-mcap RUN --out /dev/stdout` (a pipe, a device): the note "wrote ..." goes to stderr, so
// that the stream holds the MCAP alone; beside a file it goes to stdout as before
TEST(ExportMcap, TheNoteStaysOutOfAStreamTheOutputGoesTo) {
  const TempDir dir;
  const fs::path run = short_run(dir);
  const fs::path fifo = dir.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string piped;
  std::thread reader([&] { piped = read_text(fifo); });
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(export_command(run.string() + " --out " + fifo.string()), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  reader.join();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "wrote " + fifo.string() + "\n");
  EXPECT_EQ(piped.substr(0, 5), "\x89MCAP");
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(export_command(run.string() + " --out " + (dir.path() / "x.mcap").string()), 0);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(),
            "wrote " + (dir.path() / "x.mcap").string() + "\n");
}

}  // namespace
}  // namespace pedgait::cli
