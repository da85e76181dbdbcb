// Tests of app/run_support.cpp and app/output_files.cpp: what a run takes from its scenario,
// the checks before a run, outputs that are complete or absent, and errors in the project's
// words (issues 9 and 11).
#include "run_support.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "figures.hpp"
#include "output_files.hpp"
#include "pedgait/errors.hpp"
#include "temp_file.hpp"

namespace pedgait::cli {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) { return read_text(p); }

RunRequest request(const std::string& scenario, const fs::path& out) {
  RunRequest rq;
  rq.scenario = scenario;
  rq.out = out;
  rq.figures = false;
  rq.quiet = true;
  return rq;
}

// the message of the error a run throws
std::string run_error(const RunRequest& rq) {
  try {
    execute_run(rq);
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "the run of " << rq.scenario << " succeeded";
  return "";
}

const char* const kShortCommands = "commands: [[0, 0.1, 0], [0.6, 0.1, 0]]\n";

// ---- what a run takes from its scenario

TEST(ScenarioSettings, TheScenariosGaitAndRobotAreUsed) {
  const TempDir dir;
  dir.write("robots/light.yaml", "name: Light\nmass: 40\n");
  const std::string scenario = dir.write(
      "scen/a.yaml", std::string("gait: pace\nrobot: ../robots/light.yaml\n") + kShortCommands);
  const RunOutcome o = execute_run(request(scenario, dir.path() / "out"));
  EXPECT_EQ(o.log.gait, "pace");
  EXPECT_EQ(o.log.robot.name, "Light");
  EXPECT_EQ(o.log.robot.mass, 40);
  // 0.6 s at 30 ms
  EXPECT_EQ(o.log.rows.size(), 20u);
}

TEST(ScenarioSettings, TheCommandLineOverridesThem) {
  const TempDir dir;
  dir.write("light.yaml", "name: Light\n");
  const std::string other = dir.write("other.yaml", "name: Other\n");
  const std::string scenario =
      dir.write("a.yaml", std::string("gait: pace\nrobot: light.yaml\n") + kShortCommands);
  RunRequest rq = request(scenario, dir.path() / "out");
  rq.gait = "creep";
  rq.robot = other;
  const RunOutcome o = execute_run(rq);
  EXPECT_EQ(o.log.gait, "creep");
  EXPECT_EQ(o.log.robot.name, "Other");
}

// a command table whose first row, at t = 0, names a gait: the run starts in it, and the header,
// the log and summary.json name it; --gait overrides that row (not the later ones)
TEST(ScenarioSettings, AGaitAtTimeZeroIsTheGaitTheRunStartsIn) {
  const TempDir dir;
  const std::string scenario =
      dir.write("a.csv", "t,v,w,gait\n0,0.1,0,pace\n1,0.1,0,trot\n3,0.1,0,\n");
  const auto gait_of = [](const RunOutcome& o, std::size_t row) {
    return o.log.gaits.at(static_cast<std::size_t>(o.log.rows.at(row).gait));
  };
  const RunOutcome o = execute_run(request(scenario, dir.path() / "out"));
  EXPECT_EQ(o.log.gait, "pace");
  EXPECT_EQ(gait_of(o, 0), "pace");
  EXPECT_EQ(gait_of(o, o.log.rows.size() - 1), "trot");
  EXPECT_EQ(nlohmann::json::parse(read(dir.path() / "out" / "summary.json"))["gait"], "pace");

  RunRequest rq = request(scenario, dir.path() / "out2");
  rq.gait = "creep";
  const RunOutcome c = execute_run(rq);
  EXPECT_EQ(c.log.gait, "creep");
  EXPECT_EQ(gait_of(c, 0), "creep");
  EXPECT_EQ(c.log.gaits.front(), "creep");
  EXPECT_EQ(gait_of(c, c.log.rows.size() - 1), "trot");
  EXPECT_EQ(std::count(c.log.gaits.begin(), c.log.gaits.end(), "pace"), 0);
  EXPECT_EQ(nlohmann::json::parse(read(dir.path() / "out2" / "summary.json"))["gait"], "creep");
}

TEST(ScenarioSettings, AGaitAtTimeZeroComesBeforeTheScenariosGaitAndAnUnknownOneIsOnItsLine) {
  const TempDir dir;
  const std::string scenario = dir.write(
      "a.yaml", "gait: creep\ncommands:\n  - [0, 0.1, 0, pace]\n  - [0.6, 0.1, 0]\n");
  EXPECT_EQ(execute_run(request(scenario, dir.path() / "out")).log.gait, "pace");
  const std::string bad = dir.write("b.csv", "t,v,w,gait\n0,0.1,0,gallop\n0.6,0.1,0,\n");
  const std::string what = run_error(request(bad, dir.path() / "out2"));
  EXPECT_NE(what.find("b.csv:2: gait: "), std::string::npos) << what;
  EXPECT_NE(what.find("gallop"), std::string::npos) << what;
  EXPECT_FALSE(fs::exists(dir.path() / "out2" / "log.csv"));
}

TEST(ScenarioSettings, AMissingRobotFileIsAnErrorOnTheScenariosLine) {
  const TempDir dir;
  const std::string scenario = dir.write(
      "a.yaml", std::string("name: x\ngait: trot\nrobot: missing.yaml\n") + kShortCommands);
  const std::string what = run_error(request(scenario, dir.path() / "out"));
  EXPECT_EQ(what.rfind(scenario + ":3: robot: cannot open the robot file", 0), 0u) << what;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(ScenarioSettings, AnUnknownGaitOfTheScenarioIsAnErrorOnItsLine) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: gallop\n") + kShortCommands);
  const std::string what = run_error(request(scenario, dir.path() / "out"));
  EXPECT_EQ(what.rfind(scenario + ":1: gait: unknown gait 'gallop'", 0), 0u) << what;
}

TEST(ScenarioSettings, WithoutAGaitAnywhereTheFlagIsNamed) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", kShortCommands);
  const std::string what = run_error(request(scenario, dir.path() / "out"));
  EXPECT_EQ(what.rfind("--gait: required", 0), 0u) << what;
}

