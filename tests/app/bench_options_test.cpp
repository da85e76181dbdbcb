// Tests of bench_options (app/baselines_cli.cpp) with the physics simulation: `bench-gaits --sim
// ode` runs its simulations in parallel and makes the same table whatever the number of threads.
#include "bench_options.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "pedgait/errors.hpp"
#include "temp_file.hpp"

namespace pedgait::cli {
namespace {

std::string table_csv(const BenchRequest& rq, int threads) {
  baselines::BenchOptions o = bench_options(rq);
  o.scenarios.clear();  // the random set only: the paper scenarios are long in the physics
  o.threads = threads;
  std::ostringstream out;
  baselines::write_bench_csv(out, baselines::run_bench(o));
  return out.str();
}

BenchRequest physics_request() {
  BenchRequest rq;
  rq.simulator = "ode";
  rq.count = 2;
  rq.duration = 6;
  rq.gaits = {"trot", "creep"};
  rq.rules = "improved";
  rq.world.terrain = "rough";
  rq.world.seed = 5;
  rq.terrain_seeds = 2;
  return rq;
}

TEST(BenchOptions, PhysicsStudiesGiveTheSameTableOnOneThreadAndOnFour) {
  if (find_simulator("ode") == nullptr || !find_simulator("ode")->missing.empty()) {
    GTEST_SKIP() << "this build has no physics simulation";
  }
  const BenchRequest rq = physics_request();
  const std::string one = table_csv(rq, 1);
  EXPECT_EQ(table_csv(rq, 4), one);
  // 2 gaits, 2 sequences x 2 terrain seeds each: 4 runs of 6 s in each row
  EXPECT_NE(one.find("random,trot,4,"), std::string::npos) << one;
  EXPECT_NE(one.find("random,creep,4,"), std::string::npos) << one;
}

TEST(BenchOptions, TheTerrainSeedsAreDifferentWorlds) {
  if (find_simulator("ode") == nullptr || !find_simulator("ode")->missing.empty()) {
    GTEST_SKIP() << "this build has no physics simulation";
  }
  BenchRequest a = physics_request();
  a.terrain_seeds = 1;
  BenchRequest b = a;
  b.world.seed = 6;
  // (6 s: the robot leaves the flat pad around the start, where every seed is the same)
  // the planner's numbers may match (the feet touch down in the same cycles), the ground's not
  const auto last_two = [](const std::string& csv) {
    std::istringstream in(csv);
    std::string line, fields;
    std::getline(in, line);
    while (std::getline(in, line)) fields += line.substr(line.rfind(',', line.rfind(',') - 1)) + ";";
    return fields;
  };
  EXPECT_NE(last_two(table_csv(a, 2)), last_two(table_csv(b, 2)));
  // flat ground is one world whatever the seeds: one run per sequence
  BenchRequest flat = a;
  flat.world.terrain = "flat";
  flat.terrain_seeds = 3;
  const baselines::BenchOptions o = bench_options(flat);
  EXPECT_EQ(o.terrain_seeds, 1);
  EXPECT_EQ(o.worlds, "flat ground, 10 solver iterations");
}

TEST(BenchOptions, UnknownSimulatorIsNamed) {
  BenchRequest rq;
  rq.simulator = "bullet";
  try {
    (void)bench_options(rq);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--sim: unknown simulator 'bullet'"), std::string::npos)
        << e.what();
  }
}

// the message of the error bench_options throws
std::string options_error(const BenchRequest& rq) {
  try {
    (void)bench_options(rq);
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "bench_options accepted the request";
  return "";
}

const std::string kSource = PEDGAIT_SOURCE_DIR;

// docs/robots.md: `--gait` takes a built-in name or a gait file in bench-gaits too
TEST(BenchOptions, AGaitFileIsARowNamedByItsGait) {
  BenchRequest rq;
  rq.robot = kSource + "/robots/hexapod-walker.yaml";
  rq.count = 1;
  rq.duration = 3;
  rq.gaits = {"free", kSource + "/gaits/hexapod-ripple.yaml"};
  rq.rules = "both";
  baselines::BenchOptions o = bench_options(rq);
  EXPECT_EQ(o.gaits, (std::vector<std::string>{"free", "free (paper)", "ripple", "ripple (paper)"}));
  o.scenarios.clear();
  o.threads = 1;
  std::ostringstream out;
  baselines::write_bench_csv(out, baselines::run_bench(o));
  EXPECT_NE(out.str().find("random,ripple,1,"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("random,ripple (paper),1,"), std::string::npos) << out.str();
}

TEST(BenchOptions, AGaitFilesErrorsNameTheFile) {
  const TempDir dir;
  BenchRequest rq;
  rq.robot = kSource + "/robots/hexapod-walker.yaml";
  const std::string missing = (dir.path() / "none.yaml").string();
  rq.gaits = {"free", missing};
  std::string what = options_error(rq);
  EXPECT_EQ(what.rfind(missing + ": file: cannot be opened", 0), 0u) << what;
  // a leg the robot does not have: on its line
  const std::string bad = dir.write("bad.yaml", "name: odd\ngroups: [[L1, R9], [R1, L2]]\nlimiter: while-returning\n");
  rq.gaits = {bad};
  what = options_error(rq);
  EXPECT_EQ(what.rfind(bad + ":2: ", 0), 0u) << what;
  // a file whose gait takes the name of a built-in gait: the rows could not be told apart
  const std::string named = dir.write(
      "mine.yaml", "name: tripod\ngroups: [[L1, R2, L3], [R1, L2, R3]]\nlimiter: while-returning\n");
  rq.gaits = {"free", named};
  what = options_error(rq);
  EXPECT_NE(what.find("--gaits: " + named + ": its gait's name 'tripod'"), std::string::npos)
      << what;
  // a gait given twice: two rows of one name (the table ran it twice)
  rq.gaits = {"free", "wave", "free"};
  what = options_error(rq);
  EXPECT_EQ(what, "--gaits: 'free' is given twice (each gait is one row of the table)") << what;
  // an unknown name still lists the known ones
  rq.gaits = {"gallop"};
  what = options_error(rq);
  EXPECT_EQ(what.rfind("--gaits: unknown gait 'gallop' (known: tripod, wave, free", 0), 0u) << what;
}

// Chariot III without wheels has no statically stable gait of two groups or one leg at a time:
// the error named no gait (it came from a worker thread) and the output folder was made
TEST(BenchOptions, AGaitThatDoesNotFitTheRobotIsNamedBeforeTheRuns) {
  const TempDir dir;
  std::ifstream in(kSource + "/robots/chariot3-leg-list.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string wheels = "wheels: {diameter: 0.6, tread: 0.58}";
  ASSERT_NE(text.find(wheels), std::string::npos);
  text.replace(text.find(wheels), wheels.size(), "wheels: none");
  BenchRequest rq;
  rq.robot = dir.write("walker.yaml", text);
  rq.count = 1;
  rq.duration = 1;
  rq.gaits = {"trot"};
  std::string what = options_error(rq);
  EXPECT_EQ(what.rfind("--gaits trot: gait.groups.", 0), 0u) << what;
  // the default list: its first gait that does not fit
  rq.gaits.clear();
  what = options_error(rq);
  EXPECT_EQ(what.rfind("--gaits creep: gait.groups.", 0), 0u) << what;
  EXPECT_TRUE(what.ends_with("(a gait of the default list; choose others with --gaits)")) << what;
  // nothing written
  const std::filesystem::path out = dir.path() / "b";
  CLI::App app;
  app.require_subcommand(1);
  add_all_commands(app);
  EXPECT_THROW(app.parse("bench-gaits --count 1 --duration 1 --gaits trot --robot " + rq.robot +
                             " --out " + out.string(),
                         false),
               CLI::ParseError);
  EXPECT_FALSE(std::filesystem::exists(out));
}

// as `run` refuses a scenario shorter than one planner cycle
TEST(BenchOptions, RandomSequencesShorterThanOneCycleAreRefused) {
  BenchRequest rq;
  rq.count = 2;
  rq.duration = 0.001;
  rq.gaits = {"free"};
  const std::string what = options_error(rq);
  EXPECT_EQ(what.rfind("--duration: the random sequences last 0.001 s, less than one planner "
                       "cycle of Chariot III (0.03 s)",
                       0),
            0u)
      << what;
  // no random sequence: the duration is not used
  rq.count = 0;
  EXPECT_NO_THROW((void)bench_options(rq));
  // the seeds must not wrap around past 2^64 - 1 (the table said "seeds 18446744073709551615 to 1")
  rq.duration = 10;
  rq.count = 3;
  rq.seed = 18446744073709551613u;  // the last three seeds
  EXPECT_NO_THROW((void)bench_options(rq));
  rq.seed = 18446744073709551614u;
  EXPECT_EQ(options_error(rq).rfind("--seed: 18446744073709551614 leaves no room for 3", 0), 0u)
      << options_error(rq);
  // the terrain seeds of rough ground likewise; flat ground is one world, whatever its seed
  rq.seed = 1;
  rq.world.seed = 18446744073709551614u;
  rq.terrain_seeds = 3;
  rq.world.terrain = "flat";
  EXPECT_NO_THROW((void)bench_options(rq));
  rq.world.terrain = "rough";
  EXPECT_EQ(options_error(rq).rfind("--terrain-seed: 18446744073709551614 leaves no room for 3", 0),
            0u)
      << options_error(rq);
  rq.terrain_seeds = 2;  // the last two
  EXPECT_NO_THROW((void)bench_options(rq));
}

TEST(BenchGaitsCommand, BadInputWritesNothing) {
  const TempDir dir;
  for (const char* args : {"--count 2 --duration 0.001 --gaits free",
                           "--gaits free,no-such-gait", "--gaits free,none/x.yaml"}) {
    const std::filesystem::path out = dir.path() / "b";
    CLI::App app;
    app.require_subcommand(1);
    add_all_commands(app);
    try {
      app.parse(std::string("bench-gaits ") + args + " --out " + out.string(), false);
      ADD_FAILURE() << args << ": no error";
    } catch (const CLI::ParseError& e) {
      EXPECT_EQ(e.get_exit_code(), 2) << args;
    }
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

}  // namespace
}  // namespace pedgait::cli
