// Running the benchmark over two threads at most, and writing its table.
#include "pedgait/baselines/bench.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <iomanip>
#include <mutex>
#include <numbers>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace pedgait::baselines {

namespace {

std::string fixed(double x, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

BenchPlan plan_bench(const BenchOptions& o) {
  if (!o.make) throw std::invalid_argument("run_bench: no gait factory");
  if (o.count < 0) throw std::invalid_argument("run_bench: count must be >= 0");
  if (o.terrain_seeds < 1) throw std::invalid_argument("run_bench: terrain_seeds must be >= 1");
  // the planners are made up front, so that an unknown gait fails before any run
  for (const std::string& g : o.gaits) {
    if (!o.make(g)) throw std::invalid_argument("run_bench: unknown gait '" + g + "'");
  }
  // the same seeded random sequences for every gait
  BenchPlan plan;
  plan.sets.resize(1 + o.scenarios.size());
  for (int k = 0; k < o.count; ++k) {
    RandomCommandOptions rc;
    rc.seed = o.seed + static_cast<std::uint64_t>(k);
    rc.duration = o.duration;
    plan.sets[0].push_back(random_scenario(rc));
  }
  for (std::size_t s = 0; s < o.scenarios.size(); ++s) plan.sets[s + 1].push_back(o.scenarios[s]);
  for (int g = 0; g < static_cast<int>(o.gaits.size()); ++g) {
    for (int s = 0; s < static_cast<int>(plan.sets.size()); ++s) {
      for (int k = 0; k < static_cast<int>(plan.sets[s].size()); ++k) {
        for (int w = 0; w < o.terrain_seeds; ++w) plan.jobs.push_back({g, s, k, w});
      }
    }
  }
  return plan;
}

RunSummary run_bench_job(const BenchOptions& o, const BenchPlan& plan, std::size_t j) {
  const BenchJob& job = plan.jobs.at(j);
  const std::unique_ptr<GaitPlanner> planner = o.make(o.gaits[static_cast<std::size_t>(job.gait)]);
  const std::uint64_t terrain_seed = o.terrain_seed + static_cast<std::uint64_t>(job.terrain);
  const std::unique_ptr<Simulator> sim =
      o.simulator ? o.simulator(planner->robot(), terrain_seed)
                  : std::make_unique<KinematicSimulator>(planner->robot());
  const RunLog log =
      run_simulation(*planner, *sim,
                     plan.sets[static_cast<std::size_t>(job.set)][static_cast<std::size_t>(job.scenario)],
                     o.gaits[static_cast<std::size_t>(job.gait)]);
  return summarize_run(log);
}

BenchTable run_bench(const BenchOptions& o) {
  const BenchPlan plan = plan_bench(o);
  const std::vector<BenchJob>& jobs = plan.jobs;
  // each job writes its own slot: the result does not depend on the order of execution
  std::vector<RunSummary> results(jobs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&](bool report) {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      try {
        results[j] = run_bench_job(o, plan, j);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = jobs.size();
      }
      ++done;
      if (report && o.progress) {
        o.progress(static_cast<double>(done) / static_cast<double>(jobs.size()));
      }
    }
  };
  const int threads =
      static_cast<int>(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(o.threads, 1)), 1,
                                               std::max<std::size_t>(jobs.size(), 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work, false);
    } catch (const std::system_error&) {
      break;  // no more threads to be had (a process limit): the ones started do the work
    }
  }
  // the calling thread works too, and reports the progress
  work(true);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (o.progress) o.progress(1.0);
  return pool_bench(o, plan, results);
}

BenchTable pool_bench(const BenchOptions& o, const BenchPlan& plan,
                      const std::vector<RunSummary>& results) {
  const std::vector<BenchJob>& jobs = plan.jobs;
  const auto& sets = plan.sets;
  if (results.size() != jobs.size()) {
    throw std::invalid_argument("pool_bench: " + std::to_string(results.size()) +
                                " results for " + std::to_string(jobs.size()) + " jobs");
  }
  // pool the runs per gait and set, in the order of the options
  BenchTable table;
  table.simulator = o.simulator_name;
  table.worlds = o.worlds;
  table.count = o.count;
  table.seed = o.seed;
  table.duration = o.duration;
  for (int s = 0; s < static_cast<int>(sets.size()); ++s) {
    // no random sequence asked for (--count 0): no random section, not one of zeros
    if (s == 0 && o.count == 0) continue;
    BenchSection sec;
    if (s == 0) {
      sec.name = "random";
      sec.description =
          std::to_string(o.count) + " seeded random command sequences of " + fixed(o.duration, 0) +
          " s (seeds " + std::to_string(o.seed) + " to " +
          std::to_string(o.seed + static_cast<std::uint64_t>(std::max(0, o.count - 1))) + ")";
    } else {
      sec.name = sets[s][0].name;
      sec.description =
          "scenario " + sets[s][0].name + " (" + fixed(sets[s][0].duration, 0) + " s)";
    }
    for (int g = 0; g < static_cast<int>(o.gaits.size()); ++g) {
      std::vector<RunSummary> runs;
      for (std::size_t j = 0; j < jobs.size(); ++j) {
        if (jobs[j].gait == g && jobs[j].set == s) runs.push_back(results[j]);
      }
      sec.rows.push_back(pool_runs(o.gaits[g], runs));
    }
    table.sections.push_back(std::move(sec));
  }
  return table;
}