// A built-in gait that the robot cannot walk statically is named by the flag that gave it. The
// centre of mass 0.5 m ahead lies inside the four feet (at x = +-0.614 m) and the wheels, but with
// FL lifted the edge from FR (0.614, -0.623) to the left wheel (0, 0.29) crosses y = 0 at
// x = 0.195 m: creep's first group tips the robot.
TEST(ScenarioSettings, AGaitTheRobotCannotWalkIsNamedByItsFlag) {
  const TempDir dir;
  RunRequest rq = request(dir.write("a.yaml", kShortCommands), dir.path() / "out");
  rq.robot = dir.write("nose.yaml", "name: Nose\ncenter_of_mass: [0.5, 0.0]\n");
  rq.gait = "creep";
  const std::string what = run_error(rq);
  EXPECT_EQ(what.rfind("--gait creep: gait.groups.1: lifting {FL}", 0), 0u) << what;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

// ---- checks before the run

TEST(RunChecks, TooManyCyclesIsAnErrorNamingTheDuration) {
  // 200 s at a cycle of 1e-4 s: 2e6 cycles, above kMaxRunCycles (1e6)
  const TempDir dir;
  const std::string robot = dir.write("fast.yaml", "cycle_time: 1e-4\nhardware_cycle: 1e-4\n");
  const std::string scenario =
      dir.write("a.yaml", "gait: trot\nduration: 200\ncommands: [[0, 0.1, 0]]\n");
  RunRequest rq = request(scenario, dir.path() / "out");
  rq.robot = robot;
  const std::string what = run_error(rq);
  EXPECT_EQ(what.rfind(scenario + ":2: duration: a run of 200 s", 0), 0u) << what;
}

TEST(RunChecks, AnOutputPathThatIsAFileIsRefusedBeforeTheRun) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  const std::string file = dir.write("taken", "x");
  EXPECT_EQ(run_error(request(scenario, file)), "--out: '" + file + "' is not a folder");
  EXPECT_EQ(read(file), "x");
  // a folder below a file cannot be created
  const std::string below = run_error(request(scenario, fs::path(file) / "run"));
  EXPECT_EQ(below.rfind("--out: '" + file + "/run' cannot be created", 0), 0u) << below;
}

TEST(RunChecks, AnUnwritableOutputFolderIsRefusedBeforeTheRun) {
  // /proc accepts no new files, not even from root
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  const std::string what = run_error(request(scenario, "/proc/self"));
  EXPECT_EQ(what.rfind("--out: '/proc/self' is not writable", 0), 0u) << what;
}

#ifdef PEDGAIT_HAVE_SIM_ODE
// Bumps higher than the touchdown depth d (a foot in a hollow would never find the ground) are
// refused before the run, with the flags and d named, and no output folder is made; at d they
// are run (d = 0.03 m, the physics simulation's default).
TEST(RunChecks, BumpsHigherThanTheTouchdownDepthAreRefusedBeforeTheRun) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  RunRequest rq = request(scenario, dir.path() / "out");
  rq.simulator = "ode";
  rq.options.terrain = "rough";
  rq.options.bump_height = 0.031;
  EXPECT_EQ(run_error(rq),
            "--bump: a bump height of 0.031 m is more than the touchdown depth d = 0.03 m "
            "(--touchdown-depth): with the wheels or the other feet on a bump a foot in a hollow "
            "would not reach the ground; at most d");
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
  rq.options.bump_height = 0.03;
  EXPECT_EQ(execute_run(rq).cycles, 20u);
}

// A robot whose hardware cycle is no whole number of the physics simulation's 1 ms steps is an
// error at the line of its file that sets it (it was a message naming neither file nor field)
TEST(RunChecks, ARobotThePhysicsCannotStepIsNamedAtItsLine) {
  const TempDir dir;
  const std::string robot = dir.write(
      "r.yaml", "name: Odd\ncycle_time: 0.03\nhardware_cycle: 0.0015\n");
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  RunRequest rq = request(scenario, dir.path() / "out");
  rq.robot = robot;
  rq.simulator = "ode";
  try {
    (void)simulate_run(rq);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), robot);
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "hardware_cycle");
    EXPECT_NE(std::string(e.what()).find("whole number of physics steps (0.001 s)"),
              std::string::npos)
        << e.what();
  }
  // the kinematic simulation has no such steps
  rq.simulator = "kinematic";
  EXPECT_NO_THROW((void)simulate_run(rq));
}
#endif

