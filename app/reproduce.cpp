// pedgait reproduce: the paper set (fig11 with trot; fig12 with creep, trot and pace; the
// steady straight runs of Table 1), its figures and a Markdown report of metrics and ratios.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include "figures.hpp"
#ifdef PEDGAIT_HAVE_BASELINES
#include "pedgait/baselines/bench.hpp"
#endif
#include "output_files.hpp"
#include "pedgait/sim/kinematic_sim.hpp"
#include "pedgait/sim/metrics.hpp"
#include "pedgait/sim/scenario.hpp"
#include "pedgait/workspace.hpp"
#include "flag_checks.hpp"
#include "registry.hpp"
#include "reproduce.hpp"
#include "run_support.hpp"

namespace pedgait::cli {

namespace fs = std::filesystem;

double straight_stroke_through_reference(const Robot& robot, int leg) {
  const Sector s(robot.legs[leg]);
  return instantaneous_trajectory(s, foot_motion({1.0, 0.0}), s.reference_point()).l_max;
}

double trot_speed_bound(const Robot& robot) {
  // the shortest straight stroke L of the four legs over one return of the other pair
  double stroke = INFINITY;
  for (int i = 0; i < robot.leg_count(); ++i) {
    stroke = std::min(stroke, straight_stroke_through_reference(robot, i));
  }
  const ReturnSpec& r = robot.ret;
  return stroke / (r.lift_height / r.lift_speed + stroke / r.swing_speed +
                   r.lift_height / r.place_speed + r.margin_time);
}

std::vector<StrideSample> stride_samples(const RunLog& log, int leg) {
  std::vector<StrideSample> out;
  std::vector<double> lifts;
  for (std::size_t k = 1; k < log.rows.size(); ++k) {
    if (log.rows[k - 1].out.legs[leg].phase == Phase::kSupport &&
        log.rows[k].out.legs[leg].phase == Phase::kLifting) {
      lifts.push_back(static_cast<double>(k));
    }
  }
  const double dt = log.robot.cycle_time;
  for (std::size_t n = 1; n < lifts.size(); ++n) {
    const auto a = static_cast<std::size_t>(lifts[n - 1]), b = static_cast<std::size_t>(lifts[n]);
    StrideSample s;
    s.start = log.rows[a].t - dt;
    s.period = static_cast<double>(b - a) * dt;
    double support = 0, returning = 0, dist = 0;
    for (std::size_t k = a; k < b; ++k) {
      const CycleRecord& r = log.rows[k];
      if (r.out.legs[leg].phase == Phase::kSupport) support += dt;
      bool air = false;
      for (const LegOutput& l : r.out.legs) air = air || l.phase != Phase::kSupport;
      if (air) returning += dt;
      dist += std::abs(r.out.limited.v) * dt;
    }
    s.speed = dist / s.period;
    s.duty_factor = support / s.period;
    s.return_time = returning;
    // eq. (22): beta = 0.5 T_r/(S/|v|) + 1.0 (S/|v| - T_r)/(S/|v|), S/|v| = the period
    s.duty_factor_eq22 = 0.5 * returning / s.period + (s.period - returning) / s.period;
    out.push_back(s);
  }
  return out;
}

namespace {

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

void metrics_table(std::ostream& md, const std::vector<std::pair<std::string, RunOutcome*>>& runs) {
  md << "| run | mean speed [m/s] | of command | mean yaw rate [rad/s] | workspace violations | "
        "limit hits | stall time [s] | under 10 % [s] | incomplete returns | lifts/m | "
        "min margin [m] |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, o] : runs) {
    const RunMetrics& m = o->metrics;
    md << "| " << name << " | " << fmt("%.3f", m.mean_speed) << " | "
       << fmt("%.1f %%", 100 * m.mean_speed_ratio) << " | " << fmt("%.3f", m.mean_yaw_rate) << " | "
       << m.workspace_violations << " | " << m.limit_hits << " | " << fmt("%.2f", m.stall_time)
       << " | " << fmt("%.2f", m.slow_time) << " | " << m.incomplete_returns << " | "
       << fmt("%.2f", m.lifts_per_metre) << " | " << fmt("%.3f", m.min_stability_margin) << " |\n";
  }
}

void stop_list(std::ostream& md, const std::string& name, const RunMetrics& m) {
  if (m.slowdowns.empty()) {
    md << "- **" << name << "**: the limited speed never fell under 10 % of the command.\n";
    return;
  }
  for (const StallInterval& s : m.slowdowns) {
    md << "- **" << name << "**, " << fmt("%.2f", s.start) << "–" << fmt("%.2f", s.end)
       << " s: " << s.reason << ".\n";
  }
}

double steady_speed(const RunLog& log, double from) {
  const double end = log.rows.empty() ? 0 : log.rows.back().t;
  return integral_speed(log, from, end, false) / (end - from);
}

// Totals of one gait over the seeded random sequences, and each sequence's distance.
struct RandomTotals {
  double distance = 0, turn = 0, slow_time = 0;
  int stops = 0, spikes = 0;
  std::vector<double> per_seed;  // distance [m]
};

RandomTotals random_totals(const std::string& gait, const Robot& robot, int seeds) {
  RandomTotals t;
  RunOptions options;  // the improved rules
  for (int seed = 1; seed <= seeds; ++seed) {
    RandomCommandOptions ro;
    ro.seed = static_cast<std::uint64_t>(seed);
    ro.duration = 60;
    auto planner = make_pedm(resolve_gait(gait, robot), robot, options);
    const RunMetrics m = compute_metrics(run_kinematic(*planner, random_scenario(ro), gait));
    t.distance += m.distance;
    t.turn += m.mean_yaw_rate * m.duration;
    t.slow_time += m.slow_time;
    t.stops += m.stop_count();
    t.spikes += m.spike_count();
    t.per_seed.push_back(m.distance);
  }
  return t;
}

// The free gait against creep, trot and pace: paper-fig12, the seeded random set, and the
// slowly rising straight command of Fig. 11 (algorithm.md §16).
void free_gait_section(std::ostream& md, const fs::path& dir, const Robot& robot,
                       const std::function<RunOutcome(const std::string&, const std::string&,
                                                      const std::string&)>& run,
                       const RunOutcome& creep, const RunOutcome& trot, const RunOutcome& pace,
                       int seeds, const std::function<std::string(const std::string&)>& link) {
  md << "## Beyond the paper: the free gait\n\n"
     << "The gait the paper names as its next step (`--gait free`, algorithm.md §16): the "
        "planner chooses at run time which legs return, one or several at once, with three-leg "
        "support where one leg at a time is enough. All runs of this section use the improved "
        "rules.\n\n";
  const RunOutcome free = run("fig12-free", "free", "paper-fig12.yaml");
  const RunOutcome* fig12[4] = {&free, &creep, &trot, &pace};
  const char* names[4] = {"free", "creep", "trot", "pace"};
  md << "### paper-fig12\n\n| gait | distance [m] | turn [rad] | stops | spikes | under 10 % [s] "
        "| min margin [m] | time with 0 / 1 / 2 legs in the air |\n|---|---|---|---|---|---|---|---|\n";
  for (int g = 0; g < 4; ++g) {
    const RunMetrics& m = fig12[g]->metrics;
    std::string shares;
    for (std::size_t k = 0; k < 3 && k < m.legs_in_air_time.size(); ++k) {
      shares += (k ? " / " : "") + fmt("%.1f %%", 100 * m.legs_in_air_time[k] / m.duration);
    }
    md << "| " << names[g] << " | " << fmt("%.2f", m.distance) << " | "
       << fmt("%.2f", m.mean_yaw_rate * m.duration) << " | " << m.stop_count() << " | "
       << m.spike_count() << " | " << fmt("%.2f", m.slow_time) << " | "
       << fmt("%.3f", m.min_stability_margin) << " | " << shares << " |\n";
  }
  md << "\nWhy the free gait's legs lifted (the rule that set each lift off, `lift_why` in "
        "log.csv):";
  for (const auto& [why, count] : free.metrics.lift_reasons) md << " " << why << " " << count << ";";
  md << " the sets lifted together:";
  for (const auto& [set, count] : free.metrics.lifts_together) md << " " << set << " " << count << ";";
  md << "\n\n![free on paper-fig12](" << link("fig12-free/figures/overview.png")
     << ")\n\nThe support pattern marks the leg that set each lift off (red dot).\n\n";

  if (seeds > 0) {
    RandomTotals t[4];
    for (int g = 0; g < 4; ++g) t[g] = random_totals(names[g], robot, seeds);
    md << "### " << seeds << " seeded random command sequences (60 s each)\n\n"
       << "| gait | distance [m] | turn [rad] | stops | spikes | under 10 % [s] |\n"
          "|---|---|---|---|---|---|\n";
    for (int g = 0; g < 4; ++g) {
      md << "| " << names[g] << " | " << fmt("%.1f", t[g].distance) << " | "
         << fmt("%.1f", t[g].turn) << " | " << t[g].stops << " | " << t[g].spikes << " | "
         << fmt("%.1f", t[g].slow_time) << " |\n";
    }
    // each sequence against the better of trot and pace on it
    int under = 0;
    double lowest = INFINITY;
    for (int k = 0; k < seeds; ++k) {
      const double better = std::max(t[2].per_seed[k], t[3].per_seed[k]);
      const double ratio = better > 0 ? t[0].per_seed[k] / better : 1.0;
      under += ratio < 0.95;
      lowest = std::min(lowest, ratio);
    }
    md << "\nThe free gait covers " << fmt("%.1f %%", 100 * t[0].distance / std::max(t[2].distance, t[3].distance))
       << " of the better of trot and pace in total; " << under << " of the " << seeds
       << " sequences are under 95 % of the better on that sequence, the lowest at "
       << fmt("%.1f %%", 100 * lowest) << ".\n\n";
    std::printf("  free gait      %d random sequences, 4 gaits\n", seeds);
  }

  // Fig. 11's slowly rising straight command: one or two legs in the air against speed
  const RunOutcome rise[3] = {run("fig11-free", "free", "paper-fig11.yaml"),
                              run("fig11-creep-improved", "creep", "paper-fig11.yaml"),
                              run("fig11-trot-improved", "trot", "paper-fig11.yaml")};
  constexpr double kWindow = 1.5;  // [s]
  const std::vector<SpeedWindow> wins[3] = {speed_windows(rise[0].log, kWindow),
                                            speed_windows(rise[1].log, kWindow),
                                            speed_windows(rise[2].log, kWindow)};
  md << "### A slowly rising straight command (paper-fig11)\n\n"
     << "Each run in windows of " << fmt("%.1f", kWindow)
     << " s: the mean limited speed, the share of cycles with no, one and two legs in the air at "
        "the end of the cycle, and the duty factor β (the mean share of legs in support); creep "
        "and trot beside the free gait.\n\n"
     << "| window [s] | free: speed [m/s] | free: 0 / 1 / 2 legs in the air | free β | creep: "
        "speed, β | trot: speed, β |\n|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < wins[0].size(); ++k) {
    const SpeedWindow& w = wins[0][k];
    std::string shares;
    for (std::size_t j = 0; j < 3 && j < w.in_air_share.size(); ++j) {
      shares += (j ? " / " : "") + fmt("%.0f %%", 100 * w.in_air_share[j]);
    }
    const auto other = [&](int g) {
      if (k >= wins[g].size()) return std::string("–");
      return fmt("%.3f", wins[g][k].speed) + ", " + fmt("%.3f", wins[g][k].duty_factor);
    };
    md << "| " << fmt("%.1f", w.start) << "–" << fmt("%.1f", w.start + kWindow) << " | "
       << fmt("%.3f", w.speed) << " | " << shares << " | " << fmt("%.3f", w.duty_factor) << " | "
       << other(1) << " | " << other(2) << " |\n";
  }
  // the figure: shares against speed above, duty factors below
  const fs::path data = fs::absolute(dir / "fig11-free-speed.txt");
  const fs::path png = fs::absolute(dir / "fig11-free-speed.png");
  write_file_atomically(data, [&](std::ostream& f) {
    for (int g = 0; g < 3; ++g) {
      f << "# " << (g == 0 ? "free" : g == 1 ? "creep" : "trot")
        << ": speed cycles share0 share1 share2 beta\n";
      for (const SpeedWindow& w : wins[g]) {
        f << format_number(w.speed) << ' ' << w.cycles;
        for (std::size_t k = 0; k < 3; ++k) {
          f << ' ' << format_number(k < w.in_air_share.size() ? w.in_air_share[k] : 0.0);
        }
        f << ' ' << format_number(w.duty_factor) << '\n';
      }
      f << "\n\n";
    }
  });
  std::string msg;
  const bool drawn = write_speed_figure(data, png, robot.name, msg);
  if (drawn) {
    md << "\n![one and two legs in the air against speed](" << link("fig11-free-speed.png")
       << ")\n\n";
  } else {
    md << "\n(no figure: " << msg << ")\n\n";
  }
  // the shares of the free gait's cycles below creep's top speed and at trot's
  const double creep_top = wins[1].empty() ? 0 : wins[1].back().speed;
  const double trot_top = wins[2].empty() ? 0 : wins[2].back().speed;
  const auto shares_where = [&](auto&& in_range) {
    std::vector<double> sum(3, 0.0);
    double cycles = 0;
    for (const SpeedWindow& w : wins[0]) {
      if (!in_range(w.speed)) continue;
      for (std::size_t j = 0; j < 3 && j < w.in_air_share.size(); ++j) {
        sum[j] += w.in_air_share[j] * w.cycles;
      }
      cycles += w.cycles;
    }
    for (double& x : sum) x = cycles > 0 ? x / cycles : 0.0;
    return sum;
  };
  const std::vector<double> slow =
      shares_where([&](double v) { return v > 0.02 && v < creep_top; });
  const std::vector<double> fast = shares_where([&](double v) { return v >= 0.98 * trot_top; });
  md << "In the windows between 0.02 m/s and creep's top speed (" << fmt("%.3f", creep_top)
     << " m/s) the free gait has one leg in the air in " << fmt("%.0f %%", 100 * slow[1])
     << " of the cycles, two in " << fmt("%.0f %%", 100 * slow[2]) << " and none in "
     << fmt("%.0f %%", 100 * slow[0]) << "; at 98 % of trot's top speed (" << fmt("%.3f", trot_top)
     << " m/s) and above, two in " << fmt("%.0f %%", 100 * fast[2]) << ", one in "
     << fmt("%.0f %%", 100 * fast[1]) << ".\n\n";
}

}  // namespace

