// Tests of src/sim/scenario.cpp: command_at, the CSV and YAML readers, the writer and the shipped
// scenario files.
#include "pedgait/sim/scenario.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "pedgait/errors.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/robot_yaml.hpp"
#include "temp_file.hpp"

namespace pedgait {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarioDir = fs::path(PEDGAIT_SOURCE_DIR) / "scenarios";

Scenario table_of(std::vector<CommandBreakpoint> rows) {
  Scenario s;
  s.table = std::move(rows);
  s.duration = s.table.empty() ? 0 : s.table.back().t;
  return s;
}

Scenario parse_csv(const std::string& text, const std::string& name = "dir/table.csv") {
  std::istringstream in(text);
  return parse_command_table(in, name);
}

void expect_same_table(const Scenario& a, const Scenario& b) {
  ASSERT_EQ(a.table.size(), b.table.size());
  for (std::size_t i = 0; i < a.table.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    EXPECT_EQ(a.table[i].t, b.table[i].t);
    EXPECT_EQ(a.table[i].v, b.table[i].v);
    EXPECT_EQ(a.table[i].w, b.table[i].w);
    EXPECT_EQ(std::signbit(a.table[i].v), std::signbit(b.table[i].v));
    EXPECT_EQ(std::signbit(a.table[i].w), std::signbit(b.table[i].w));
  }
}

// ---- command_at

// rows: (2: 1, 0), ramp to (4: 3, 1), step to (4: -1, 0), ramp to (8: 1, 2)
const Scenario kRampStep = table_of({{2, 1, 0}, {4, 3, 1}, {4, -1, 0}, {8, 1, 2}});

TEST(CommandAt, BeforeTheFirstRowTheFirstRowHolds) {
  EXPECT_EQ(command_at(kRampStep, 0), (Twist{1, 0}));
  EXPECT_EQ(command_at(kRampStep, -5), (Twist{1, 0}));
  EXPECT_EQ(command_at(kRampStep, 2), (Twist{1, 0}));
}

TEST(CommandAt, LinearBetweenRows) {
  // midpoint of (2: 1, 0) -> (4: 3, 1)
  EXPECT_EQ(command_at(kRampStep, 3), (Twist{2, 0.5}));
  // a quarter of the way from (2: 1, 0): 1 + 0.25 * 2, 0 + 0.25 * 1
  EXPECT_EQ(command_at(kRampStep, 2.5), (Twist{1.5, 0.25}));
  // midpoint of (4: -1, 0) -> (8: 1, 2)
  EXPECT_EQ(command_at(kRampStep, 6), (Twist{0, 1}));
}

TEST(CommandAt, AStepTakesTheLaterRowAtItsTime) {
  EXPECT_EQ(command_at(kRampStep, 4), (Twist{-1, 0}));
  // just before the step the ramp is almost at (3, 1)
  const Twist before = command_at(kRampStep, 4 - 1e-9);
  EXPECT_NEAR(before.v, 3, 1e-8);
  EXPECT_NEAR(before.w, 1, 1e-8);
}

TEST(CommandAt, ThreeRowsAtOneTimeTheLastHolds) {
  const Scenario s = table_of({{0, 1, 1}, {1, 2, 2}, {1, 3, 3}, {1, 4, 4}, {2, 4, 4}});
  EXPECT_EQ(command_at(s, 1), (Twist{4, 4}));
  EXPECT_EQ(command_at(s, 0.5), (Twist{1.5, 1.5}));
}

TEST(CommandAt, AfterTheLastRowItHolds) {
  EXPECT_EQ(command_at(kRampStep, 8), (Twist{1, 2}));
  EXPECT_EQ(command_at(kRampStep, 100), (Twist{1, 2}));
}

TEST(CommandAt, OneRowHoldsEverywhere) {
  const Scenario s = table_of({{3, 0.25, -0.5}});
  for (double t : {-1.0, 0.0, 3.0, 10.0}) EXPECT_EQ(command_at(s, t), (Twist{0.25, -0.5}));
}

TEST(CommandAt, RowsAtTheEndsOfTheDoublesInterpolateFinitely) {
  // issue 9: rows 0,1e308,-1e308 and 2,-1e308,1e308: b - a overflows to -inf, a + f (b - a)
  // was infinite and every cycle was rejected. Halfway the command is 0; a quarter of the way
  // it is 1e308 * 0.75 - 1e308 * 0.25 = 5e307.
  const Scenario s = table_of({{0, 1e308, -1e308}, {2, -1e308, 1e308}});
  EXPECT_EQ(command_at(s, 1), (Twist{0, 0}));
  const Twist quarter = command_at(s, 0.5);
  EXPECT_DOUBLE_EQ(quarter.v, 5e307);
  EXPECT_DOUBLE_EQ(quarter.w, -5e307);
  for (double t = 0; t <= 2; t += 0.03) {
    const Twist c = command_at(s, t);
    EXPECT_TRUE(std::isfinite(c.v) && std::isfinite(c.w)) << "t = " << t;
    EXPECT_LE(std::abs(c.v), 1e308) << "t = " << t;
  }
  // the largest doubles of opposite signs
  const double big = std::numeric_limits<double>::max();
  const Scenario extreme = table_of({{0, big, -big}, {1, -big, big}});
  EXPECT_TRUE(std::isfinite(command_at(extreme, 0.3).v));
}

TEST(CommandAt, EmptyTableIsRest) {
  EXPECT_EQ(command_at(Scenario{}, 1), (Twist{0, 0}));
}

// ---- CSV command table

TEST(ParseCommandTable, ReadsRowsCommentsBlankLinesAndSpaces) {
  const Scenario s = parse_csv(
      "# a comment before the header\n"
      "\n"
      " t , v ,w \r\n"
      "0,0.5,0\n"
      "  # an indented comment\n"
      "10 , +0.5 , -1e-1\r\n"
      "\n"
      "10,0,-0.5\n"
      "15.5,0,-0.5\n",
      "some/dir/my-table.csv");
  EXPECT_EQ(s.name, "my-table");
  EXPECT_EQ(s.duration, 15.5);
  EXPECT_FALSE(s.gait);
  EXPECT_FALSE(s.robot_file);
  expect_same_table(s, table_of({{0, 0.5, 0}, {10, 0.5, -0.1}, {10, 0, -0.5}, {15.5, 0, -0.5}}));
}

TEST(ParseCommandTable, AByteOrderMarkBeforeTheHeaderIsNotContent) {
  // a table saved by a spreadsheet starts with the UTF-8 byte-order mark EF BB BF
  const Scenario s = parse_csv("\xEF\xBB\xBFt,v,w\n0,0.2,0\n5,0.2,0.1\n", "bom.csv");
  EXPECT_EQ(s.duration, 5);
  expect_same_table(s, table_of({{0, 0.2, 0}, {5, 0.2, 0.1}}));
  // only before the first line: elsewhere it is a field's text
  EXPECT_THROW(parse_csv("t,v,w\n\xEF\xBB\xBF" "0,0.2,0\n5,0.2,0\n", "bom2.csv"), InputError);
}

struct BadInput {
  const char* text;
  int line;
  const char* field;
  const char* message;  // a part of the message
};

void expect_input_error(const std::function<void()>& parse, const std::string& file,
                        const BadInput& c) {
  SCOPED_TRACE(c.text);
  try {
    parse();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), c.line);
    EXPECT_EQ(e.field(), c.field);
    const std::string what = e.what();
    // no line known (0): none written
    const std::string prefix =
        file + (c.line > 0 ? ":" + std::to_string(c.line) : "") + ": " + c.field + ": ";
    EXPECT_EQ(what.substr(0, prefix.size()), prefix) << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << what;
  }
}