// Every run (the command line, Python, the server) checks its options against the command line's
// ranges (pedgait run --help): a value outside is a ConfigError naming the field, and nothing is
// written; the ends of the ranges are taken.
TEST(RunChecks, OptionsOutsideTheCommandLinesRangesAreRefusedNamingTheField) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::function<void(RunOptions&)>, std::string>> cases = {
      {[](RunOptions& o) { o.terrain = "hilly"; }, "terrain"},
      {[](RunOptions& o) { o.bump_height = -0.01; }, "bump_height"},
      {[](RunOptions& o) { o.bump_height = 1.01; }, "bump_height"},
      {[nan](RunOptions& o) { o.bump_height = nan; }, "bump_height"},
      {[](RunOptions& o) { o.touchdown_depth = 0.51; }, "touchdown_depth"},
      {[](RunOptions& o) { o.solver_iterations = 0; }, "solver_iterations"},
      {[](RunOptions& o) { o.solver_iterations = 1001; }, "solver_iterations"},
      {[](RunOptions& o) { o.max_acceleration = -1.0; }, "max_acceleration"},
      {[](RunOptions& o) { o.max_acceleration = 100.5; }, "max_acceleration"},
      {[](RunOptions& o) {
         o.max_yaw_acceleration = std::numeric_limits<double>::infinity();
       },
       "max_yaw_acceleration"},
  };
  for (const auto& [set, field] : cases) {
    RunRequest rq = request(scenario, dir.path() / "out");
    set(rq.options);
    try {
      execute_run(rq);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field);
    }
    EXPECT_FALSE(fs::exists(dir.path() / "out")) << field;
  }
  RunRequest ends = request(scenario, dir.path() / "ends");
  ends.options.bump_height = 1.0;
  ends.options.solver_iterations = 1000;
  ends.options.max_acceleration = 100.0;
  ends.options.max_yaw_acceleration = 0.0;
  EXPECT_EQ(execute_run(ends).cycles, 20u);
}

#ifdef PEDGAIT_HAVE_SIM_ODE
// A touchdown depth at or below the hips is named by its option, with the robot's hip height (it
// was blamed on the gait: "--gait trot: touchdown_depth: ...")
TEST(RunChecks, ATouchdownDepthTooDeepIsNamedByItsOption) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  for (const std::string gait : {"trot", ""}) {
    RunRequest rq = request(scenario, dir.path() / "out");
    rq.gait = gait;  // from the command line, or the scenario's
    rq.simulator = "ode";
    rq.options.touchdown_depth = 0.5;
    EXPECT_EQ(run_error(rq),
              "--touchdown-depth: 0.5 m is too deep for Chariot III: must be a finite number in "
              "[0, hip_height), hip_height 0.3 m");
  }
}
#endif

// ---- outputs complete or absent

TEST(Outputs, ARunWritesTheLogAndASummaryOfValidJsonAndNoTemporaryFile) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  execute_run(request(scenario, dir.path() / "out"));
  const nlohmann::json summary = nlohmann::json::parse(read(dir.path() / "out" / "summary.json"));
  EXPECT_EQ(summary["cycles"], 20);
  EXPECT_EQ(summary["rejected_cycles"], 0);
  EXPECT_EQ(read(dir.path() / "out" / "log.csv").find("t,cmd_v,cmd_w,v,w,x,y,yaw,"), 0u);
  for (const auto& entry : fs::directory_iterator(dir.path() / "out")) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

// A name or a path goes into gnuplot's script as a single-quoted string: a quote doubled and a
// line break (which would end gnuplot's command) a space, by gnuplot's quoting rules.
TEST(Figures, NamesAndPathsAreQuotedForGnuplot) {
  EXPECT_EQ(gnuplot_string("trot on a"), "'trot on a'");
  EXPECT_EQ(gnuplot_string("x' . system('id') . '"), "'x'' . system(''id'') . '''");
  EXPECT_EQ(gnuplot_string("a\nb\rc\td"), "'a b c d'");
  EXPECT_EQ(gnuplot_string("`id` \\ \""), "'`id` \\ \"'");
  EXPECT_EQ(gnuplot_string(""), "''");
}

// A scenario, a gait file and an output folder whose names would run a command if pasted into
// gnuplot's script or a shell's command line run nothing: the figures are drawn and no file of
// the commands appears.
TEST(Figures, NamesThatHoldCommandsRunNothing) {
  if (!gnuplot_found()) {
    GTEST_SKIP() << "gnuplot not installed";
  }
  const TempDir dir;
  const fs::path marker = dir.path() / "ran";
  const std::string call = "' . system('touch " + marker.string() + "') . '";
  const std::string shell = "'$(touch " + marker.string() + ")'";
  const std::string scenario =
      dir.write("a.yaml", "name: \"s" + call + "\"\n" + std::string(kShortCommands));
  RunRequest rq = request(scenario, dir.path() / ("out" + shell));
  rq.gait = dir.write("g.yaml", "name: \"g" + call +
                                    "\"\ngroups: [[FL, HR], [FR, HL]]\nlimiter: while-returning\n");
  rq.figures = true;
  execute_run(rq);
  EXPECT_TRUE(fs::is_regular_file(rq.out / "figures" / "overview.svg"));
  EXPECT_FALSE(fs::exists(marker));
  // the close-up's title and paths (its script is named after its PNG)
  std::string message;
  const fs::path png = rq.out / ("w" + shell + ".png");
  fs::create_directories(png.parent_path());  // the marker's path holds slashes
  EXPECT_TRUE(write_window_figure(rq.out, {"FL", "FR", "HL", "HR"}, 0, 0.5, png, "t" + call,
                                  message))
      << message;
  EXPECT_TRUE(fs::is_regular_file(png));
  EXPECT_FALSE(fs::exists(marker));
}

