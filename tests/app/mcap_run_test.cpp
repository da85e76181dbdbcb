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

// `run --mcap` writes the MCAP as the run goes (the rows are not kept): it is byte for byte the
// MCAP that export-mcap writes from the run's log.csv read back, through a gait change (the
// events name the gait in force) and the cycle of the change, with no temporary file left.
TEST(RunMcap, StreamedAsTheRunGoesItIsTheMcapOfTheLog) {
  const TempDir dir;
  RunRequest rq;
  rq.scenario = dir.write("a.csv", "t,v,w,gait\n0,0.2,0,creep\n1.5,0.2,0.1,trot\n3,0.1,0.1,\n");
  rq.out = dir.path() / "run";
  rq.figures = false;
  rq.quiet = true;
  rq.mcap = true;
  rq.keep_rows = false;
  const RunOutcome o = execute_run(rq);
  EXPECT_TRUE(o.log.rows.empty());
  EXPECT_EQ(o.cycles, 100u);
  const std::string streamed = read_text(rq.out / "run.mcap");
  ASSERT_GT(streamed.size(), 1000u);
  EXPECT_NE(streamed.find("\"gait\":\"creep\""), std::string::npos);
  EXPECT_NE(streamed.find("\"gait\":\"trot\""), std::string::npos);
  EXPECT_EQ(export_command(rq.out.string() + " --out " + (dir.path() / "x.mcap").string()), 0);
  EXPECT_EQ(read_text(dir.path() / "x.mcap"), streamed);
  for (const auto& f : fs::directory_iterator(rq.out)) {
    EXPECT_EQ(f.path().filename().string().find(".tmp"), std::string::npos) << f.path();
  }
}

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
                       own.filename().string() + " (" + own.string() +
                       "): the MCAP would write over it\n");
  }
  EXPECT_EQ(read_text(run / "log.csv"), log);
  EXPECT_EQ(read_text(run / "summary.json"), summary);
  // another file is written
  EXPECT_EQ(export_command(run.string() + " --out " + (dir.path() / "x.mcap").string()), 0);
  EXPECT_TRUE(fs::exists(dir.path() / "x.mcap"));
}

// A robot with the run's legs that is not the run's robot (summary.json names it) is refused: the
// MCAP's metadata and URDF would describe another machine
TEST(ExportMcap, ARobotThatIsNotTheRunsIsRefused) {
  const TempDir dir;
  const fs::path run = short_run(dir);  // Chariot III
  const std::string other = (fs::path(PEDGAIT_SOURCE_DIR) / "robots" / "chariot3.yaml").string();
  std::string text = read_text(other);  // the same legs, another name
  text.replace(text.find("name: Chariot III"), 17, "name: Chariot IV");
  const std::string renamed = dir.write("renamed.yaml", text);
  const fs::path out = dir.path() / "x.mcap";
  ::testing::internal::CaptureStderr();
  EXPECT_NE(export_command(run.string() + " --robot " + renamed + " --out " + out.string()), 0);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("the run's robot is \"Chariot III\", not Chariot IV"), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(out));
  // the run's own robot, by file, is taken
  EXPECT_EQ(export_command(run.string() + " --robot " + other + " --out " + out.string()), 0);
  EXPECT_TRUE(fs::exists(out));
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

namespace pedgait::cli {
namespace {

// The commands that write one named output (urdf, export-mcap) or a folder's table (bench-gaits)
// refuse an output that is one of their inputs: each wrote over its robot file (urdf's and
// export-mcap's --out r.yaml left URDF or MCAP in the robot's place), or a gait file given to
// bench-gaits, and said "wrote". The input is left as it was.
TEST(Outputs, NoCommandWritesOverItsInputs) {
  const TempDir dir;
  const fs::path run = short_run(dir);
  const std::string robot_text = read_text(std::string(PEDGAIT_SOURCE_DIR) + "/robots/chariot3.yaml");
  const std::string robot = dir.write("r.yaml", robot_text);
  const std::string hexapod =
      dir.write("bench/bench.md", read_text(std::string(PEDGAIT_SOURCE_DIR) + "/robots/hexapod-walker.yaml"));
  const std::string tripod = dir.write(
      "bench/bench.csv", read_text(std::string(PEDGAIT_SOURCE_DIR) + "/gaits/tripod-by-names.yaml"));
  const auto unchanged = [&] {
    EXPECT_EQ(read_text(robot), robot_text);
    EXPECT_EQ(read_text(tripod).rfind("# ", 0), 0u);
  };
  // the command refused, saying what it would write over
  const auto refused = [](const std::string& args, const std::string& message) {
    ::testing::internal::CaptureStderr();
    const int code = run_command(args);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(code, 0) << args;
    EXPECT_NE(err.find(message), std::string::npos) << args << ": " << err;
  };
  // urdf needs the physics model in the build: with one, --out is checked before it is written
#ifdef PEDGAIT_HAVE_SIM_ODE
  refused("urdf --robot " + robot + " --out " + robot,
          "is the robot file (" + robot + "): the URDF would write over it");
  unchanged();
#endif
  refused("export-mcap " + run.string() + " --robot " + robot + " --out " + robot,
          "is the robot file (" + robot + "): the MCAP would write over it");
  unchanged();
  // a gait file and the robot file as bench-gaits' tables, with hard links too
  refused("bench-gaits --count 0 --duration 1 --robot " + hexapod + " --gaits " + tripod +
              " --out " + (dir.path() / "bench").string(),
          "is the bench's gait file (" + tripod + "): the bench would write over it");
  unchanged();
  fs::create_directories(dir.path() / "sweep");
  fs::create_hard_link(robot, dir.path() / "sweep" / "sweep.md");
  refused("bench-gaits --count 0 --duration 1 --sweep --robot " + robot + " --gaits trot --out " +
              (dir.path() / "sweep").string(),
          "is the bench's robot file (" + robot + "): the bench would write over it");
  unchanged();
}

}  // namespace
}  // namespace pedgait::cli
