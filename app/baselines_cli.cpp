// The baseline gaits in the registry, and `pedgait bench-gaits` (issue 4).
#ifdef PEDGAIT_HAVE_BASELINES

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <limits>
#include <thread>

#include "bench_options.hpp"
#include "flag_checks.hpp"
#include "output_files.hpp"
#include "pedgait/baselines/baselines.hpp"
#include "pedgait/baselines/bench.hpp"
#include "pedgait/errors.hpp"
#include "registry.hpp"
#include "run_support.hpp"

namespace pedgait::cli {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<GaitPlanner> make(const std::string& name, const Robot& robot) {
  return baselines::make_baseline(name, robot);
}

const Registration simple_trot_reg("simple-trot", [](const Robot& r, const RunOptions&) {
  return make("simple-trot", r);
});
const Registration intermittent_trot_reg("intermittent-trot",
                                         [](const Robot& r, const RunOptions&) {
                                           return make("intermittent-trot", r);
                                         });
const Registration fixed_period_reg("fixed-period", [](const Robot& r, const RunOptions&) {
  return make("fixed-period", r);
});

// A PEDM gait under the paper's rules is named "NAME (paper)" in the table.
constexpr std::string_view kPaperSuffix = " (paper)";
// The gait of a row's name, and whether it runs the paper's rules.
std::string gait_of_row(const std::string& name, bool* paper = nullptr) {
  const bool p = name.ends_with(kPaperSuffix);
  if (paper) *paper = p;
  return p ? name.substr(0, name.size() - kPaperSuffix.size()) : name;
}

// A gait file in --gaits (names_gait_file, as resolve_gait tells one from a name), not a name of
// the registry or a baseline with parameters.
bool is_gait_file(const std::string& g, const std::vector<std::string>& registered) {
  if (g.find('@') != std::string::npos) return false;
  if (std::find(registered.begin(), registered.end(), g) != registered.end()) return false;
  return names_gait_file(g);
}

}  // namespace