// A figure cut short (the disk filled under gnuplot, which then did not always fail) is told from
// a whole one: a PNG ends with its IEND chunk, an SVG with its closing tag.
TEST(Figures, AFigureCutShortIsToldFromAWholeOne) {
  const TempDir dir;
  const std::string iend("\x00\x00\x00\x00IEND\xae\x42\x60\x82", 12);
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + std::string(100, 'x');
  EXPECT_TRUE(figure_complete(dir.write("a.png", png + iend)));
  EXPECT_FALSE(figure_complete(dir.write("b.png", png + iend.substr(0, 8))));
  EXPECT_FALSE(figure_complete(dir.write("c.png", png)));
  EXPECT_TRUE(figure_complete(dir.write("a.svg", "<svg>\n<g>\n</g>\n</svg>\n\n")));
  EXPECT_FALSE(figure_complete(dir.write("b.svg", "<svg>\n<g>\n</g>\n</sv")));
  EXPECT_FALSE(figure_complete(dir.write("c.svg", "")));
  EXPECT_FALSE(figure_complete(dir.path() / "missing.svg"));
}

// The figures of a run into a folder named relative to the working folder are drawn (gnuplot
// runs in the figures' folder; its error file was once opened after that change of folder)
TEST(Figures, ARelativeOutputFolderGetsItsFigures) {
  if (!gnuplot_found()) {
    GTEST_SKIP() << "gnuplot not installed";
  }
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string(kShortCommands));
  const ScopedCwd cwd(dir.path());
  RunRequest rq = request(scenario, "rel/run");
  rq.gait = "trot";
  rq.figures = true;
  EXPECT_NO_THROW(execute_run(rq));
  EXPECT_TRUE(figure_complete(dir.path() / "rel/run/figures/overview.svg"));
  EXPECT_TRUE(figure_complete(dir.path() / "rel/run/figures/path.png"));
}

// The speed figure named by paths relative to the working folder is drawn (gnuplot runs in the
// script's folder, so the script names its files by absolute paths)
TEST(Figures, TheSpeedFigureTakesRelativePaths) {
  if (!gnuplot_found()) {
    GTEST_SKIP() << "gnuplot not installed";
  }
  const TempDir dir;
  // three sets (free, creep, trot) of speed, _, shares of none, one and two legs, duty factor
  (void)dir.write("figs/speed.txt",
                  "0.1 0 0.5 0.5 0 0.8\n0.2 0 0.4 0.6 0 0.7\n\n\n0.1 0 0 0 0 0.9\n0.2 0 0 0 0 "
                  "0.85\n\n\n0.1 0 0 0 0 0.6\n0.2 0 0 0 0 0.55\n");
  const ScopedCwd cwd(dir.path());
  std::string message;
  EXPECT_TRUE(write_speed_figure("figs/speed.txt", "figs/speed.png", "R", message)) << message;
  EXPECT_TRUE(figure_complete(dir.path() / "figs" / "speed.png"));
}

// Without gnuplot on PATH a run keeps its figures' data and script (to be drawn later) and says
// so; nothing of gnuplot's is left behind, and the speed figure says gnuplot is missing.
TEST(Figures, WithoutGnuplotTheDataAndScriptAreKept) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string(kShortCommands));
  fs::create_directories(dir.path() / "empty-bin");
  const ScopedEnv path("PATH", (dir.path() / "empty-bin").c_str());
  ASSERT_FALSE(gnuplot_found());
  RunRequest rq = request(scenario, dir.path() / "run");
  rq.gait = "trot";
  rq.figures = true;
  EXPECT_NO_THROW(execute_run(rq));
  const fs::path figs = dir.path() / "run" / "figures";
  EXPECT_TRUE(fs::is_regular_file(figs / "plot.gp"));
  EXPECT_FALSE(fs::exists(figs / "gnuplot.err"));
  EXPECT_FALSE(fs::exists(figs / "overview.svg"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "run" / "log.csv"));
  (void)dir.write("speed.txt", "0.1 0 0.5 0.5 0 0.8\n");
  std::string message;
  EXPECT_FALSE(write_speed_figure(dir.path() / "speed.txt", dir.path() / "speed.png", "R", message));
  EXPECT_EQ(message, "gnuplot not found (apt-get install gnuplot-nox)");
}

// summary.json names the rules of a PEDM gait (the improved ones unless asked otherwise); the
// paper's rules give the paper's run, the improved ones another on a command that changes
TEST(Outputs, TheSummaryNamesTheRules) {
  const TempDir dir;
  const std::string scenario = dir.write(
      "a.yaml",
      "gait: trot\ncommands: [[0, 0, -0.5], [15, 0, -0.5], [15, 0.5, 0], [18, 0.5, 0]]\n");
  RunRequest improved = request(scenario, dir.path() / "improved");
  execute_run(improved);
  RunRequest paper = request(scenario, dir.path() / "paper");
  paper.options.rules = PlannerRules::kPaper;
  execute_run(paper);
  const auto summary = [&](const char* name) {
    return nlohmann::json::parse(read(dir.path() / name / "summary.json"));
  };
  EXPECT_EQ(summary("improved")["rules"], "improved");
  EXPECT_EQ(summary("paper")["rules"], "paper");
  EXPECT_NE(read(dir.path() / "improved" / "log.csv"), read(dir.path() / "paper" / "log.csv"));
  // a baseline has rules of its own: no "rules" key
  RunRequest baseline = request(scenario, dir.path() / "baseline");
  baseline.gait = "simple-trot";
  execute_run(baseline);
  EXPECT_FALSE(summary("baseline").contains("rules"));
}

