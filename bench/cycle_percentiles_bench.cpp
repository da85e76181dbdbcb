// The planner cycle's time call by call, with preemption removed: the same seeded random command
// sequence is run R times from the same start (the planner is deterministic, so call k does the
// same work in every run), each call timed on its own, and call k's time is the least of its R
// times. Prints the percentiles of those times per gait: median, p90, p99, p99.9 and the worst
// call, in microseconds, and the share of cycles with an event (a lift or a touchdown).
//
//   build/bench/cycle_percentiles_bench [--cycles 20000] [--runs 7] [--seed 1] [--gait NAME]
//                                       [--rules paper|improved] [--json]
//
// Not a Google Benchmark: its statistics are over iterations, not over the calls of a sequence.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "pedgait/gait.hpp"
#include "pedgait/planner.hpp"
#include "pedgait/sim/scenario.hpp"

namespace pedgait {
namespace {

struct Options {
  std::size_t cycles = 20000;
  int runs = 7;
  std::uint64_t seed = 1;
  bool json = false;
  std::vector<std::string> gaits{"creep", "trot", "pace", "free"};
  PlannerRules rules = PlannerRules::kImproved;
};

struct Result {
  std::string gait;
  std::vector<double> least;  // [us] per call
  double event_share = 0;
};

std::vector<Twist> random_commands(const Options& o) {
  RandomCommandOptions rc;
  rc.seed = o.seed;
  rc.duration = static_cast<double>(o.cycles) * 0.03;
  const Scenario s = random_scenario(rc);
  std::vector<Twist> cmds(o.cycles);
  for (std::size_t k = 0; k < o.cycles; ++k) {
    cmds[k] = command_at(s, static_cast<double>(k) * 0.03);
  }
  return cmds;
}

Result measure(const std::string& name, const GaitSpec& gait, PlannerRules rules,
               const std::vector<Twist>& cmds, int runs) {
  Result r;
  r.gait = name;
  r.least.assign(cmds.size(), 1e300);
  std::size_t events = 0;
  for (int run = 0; run < runs; ++run) {
    PlannerConfig config{chariot3(), gait};
    config.rules = rules;
    Planner planner(config);
    PlannerInput in;
    PlannerOutput out;
    for (std::size_t k = 0; k < cmds.size(); ++k) {
      in.command = cmds[k];
      const auto t0 = std::chrono::steady_clock::now();
      planner.update(in, out);
      const auto t1 = std::chrono::steady_clock::now();
      const double us = std::chrono::duration<double, std::micro>(t1 - t0).count();
      r.least[k] = std::min(r.least[k], us);
      if (run == 0) {
        for (int i = 0; i < planner.robot().leg_count(); ++i) {
          if (out.legs[i].events & (kEventLift | kEventTouchdown)) {
            ++events;
            break;
          }
        }
      }
    }
  }
  r.event_share = static_cast<double>(events) / static_cast<double>(cmds.size());
  return r;
}

// the value below which a share q of the sorted values lie (nearest rank)
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

int run(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const auto value = [&](const char* flag) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "cycle_percentiles_bench: %s needs a value\n", flag);
        std::exit(2);
      }
      return argv[++i];
    };
    if (std::strcmp(argv[i], "--cycles") == 0) {
      o.cycles = std::strtoul(value("--cycles"), nullptr, 10);
    } else if (std::strcmp(argv[i], "--runs") == 0) {
      o.runs = std::atoi(value("--runs"));
    } else if (std::strcmp(argv[i], "--seed") == 0) {
      o.seed = std::strtoull(value("--seed"), nullptr, 10);
    } else if (std::strcmp(argv[i], "--json") == 0) {
      o.json = true;
    } else if (std::strcmp(argv[i], "--gait") == 0) {
      const std::string name = value("--gait");
      if (!builtin_gait(name, chariot3())) {
        std::fprintf(stderr, "cycle_percentiles_bench: unknown gait '%s'\n", name.c_str());
        return 2;
      }
      o.gaits.assign(1, name);
    } else if (std::strcmp(argv[i], "--rules") == 0) {
      const char* text = value("--rules");
      if (!parse_rules(text, o.rules)) {
        std::fprintf(stderr, "cycle_percentiles_bench: --rules is paper or improved, not '%s'\n",
                     text);
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: cycle_percentiles_bench [--cycles N] [--runs R] [--seed S] "
                           "[--gait NAME] [--rules paper|improved] [--json]\n");
      return 2;
    }
  }
  if (o.cycles < 1 || o.runs < 1) {
    std::fprintf(stderr, "cycle_percentiles_bench: --cycles and --runs must be at least 1\n");
    return 2;
  }
  const std::vector<Twist> cmds = random_commands(o);
  std::vector<Result> results;
  for (const std::string& name : o.gaits) {
    results.push_back(measure(name, *builtin_gait(name, chariot3()), o.rules, cmds, o.runs));
  }
  if (!o.json) {
    std::printf("planner cycle on Chariot III (%s rules), %zu cycles of random commands (seed %llu), "
                "least of %d runs per call [us]\n",
                rules_name(o.rules), o.cycles, static_cast<unsigned long long>(o.seed), o.runs);
    std::printf("%-6s %8s %8s %8s %8s %8s %8s\n", "gait", "median", "p90", "p99", "p99.9", "worst",
                "events");
  }
  for (std::size_t g = 0; g < results.size(); ++g) {
    std::vector<double> s = results[g].least;
    std::sort(s.begin(), s.end());
    const double p50 = percentile(s, 0.5), p90 = percentile(s, 0.9), p99 = percentile(s, 0.99),
                 p999 = percentile(s, 0.999), worst = s.back();
    if (o.json) {
      std::printf("%s{\"gait\":\"%s\",\"median\":%.4f,\"p90\":%.4f,\"p99\":%.4f,\"p99_9\":%.4f,"
                  "\"worst\":%.4f,\"event_share\":%.4f}%s\n",
                  g == 0 ? "[" : " ", results[g].gait.c_str(), p50, p90, p99, p999, worst,
                  results[g].event_share, g + 1 == results.size() ? "]" : ",");
    } else {
      std::printf("%-6s %8.3f %8.3f %8.3f %8.3f %8.3f %7.1f%%\n", results[g].gait.c_str(), p50, p90,
                  p99, p999, worst, 100 * results[g].event_share);
    }
  }
  return 0;
}

}  // namespace
}  // namespace pedgait

int main(int argc, char** argv) {
  return pedgait::run(argc, argv);
}