int BenchRequest::default_threads() {
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

baselines::BenchOptions bench_options(const BenchRequest& rq) {
  check_range(kCountRange, rq.count);
  check_range(kDurationRange, rq.duration);
  check_range(kTerrainSeedsRange, rq.terrain_seeds);
  check_run_options(rq.world);
  const auto robot = std::make_shared<const Robot>(load_robot_or_default(rq.robot));
  // a run of the random set shorter than one planner cycle has nothing to simulate (as in `run`)
  Scenario random;
  random.duration = rq.duration;
  long cycles = 1;
  try {
    if (rq.count > 0) cycles = run_cycles(random, robot->cycle_time);
  } catch (const InputError& e) {
    throw OptionError("--duration", e.reason());  // too many cycles: no file names it
  }
  if (cycles == 0) {
    throw OptionError("--duration", "the random sequences last " + format_number(rq.duration) +
                                        " s, less than one planner cycle of " + robot->name +
                                        " (" + format_number(robot->cycle_time) +
                                        " s): nothing to simulate");
  }
  // the seeds seed, seed + 1, ..., seed + count - 1 must not wrap around past 2^64 - 1
  if (rq.count > 0 &&
      rq.seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(rq.count - 1)) {
    throw OptionError("--seed", std::to_string(rq.seed) + " leaves no room for " +
                                    std::to_string(rq.count) +
                                    " sequences (seed + count - 1 passes 18446744073709551615)");
  }
  // the terrain seeds likewise (rough terrain: terrain-seed, + 1, ...; flat ground has one world)
  if (rq.world.terrain == "rough" &&
      rq.world.seed > std::numeric_limits<std::uint64_t>::max() -
                          static_cast<std::uint64_t>(rq.terrain_seeds - 1)) {
    throw OptionError("--terrain-seed",
                      std::to_string(rq.world.seed) + " leaves no room for " +
                          std::to_string(rq.terrain_seeds) +
                          " terrain seeds (terrain-seed + terrain-seeds - 1 passes "
                          "18446744073709551615)");
  }
  baselines::BenchOptions o;
  o.count = rq.count;
  o.seed = rq.seed;
  o.duration = rq.duration;
  o.threads = rq.threads;
  if (rq.sweep) {
    o.gaits = baselines::sweep_gaits();
  } else if (!rq.gaits.empty()) {
    o.gaits = rq.gaits;
  } else {
    // the robot's built-in PEDM gaits, then the baselines
    o.gaits = builtin_gait_names(*robot);
    for (const std::string_view b : baselines::kBaselineNames) o.gaits.emplace_back(b);
  }
  // gait files, read now (their errors name the file), each in the rows named by its gait's name
  const auto registered = gait_names(*robot);
  const auto files = std::make_shared<std::map<std::string, GaitSpec>>();
  if (!rq.sweep) {
    for (std::string& g : o.gaits) {
      if (!is_gait_file(g, registered)) continue;
      GaitSpec spec = resolve_gait(g, *robot);
      const bool taken =
          std::find(registered.begin(), registered.end(), spec.name) != registered.end() ||
          std::find(o.gaits.begin(), o.gaits.end(), spec.name) != o.gaits.end() ||
          files->count(spec.name) > 0 || spec.name.find('@') != std::string::npos ||
          spec.name.ends_with(kPaperSuffix);
      if (taken) {
        throw OptionError("--gaits", g + ": its gait's name '" + spec.name +
                                         "' names another gait of the table (give the file "
                                         "another 'name:')");
      }
      g = spec.name;
      files->emplace(spec.name, std::move(spec));
    }
    // each gait once: the rows of a gait given twice could not be told apart
    for (auto g = o.gaits.begin(); g != o.gaits.end(); ++g) {
      if (std::find(o.gaits.begin(), g, *g) != g) {
        throw OptionError("--gaits",
                          "'" + *g + "' is given twice (each gait is one row of the table)");
      }
    }
  }
  // each PEDM gait under the rules asked for; with both, the paper's rules in rows of their own
  if (!rq.sweep && rq.rules != "improved") {
    std::vector<std::string> with_rules;
    for (const std::string& g : o.gaits) {
      const bool pedm = g.find('@') == std::string::npos && !is_registered_gait(g);
      if (!pedm || rq.rules == "both") with_rules.push_back(g);
      if (pedm) with_rules.push_back(g + std::string(kPaperSuffix));
    }
    o.gaits = with_rules;
  }
  // every gait by a registered name, a gait file or a baseline with parameters, checked before
  // the runs
  for (const std::string& name : o.gaits) {
    const std::string g = gait_of_row(name);
    if (g.find('@') == std::string::npos && files->count(g) == 0 &&
        std::find(registered.begin(), registered.end(), g) == registered.end()) {
      throw OptionError("--gaits", "unknown gait '" + g + "' (known: " + known_names(registered) +
                                       "; or a gait file .yaml)");
    }
  }
  // the simulator, and the planner options that go with it (the factories own copies)
  const SimulatorInfo& sim = require_simulator(rq.simulator);
  RunOptions options = rq.world;
  apply_planner_options(options, sim);
  if (sim.check) sim.check(options);  // before any run, not in the first job
  o.simulator = [&sim, options](const Robot& r, std::uint64_t terrain_seed) {
    RunOptions world = options;
    world.seed = terrain_seed;
    return sim.make(r, world);
  };
  o.simulator_name = rq.simulator;
  o.terrain_seed = rq.world.seed;
  const bool has_terrain =
      std::find(sim.options.begin(), sim.options.end(), "--terrain") != sim.options.end();
  const bool rough = has_terrain && rq.world.terrain == "rough";
  // flat ground, or a simulator without terrain, is one world whatever the seed: one run each
  o.terrain_seeds = rough ? rq.terrain_seeds : 1;
  if (rough) {
    const std::uint64_t last = rq.world.seed + static_cast<std::uint64_t>(rq.terrain_seeds - 1);
    o.worlds = "rough terrain (bumps " + format_number(rq.world.bump_height) + " m), seed" +
               (rq.terrain_seeds > 1 ? "s " + std::to_string(rq.world.seed) + " to " +
                                           std::to_string(last)
                                     : " " + std::to_string(rq.world.seed));
  } else if (has_terrain) {
    o.worlds = "flat ground";
  }
  if (has_terrain) {
    o.worlds += ", " + std::to_string(rq.world.solver_iterations) + " solver iterations";
  }
  // registered gaits by name; a baseline with parameters ("simple-trot@3.2") directly
  o.make = [robot, options, files](const std::string& name) -> std::unique_ptr<GaitPlanner> {
    if (name.find('@') != std::string::npos) return baselines::make_baseline(name, *robot);
    bool paper = false;
    const std::string gait = gait_of_row(name, &paper);
    RunOptions row = options;
    if (paper) row.rules = PlannerRules::kPaper;
    if (const auto file = files->find(gait); file != files->end()) {
      return make_pedm(file->second, *robot, row);
    }
    return make_gait(gait, *robot, row);
  };
  // every gait fits the robot (its stability, a baseline's legs), checked before the runs and
  // the output folder: the error names the gait (it came from a worker thread, naming none)
  for (const std::string& name : o.gaits) {
    try {
      (void)o.make(name);
    } catch (const ConfigError& e) {
      throw OptionError("--gaits " + gait_of_row(name),
                        e.what() + std::string(rq.gaits.empty() && !rq.sweep
                                                   ? " (a gait of the default list; choose "
                                                     "others with --gaits)"
                                                   : ""));
    }
  }
  // the paper scenarios (not in the sweep, which chooses parameters on the random set only)
  if (!rq.sweep) {
    const fs::path dir = rq.scenarios.empty() ? source_dir() / "scenarios" : fs::path(rq.scenarios);
    for (const char* name : {"paper-fig11.yaml", "paper-fig12.yaml"}) {
      o.scenarios.push_back(load_scenario((dir / name).string()));
    }
  }
  return o;
}

namespace {

void run_bench_command(const BenchRequest& rq) {
  const fs::path out(rq.out);
  // the inputs first (gaits, files, duration), then the output folder: nothing made for bad input
  baselines::BenchOptions o = bench_options(rq);
  const std::string stem = rq.sweep ? "sweep" : "bench";
  InputFiles inputs = {{"robot file", rq.robot}};
  for (const std::string& g : rq.gaits) {
    if (names_gait_file(g)) inputs.emplace_back("gait file", g);
  }
  for (const char* ext : {".csv", ".md"}) {
    refuse_writing_over(out / (stem + ext), inputs, "--out", "the bench's", "the bench");
  }
  prepare_output_dir(out, "--out");
  o.progress = [](double f) {
    std::fprintf(stderr, "\rbench-gaits: %3.0f %%", 100 * f);
    if (f >= 1) std::fprintf(stderr, "\n");
  };
  const baselines::BenchTable table = baselines::run_bench(o);

  baselines::write_bench_markdown(std::cout, table);
  write_file_atomically(out / (stem + ".csv"),
                        [&](std::ostream& f) { baselines::write_bench_csv(f, table); });
  write_file_atomically(out / (stem + ".md"),
                        [&](std::ostream& f) { baselines::write_bench_markdown(f, table); });
  std::cout << "wrote " << (out / (stem + ".csv")).string() << " and "
            << (out / (stem + ".md")).string() << '\n';
}

// pedgait bench-gaits [--count N --seed S --duration D --out DIR --scenarios DIR]
void add_bench(CLI::App& app) {
  auto rq = std::make_shared<BenchRequest>();
  auto* sub = app.add_subcommand(
      "bench-gaits",
      "every gait over the same seeded random commands and the paper scenarios: one table");
  sub->add_option("--count", rq->count, "random command sequences")
      ->capture_default_str()
      ->check(CLI::Range(static_cast<int>(kCountRange.lo), static_cast<int>(kCountRange.hi)));
  sub->add_option("--seed", rq->seed, "seed of the first sequence (then seed + 1, ...)")
      ->check(unsigned_decimal())
      ->capture_default_str();
  sub->add_option("--duration", rq->duration, "length of each random sequence [s]")
      ->capture_default_str()
      ->check(finite_range(kDurationRange.lo, kDurationRange.hi, kDurationRange.unit));
  sub->add_option("--out", rq->out, "output folder (bench.csv, bench.md)")
      ->capture_default_str()
      ->check(non_empty());
  sub->add_option("--scenarios", rq->scenarios,
                  "folder of paper-fig11.yaml and paper-fig12.yaml (default: the source tree's)")
      ->check(non_empty());
  sub->add_option("--robot", rq->robot, "YAML robot file (default: built-in Chariot III)")
      ->check(non_empty());
  sub->add_option("--gaits", rq->gaits,
                  "gaits to run: names or gait files, a file's rows named by its gait's name "
                  "(default: the robot's built-in gaits and the baselines)")
      ->delimiter(',');
  sub->add_option("--threads", rq->threads,
                  "worker threads, one run each at a time (default: one per core; the table "
                  "is the same whatever their number)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--sim", rq->simulator, "simulator: " + known_names(simulator_names()))
      ->capture_default_str();
  add_world_options(*sub, rq->world, "--terrain-seed");
  sub->add_option("--terrain-seeds", rq->terrain_seeds,
                  "rough terrain: every run on this many terrain seeds (--terrain-seed, + 1, "
                  "...), pooled in its row")
      ->check(CLI::Range(static_cast<int>(kTerrainSeedsRange.lo),
                         static_cast<int>(kTerrainSeedsRange.hi)))
      ->capture_default_str();
  sub->add_option("--rules", rq->rules,
                  "rules of the PEDM gaits: both (rows 'NAME' with the improved rules and "
                  "'NAME (paper)' with the paper's), improved or paper (docs/algorithm.md §15)")
      ->check(CLI::IsMember({"both", "improved", "paper"}))
      ->capture_default_str();
  sub->add_flag(
      "--sweep", rq->sweep,
      "run the baselines' parameter grid on the random set instead (sweep.csv, sweep.md)");
  sub->callback([rq, sub] {
    check_simulator_flags(*sub, rq->simulator, {{"--seed", "--terrain-seed"},
                                                {"--seed", "--terrain-seeds"}});
    try {
      run_bench_command(*rq);
    } catch (const std::exception& e) {
      throw CLI::RuntimeError(report_error(e));
    }
  });
}

const Registration bench_cmd(40, add_bench);

}  // namespace
}  // namespace pedgait::cli

#endif  // PEDGAIT_HAVE_BASELINES