TEST(Outputs, ANameThatIsNotUtf8StillGivesAWholeSummary) {
  // a CSV file whose name has the byte 0xFF: the scenario's name comes from it
  const TempDir dir;
  const std::string scenario = dir.write("bad\xff.csv", "t,v,w\n0,0.1,0\n0.3,0.1,0\n");
  RunRequest rq = request(scenario, dir.path() / "out");
  rq.gait = "trot";
  execute_run(rq);
  const nlohmann::json summary = nlohmann::json::parse(read(dir.path() / "out" / "summary.json"));
  // U+FFFD in place of the byte
  EXPECT_EQ(summary["scenario"], "bad\xef\xbf\xbd");
}

TEST(Summary, StopsAndSpikesWithWhereAndWhyAndTheLegByName) {
  RunMetrics m;
  StallInterval stop;
  stop.start = 15.21;
  stop.end = 16.92;
  stop.leg = 3;
  stop.reason = "support leg HR touched down";
  m.stops = {stop};
  m.stop_time = 1.71;
  SpeedSpike spike;
  spike.start = 15.0;
  spike.t = 15.03;
  spike.end = 15.24;
  spike.peak = 0.5;
  spike.after = 0.026;
  spike.reason = "waiting for FR, HR to return";
  m.spikes = {spike};
  const nlohmann::json j = metrics_json(m, chariot3());
  EXPECT_EQ(j["stop_count"], 1);
  EXPECT_EQ(j["stop_time"], 1.71);
  ASSERT_EQ(j["stops"].size(), 1u);
  EXPECT_EQ(j["stops"][0]["start"], 15.21);
  EXPECT_EQ(j["stops"][0]["end"], 16.92);
  EXPECT_EQ(j["stops"][0]["leg"], "HR");
  EXPECT_EQ(j["stops"][0]["reason"], "support leg HR touched down");
  EXPECT_EQ(j["spike_count"], 1);
  ASSERT_EQ(j["spikes"].size(), 1u);
  const nlohmann::json& s = j["spikes"][0];
  EXPECT_EQ(s["start"], 15.0);
  EXPECT_EQ(s["t"], 15.03);
  EXPECT_EQ(s["end"], 15.24);
  EXPECT_EQ(s["before"], 0.0);
  EXPECT_EQ(s["peak"], 0.5);
  EXPECT_EQ(s["after"], 0.026);
  EXPECT_EQ(s["leg"], "");  // no leg at its limit: empty, as in the other lists
  EXPECT_EQ(s["reason"], "waiting for FR, HR to return");
  // the keys that were there before are still there
  for (const char* key : {"stall_time", "stalls", "slow_time", "slowdowns", "limit_hits"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(Outputs, AFailedWriteLeavesNeitherTheFileNorATemporary) {
  const TempDir dir;
  const fs::path target = dir.path() / "x.txt";
  EXPECT_THROW(write_file_atomically(target,
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("stop");
                                     }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_FALSE(fs::exists(temporary_path(target)));
  // a file already there is kept until a new one is complete
  std::ofstream(target) << "old";
  EXPECT_THROW(write_file_atomically(target, [](std::ostream&) { throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_EQ(read(target), "old");
  write_file_atomically(target, [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(read(target), "new");
}

// The figures' folder replaces the one of an earlier run, never a file of the user's that has
// its name (it was deleted)
TEST(Outputs, AFileWhereAFolderGoesIsKept) {
  const TempDir dir;
  const fs::path target = dir.path() / "figures";
  std::ofstream(target) << "mine";
  const fs::path staged = dir.path() / "staged";
  fs::create_directories(staged);
  std::ofstream(staged / "a.png") << "png";
  EXPECT_THROW(replace_dir(staged, target), std::runtime_error);
  EXPECT_EQ(read(target), "mine");
  EXPECT_FALSE(fs::exists(staged));
  // a folder is replaced
  fs::remove(target);
  fs::create_directories(target / "old");
  fs::create_directories(staged);
  std::ofstream(staged / "a.png") << "png";
  replace_dir(staged, target);
  EXPECT_TRUE(fs::exists(target / "a.png"));
  EXPECT_FALSE(fs::exists(target / "old"));
}

// A target that is not a regular file (`pedgait urdf --out /dev/null`, a FIFO) is written in
// place: renaming the temporary over it put a regular file where the device was (in /dev, as root).
TEST(Outputs, AFifoOrADeviceIsWrittenInPlaceNotReplaced) {
  const TempDir dir;
  const fs::path fifo = dir.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // a reader first, so that opening the FIFO to write does not wait
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  write_file_atomically(fifo, [](std::ostream& out) { out << "urdf"; });
  EXPECT_TRUE(fs::is_fifo(fifo));
  std::array<char, 16> buf{};
  const ssize_t n = ::read(reader, buf.data(), buf.size());
  ::close(reader);
  EXPECT_EQ(std::string(buf.data(), n > 0 ? static_cast<std::size_t>(n) : 0), "urdf");
  EXPECT_FALSE(fs::exists(temporary_path(fifo)));
}

// A write that fails says why, whoever writes the stream: /dev/full (a device, written in place)
// refuses every write with ENOSPC, for any user. The MCAP writer writes the stream itself, and
// its error had no reason.
TEST(Outputs, AFailedWriteSaysWhyWhoeverWritesTheStream) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  const std::string why = "/dev/full: cannot be written (No space left on device)";
  const std::string big(1 << 20, 'x');  // past the stream's buffer: written before commit()
  const auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] {
              AtomicFile file("/dev/full");
              file.stream() << big;
              file.check();
            }),
            why);
  EXPECT_EQ(message([&] {
              AtomicFile file("/dev/full");
              file.write(big);
              file.check();
            }),
            why);
  // a short text fails at the flush of commit()
  EXPECT_EQ(message([&] {
              AtomicFile file("/dev/full");
              file.stream() << "short";
              file.check();
              file.commit();
            }),
            why);
  EXPECT_EQ(message([&] { write_file_atomically("/dev/full", [](std::ostream& o) { o << "x"; }); }),
            why);
}

// A full disk: a tmpfs of 200 kB (mounting needs root; skipped otherwise). The run's log of 40 s
// is about 1.5 MB: the run is an error naming log.csv, and no file is left half written.
TEST(Outputs, AFullDiskIsAnErrorAndLeavesNoPartialFile) {
  const TempDir dir;
  const fs::path mnt = dir.path() / "small";
  const ScopedTmpfs disk(mnt, "200k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const std::string scenario =
      dir.write("a.yaml", "gait: trot\nduration: 40\ncommands: [[0, 0.3, 0]]\n");
  const std::string what = run_error(request(scenario, mnt / "run"));
  EXPECT_EQ(what,
            (mnt / "run" / "log.csv").string() + ": cannot be written (No space left on device)");
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(mnt / "run")) {
    left.push_back(entry.path().filename().string());
  }
  EXPECT_TRUE(left.empty()) << left.front();
}

// A run that writes its log and summary and then fails (its figures: a gnuplot that fails) into
// the folder of an earlier run removes that run's figures and view.html: they were left beside
// the new log, of another run.
TEST(Outputs, ARunThatFailsAfterItsLogLeavesNoOutputOfAnEarlierRun) {
  if (!gnuplot_found()) GTEST_SKIP() << "no gnuplot: the figures are not written";
  const TempDir dir;
  RunRequest rq = request(dir.write("short.yaml", std::string("gait: trot\n") + kShortCommands),
                          dir.path() / "run");
  rq.figures = true;
  (void)execute_run(rq);
  ASSERT_TRUE(fs::is_directory(dir.path() / "run" / "figures"));
  const bool viewer = fs::is_regular_file(dir.path() / "run" / "view.html");
  // a gnuplot that writes nothing
  const std::string fake = dir.write("bin/gnuplot", "#!/bin/sh\nexit 1\n");
  fs::permissions(fake, fs::perms::owner_all);
  const ScopedEnv path("PATH", (dir.path() / "bin").c_str());
  const std::string what = run_error(rq);
  EXPECT_NE(what.find(std::string("summary.json were written; the earlier run's figures/") +
                      (viewer ? " and view.html" : "") +
                      " were removed: they were not of this run)"),
            std::string::npos)
      << what;
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir.path() / "run")) {
    left.push_back(entry.path().filename().string());
  }
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"log.csv", "summary.json"}));
}