std::vector<SpeedWindow> speed_windows(const RunLog& log, double window) {
  const int n = log.robot.leg_count();
  std::vector<SpeedWindow> out;
  for (const CycleRecord& r : log.rows) {
    // the cycle ending at t spans (t - dt, t]: its window is the one of its start
    const double start = r.t - log.robot.cycle_time;
    const auto k = static_cast<std::size_t>(std::max(0.0, std::floor(start / window + 1e-9)));
    if (k >= 1000000) break;
    if (out.size() <= k) out.resize(k + 1);
    SpeedWindow& w = out[k];
    if (w.in_air_share.empty()) w.in_air_share.assign(static_cast<std::size_t>(n) + 1, 0.0);
    int air = 0;
    for (int i = 0; i < n; ++i) air += r.out.legs[i].phase != Phase::kSupport;
    ++w.cycles;
    w.speed += std::abs(r.out.limited.v);
    w.in_air_share[static_cast<std::size_t>(air)] += 1;
    w.duty_factor += static_cast<double>(n - air) / n;
  }
  std::vector<SpeedWindow> kept;
  for (std::size_t k = 0; k < out.size(); ++k) {
    SpeedWindow w = out[k];
    if (w.cycles == 0) continue;
    w.start = static_cast<double>(k) * window;
    w.speed /= w.cycles;
    for (double& x : w.in_air_share) x /= w.cycles;
    w.duty_factor /= w.cycles;
    kept.push_back(std::move(w));
  }
  return kept;
}