TEST(ParseCommandTable, ErrorsNameFileLineAndField) {
  const BadInput cases[] = {
      {"", 1, "header", "missing header"},
      {"# only a comment\n", 1, "header", "missing header"},
      {"t,v\n0,0\n", 1, "header", "not a command table: expected the header 't,v,w'"},
      {"# c\n\nt,v,x\n0,0,0\n", 3, "header", "expected the header 't,v,w'"},
      {"v,t,w\n", 1, "header", "not a command table"},
      {"0,0.5,0\n", 1, "header", "expected the header 't,v,w'"},
      {"t,v,w\n", 1, "t", "no command rows"},
      // lines ended by a carriage return alone (read as one line); CRLF is read
      {"t,v,w\r0,0.3,0\r3,0.3,0\r", 1, "header", "a line ends in a carriage return alone"},
      {"t,v,w\r\n0,0.3,0\r3,0.3,0\r\n", 2, "row", "a line ends in a carriage return alone"},
      {"t,v,w\n# c\n", 2, "t", "no command rows"},
      {"t,v,w\n0,0.5,0\n1,abc,0\n", 3, "v", "not a number 'abc'"},
      {"t,v,w\nx,0.5,0\n", 2, "t", "not a number 'x'"},
      {"t,v,w\n0,0.5,0w\n", 2, "w", "not a number '0w'"},
      {"t,v,w\n0,1 2,0\n", 2, "v", "not a number '1 2'"},
      {"t,v,w\n0,0.5,\n", 2, "w", "missing value"},
      {"t,v,w\n0,,0\n", 2, "v", "missing value"},
      {"t,v,w\n0,0.5\n", 2, "w", "expected 3 fields"},
      {"t,v,w\n0\n", 2, "v", "expected 3 fields"},
      {"t,v,w\n0,0.5,0,1\n", 2, "w", "found 4"},
      {"t,v,w\n0,0.5,nan\n", 2, "w", "not finite 'nan'"},
      {"t,v,w\n0,inf,0\n", 2, "v", "not finite 'inf'"},
      {"t,v,w\n0,0.5,0\n1e999,0,0\n", 3, "t", "out of range"},
      {"t,v,w\n-1,0,0\n1,0,0\n", 2, "t", "negative time"},
      {"t,v,w\n1,0,0\n\n# back in time\n0.5,0,0\n", 5, "t", "before the previous row"},
      {"t,v,w\n0,0.5,0\n", 2, "t", "must be > 0"},
      // issue 11: a row at 1e7 s asked for 3e8 cycles; a day is the longest run
      {"t,v,w\n0,0.5,0\n1e7,0,0\n", 3, "t", "beyond the longest run, 86400 s"},
      {"t,v,w\n0,0.5,0\n86400.001,0,0\n", 3, "t", "beyond the longest run"},
  };
  for (const BadInput& c : cases) {
    expect_input_error([&] { parse_csv(c.text, "dir/bad.csv"); }, "dir/bad.csv", c);
  }
}