// A run whose MCAP the disk cannot hold stops once its first cycles have shown the file's size
// (a 10-minute trot: about 270 MB, on a tmpfs of 40 MB), with an error naming run.mcap and the
// sizes, and leaves nothing; a short run on the same disk is written.
TEST(Outputs, AnMcapTheDiskCannotHoldStopsTheRunEarly) {
  const TempDir dir;
  const fs::path mnt = dir.path() / "small";
  const ScopedTmpfs disk(mnt, "40m");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  RunRequest rq = request(dir.write("a.yaml", "gait: trot\nduration: 600\ncommands: [[0, 0.3, 0]]\n"),
                          mnt / "run");
  rq.mcap = true;
  rq.keep_rows = false;
  const std::string what = run_error(rq);
  EXPECT_EQ(what.rfind((mnt / "run" / "run.mcap").string() + ": would need about 0.2", 0), 0u)
      << what;
  EXPECT_NE(what.find("(20000 cycles), and the disk has 0.0"), std::string::npos) << what;
  EXPECT_TRUE(fs::is_empty(mnt / "run"));
  rq.scenario = dir.write("b.yaml", "gait: trot\nduration: 60\ncommands: [[0, 0.3, 0]]\n");
  EXPECT_EQ(execute_run(rq).cycles, 2000u);
  EXPECT_TRUE(fs::is_regular_file(mnt / "run" / "run.mcap"));
}