int reproduce(const ReproduceOptions& opt) {
  // the paper's runs are creep, trot and pace: a robot that has them, checked before any output
  const Robot robot = load_robot_or_default(opt.robot);
  for (const char* gait : {"creep", "trot", "pace"}) {
    if (!builtin_gait(gait, robot)) {
      throw std::runtime_error("--robot: the paper's runs are creep, trot and pace; " + robot.name +
                               " (" + std::to_string(robot.leg_count()) + " legs) has no " + gait +
                               " (its gaits: " + known_names(builtin_gait_names(robot)) +
                               "; run them with `pedgait run --gait`)");
    }
  }
  const fs::path dir = opt.out;
  const fs::path scenarios = opt.scenarios.empty() ? source_dir() / "scenarios" : opt.scenarios;
  const fs::path report = opt.report.empty() ? dir / "reproduction.md" : opt.report;
  // a folder in the report's place: else refused only once every run is done
  if (fs::is_directory(report)) {
    throw std::runtime_error("--report: '" + report.string() + "' is a folder, not a file");
  }
  // both output folders checked before the runs
  prepare_output_dir(dir, "--out");
  const fs::path report_dir = fs::absolute(report).parent_path();
  prepare_output_dir(report_dir, "--report");
  // the paper's figures and numbers come from the paper's rules; the improved rules beside them
  const auto run = [&](const std::string& name, const std::string& gait, const std::string& sc,
                       PlannerRules rules = PlannerRules::kPaper) {
    RunRequest rq;
    rq.options.rules = rules;
    rq.gait = gait;
    rq.scenario = (scenarios / sc).string();
    rq.robot = opt.robot;
    rq.out = dir / name;
    rq.quiet = true;
    RunOutcome o = execute_run(rq);
    std::printf(
        "  %-14s %-6s %-18s mean speed %.3f m/s, violations %d, limit hits %d, "
        "stall %.2f s\n",
        name.c_str(), gait.c_str(), sc.c_str(), o.metrics.mean_speed,
        o.metrics.workspace_violations, o.metrics.limit_hits, o.metrics.stall_time);
    return o;
  };
  constexpr PlannerRules kImproved = PlannerRules::kImproved;
  std::printf("pedgait reproduce -> %s\n", dir.string().c_str());
  RunOutcome fig11 = run("fig11-trot", "trot", "paper-fig11.yaml");
  RunOutcome creep = run("fig12-creep", "creep", "paper-fig12.yaml");
  RunOutcome trot = run("fig12-trot", "trot", "paper-fig12.yaml");
  RunOutcome pace = run("fig12-pace", "pace", "paper-fig12.yaml");
  RunOutcome steady_creep = run("steady-creep", "creep", "straight-fast.yaml");
  RunOutcome steady_trot = run("steady-trot", "trot", "straight-fast.yaml");
  RunOutcome creep_i = run("fig12-creep-improved", "creep", "paper-fig12.yaml", kImproved);
  RunOutcome trot_i = run("fig12-trot-improved", "trot", "paper-fig12.yaml", kImproved);
  RunOutcome pace_i = run("fig12-pace-improved", "pace", "paper-fig12.yaml", kImproved);
  RunOutcome steady_trot_i = run("steady-trot-improved", "trot", "straight-fast.yaml", kImproved);

  // the robot of the runs (loaded above)
  const Comparison tc = compare_runs(trot.log, creep.log);
  const Comparison pc = compare_runs(pace.log, creep.log);
  const Comparison pt = compare_runs(pace.log, trot.log);
  const double bound = trot_speed_bound(robot);
  const double v_trot = steady_speed(steady_trot.log, 10),
               v_creep = steady_speed(steady_creep.log, 10);
  double stroke = INFINITY;
  for (int i = 0; i < robot.leg_count(); ++i)
    stroke = std::min(stroke, straight_stroke_through_reference(robot, i));

  // links from the report to the run folders
  const fs::path rel = fs::relative(fs::absolute(dir), report_dir);
  const auto link = [&](const std::string& p) { return (rel / p).generic_string(); };

  // Fig. 14: the first return after a command change in the trot run that lands short
  double short_t = -1, short_by = 0;
  std::string short_leg;
  for (std::size_t k = 1; k < trot.log.rows.size() && short_t < 0; ++k) {
    for (int i = 0; i < robot.leg_count(); ++i) {
      const LegOutput& a = trot.log.rows[k - 1].out.legs[i];
      if (a.phase == Phase::kSupport || trot.log.rows[k].out.legs[i].phase != Phase::kSupport) {
        continue;
      }
      const double miss = norm(Vec2{a.foot.x, a.foot.y} - a.target_landing_point);
      if (miss > 1e-3 && trot.log.rows[k].t > 17) {
        short_t = trot.log.rows[k].t;
        short_by = miss;
        short_leg = robot.legs[i].name;
        break;
      }
    }
  }
  std::string msg;
  const bool fig14 = short_t > 0 && write_window_figure(
                                        dir / "fig12-trot", robot.leg_names(), short_t - 2.5,
                                        short_t + 1.0, dir / "fig14-trot.png",
                                        "trot: a command change during a swing (cf. Fig. 14)", msg);

  std::ostringstream md;
  md << "# Reproduction of the paper's results\n\n"
     << "Regenerated by `pedgait reproduce --out " << dir.string()
     << "`: every figure and number below comes from the runs in this folder (kinematic "
        "simulation of "
     << robot.name << ", gait cycle " << fmt("%.0f", robot.cycle_time * 1000)
     << " ms). Each run folder holds `log.csv`, `summary.json`, `figures/` and `view.html`.\n\n";

  md << "## Speed against the creep gait (eqs. 23, 24)\n\n"
     << "| runs | K_s (straight, 0–10 s and 15–33 s) | K_r (yaw rate, 10–15, 20–25, 30–33 s) | "
        "mean speed ratio |\n|---|---|---|---|\n"
     << "| trot / creep | " << fmt("%.2f", tc.k_s) << " | " << fmt("%.2f", tc.k_r) << " | "
     << fmt("%.2f", tc.mean_speed_ratio) << " |\n"
     << "| pace / creep | " << fmt("%.2f", pc.k_s) << " | " << fmt("%.2f", pc.k_r) << " | "
     << fmt("%.2f", pc.mean_speed_ratio) << " |\n"
     << "| pace / trot | " << fmt("%.2f", pt.k_s) << " | " << fmt("%.2f", pt.k_r) << " | "
     << fmt("%.2f", pt.mean_speed_ratio) << " |\n\n"
     << "Returning two legs at a time makes trot and pace about three times as fast as creep "
        "on the same commands; pace's pairs are both-inner or both-outer legs when turning, so "
        "each pair takes its own limit and pace turns a little faster than trot.\n\n";

  md << "## Fig. 12: the same commands with creep, trot and pace\n\n";
  metrics_table(md, {{"fig12 creep", &creep}, {"fig12 trot", &trot}, {"fig12 pace", &pace}});
  md << "\nWhere the limited speed fell under 10 % of the command, and why (a stop that the "
        "rules force after a sudden change of direction, algorithm.md §7, is reported, not "
        "hidden):\n\n";
  stop_list(md, "creep", creep.metrics);
  stop_list(md, "trot", trot.metrics);
  stop_list(md, "pace", pace.metrics);
  md << "\n### The improved rules beside the paper's\n\n"
        "pedgait's default rules (`--rules improved`, algorithm.md §15) on the same commands: "
        "a foot being put down away from its target is counted where it will stand from the "
        "moment the command changes, and a return is cut short when landing where the feet are "
        "keeps the robot moving. The figures and numbers above are the paper's rules "
        "(`--rules paper`).\n\n";
  metrics_table(md, {{"fig12 creep, improved", &creep_i},
                     {"fig12 trot, improved", &trot_i},
                     {"fig12 pace, improved", &pace_i}});
  md << "\n";
  stop_list(md, "creep, improved", creep_i.metrics);
  stop_list(md, "trot, improved", trot_i.metrics);
  stop_list(md, "pace, improved", pace_i.metrics);
  md << "\nSteady straight top speed of trot (0.6 m/s commanded, mean after 10 s): "
     << fmt("%.4f", steady_speed(steady_trot_i.log, 10)) << " m/s with the improved rules, "
     << fmt("%.4f", steady_speed(steady_trot.log, 10)) << " m/s with the paper's.\n";
  md << "\nFrom top to bottom: speed and yaw rate (command dashed, limited solid), support "
        "pattern (a bar while a leg is in support, grey where all four are), normalized foot "
        "position l/l_max of each leg (rising in support, falling during its return).\n";
  for (const auto& [name, label] :
       {std::pair{"fig12-trot", "Fig. 12: trot"}, std::pair{"fig12-pace", "Fig. 15: pace"},
        std::pair{"fig12-creep", "Creep on the same commands"}}) {
    md << "\n### " << label << "\n\n![" << label << " on paper-fig12]("
       << link(std::string(name) + "/figures/overview.png") << ")\n\n![" << label << " path]("
       << link(std::string(name) + "/figures/path.png") << ")\n";
  }

  md << "\n## Fig. 11: trot under a slowly rising straight command\n\n"
     << "![fig11 trot](" << link("fig11-trot/figures/overview.png") << ")\n\n"
     << "Duty factor of leg FL per gait cycle against the mean limited speed of that cycle, "
        "measured, and eq. (22) with the measured stride period and return time:\n\n"
     << "| cycle start [s] | mean limited speed [m/s] | period [s] | return time [s] | β "
        "measured | β eq. (22) |\n|---|---|---|---|---|---|\n";
  for (const StrideSample& s : stride_samples(fig11.log, 0)) {
    md << "| " << fmt("%.2f", s.start) << " | " << fmt("%.3f", s.speed) << " | "
       << fmt("%.2f", s.period) << " | " << fmt("%.2f", s.return_time) << " | "
       << fmt("%.3f", s.duty_factor) << " | " << fmt("%.3f", s.duty_factor_eq22) << " |\n";
  }
  md << "\nAt low speed the trot is intermittent (β between 0.5 and 1, four-leg support between "
        "the returns); β falls as the speed rises until it reaches 0.5, where a return ends just "
        "as the other pair reaches its limit; beyond it the limited speed stays at "
     << fmt("%.3f", steady_speed(fig11.log, 38)) << " m/s while the command keeps rising.\n\n";

  md << "## Fig. 14: a command change during a swing\n\n";
  if (fig14) {
    md << "![fig14](" << link("fig14-trot.png") << ")\n\n"
       << "When the command changes while a pair swings, x_d moves but C_rt was fixed at the "
          "start of the swing, so the two feet no longer arrive together: the pair is put down "
          "when the first arrives and "
       << short_leg << " lands " << fmt("%.0f", 1000 * short_by)
       << " mm short of its target at t = " << fmt("%.2f", short_t)
       << " s. The paper accepts this; we count such returns (" << trot.metrics.incomplete_returns
       << " in the trot run, " << pace.metrics.incomplete_returns << " in pace).\n\n";
  } else {
    md << "No return of the trot run landed short of its target"
       << (msg.empty() ? "" : " (" + msg + ")") << ".\n\n";
  }
#ifdef PEDGAIT_HAVE_BASELINES
  if (opt.bench_count > 0) {
    baselines::BenchOptions bo;
    bo.count = opt.bench_count;
    bo.make = [&robot](const std::string& name) {
      RunOptions paper;
      paper.rules = PlannerRules::kPaper;  // the paper's numbers
      return make_gait(name, robot, paper);
    };
    for (const char* name : {"paper-fig11.yaml", "paper-fig12.yaml"}) {
      bo.scenarios.push_back(load_scenario((scenarios / name).string()));
    }
    const baselines::BenchTable table = baselines::run_bench(bo);
    md << "## Side by side: the PEDM gaits and the baselines\n\n"
       << "Every gait on the same " << opt.bench_count
       << " seeded random command sequences of 60 s (steps, ramps, reversals, spins, values "
          "beyond the limits) and on the paper's scenarios (`pedgait bench-gaits` gives the same "
          "table; the baselines are described in docs/baselines.md). The PEDM gaits answer a "
          "command change in the cycle that sees it and never drive a foot to its limit; the "
          "fixed-period baselines do not know the workspace, so the body has to stop at an edge "
          "until the legs recover, which shows as limit hits and stall time.\n\n";
    std::ostringstream tbl;
    baselines::write_bench_markdown(tbl, table);
    md << tbl.str() << "\n";
    std::printf("  bench-gaits    %d random sequences and the paper scenarios\n", opt.bench_count);
  }
#endif
  md << "## Table 1: top speed of straight walking\n\n"
     << "Straight command of 0.6 m/s (above every limit), mean limited speed after 10 s:\n\n"
     << "| gait | limited speed [m/s] | min stability margin [m] |\n|---|---|---|\n"
     << "| creep | " << fmt("%.4f", v_creep) << " | "
     << fmt("%.3f", steady_creep.metrics.min_stability_margin) << " |\n"
     << "| trot | " << fmt("%.4f", v_trot) << " | "
     << fmt("%.3f", steady_trot.metrics.min_stability_margin) << " |\n\n"
     << "Creep runs at " << fmt("%.2f", v_creep / v_trot)
     << " of trot (one return moves the body L/3 instead of L). The bound that follows from "
        "geometry: the shortest straight stroke through the reference point L = "
     << fmt("%.4f", stroke)
     << " m over T_up + L/v_r + T_down + T_cr = " << fmt("%.4f", stroke / bound) << " s gives "
     << fmt("%.4f", bound) << " m/s; steady trot runs at "
     << fmt("%+.2f %%", 100 * (v_trot / bound - 1))
     << " of it: a pair lifts at the start of the cycle in which t_m falls to T_cr, a little "
        "before its movable limit, so the swing is slightly shorter than L.\n\n";
  if (opt.free_seeds >= 0 && builtin_gait("free", robot)) {
    free_gait_section(
        md, dir, robot,
        [&](const std::string& name, const std::string& gait, const std::string& sc) {
          return run(name, gait, sc, kImproved);
        },
        creep_i, trot_i, pace_i, opt.free_seeds, link);
  }
  write_file_atomically(report, [&md](std::ostream& f) { f << md.str(); });
  std::printf("report: %s\n", report.string().c_str());
  return 0;
}

namespace {

void add_reproduce(CLI::App& app) {
  auto opt = std::make_shared<ReproduceOptions>();
  auto* sub = app.add_subcommand("reproduce", "the paper's runs, figures and report");
  sub->add_option("--out", opt->out, "output folder")->capture_default_str()->check(non_empty());
  sub->add_option("--report", opt->report, "the Markdown report (default OUT/reproduction.md)")
      ->check(non_empty());
  sub->add_option("--bench-count", opt->bench_count,
                  "random sequences of the side-by-side comparison (0: leave it out)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sub->add_option("--free-seeds", opt->free_seeds,
                  "random sequences of the free gait's section (0: paper-fig12 and fig11 only)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sub->add_option("--robot", opt->robot, "YAML robot file (default: built-in Chariot III)")
      ->check(non_empty());
  sub->add_option("--scenarios", opt->scenarios, "folder of the paper scenarios")
      ->check(non_empty());
  sub->callback([opt] {
    try {
      reproduce(*opt);
    } catch (const std::exception& e) {
      throw CLI::RuntimeError(report_error(e));
    }
  });
}

const Registration reproduce_cmd(30, add_reproduce);

}  // namespace
}  // namespace pedgait::cli