TEST(ParseCommandTable, MessageReadsFileLineFieldWhat) {
  try {
    parse_csv("t,v,w\n0,0,0\n\n1,0,0\n2,0,0\n# x\n3,abc,0\n", "scenarios/x.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "scenarios/x.csv:7: v: not a number 'abc'");
  }
}

// ---- writing

TEST(WriteCommandTable, WritesHeaderAndShortestNumbers) {
  std::ostringstream out;
  write_command_table(out, table_of({{0, 0.5, 0}, {10, 0.1, -0.3}, {12.25, -2, 1e-7}}));
  EXPECT_EQ(out.str(), "t,v,w\n0,0.5,0\n10,0.1,-0.3\n12.25,-2,1e-07\n");
}

TEST(WriteCommandTable, ParseOfWriteReproducesTheTable) {
  const Scenario s = table_of({{0, 1.0 / 3.0, -0.0},
                               {0, 2.0 / 3.0, std::nextafter(0.1, 1.0)},
                               {1e-300, -12345.678901234567, 5e-324},
                               {0.1 + 0.2, 1.7976931348623157e308, -2.2250738585072014e-308},
                               {86400, 0, 0}});
  std::ostringstream out;
  write_command_table(out, s);
  const Scenario back = parse_csv(out.str(), "back.csv");
  expect_same_table(back, s);
  EXPECT_EQ(back.duration, 86400);
}

// ---- YAML scenario

TEST(ParseScenarioYaml, ReadsTriplesMapsAndOptionalKeys) {
  const Scenario s = parse_scenario_yaml(
      "name: demo\n"
      "gait: trot\n"
      "robot: ../robots/chariot3.yaml\n"
      "duration: 12.5\n"
      "commands:\n"
      "  - [0, 0.5, 0]\n"
      "  - {t: 10, v: 0.5, w: 0}\n"
      "  - {w: -0.5, t: 10, v: 0}\n"
      "  - [11, -0.25, +1e-1]\n",
      "dir/demo-file.yaml");
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.gait, "trot");
  EXPECT_EQ(s.robot_file, "../robots/chariot3.yaml");
  EXPECT_EQ(s.duration, 12.5);
  expect_same_table(s, table_of({{0, 0.5, 0}, {10, 0.5, 0}, {10, 0, -0.5}, {11, -0.25, 0.1}}));
}

TEST(ParseScenarioYaml, DefaultsAreTheFileStemAndTheLastBreakpoint) {
  const Scenario s = parse_scenario_yaml("commands: [[0, 0, 0], [7, 0.2, 0]]\n", "a/b/ramp.yaml");
  EXPECT_EQ(s.name, "ramp");
  EXPECT_EQ(s.duration, 7);
  EXPECT_FALSE(s.gait);
  EXPECT_FALSE(s.robot_file);
  EXPECT_EQ(command_at(s, 3.5), (Twist{0.1, 0}));
}

TEST(ParseScenarioYaml, DurationMayOutlastTheTable) {
  const Scenario s = parse_scenario_yaml("duration: 20\ncommands: [[0, 0.3, 0]]\n", "hold.yaml");
  EXPECT_EQ(s.duration, 20);
  EXPECT_EQ(command_at(s, 19), (Twist{0.3, 0}));
}

TEST(ParseScenarioYaml, RandomGeneratesTheTable) {
  RandomCommandOptions o;
  o.seed = 3;
  o.duration = 20;
  o.max_speed = 0.5;
  const Scenario expected = random_scenario(o);

  const Scenario s =
      parse_scenario_yaml("random: {seed: 3, duration: 20, max_speed: 0.5}\n", "dir/rand.yaml");
  EXPECT_EQ(s.name, "random-3");
  EXPECT_EQ(s.duration, 20);
  expect_same_table(s, expected);

  // the scenario's duration is the generator's when random.duration is absent; a name overrides
  const Scenario named = parse_scenario_yaml(
      "name: mine\nduration: 20\nrandom: {seed: 3, max_speed: 0.5}\n", "dir/rand.yaml");
  EXPECT_EQ(named.name, "mine");
  expect_same_table(named, expected);
}

