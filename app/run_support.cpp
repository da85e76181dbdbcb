#include "run_support.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "figures.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/sim/scenario.hpp"
#if __has_include("viewer.hpp")
#include "viewer.hpp"
#define PEDGAIT_HAVE_VIEWER 1
#endif

namespace pedgait::cli {

namespace fs = std::filesystem;

fs::path source_dir() {
  return fs::path(PEDGAIT_SOURCE_DIR);
}

Robot load_robot_or_default(const std::string& path) {
  return path.empty() ? chariot3() : load_robot_yaml(path);
}

int report_error(const std::exception& e) {
  std::cerr << "pedgait: " << e.what() << '\n';
  return 2;
}

nlohmann::json robot_json(const Robot& r) {
  nlohmann::json legs = nlohmann::json::array();
  for (int i = 0; i < kLegCount; ++i) {
    const LegSpec& l = r.legs[i];
    const Sector s(l);
    legs.push_back({{"name", kLegNames[i]},
                    {"base", {l.base.x, l.base.y}},
                    {"inner_radius", l.workspace.inner_radius},
                    {"outer_radius", l.workspace.outer_radius},
                    {"angle_min", l.workspace.angle_min},
                    {"angle_max", l.workspace.angle_max},
                    {"lateral_sign", l.lateral_sign},
                    {"end_sign", l.end_sign},
                    {"reference_point", {s.reference_point().x, s.reference_point().y}}});
  }
  return {
      {"name", r.name},
      {"mass", r.mass},
      {"hip_height", r.hip_height},
      {"cycle_time", r.cycle_time},
      {"links",
       {{"hip_offset", r.links.hip_offset}, {"thigh", r.links.thigh}, {"shank", r.links.shank}}},
      {"wheels", {{"diameter", r.wheels.diameter}, {"tread", r.wheels.tread}}},
      {"return",
       {{"lift_height", r.ret.lift_height},
        {"lift_speed", r.ret.lift_speed},
        {"swing_speed", r.ret.swing_speed},
        {"place_speed", r.ret.place_speed},
        {"margin_time", r.ret.margin_time}}},
      {"legs", legs}};
}

nlohmann::json metrics_json(const RunMetrics& m) {
  nlohmann::json per_leg = nlohmann::json::object();
  for (int i = 0; i < kLegCount; ++i) {
    per_leg[kLegNames[i]] = {
        {"duty_factor", m.duty_factor[i]}, {"stride", m.stride[i]}, {"lifts", m.lifts[i]}};
  }
  const auto intervals = [](const std::vector<StallInterval>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const StallInterval& s : list) {
      a.push_back({{"start", s.start},
                   {"end", s.end},
                   {"leg", s.leg >= 0 ? kLegNames[s.leg] : ""},
                   {"reason", s.reason}});
    }
    return a;
  };
  return {{"duration", m.duration},
          {"distance", m.distance},
          {"mean_speed", m.mean_speed},
          {"mean_yaw_rate", m.mean_yaw_rate},
          {"mean_speed_ratio", m.mean_speed_ratio},
          {"lifts_per_metre", m.lifts_per_metre},
          {"limit_hits", m.limit_hits},
          {"stall_time", m.stall_time},
          {"stalls", intervals(m.stalls)},
          {"slow_time", m.slow_time},
          {"slowdowns", intervals(m.slowdowns)},
          {"incomplete_returns", m.incomplete_returns},
          {"incomplete_return_reasons",
           {{"forced_placing", m.incomplete_forced},
            {"swing_time_bound", m.incomplete_swing_bound},
            {"target_moved", m.incomplete_target_moved}}},
          {"longest_return", m.longest_return},
          {"longest_return_leg", m.longest_return_leg >= 0 ? kLegNames[m.longest_return_leg] : ""},
          {"longest_return_end", m.longest_return_end},
          {"air_time", m.air_time},
          {"forced_placings", m.forced_placings},
          {"workspace_violations", m.workspace_violations},
          {"max_violation", m.max_violation},
          {"min_stability_margin", m.min_stability_margin},
          {"mean_stability_margin", m.mean_stability_margin},
          {"max_support_slip", m.max_support_slip},
          {"legs", per_leg}};
}

nlohmann::json summary_json(const RunLog& log, const RunMetrics& m) {
  return {{"gait", log.gait},
          {"scenario", log.scenario},
          {"simulator", log.simulator},
          {"duration", m.duration},
          {"cycle_time", log.robot.cycle_time},
          {"cycles", log.rows.size()},
          {"robot", robot_json(log.robot)},
          {"metrics", metrics_json(m)}};
}

