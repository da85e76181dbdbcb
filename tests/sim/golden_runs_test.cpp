// Golden hashes of the paper's runs (the set `pedgait reproduce` makes, kinematic simulation,
// the paper's rules) and of runs on seeded random commands: the whole log.csv of each run, hashed
// with 64-bit FNV-1a, without the gait column added at its end since. The paper runs' values were
// captured from the code that reproduced the paper's figures and numbers, the random runs' after
// the guarantee in every mode and bounded returns (docs/algorithm.md §10, §11); a change of any
// digit in any cycle of these runs fails here. They guard against drift, not correctness: the paper
// behaviour tests (paper_behaviour_test.cpp) check the numbers themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fnv1a.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {
namespace {

// FNV-1a of the written text: a change anywhere in it changes it
using testing_support::fnv1a;

// The log as it was written before it had the why columns (margin, lifted, lift_by, lift_why
// after scale) and joint columns by joint name (NAME_hip_yaw, ... were NAME_q1, ...): the why
// columns are cut from every line and the joint columns get their old names, after checking that they are what they say (a
// margin in every row, a lift with the leg and the reason that set it off, or none of them), so
// that the rest is hashed against the values captured before they existed.
std::string without_why_columns(const std::string& text) {
  std::string out;
  std::size_t pos = 0;
  bool header = true;
  std::size_t why = 0;  // index of the margin column
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string line = text.substr(pos, end - pos);
    std::vector<std::string> fields;
    for (std::size_t a = 0;;) {
      const std::size_t b = line.find(',', a);
      fields.push_back(line.substr(a, b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    if (header) {
      // the joint columns were named NAME_q1, NAME_q2, NAME_q3 then
      for (std::string& f : fields) {
        for (const auto& [now, before] : {std::pair{"_hip_yaw", "_q1"}, std::pair{"_hip_pitch", "_q2"},
                                          std::pair{"_knee", "_q3"}}) {
          const std::string suffix = now;
          if (f.size() > suffix.size() && f.ends_with(suffix)) {
            f = f.substr(0, f.size() - suffix.size()) + before;
          }
        }
      }
      const auto it = std::find(fields.begin(), fields.end(), "margin");
      EXPECT_TRUE(it + 4 <= fields.end() && it[1] == "lifted" && it[2] == "lift_by" &&
                  it[3] == "lift_why");
      why = static_cast<std::size_t>(it - fields.begin());
    }
    if (why + 4 > fields.size()) break;
    if (!header) {
      EXPECT_FALSE(fields[why].empty());
      EXPECT_EQ(fields[why + 1].empty(), fields[why + 2].empty()) << line.substr(0, 80);
      EXPECT_EQ(fields[why + 1].empty(), fields[why + 3].empty()) << line.substr(0, 80);
    }
    fields.erase(fields.begin() + static_cast<std::ptrdiff_t>(why),
                 fields.begin() + static_cast<std::ptrdiff_t>(why + 4));
    for (std::size_t k = 0; k < fields.size(); ++k) out += (k ? "," : "") + fields[k];
    out += "\n";
    header = false;
    pos = end + 1;
  }
  return out;
}

// The log as it was written before it had the why columns and the gait column at its end: every
// line ends with ",gait" (the header) or ",NAME" (a row, the gait in force), which is checked and
// cut.
std::string as_before_new_columns(const std::string& text, const std::string& gait) {
  const std::string cut = without_why_columns(text);
  std::string out;
  std::size_t pos = 0;
  bool header = true;
  while (pos < cut.size()) {
    const std::size_t end = cut.find('\n', pos);
    const std::string line = cut.substr(pos, end - pos);
    const std::string tail = "," + (header ? std::string("gait") : gait);
    EXPECT_TRUE(line.size() > tail.size() && line.ends_with(tail)) << line.substr(0, 80);
    out += line.substr(0, line.size() - tail.size()) + "\n";
    header = false;
    pos = end + 1;
  }
  return out;
}

std::string log_text(const std::string& gait, const std::string& scenario) {
  Planner p(PlannerConfig{chariot3(), *gait_by_name(gait), PlannerRules::kPaper});
  const Scenario sc = load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/" + scenario);
  std::ostringstream out;
  write_log_csv(out, run_kinematic(p, sc, gait));
  return as_before_new_columns(out.str(), gait);
}

struct Golden {
  const char* gait;
  const char* scenario;
  std::uint64_t hash;
};

class PaperRuns : public ::testing::TestWithParam<Golden> {};

TEST_P(PaperRuns, LogIsUnchanged) {
  const Golden g = GetParam();
  const std::string text = log_text(g.gait, g.scenario);
  EXPECT_GT(text.size(), 100000u);
  EXPECT_EQ(fnv1a(text), g.hash) << g.gait << " on " << g.scenario << ": got 0x" << std::hex
                                 << fnv1a(text);
}

INSTANTIATE_TEST_SUITE_P(
    Reproduction, PaperRuns,
    ::testing::Values(Golden{"trot", "paper-fig11.yaml", 0x7416f10abfd12da1ull},
                      Golden{"creep", "paper-fig12.yaml", 0x7977b09ad56a21caull},
                      Golden{"trot", "paper-fig12.yaml", 0x417619fd4033de14ull},
                      Golden{"pace", "paper-fig12.yaml", 0x9a9ae79c275856aeull},
                      Golden{"creep", "straight-fast.yaml", 0xc612bf335110d16eull},
                      Golden{"trot", "straight-fast.yaml", 0xa610e39042ff615cull}),
    [](const ::testing::TestParamInfo<Golden>& info) {
      std::string s = std::string(info.param.gait) + "_" + info.param.scenario;
      for (char& c : s) {
        if (c == '-' || c == '.') c = '_';
      }
      return s;
    });

// Seeded random commands (random_commands.cpp, 60 s each): the paper's rules under steps, ramps,
// reversals and spins, including the swings that end at their time bound.
struct GoldenRandom {
  const char* gait;
  std::uint64_t seed;
  std::uint64_t hash;
};

class RandomRuns : public ::testing::TestWithParam<GoldenRandom> {};

TEST_P(RandomRuns, LogIsUnchanged) {
  const GoldenRandom g = GetParam();
  RandomCommandOptions opt;
  opt.seed = g.seed;
  opt.duration = 60;
  Planner p(PlannerConfig{chariot3(), *gait_by_name(g.gait), PlannerRules::kPaper});
  std::ostringstream out;
  write_log_csv(out, run_kinematic(p, random_scenario(opt), g.gait));
  const std::string text = as_before_new_columns(out.str(), g.gait);
  EXPECT_EQ(fnv1a(text), g.hash) << g.gait << " seed " << g.seed << ": got 0x" << std::hex
                                 << fnv1a(text);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomRuns,
                         ::testing::Values(GoldenRandom{"creep", 1, 0x5b1107613379bfbdull},
                                           GoldenRandom{"trot", 1, 0x7918c3f32d9a99d4ull},
                                           GoldenRandom{"pace", 1, 0xdfd537dd47d6b2eeull},
                                           GoldenRandom{"creep", 2, 0xc2be09a9f14084e5ull},
                                           GoldenRandom{"trot", 2, 0x8aaf2c520d78aef7ull},
                                           GoldenRandom{"pace", 2, 0x990157974f4d183cull}),
                         [](const ::testing::TestParamInfo<GoldenRandom>& info) {
                           return std::string(info.param.gait) + "_seed" +
                                  std::to_string(info.param.seed);
                         });

// The improved rules (the default, docs/algorithm.md §15, §16) on seeded random commands and on
// paper-fig12, every gait: the whole log, every column. These guard against drift while the
// planner is made faster, as the paper's runs do; unlike those, a change of the improved rules
// changes them on purpose, and then the new values are taken in the same commit, with the
// reason. The planner's behaviour itself is checked by the improved-rules and free-gait tests.
struct GoldenImproved {
  const char* gait;
  const char* scenario;  // a file of scenarios/, or "" for seed 3's random commands
  std::uint64_t hash;
};

class ImprovedRuns : public ::testing::TestWithParam<GoldenImproved> {};

TEST_P(ImprovedRuns, LogIsUnchanged) {
  const GoldenImproved g = GetParam();
  const Robot robot = chariot3();
  Planner p(PlannerConfig{robot, *builtin_gait(g.gait, robot), PlannerRules::kImproved});
  RandomCommandOptions opt;
  opt.seed = 3;
  opt.duration = 60;
  const bool random = *g.scenario == '\0';
  const Scenario sc =
      random ? random_scenario(opt)
             : load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/" + g.scenario);
  std::ostringstream out;
  write_log_csv(out, run_kinematic(p, sc, g.gait));
  const std::string text = out.str();
  EXPECT_GT(text.size(), 100000u);
  EXPECT_EQ(fnv1a(text), g.hash) << g.gait << " on " << (random ? "seed 3" : g.scenario)
                                 << ": got 0x" << std::hex << fnv1a(text);
}

// creep, trot and pace were taken again when the improved rules' eq. (13) search and their chain
// over every group started from the last cycle's scale: the roots move within the searches' widths
// (the same events in every cycle of seeds 3, 7, 11 and 19, the scales within 1e-9; a review's
// 4.6 million cycles on every robot without gait changes: the same events, the scales within
// 2.2e-9); the free gait's when its landings at a slow command were hedged toward c_i
// (algorithm.md §16, "Slow commands"), trot's and pace's when theirs were too
INSTANTIATE_TEST_SUITE_P(
    Default, ImprovedRuns,
    ::testing::Values(GoldenImproved{"creep", "", 0x41f02368e0bb2f12ull},
                      GoldenImproved{"trot", "", 0x3449485ddcdc4e73ull},
                      GoldenImproved{"pace", "", 0x488a36f58ddd9f4cull},
                      GoldenImproved{"free", "", 0x2878fe2b486f7387ull},
                      GoldenImproved{"free", "paper-fig12.yaml", 0xcb5e7811c8dcb605ull}),
    [](const ::testing::TestParamInfo<GoldenImproved>& info) {
      std::string s = std::string(info.param.gait) + "_" +
                      (*info.param.scenario != '\0' ? info.param.scenario : "seed3");
      for (char& c : s) {
        if (c == '-' || c == '.') c = '_';
      }
      return s;
    });

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

std::vector<std::vector<std::string>> csv_cells(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (std::size_t c = line.find(','); c != std::string::npos; c = line.find(',', start)) {
      cells.push_back(line.substr(start, c - start));
      start = c + 1;
    }
    cells.push_back(line.substr(start));
    rows.push_back(std::move(cells));
  }
  return rows;
}

// Chariot III written as a leg list (robots/chariot3-leg-list.yaml) gives the built-in robot's
// runs: every cell of every row the same text, or numbers within 1e-9.
TEST(LegListForm, Chariot3GivesTheSameLogs) {
  const Robot listed =
      load_robot_yaml(std::string(PEDGAIT_SOURCE_DIR) + "/robots/chariot3-leg-list.yaml");
  const Scenario sc =
      load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/paper-fig12.yaml");
  RandomCommandOptions opt;
  opt.seed = 3;
  const Scenario random = random_scenario(opt);
  for (const char* gait : {"creep", "trot", "pace"}) {
    for (const Scenario* s : {&sc, &random}) {
      SCOPED_TRACE(std::string(gait) + " on " + s->name);
      std::ostringstream a, b;
      Planner pa(PlannerConfig{chariot3(), *gait_by_name(gait), PlannerRules::kPaper});
      Planner pb(PlannerConfig{listed, *builtin_gait(gait, listed), PlannerRules::kPaper});
      write_log_csv(a, run_kinematic(pa, *s, gait));
      write_log_csv(b, run_kinematic(pb, *s, gait));
      const auto ra = csv_cells(a.str()), rb = csv_cells(b.str());
      ASSERT_EQ(ra.size(), rb.size());
      ASSERT_GT(ra.size(), 1000u);
      int differing = 0;
      for (std::size_t k = 0; k < ra.size(); ++k) {
        ASSERT_EQ(ra[k].size(), rb[k].size()) << "row " << k;
        for (std::size_t c = 0; c < ra[k].size(); ++c) {
          if (ra[k][c] == rb[k][c]) continue;
          ++differing;
          EXPECT_NEAR(std::stod(ra[k][c]), std::stod(rb[k][c]), 1e-9)
              << "row " << k << " column " << ra[0][c];
        }
      }
      EXPECT_EQ(differing, 0);  // in fact the same text
    }
  }
}

// Drift guards of the runs beyond the paper (their values captured when gait changes and the
// six-legged robots came in): the whole log.csv, gait column included.
struct GoldenScenario {
  const char* scenario;
  const char* gait;  // nullptr: the scenario's
  std::uint64_t hash;
};
class NewRuns : public ::testing::TestWithParam<GoldenScenario> {};

TEST_P(NewRuns, LogIsUnchanged) {
  const GoldenScenario g = GetParam();
  const Scenario sc = load_scenario(std::string(PEDGAIT_SOURCE_DIR) + "/scenarios/" + g.scenario);
  const Robot robot = sc.robot_file ? load_robot_yaml(scenario_robot_path(sc)) : chariot3();
  const std::string gait = g.gait ? g.gait : *sc.gait;
  Planner p(PlannerConfig{robot, resolve_gait(gait, robot), PlannerRules::kPaper});
  std::ostringstream out;
  write_log_csv(out, run_kinematic(p, sc, gait));
  const std::string text = without_why_columns(out.str());
  EXPECT_EQ(fnv1a(text), g.hash) << g.scenario << ": got 0x" << std::hex << fnv1a(text);
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, NewRuns,
    ::testing::Values(GoldenScenario{"gait-changes.csv", "creep", 0xc49e65a56056e101ull},
                      GoldenScenario{"hexapod-walker.yaml", nullptr, 0xa71f9afa29a857cdull}),
    [](const ::testing::TestParamInfo<GoldenScenario>& info) {
      std::string s = info.param.scenario;
      for (char& c : s) {
        if (c == '-' || c == '.') c = '_';
      }
      return s;
    });

}  // namespace
}  // namespace pedgait