void write_bench_markdown(std::ostream& out, const BenchTable& table) {
  // a simulator other than the kinematic one says so, and counts the runs that broke its limits
  const bool physics = table.simulator != "kinematic";
  for (const BenchSection& sec : table.sections) {
    out << "### " << sec.name << ": " << sec.description;
    if (physics) {
      out << "; simulator " << table.simulator << (table.worlds.empty() ? "" : ", ") << table.worlds;
    }
    out << "\n\n";
    out << "| gait | speed / command | yaw rate / command | response delay mean / max [s] "
           "| unanswered changes | stall time [s] | stops | stop time [s] | spikes | limit hits "
           "| workspace violations | incomplete returns | longest return [s] "
           "| time with a group in the air | min stability margin [m] | lifts per metre "
           "| stride use |"
        << (physics ? " max tilt [deg] | max slip per stance [cm] | runs breaking a check |" : "")
        << "\n";
    out << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
        << (physics ? "---|---|---|" : "") << "\n";
    for (const BenchRow& r : sec.rows) {
      out << "| " << r.gait << " | " << fixed(r.speed_fraction, 3) << " | "
          << fixed(r.yaw_fraction, 3) << " | " << fixed(r.mean_delay, 3) << " / "
          << fixed(r.max_delay, 2) << " | " << r.unanswered << " of " << r.changes << " | "
          << fixed(r.stall_time, 2) << " | " << r.stops << " | " << fixed(r.stop_time, 2) << " | "
          << r.spikes << " | " << r.limit_hits << " | " << r.workspace_violations << " | "
          << r.incomplete_returns << " | " << fixed(r.longest_return, 2) << " | "
          << fixed(100 * r.air_fraction, 1) << " % | " << fixed(r.min_stability_margin, 3) << " | "
          << fixed(r.lifts_per_metre, 2) << " | " << fixed(r.stride_use, 3) << " |";
      if (physics) {
        out << ' ' << fixed(r.max_tilt * 180 / std::numbers::pi, 2) << " | "
            << fixed(100 * r.max_slip, 2) << " | " << r.failed_runs << " of " << r.runs << " |";
      }
      out << "\n";
    }
    out << "\n";
  }
}

void write_bench_csv(std::ostream& out, const BenchTable& table) {
  out << "set,gait,runs,duration,speed_fraction,yaw_fraction,mean_delay,max_delay,changes,"
         "unanswered,stall_time,limit_hits,workspace_violations,incomplete_returns,"
         "min_stability_margin,lifts_per_metre,stride_use,longest_return,air_fraction,stops,"
         "stop_time,spikes,failed_runs,max_tilt,max_slip\n";
  for (const BenchSection& sec : table.sections) {
    for (const BenchRow& r : sec.rows) {
      out << sec.name << ',' << r.gait << ',' << r.runs << ',' << format_number(r.duration) << ','
          << format_number(r.speed_fraction) << ',' << format_number(r.yaw_fraction) << ','
          << format_number(r.mean_delay) << ',' << format_number(r.max_delay) << ',' << r.changes
          << ',' << r.unanswered << ',' << format_number(r.stall_time) << ',' << r.limit_hits << ','
          << r.workspace_violations << ',' << r.incomplete_returns << ','
          << format_number(r.min_stability_margin) << ',' << format_number(r.lifts_per_metre) << ','
          << format_number(r.stride_use) << ',' << format_number(r.longest_return) << ','
          << format_number(r.air_fraction) << ',' << r.stops << ',' << format_number(r.stop_time)
          << ',' << r.spikes << ',' << r.failed_runs << ',' << format_number(r.max_tilt) << ','
          << format_number(r.max_slip) << '\n';
    }
  }
}

}  // namespace pedgait::baselines