TEST(ParseScenarioYaml, ErrorsNameFileLineAndField) {
  const BadInput cases[] = {
      {"commands:\n  - [0, 0.5, 0]\n  - [1, abc, 0]\n", 3, "commands[1].v", "not a number 'abc'"},
      {"commands:\n  - [0, 0.5, 0]\n  - {t: 1, v: 0, w: .inf}\n", 3, "commands[1].w",
       "not finite '.inf'"},
      {"commands:\n  - [0, .nan, 0]\n", 2, "commands[0].v", "not finite"},
      {"commands:\n  - [0, [1], 0]\n", 2, "commands[0].v", "expected a number"},
      {"name: x\nspeed: 3\ncommands: [[0, 1, 0]]\n", 2, "speed", "unknown key"},
      {"duration: 3\ncommands: [[0, 1, 0]]\nduration: 4\n", 3, "duration", "duplicate key"},
      {"commands:\n  - {t: 0, v: 1, w: 0, v: 2}\n", 2, "commands[0].v", "duplicate key"},
      {"commands:\n  - [1, 0, 0]\n\n  - {t: 2, v: 1, x: 0}\n", 4, "commands[1].x", "unknown key"},
      {"commands:\n  - [1, 0, 0]\n  - {t: 2, v: 1}\n", 3, "commands[1].w", "missing"},
      {"commands:\n  - [1, 0, 0]\n  - [2, 1]\n", 3, "commands[1]", "expected [t, v, w]"},
      {"commands:\n  - [1, 0, 0]\n  - 2\n", 3, "commands[1]", "expected [t, v, w]"},
      {"commands:\n  - [1, 0, 0]\n  - [2, 0, 0]\n  - [1.5, 0, 0]\n", 4, "commands[2].t",
       "before the previous row"},
      {"commands:\n  - {t: 3, v: 0, w: 0}\n  - {v: 0, w: 0,\n     t: 2}\n", 4, "commands[1].t",
       "before the previous row"},
      {"commands:\n  - [-1, 0, 0]\n", 2, "commands[0].t", "negative time"},
      {"commands: []\n", 1, "commands", "no command rows"},
      {"commands: 3\n", 1, "commands", "expected a list"},
      {"name: x\n", 1, "commands", "missing"},
      {"commands: [[0, 1, 0]]\ntable: t.csv\n", 2, "table", "only one of"},
      {"commands: [[0, 1, 0]]\nrandom: {seed: 1}\n", 2, "random", "only one of"},
      {"duration: 0\ncommands: [[0, 1, 0]]\n", 1, "duration", "must be > 0"},
      {"commands: [[0, 1, 0]]\nduration: -1\n", 2, "duration", "must be > 0"},
      {"commands: [[0, 1, 0]]\nduration: ten\n", 2, "duration", "not a number 'ten'"},
      {"commands: [[0, 1, 0]]\nduration: .inf\n", 2, "duration", "not finite"},
      {"commands: [[0, 1, 0], [0, 2, 0]]\n", 1, "duration", "must be > 0"},
      {"name: [a]\ncommands: [[0, 1, 0], [1, 1, 0]]\n", 1, "name", "expected a string"},
      {"gait: {a: 1}\ncommands: [[0, 1, 0], [1, 1, 0]]\n", 1, "gait", "expected a string"},
      {"commands: [[0, 1, 0], [1, 1, 0]]\nrobot: ''\n", 2, "robot", "empty"},
      {"random: {seed: 1, speed: 2}\n", 1, "random.speed", "unknown key"},
      {"random:\n  seed: -1\n", 2, "random.seed", "non-negative integer '-1'"},
      {"random:\n  seed: 1.5\n", 2, "random.seed", "non-negative integer"},
      {"random:\n  max_speed: -0.1\n", 2, "random.max_speed", "must be >= 0"},
      {"random:\n  duration: 0\n", 2, "random.duration", "must be > 0"},
      {"random:\n  min_segment: 3\n  max_segment: 2\n", 3, "random.max_segment",
       "must be >= random.min_segment"},
      {"random: 5\n", 1, "random", "expected a map"},
      {"- 1\n- 2\n", 1, "yaml", "expected a map"},
      // issue 11: keys of any node type, a second document, the bounds of a run
      {"{a: 1}: 2\ncommands: [[0, 1, 0], [1, 1, 0]]\n", 1, "scenario",
       "a key must be a plain name"},
      {"commands: [[0, 1, 0], [1, 1, 0]]\n[x]: 1\n", 2, "scenario", "a key must be a plain name"},
      {"random:\n  ? [seed]\n  : 1\n", 2, "random", "a key must be a plain name"},
      {"commands: [[0, 1, 0], [1, 1, 0]]\n---\ncommands: [[0, 2, 0], [1, 2, 0]]\n", 2, "yaml",
       "a second YAML document"},
      {"duration: 1e9\ncommands: [[0, 1, 0]]\n", 1, "duration", "at most 86400 s"},
      {"commands:\n  - [0, 1, 0]\n  - [1e7, 1, 0]\n", 3, "commands[1].t", "beyond the longest run"},
      {"random: {duration: 1e6}\n", 1, "random.duration", "at most 86400 s"},
      {"duration: 1e6\nrandom: {seed: 2}\n", 1, "duration", "at most 86400 s"},
      {"random:\n  duration: 10\n  min_segment: 1e-9\n  max_segment: 1\n", 3, "random.min_segment",
       "too short for the duration"},
      {"random:\n  max_speed: 1e308\n", 2, "random.max_speed", "must be <= 1000"},
      {"random:\n  seed: 4\n  max_yaw_rate: 1001\n", 3, "random.max_yaw_rate", "must be <= 1000"},
      // a raw byte 0xFF (the YAML escape \xff in quotes would be the valid character U+00FF)
      {"name: a\xff"
       "b\ncommands: [[0, 1, 0], [1, 1, 0]]\n",
       1, "name", "not valid UTF-8"},
      {"name: \"two\\nlines\"\ncommands: [[0, 1, 0], [1, 1, 0]]\n", 1, "name", "control character"},
      {"commands: [[0, 1, 0]\nname: x\n", 2, "yaml", ""},
      // an empty value is named on the line of its key (yaml-cpp marks it on the next line)
      {"commands:\nname: x\n", 1, "commands", "expected a list"},
      {"random:\n\nname: x\n", 1, "random", "expected a map"},
      // an empty file has no line of its own: the first
      {"", 1, "yaml", "expected a map"},
      {"# nothing\n", 1, "yaml", "expected a map"},
  };
  for (const BadInput& c : cases) {
    expect_input_error([&] { parse_scenario_yaml(c.text, "dir/bad.yaml"); }, "dir/bad.yaml", c);
  }
}