// A disk that fills before the run has foreseen its MCAP's size (a tmpfs of 2 MB; the MCAP takes
// about 14 kB a cycle, so the disk is full after some 150 cycles, before the 1024th): the error
// names run.mcap and says why, and nothing is left.
TEST(Outputs, AnMcapThatFillsTheDiskSaysWhy) {
  const TempDir dir;
  const fs::path mnt = dir.path() / "small";
  const ScopedTmpfs disk(mnt, "2m");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  RunRequest rq = request(dir.write("a.yaml", "gait: trot\nduration: 60\ncommands: [[0, 0.3, 0]]\n"),
                          mnt / "run");
  rq.mcap = true;
  rq.keep_rows = false;
  EXPECT_EQ(run_error(rq),
            (mnt / "run" / "run.mcap").string() + ": cannot be written (No space left on device)");
  EXPECT_TRUE(fs::is_empty(mnt / "run"));
}

// The files a run writes in its folder: a pipe of that name held the run for ever (no reader),
// and a scenario there was written over by the log; each is refused before the run, naming the
// file, and the folder keeps what it had.
TEST(Outputs, ARunsOwnFilesThatArePipesFoldersOrItsInputsAreRefused) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  ASSERT_EQ(::mkfifo((out / "log.csv").c_str(), 0644), 0);
  EXPECT_EQ(run_error(request(scenario, out)),
            "--out: '" + (out / "log.csv").string() +
                "' is a pipe or a socket, not a file the run may replace");
  fs::remove(out / "log.csv");
  fs::create_directories(out / "view.html");
  EXPECT_EQ(run_error(request(scenario, out)),
            "--out: '" + (out / "view.html").string() +
                "' is a folder, not a file the run may replace");
  fs::remove(out / "view.html");
  // a device (through a link: /dev/null itself is never written over)
  fs::create_symlink("/dev/null", out / "summary.json");
  EXPECT_EQ(run_error(request(scenario, out)),
            "--out: '" + (out / "summary.json").string() +
                "' is a device, not a file the run may replace");
  fs::remove(out / "summary.json");
  // run.mcap only with --mcap
  ASSERT_EQ(::mkfifo((out / "run.mcap").c_str(), 0644), 0);
  RunRequest mcap = request(scenario, out);
  mcap.mcap = true;
  EXPECT_NE(run_error(mcap).find("run.mcap' is a pipe"), std::string::npos);
  EXPECT_EQ(execute_run(request(scenario, out)).cycles, 20u);
  fs::remove(out / "run.mcap");
  // the scenario as the log's name
  const std::string table = dir.write("out2/log.csv", "t,v,w,gait\n0,0.1,0,trot\n0.6,0.1,0,\n");
  const std::string before = read(table);
  EXPECT_EQ(run_error(request(table, dir.path() / "out2")),
            "--out: '" + (dir.path() / "out2" / "log.csv").string() + "' is the run's scenario (" +
                table + "): the run would write over it");
  EXPECT_EQ(read(table), before);
  // the same through a YAML scenario's `table:`
  const std::string yaml = dir.write("out2/s.yaml", "gait: trot\ntable: log.csv\n");
  EXPECT_EQ(run_error(request(yaml, dir.path() / "out2")),
            "--out: '" + (dir.path() / "out2" / "log.csv").string() +
                "' is the run's command table (" + table + "): the run would write over it");
  EXPECT_EQ(read(table), before);
  // an input in the figures' folder, which the run's figures replace whole
  const std::string inside = dir.write("out3/figures/s.yaml", std::string("gait: trot\n") + kShortCommands);
  RunRequest figures = request(inside, dir.path() / "out3");
  figures.figures = true;
  EXPECT_EQ(run_error(figures), "--out: the run's scenario (" + inside + ") lies in '" +
                                    (dir.path() / "out3" / "figures").string() +
                                    "', which the run's figures replace");
  EXPECT_TRUE(fs::exists(inside));
}

// ---- errors in the project's words

TEST(ReportError, ALibrarysTextNeverReachesTheUser) {
  const auto reported = [](const std::exception& e) {
    ::testing::internal::CaptureStderr();
    const int code = report_error(e);
    EXPECT_NE(code, 0);
    return ::testing::internal::GetCapturedStderr();
  };
  EXPECT_EQ(reported(InputError("a.yaml", 3, "mass", "must be > 0")),
            "pedgait: a.yaml:3: mass: must be > 0\n");
  EXPECT_EQ(reported(std::bad_alloc()), "pedgait: out of memory\n");
  // the project's option checks throw invalid_argument with their own message
  EXPECT_EQ(reported(std::invalid_argument("--terrain: unknown terrain 'x' (flat or rough)")),
            "pedgait: --terrain: unknown terrain 'x' (flat or rough)\n");
  const std::string at = reported(std::out_of_range("map::at"));
  EXPECT_EQ(at.find("map::at"), std::string::npos) << at;
  EXPECT_EQ(at.rfind("pedgait: internal error", 0), 0u) << at;
  const std::string fs_error =
      reported(fs::filesystem_error("filesystem error: cannot create directories", fs::path("/x/y"),
                                    std::make_error_code(std::errc::permission_denied)));
  EXPECT_EQ(fs_error, "pedgait: /x/y: cannot be accessed (Permission denied)\n");
}