namespace {

// "[run] trot paper-fig12  45 %" on stderr, only for runs that take more than a second
class Progress {
 public:
  explicit Progress(std::string label, bool enabled)
      : label_(std::move(label)), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
  void operator()(double fraction) {
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed < 1.0 && fraction < 1.0) return;
    if (elapsed < 1.0 && !shown_) return;
    std::fprintf(stderr, "\r[run] %s %5.1f %%  %.1f s", label_.c_str(), 100 * fraction, elapsed);
    shown_ = true;
  }
  ~Progress() {
    if (shown_) std::fputc('\n', stderr);
  }

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
};

void print_summary(const RunOutcome& o, const std::string& notes) {
  const RunMetrics& m = o.metrics;
  std::printf("%s on %s (%s): %.2f s, %zu cycles, distance %.2f m\n", o.log.gait.c_str(),
              o.log.scenario.c_str(), o.log.simulator.c_str(), m.duration, o.log.rows.size(),
              m.distance);
  std::printf("  mean speed %.3f m/s (%.1f %% of the command), mean |yaw rate| %.3f rad/s\n",
              m.mean_speed, 100 * m.mean_speed_ratio, m.mean_yaw_rate);
  std::printf("  duty factor FL %.3f FR %.3f HL %.3f HR %.3f, lifts per metre %.2f\n",
              m.duty_factor[0], m.duty_factor[1], m.duty_factor[2], m.duty_factor[3],
              m.lifts_per_metre);
  std::printf(
      "  workspace violations %d, limit hits %d, stall time %.2f s, incomplete returns %d "
      "(forced placings %d), min stability margin %.3f m\n",
      m.workspace_violations, m.limit_hits, m.stall_time, m.incomplete_returns, m.forced_placings,
      m.min_stability_margin);
  if (m.incomplete_returns > 0) {
    std::printf("  incomplete returns: %d put down early, %d at the swing time bound, %d after the "
                "target moved\n",
                m.incomplete_forced, m.incomplete_swing_bound, m.incomplete_target_moved);
  }
  std::printf("  longest return %.2f s (%s, touched down at %.2f s), a group in the air %.1f %% of "
              "the time\n",
              m.longest_return, m.longest_return_leg >= 0 ? kLegNames[m.longest_return_leg] : "-",
              m.longest_return_end, m.duration > 0 ? 100 * m.air_time / m.duration : 0.0);
  for (const StallInterval& s : m.stalls) {
    std::printf("  stall %.2f-%.2f s: %s\n", s.start, s.end, s.reason.c_str());
  }
  for (const StallInterval& s : m.slowdowns) {
    std::printf("  below 10 %% of the command %.2f-%.2f s: %s\n", s.start, s.end, s.reason.c_str());
  }
  std::printf("  wrote %s/{log.csv,summary.json}%s\n", o.dir.string().c_str(), notes.c_str());
}

}  // namespace

RunOutcome execute_run(const RunRequest& rq) {
  // names first, then files
  const auto known = [](const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  const SimulatorFn* sim = find_simulator(rq.simulator);
  if (!sim) {
    throw std::runtime_error("--sim: simulator '" + rq.simulator +
                             "' is not available (built: " + known(simulator_names()) + ")");
  }
  const auto gaits = gait_names();
  if (std::find(gaits.begin(), gaits.end(), rq.gait) == gaits.end()) {
    throw std::runtime_error("--gait: unknown gait '" + rq.gait + "' (known: " + known(gaits) +
                             ")");
  }
  const Robot robot = load_robot_or_default(rq.robot);
  const Scenario scenario = load_scenario(rq.scenario);
  std::unique_ptr<GaitPlanner> planner = make_gait(rq.gait, robot, rq.options);

  RunOutcome o;
  {
    Progress progress(rq.gait + " " + scenario.name, !rq.quiet);
    o.log = (*sim)(*planner, scenario, rq.gait, rq.options, [&progress](double f) { progress(f); });
  }
  o.metrics = compute_metrics(o.log);
  o.dir = rq.out;
  fs::create_directories(o.dir);
  {
    std::ofstream f(o.dir / "log.csv");
    write_log_csv(f, o.log);
    if (!f) throw std::runtime_error((o.dir / "log.csv").string() + ": cannot be written");
  }
  {
    std::ofstream f(o.dir / "summary.json");
    f << summary_json(o.log, o.metrics).dump(2) << '\n';
  }
  std::string notes;
  if (rq.figures) {
    std::string msg;
    notes += write_figures(o.log, o.dir, msg) ? ", figures/" : "";
    if (notes.empty()) std::fprintf(stderr, "pedgait: %s\n", msg.c_str());
  }
#ifdef PEDGAIT_HAVE_VIEWER
  {
    std::string msg;
    if (write_view_html(o.dir, msg)) {
      notes += ", view.html";
    } else if (!rq.quiet) {
      std::fprintf(stderr, "pedgait: %s\n", msg.c_str());
    }
  }
#endif
  if (!rq.quiet) print_summary(o, notes);
  return o;
}

}  // namespace pedgait::cli