TEST(ParseScenarioYaml, TableIsReadRelativeToTheYamlFile) {
  const TempDir dir;
  dir.write("sub/tables/steps.csv", "t,v,w\n0,0.2,0\n5,0.2,0\n5,0,1\n6,0,1\n");
  const std::string yaml = dir.write("sub/s.yaml", "name: from-table\ntable: tables/steps.csv\n");
  const Scenario s = load_scenario(yaml);
  EXPECT_EQ(s.name, "from-table");
  EXPECT_EQ(s.duration, 6);
  expect_same_table(s, table_of({{0, 0.2, 0}, {5, 0.2, 0}, {5, 0, 1}, {6, 0, 1}}));
}

// as with `commands` (DurationMayOutlastTheTable): a table of one row at t = 0 held for the
// YAML's duration was refused, "the last row's time is the run's duration and must be > 0"
TEST(ParseScenarioYaml, DurationMayOutlastATableFile) {
  const TempDir dir;
  const std::string csv = dir.write("hold.csv", "t,v,w\n0,0.3,0\n");
  const Scenario s = load_scenario(dir.write("s.yaml", "duration: 20\ntable: hold.csv\n"));
  EXPECT_EQ(s.duration, 20);
  EXPECT_EQ(s.duration_source.line, 1);
  EXPECT_EQ(s.duration_source.field, "duration");
  EXPECT_EQ(command_at(s, 19), (Twist{0.3, 0}));
  // without a duration the table's last row still sets it, and must be > 0
  expect_input_error([&] { load_scenario(dir.write("n.yaml", "table: hold.csv\n")); }, csv,
                     {"", 2, "t", "must be > 0"});
}

TEST(ParseScenarioYaml, TableErrorsNameTheTableFile) {
  const TempDir dir;
  const std::string csv = dir.write("t.csv", "t,v,w\n0,0.2,0\n1,0.2,oops\n");
  const std::string yaml = dir.write("s.yaml", "# header\ntable: t.csv\n");
  expect_input_error([&] { load_scenario(yaml); }, csv, {"", 3, "w", "not a number 'oops'"});
  const std::string missing = dir.write("m.yaml", "# header\n\ntable: nowhere.csv\n");
  expect_input_error([&] { load_scenario(missing); }, missing, {"", 3, "table", "cannot open"});
}

// ---- where values were written, the length of a run, the scenario's robot file