// a gait of this test only: trot, with the command of chosen cycles replaced by one that is not
// finite, which the planner rejects (planner.hpp)
int g_rejected_every = 0;  // every n-th cycle rejected; 1: all
class RejectingTrot final : public GaitPlanner {
 public:
  explicit RejectingTrot(const Robot& robot) : trot_(PlannerConfig{robot, trot_gait()}) {}
  Result update(const PlannerInput& in, PlannerOutput& out) noexcept override {
    PlannerInput given = in;
    if (cycle_++ % g_rejected_every == 0) given.command.v = NAN;
    return trot_.update(given, out);
  }
  void reset() noexcept override {
    trot_.reset();
    cycle_ = 0;
  }
  const Robot& robot() const noexcept override { return trot_.robot(); }
  double cycle_time() const noexcept override { return trot_.cycle_time(); }
  std::string_view gait_name() const noexcept override { return "rejecting-trot"; }

 private:
  Planner trot_;
  long cycle_ = 0;
};
const Registration rejecting_gait("rejecting-test", [](const Robot& robot, const RunOptions&) {
  return std::unique_ptr<GaitPlanner>(std::make_unique<RejectingTrot>(robot));
});

TEST(RejectedCycles, ARunWithEveryCycleRejectedIsAnErrorAndWritesNothing) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  RunRequest rq = request(scenario, dir.path() / "out");
  rq.gait = "rejecting-test";
  g_rejected_every = 1;
  const std::string what = run_error(rq);
  EXPECT_EQ(what, scenario +
                      ": every cycle of the run (20) was rejected: the command was not "
                      "finite; nothing written");
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "log.csv"));
  // every second cycle of 20: 10 rejected, counted in the summary
  g_rejected_every = 2;
  execute_run(rq);
  const nlohmann::json summary = nlohmann::json::parse(read(dir.path() / "out" / "summary.json"));
  EXPECT_EQ(summary["rejected_cycles"], 10);
}

TEST(RejectedCycles, AreCounted) {
  RunLog log;
  log.rows.resize(5);
  log.rows[1].out.result = Result::kNonFiniteCommand;
  log.rows[4].out.result = Result::kNonFiniteCommand;
  EXPECT_EQ(count_rejected_cycles(log), 2);
}

}  // namespace
}  // namespace pedgait::cli

namespace pedgait::cli {
namespace {

// ---- runs streamed to disk (issue 16)

TEST(StreamedRuns, WriteTheSameFilesAsARunHeldInMemoryAndKeepNoRows) {
  const TempDir dir;
  const std::string scenario = dir.write(
      "r.yaml", "name: r\ngait: free\nrandom:\n  seed: 4\n  duration: 30\n");
  RunRequest kept = request(scenario, dir.path() / "kept");
  RunRequest streamed = request(scenario, dir.path() / "streamed");
  streamed.keep_rows = false;
  const RunOutcome a = execute_run(kept);
  const RunOutcome b = execute_run(streamed);
  EXPECT_EQ(a.log.rows.size(), 1000u);
  EXPECT_TRUE(b.log.rows.empty());
  EXPECT_EQ(b.cycles, 1000u);
  EXPECT_EQ(a.cycles, 1000u);
  // log.csv as write_log_csv writes the rows kept; summary.json the same
  std::ostringstream csv;
  write_log_csv(csv, a.log);
  EXPECT_EQ(read(dir.path() / "streamed" / "log.csv"), csv.str());
  EXPECT_EQ(read(dir.path() / "kept" / "log.csv"), csv.str());
  nlohmann::json sa = nlohmann::json::parse(read(dir.path() / "kept" / "summary.json"));
  nlohmann::json sb = nlohmann::json::parse(read(dir.path() / "streamed" / "summary.json"));
  EXPECT_EQ(sa, sb);
  // and the metrics the same as compute_metrics over the rows
  EXPECT_EQ(summary_json(a.log, compute_metrics(a.log))["metrics"], sb["metrics"]);
  // no temporary file is left
  for (const auto& entry : fs::directory_iterator(dir.path() / "streamed")) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

TEST(StreamedRuns, ARunShorterThanOneCycleIsAnInputErrorAndWritesNothing) {
  const TempDir dir;
  const std::string scenario =
      dir.write("tiny.yaml", "name: tiny\ncommands: [[0, 0.1, 0], [0.01, 0.1, 0]]\n");
  RunRequest rq = request(scenario, dir.path() / "out");
  rq.gait = "trot";
  rq.keep_rows = false;
  const std::string what = run_error(rq);
  EXPECT_NE(what.find(scenario), std::string::npos) << what;
  EXPECT_NE(what.find("the run lasts 0.01 s, less than one planner cycle (0.03 s)"),
            std::string::npos)
      << what;
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "log.csv"));
}

TEST(StreamedRuns, ARunWhoseEveryCycleIsRejectedLeavesNoFile) {
  const TempDir dir;
  const std::string scenario = dir.write("a.yaml", std::string("gait: trot\n") + kShortCommands);
  RunRequest rq = request(scenario, dir.path() / "out");
  rq.gait = "rejecting-test";
  rq.figures = true;  // the figures' staged folder too
  rq.keep_rows = false;
  g_rejected_every = 1;
  EXPECT_NE(run_error(rq).find("every cycle of the run (20)"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "log.csv"));
  for (const auto& entry : fs::directory_iterator(dir.path() / "out")) {
    ADD_FAILURE() << "left behind: " << entry.path();
  }
}

}  // namespace
}  // namespace pedgait::cli