TEST(ScenarioSources, DurationComesFromTheKeyTheLastRowOrTheTable) {
  const Scenario given =
      parse_scenario_yaml("name: a\nduration: 30\ncommands: [[0, 1, 0]]\n", "d/a.yaml");
  EXPECT_EQ(given.duration_source.line, 2);
  EXPECT_EQ(given.duration_source.field, "duration");
  const Scenario rows =
      parse_scenario_yaml("commands:\n  - [0, 1, 0]\n\n  - [5, 1, 0]\n", "d/b.yaml");
  EXPECT_EQ(rows.duration_source.line, 4);
  EXPECT_EQ(rows.duration_source.field, "commands[1].t");
  const Scenario csv = parse_csv("t,v,w\n0,1,0\n# c\n7,1,0\n", "d/c.csv");
  EXPECT_EQ(csv.duration_source.file, "d/c.csv");
  EXPECT_EQ(csv.duration_source.line, 4);
  EXPECT_EQ(csv.duration_source.field, "t");
}

TEST(RunCycles, CountsTheCyclesAndRefusesTooManyNamingTheDuration) {
  const Scenario s =
      parse_scenario_yaml("name: a\nduration: 30\ncommands: [[0, 1, 0]]\n", "d/a.yaml");
  EXPECT_EQ(run_cycles(s, 0.03), 1000);
  // 30 s at 1e-4 s is 300000 cycles, within the bound of 1e6; at 1e-5 s 3e6 are too many
  EXPECT_EQ(run_cycles(s, 1e-4), 300000);
  try {
    run_cycles(s, 1e-5);
    FAIL() << "accepted 3e6 cycles";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "d/a.yaml");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "duration");
  }
  // a day at 30 ms is 2.88e6 cycles
  const Scenario day = parse_csv("t,v,w\n0,1,0\n86400,1,0\n", "d/day.csv");
  EXPECT_THROW(run_cycles(day, 0.03), InputError);
}

TEST(ScenarioRobotPath, IsRelativeToTheScenarioFile) {
  const Scenario s = parse_scenario_yaml(
      "robot: ../robots/mine.yaml\ngait: pace\ncommands: [[0, 1, 0], [1, 1, 0]]\n",
      "dir/scen/a.yaml");
  EXPECT_EQ(scenario_robot_path(s), "dir/scen/../robots/mine.yaml");
  EXPECT_EQ(s.robot_source.line, 1);
  EXPECT_EQ(s.gait_source.line, 2);
  EXPECT_EQ(*s.gait, "pace");
  const Scenario absolute =
      parse_scenario_yaml("robot: /r/x.yaml\ncommands: [[0, 1, 0], [1, 1, 0]]\n", "d/a.yaml");
  EXPECT_EQ(scenario_robot_path(absolute), "/r/x.yaml");
  const Scenario none = parse_scenario_yaml("commands: [[0, 1, 0], [1, 1, 0]]\n", "d/a.yaml");
  EXPECT_EQ(scenario_robot_path(none), "");
}

// ---- load_scenario

TEST(LoadScenario, ChoosesTheReaderByExtension) {
  const TempDir dir;
  const std::string yaml_text = "commands: [[0, 0.1, 0], [2, 0.1, 0]]\n";
  for (const char* name : {"a.yaml", "b.yml", "c.YAML"}) {
    const Scenario s = load_scenario(dir.write(name, yaml_text));
    EXPECT_EQ(s.duration, 2) << name;
    EXPECT_EQ(s.name, fs::path(name).stem().string());
  }
  for (const char* name : {"d.csv", "e.txt", "f"}) {
    const Scenario s = load_scenario(dir.write(name, "t,v,w\n0,0.1,0\n3,0.1,0\n"));
    EXPECT_EQ(s.duration, 3) << name;
  }
}

TEST(LoadScenario, MissingFileIsAnInputError) {
  const std::string path = (fs::temp_directory_path() / "pedgait-no-such-file.yaml").string();
  expect_input_error([&] { load_scenario(path); }, path, {"", 0, "file", "cannot be opened"});
  const std::string csv = (fs::temp_directory_path() / "pedgait-no-such-file.csv").string();
  expect_input_error([&] { load_scenario(csv); }, csv, {"", 0, "file", "cannot be opened"});
}

TEST(LoadScenario, AFolderIsNamedAsOneWithoutALine) {
  const TempDir dir;
  const std::string folder = fs::path(dir.write("scenarios/a.yaml", "")).parent_path().string();
  expect_input_error([&] { load_scenario(folder); }, folder,
                     {"", 0, "file", "is a folder, not a scenario file"});
  // a folder named like a YAML file, and a folder as a scenario's table
  const std::string yaml = fs::path(dir.write("b.yaml/x", "")).parent_path().string();
  expect_input_error([&] { load_scenario(yaml); }, yaml, {"", 0, "file", "is a folder"});
  const std::string scenario = dir.write("c.yaml", "# c\ntable: scenarios\n");
  expect_input_error([&] { load_scenario(scenario); }, scenario,
                     {"", 2, "table", "is a folder, not a CSV command table"});
}

// A named pipe as a scenario, a scenario's table, a gait or a robot file is refused at once (the
// opening waited for a writer forever: the run hung)
TEST(LoadScenario, ANamedPipeIsRefusedNotWaitedFor) {
  const TempDir dir;
  const std::string fifo = (dir.path() / "pipe.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_input_error([&] { load_scenario(fifo); }, fifo,
                     {"", 0, "file", "is a pipe or a socket, not a YAML scenario"});
  const std::string csv = (dir.path() / "pipe.csv").string();
  ASSERT_EQ(::mkfifo(csv.c_str(), 0600), 0);
  expect_input_error([&] { load_scenario(csv); }, csv, {"", 0, "file", "is a pipe or a socket"});
  const std::string scenario = dir.write("c.yaml", "# c\ntable: pipe.csv\n");
  expect_input_error([&] { load_scenario(scenario); }, scenario,
                     {"", 2, "table", "is a pipe or a socket, not a CSV command table"});
  EXPECT_THROW(load_robot_yaml(fifo), InputError);
  EXPECT_THROW(load_gait_yaml(fifo, chariot3()), InputError);
}

TEST(LoadScenario, YamlErrorsNameThePath) {
  const TempDir dir;
  const std::string path = dir.write("bad.yaml", "# header\ncommands:\n  - [0, x, 0]\n");
  expect_input_error([&] { load_scenario(path); }, path, {"", 3, "commands[0].v", "'x'"});
}

// ---- the shipped scenario files

Scenario shipped(const char* name) {
  return load_scenario((kScenarioDir / name).string());
}

void expect_command(const Scenario& s, double t, Twist expected) {
  const Twist c = command_at(s, t);
  EXPECT_NEAR(c.v, expected.v, 1e-12) << s.name << " at t = " << t;
  EXPECT_NEAR(c.w, expected.w, 1e-12) << s.name << " at t = " << t;
}

void expect_paper_fig12(const Scenario& s) {
  EXPECT_EQ(s.duration, 40);
  expect_command(s, 0, {0.5, 0});
  expect_command(s, 9.99, {0.5, 0});
  // spin in place to the right from exactly t = 10
  expect_command(s, 10, {0, -0.5});
  expect_command(s, 12, {0, -0.5});
  expect_command(s, 15, {0.5, 0});
  expect_command(s, 17.5, {0.5, 0});
  // curve to the left, then straight
  expect_command(s, 20, {0.5, 0.3});
  expect_command(s, 22, {0.5, 0.3});
  expect_command(s, 27, {0.5, 0});
  // curve to the right with v lowered linearly: at 32.5 s halfway from 0.5 to 0.1
  expect_command(s, 30, {0.5, -0.3});
  expect_command(s, 32.5, {0.3, -0.3});
  expect_command(s, 34, {0.18, -0.3});
  expect_command(s, 35, {0.1, 0});
  expect_command(s, 38, {0.1, 0});
  expect_command(s, 40, {0.1, 0});
}

TEST(ShippedScenarios, PaperFig12Yaml) {
  const Scenario s = shipped("paper-fig12.yaml");
  EXPECT_EQ(s.name, "paper-fig12");
  expect_paper_fig12(s);
}

TEST(ShippedScenarios, PaperFig12CsvIsTheSameTable) {
  const Scenario csv = shipped("paper-fig12.csv");
  EXPECT_EQ(csv.name, "paper-fig12");
  expect_paper_fig12(csv);
  expect_same_table(csv, shipped("paper-fig12.yaml"));
}

TEST(ShippedScenarios, PaperFig11) {
  const Scenario s = shipped("paper-fig11.yaml");
  EXPECT_EQ(s.duration, 45);
  // slow rise 0 -> 0.2 over 0-12 s, constant to 20 s, rise to 0.6 by 40 s, hold to 45 s
  expect_command(s, 0, {0, 0});
  expect_command(s, 6, {0.1, 0});
  expect_command(s, 12, {0.2, 0});
  expect_command(s, 16, {0.2, 0});
  expect_command(s, 30, {0.4, 0});
  expect_command(s, 40, {0.6, 0});
  expect_command(s, 45, {0.6, 0});
  for (const CommandBreakpoint& b : s.table) EXPECT_EQ(b.w, 0);
}

TEST(ShippedScenarios, RandomExample) {
  const Scenario s = shipped("random-example.yaml");
  RandomCommandOptions o;
  o.seed = 7;
  o.duration = 60;
  EXPECT_EQ(s.duration, 60);
  EXPECT_EQ(s.name, "random-7");
  expect_same_table(s, random_scenario(o));
}

TEST(ShippedScenarios, StraightFast) {
  const Scenario s = shipped("straight-fast.yaml");
  EXPECT_EQ(s.duration, 30);
  for (double t : {0.0, 15.0, 30.0}) expect_command(s, t, {0.6, 0});
}

TEST(ShippedScenarios, EveryFileLoadsAndHasACommentHeader) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kScenarioDir)) {
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    const Scenario s = load_scenario(path);
    EXPECT_GT(s.duration, 0);
    ASSERT_FALSE(s.table.empty());
    for (std::size_t i = 1; i < s.table.size(); ++i) EXPECT_LE(s.table[i - 1].t, s.table[i].t);
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.substr(0, 2), "# ");
    ++count;
  }
  EXPECT_GE(count, 5);
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// t,v,w,gait: a gait named on a row takes over from its time; an empty cell changes nothing
TEST(GaitChanges, FromTheFourthColumnOfACommandTable) {
  const Scenario s = parse_csv(
      "t,v,w,gait\n"
      "0,0.3,0,\n"
      "# a comment\n"
      "12.0,0.4,0,pace\n"
      "20,0.4,0.1,\n"
      "30,0.2,0, gaits/my-tripod.yaml \n");
  ASSERT_EQ(s.table.size(), 4u);
  ASSERT_EQ(s.gait_changes.size(), 2u);
  EXPECT_EQ(s.gait_changes[0].t, 12.0);
  EXPECT_EQ(s.gait_changes[0].gait, "pace");
  EXPECT_EQ(s.gait_changes[0].source.line, 4);
  EXPECT_EQ(s.gait_changes[1].gait, "gaits/my-tripod.yaml");
  EXPECT_EQ(scenario_gait_path(s, s.gait_changes[1].gait), "dir/gaits/my-tripod.yaml");
  EXPECT_EQ(scenario_gait_path(s, "pace"), "pace");
  // written back with the column, read back the same
  std::ostringstream out;
  write_command_table(out, s);
  const Scenario back = parse_csv(out.str());
  expect_same_table(s, back);
  ASSERT_EQ(back.gait_changes.size(), 2u);
  EXPECT_EQ(back.gait_changes[1].t, 30.0);
  EXPECT_EQ(back.gait_changes[1].gait, "gaits/my-tripod.yaml");
  // a table without the column has none
  EXPECT_TRUE(parse_csv("t,v,w\n0,0.3,0\n5,0.3,0\n").gait_changes.empty());
}

TEST(GaitChanges, CommandTableErrors) {
  const auto error = [](const std::string& text) {
    try {
      parse_csv(text);
    } catch (const InputError& e) {
      return std::to_string(e.line()) + " " + e.field();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error("t,v,w,gate\n0,0,0,\n"), "1 header");
  EXPECT_EQ(error("t,v,w,gait\n0,0,0\n"), "2 gait");  // three fields under four columns
  EXPECT_EQ(error("t,v,w,gait\n0,0,0,trot,x\n"), "2 gait");
  EXPECT_EQ(error("t,v,w\n0,0,0,trot\n"), "2 w");  // a fourth field without the column
}

TEST(GaitChanges, FromAYamlScenariosCommands) {
  const Scenario s = parse_scenario_yaml(
      "commands:\n"
      "  - [0, 0.3, 0]\n"
      "  - [10, 0.3, 0, trot]\n"
      "  - {t: 20, v: 0.2, w: 0, gait: creep}\n",
      "dir/s.yaml");
  ASSERT_EQ(s.gait_changes.size(), 2u);
  EXPECT_EQ(s.gait_changes[0].t, 10.0);
  EXPECT_EQ(s.gait_changes[0].gait, "trot");
  EXPECT_EQ(s.gait_changes[0].source.line, 3);
  EXPECT_EQ(s.gait_changes[1].gait, "creep");
  EXPECT_EQ(s.gait_changes[1].source.line, 4);
  try {
    parse_scenario_yaml("commands:\n  - [0, 0.3, 0, trot, 1]\n", "s.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// An input that never ends (/dev/zero given as a file) is refused as it is read, not read until
// memory runs out: a YAML scenario past kMaxInputFileBytes, a table line past any row's length.
TEST(LoadScenario, AnEndlessInputIsRefusedAsItIsRead) {
  const TempDir dir;
  const auto endless = [&](const std::string& name) {
    const std::string link = (dir.path() / name).string();
    std::filesystem::create_symlink("/dev/zero", link);
    return link;
  };
  const std::string yaml = endless("z.yaml");
  try {
    load_scenario(yaml);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), yaml);
    EXPECT_NE(std::string(e.what()).find("longer than 16 MB"), std::string::npos) << e.what();
  }
  const std::string csv = endless("z.csv");
  try {
    load_scenario(csv);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.field(), "line");
  }
  // a long comment line is still read
  std::string text = "# " + std::string(60000, 'x') + "\nt,v,w\n0,0.1,0\n2,0.1,0\n";
  EXPECT_EQ(load_scenario(dir.write("long.csv", text)).duration, 2);
}

}  // namespace
}  // namespace pedgait
