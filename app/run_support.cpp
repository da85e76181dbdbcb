#include "run_support.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <new>
#include <optional>
#include <sstream>
#include <system_error>
#include <yaml-cpp/yaml.h>

#include "figures.hpp"
#include "json_depth.hpp"
#include "mcap_run.hpp"
#include "output_files.hpp"
#include "pedgait/errors.hpp"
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

namespace {

// a run folder's log.csv, there (a folder there is refused by the reader as one)
std::string run_log_path(const fs::path& run_dir) {
  const fs::path path = run_dir / "log.csv";
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) && !fs::is_directory(path, ec)) {
    throw std::runtime_error(run_dir.string() + ": no log.csv (a run folder of `pedgait run`)");
  }
  return path.string();
}

void require_rows(std::size_t rows, const std::string& path) {
  if (rows == 0) {
    throw InputError(path, 1, "row",
                     "no rows after the header (a run writes one per planner cycle)");
  }
}

}  // namespace

RunLog read_run_log(const fs::path& run_dir) {
  const std::string path = run_log_path(run_dir);
  RunLog log = read_log_csv(path);
  require_rows(log.rows.size(), path);
  return log;
}

void check_run_log(const fs::path& run_dir) {
  const std::string path = run_log_path(run_dir);
  require_rows(check_log_csv(path), path);
}

Robot load_robot_or_default(const std::string& path) {
  return path.empty() ? chariot3() : load_robot_yaml(path);
}

std::optional<nlohmann::json> read_summary_json(const fs::path& run_dir, std::string& problem) {
  const fs::path path = run_dir / "summary.json";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) {
    problem = "cannot read " + path.string();
    return std::nullopt;
  }
  if (!json_nests_within(text.view())) {
    problem = path.string() + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
    return std::nullopt;
  }
  try {
    return nlohmann::json::parse(text.view());
  } catch (const nlohmann::json::parse_error& e) {
    problem = path.string() + ": not valid JSON at byte " + std::to_string(e.byte);
    return std::nullopt;
  }
}

int report_error(const std::exception& e) {
  // the project's own messages (InputError and ConfigError are runtime errors) as they are;
  // a library's exception text never reaches the user: a message of our own instead
  std::string message;
  if (const auto* fs_error = dynamic_cast<const fs::filesystem_error*>(&e)) {
    message =
        fs_error->path1().string() + ": cannot be accessed (" + fs_error->code().message() + ")";
  } else if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr) {
    message = "out of memory";
  } else if ((dynamic_cast<const std::runtime_error*>(&e) != nullptr &&
              dynamic_cast<const std::system_error*>(&e) == nullptr) ||
             dynamic_cast<const std::invalid_argument*>(&e) != nullptr) {
    // the project's checks throw runtime errors and, for options, invalid_argument
    message = e.what();
  } else {
    message = "internal error (a bug: please report it with the command line that gave it)";
  }
  std::cerr << "pedgait: " << message << '\n';
  return 2;
}

int count_rejected_cycles(const RunLog& log) {
  int n = 0;
  for (const CycleRecord& r : log.rows) n += r.out.result != Result::kOk ? 1 : 0;
  return n;
}

std::string dump_json(const nlohmann::json& j) {
  // a byte that is not UTF-8 (a file name, say) becomes U+FFFD: the dump cannot fail half-way
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json robot_json(const Robot& r) {
  nlohmann::json legs = nlohmann::json::array();
  for (const LegSpec& l : r.legs) {
    const Sector s(l);
    legs.push_back({{"name", l.name},
                    {"base", {l.base.x, l.base.y}},
                    {"inner_radius", l.workspace.inner_radius},
                    {"outer_radius", l.workspace.outer_radius},
                    {"angle_min", l.workspace.angle_min},
                    {"angle_max", l.workspace.angle_max},
                    {"lateral_sign", l.lateral_sign},
                    {"end_sign", l.end_sign},
                    {"reference_point", {s.reference_point().x, s.reference_point().y}}});
  }
  // no wheels: {"present": false}; the axle's x only where it is not under the centre
  nlohmann::json wheels = {{"present", false}};
  if (r.wheels.present) {
    wheels = {{"diameter", r.wheels.diameter}, {"tread", r.wheels.tread}};
    if (r.wheels.axle_x != 0) wheels["axle_x"] = r.wheels.axle_x;
  }
  return {
      {"name", r.name},
      {"mass", r.mass},
      {"hip_height", r.hip_height},
      {"cycle_time", r.cycle_time},
      {"links",
       {{"hip_offset", r.links.hip_offset}, {"thigh", r.links.thigh}, {"shank", r.links.shank}}},
      {"wheels", wheels},
      {"return",
       {{"lift_height", r.ret.lift_height},
        {"lift_speed", r.ret.lift_speed},
        {"swing_speed", r.ret.swing_speed},
        {"place_speed", r.ret.place_speed},
        {"margin_time", r.ret.margin_time}}},
      {"legs", legs}};
}

nlohmann::json metrics_json(const RunMetrics& m, const Robot& robot) {
  const auto leg_name = [&](int i) { return i >= 0 ? robot.legs[i].name : std::string(); };
  nlohmann::json per_leg = nlohmann::json::object();
  for (int i = 0; i < robot.leg_count() && i < static_cast<int>(m.lifts.size()); ++i) {
    per_leg[robot.legs[i].name] = {
        {"duty_factor", m.duty_factor[i]}, {"stride", m.stride[i]}, {"lifts", m.lifts[i]}};
  }
  const auto intervals = [&](const std::vector<StallInterval>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const StallInterval& s : list) {
      a.push_back(
          {{"start", s.start}, {"end", s.end}, {"leg", leg_name(s.leg)}, {"reason", s.reason}});
    }
    return a;
  };
  nlohmann::json spikes = nlohmann::json::array();
  for (const SpeedSpike& s : m.spikes) {
    spikes.push_back({{"start", s.start},
                      {"t", s.t},
                      {"end", s.end},
                      {"before", s.before},
                      {"peak", s.peak},
                      {"after", s.after},
                      {"leg", leg_name(s.leg)},
                      {"reason", s.reason}});
  }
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
          {"stop_count", m.stop_count()},
          {"stop_time", m.stop_time},
          {"stops", intervals(m.stops)},
          {"spike_count", m.spike_count()},
          {"spikes", spikes},
          {"incomplete_returns", m.incomplete_returns},
          {"incomplete_return_reasons",
           {{"forced_placing", m.incomplete_forced},
            {"early_placing", m.incomplete_early},
            {"swing_time_bound", m.incomplete_swing_bound},
            {"target_moved", m.incomplete_target_moved}}},
          {"longest_return", m.longest_return},
          {"longest_return_leg", leg_name(m.longest_return_leg)},
          {"longest_return_end", m.longest_return_end},
          {"air_time", m.air_time},
          {"legs_in_air_time", m.legs_in_air_time},
          {"lifts_together", m.lifts_together},
          {"lift_reasons", m.lift_reasons},
          {"forced_placings", m.forced_placings},
          {"lifted_again", m.lifts_again},
          {"workspace_violations", m.workspace_violations},
          {"max_violation", m.max_violation},
          {"min_stability_margin", m.min_stability_margin},
          {"mean_stability_margin", m.mean_stability_margin},
          {"max_support_slip", m.max_support_slip},
          {"legs", per_leg}};
}

nlohmann::json summary_json(const RunLog& log, const RunMetrics& m) {
  return summary_json(log, m, log.rows.size(), count_rejected_cycles(log));
}

nlohmann::json summary_json(const RunLog& log, const RunMetrics& m, std::size_t cycles,
                            int rejected) {
  nlohmann::json checks = nlohmann::json::object();
  for (const auto& [name, value] : log.simulator_checks) checks[name] = value;
  return {{"gait", log.gait},
          {"scenario", log.scenario},
          {"simulator", log.simulator},
          {"duration", m.duration},
          {"cycle_time", log.robot.cycle_time},
          {"cycles", cycles},
          {"rejected_cycles", rejected},
          {"robot", robot_json(log.robot)},
          {"metrics", metrics_json(m, log.robot)},
          {"simulator_checks", checks},
          {"problems", log.problems}};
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
              o.log.scenario.c_str(), o.log.simulator.c_str(), m.duration, o.cycles, m.distance);
  std::printf("  mean speed %.3f m/s (%.1f %% of the command), mean |yaw rate| %.3f rad/s\n",
              m.mean_speed, 100 * m.mean_speed_ratio, m.mean_yaw_rate);
  std::printf("  duty factor");
  for (std::size_t i = 0; i < m.duty_factor.size(); ++i) {
    std::printf(" %s %.3f", o.log.robot.legs[i].name.c_str(), m.duty_factor[i]);
  }
  std::printf(", lifts per metre %.2f\n", m.lifts_per_metre);
  if (o.log.gaits.size() > 1) {
    std::string gaits;
    for (const std::string& g : o.log.gaits) gaits += (gaits.empty() ? "" : ", ") + g;
    std::printf("  gaits in force: %s\n", gaits.c_str());
  }
  std::printf(
      "  workspace violations %d, limit hits %d, stall time %.2f s, incomplete returns %d "
      "(forced placings %d), min stability margin %.3f m\n",
      m.workspace_violations, m.limit_hits, m.stall_time, m.incomplete_returns, m.forced_placings,
      m.min_stability_margin);
  if (m.incomplete_returns > 0) {
    std::printf(
        "  incomplete returns: %d put down early by the lift rule, %d by the improved rules, %d at "
        "the swing time bound, %d after the target moved\n",
        m.incomplete_forced, m.incomplete_early, m.incomplete_swing_bound,
        m.incomplete_target_moved);
  }
  std::printf(
      "  longest return %.2f s (%s, touched down at %.2f s), a group in the air %.1f %% of "
      "the time\n",
      m.longest_return,
      m.longest_return_leg >= 0 ? o.log.robot.legs[m.longest_return_leg].name.c_str() : "-",
      m.longest_return_end, m.duration > 0 ? 100 * m.air_time / m.duration : 0.0);
  if (m.duration > 0 && m.legs_in_air_time.size() > 2) {
    std::printf("  legs in the air:");
    const char* sep = " ";
    for (std::size_t k = 0; k < m.legs_in_air_time.size(); ++k) {
      if (m.legs_in_air_time[k] > 0) {
        std::printf("%s%zu for %.1f %%", sep, k, 100 * m.legs_in_air_time[k] / m.duration);
        sep = ", ";
      }
    }
    std::printf(" of the time\n");
  }
  for (const StallInterval& s : m.stalls) {
    std::printf("  stall %.2f-%.2f s: %s\n", s.start, s.end, s.reason.c_str());
  }
  for (const StallInterval& s : m.slowdowns) {
    std::printf("  below 10 %% of the command %.2f-%.2f s: %s\n", s.start, s.end, s.reason.c_str());
  }
  for (const StallInterval& s : m.stops) {
    std::printf("  stop %.2f-%.2f s (%.2f s): %s\n", s.start, s.end, s.end - s.start,
                s.reason.c_str());
  }
  for (const SpeedSpike& s : m.spikes) {
    std::printf("  speed spike %.3f -> %.3f -> %.3f m/s at %.2f s (%.2f-%.2f s), fell: %s\n",
                s.before, s.peak, s.after, s.t, s.start, s.end, s.reason.c_str());
  }
  if (o.rejected > 0) {
    std::printf(
        "  rejected cycles %d of %zu (a command that is not finite: the robot held still)\n",
        o.rejected, o.cycles);
  }
  for (const std::string& p : o.log.problems) std::printf("  problem: %s\n", p.c_str());
  std::printf("  wrote %s/{log.csv,summary.json}%s\n", o.dir.string().c_str(), notes.c_str());
}

}  // namespace

std::string known_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

namespace {

// the gait a run starts in: the command line's, else the scenario's at t = 0 (a gait change at
// t = 0, else its `gait:`): a registered planner (the baselines), a PEDM gait built in for the
// robot, or a gait file. The changes at t = 0 are taken out of the scenario: the run starts in
// the last of them, or in --gait, which overrides them (docs/robots.md); the later ones stay.
struct RunGait {
  std::string name;  // as the run names it: the registered name or the PEDM gait's name
  std::unique_ptr<GaitPlanner> planner;
};
// The planner settings that the run's options give (touchdown depth against the robot's hips;
// the bounds, in their ranges by check_run_options), checked once before any gait is made: an
// error is named by its option, not blamed on the gait it would have been built for.
void check_planner_options(const RunOptions& options, const Robot& robot) {
  try {
    validate_settings(planner_config(GaitSpec{}, robot, options));
  } catch (const ConfigError& e) {
    if (e.field() != "touchdown_depth") throw;
    throw OptionError("--touchdown-depth",
                      format_number(options.touchdown_depth) + " m is too deep for " + robot.name +
                          ": " + std::string(e.what()).substr(e.field().size() + 2) +
                          ", hip_height " + format_number(robot.hip_height) + " m");
  }
}

RunGait resolve_run_gait(const RunRequest& rq, const RunOptions& options, Scenario& scenario,
                         const Robot& robot) {
  const auto make = [&](const std::string& g) -> RunGait {
    if (is_registered_gait(g)) return {g, make_gait(g, robot, options)};
    const GaitSpec spec = resolve_gait(g, robot);
    return {spec.name, make_pedm(spec, robot, options)};
  };
  // the changes the run's first cycle would request (run_simulation: at or before 0 + 1e-9 s)
  auto& changes = scenario.gait_changes;
  const auto later = std::find_if(changes.begin(), changes.end(),
                                  [](const GaitChange& c) { return c.t > 1e-9; });
  std::optional<GaitChange> at_start;
  if (later != changes.begin()) at_start = *(later - 1);
  changes.erase(changes.begin(), later);
  if (!rq.gait.empty()) {
    try {
      return make(rq.gait);
    } catch (const ConfigError& e) {
      // a gait that does not fit the robot: named by the flag that gave it (the robot by name
      // in the message)
      if (e.field() != "gait") throw OptionError("--gait " + rq.gait, e.what());
      throw OptionError("--gait", std::string(e.what()).substr(6) +
                                      "; registered: " + known_names(gait_names(robot)));
    }
  }
  if (at_start) {
    try {
      return make(scenario_gait_path(scenario, at_start->gait));
    } catch (const ConfigError& e) {
      const SourceLine& at = at_start->source;
      throw InputError(
          at.file, at.line, at.field.empty() ? "gait" : at.field,
          std::string(e.what()).substr(e.field().size() + 2) +
              (e.field() == "gait" ? "; registered: " + known_names(gait_names(robot)) : ""));
    }
  }
  if (!scenario.gait) {
    throw OptionError("--gait", "required (the scenario " + rq.scenario +
                                    " names no gait: give --gait, 'gait:' in the scenario or a "
                                    "gait in its first row, at t = 0)");
  }
  try {
    return make(scenario_gait_path(scenario, *scenario.gait));
  } catch (const ConfigError& e) {
    const SourceLine& at = scenario.gait_source;
    throw InputError(
        at.file, at.line, "gait",
        std::string(e.what()).substr(e.field().size() + 2) +
            (e.field() == "gait" ? "; registered: " + known_names(gait_names(robot)) : ""));
  }
}

// the robot of a run: --robot, else the scenario's robot file, else Chariot III
Robot resolve_robot(const RunRequest& rq, const Scenario& scenario) {
  if (!rq.robot.empty()) return load_robot_yaml(rq.robot);
  const std::string path = scenario_robot_path(scenario);
  if (path.empty()) return chariot3();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    const SourceLine& at = scenario.robot_source;
    throw InputError(
        at.file, at.line, "robot",
        "cannot open the robot file '" + path + "' (relative to the scenario's folder)");
  }
  return load_robot_yaml(path);
}

}  // namespace

namespace {

// Throws a ConfigError about a field of the run's robot as an InputError at the field's line of the
// robot's file (the file's first line when the field is not written there: its default was
// taken); of the built-in Chariot III, a runtime error naming it.
[[noreturn]] void throw_robot_file_error(const std::string& path, const ConfigError& e,
                                         const std::string& simulator) {
  const std::string what = std::string(e.what()).substr(e.field().size() + 2);
  if (path.empty()) {
    throw std::runtime_error("the built-in Chariot III: " + e.field() + ": " + what + " (--sim " +
                             simulator + ")");
  }
  int line = 1;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (root.IsMap() && root[e.field()]) line = root[e.field()].Mark().line + 1;
  } catch (const YAML::Exception&) {
    // the file loaded as a robot already: its first line then
  }
  throw InputError(path, line, e.field(), what + " (--sim " + simulator + ")");
}

// The files a run writes in its folder: a pipe, a device or a socket of that name would take the
// file as it is written (a pipe with no reader holds the run for ever), a folder could not be
// replaced, and one of the run's inputs there would be written over: refused before the run.
void check_output_files(const RunRequest& rq, const InputFiles& inputs) {
  std::vector<std::string> names = {"log.csv", "summary.json", "view.html"};
  if (rq.mcap) names.emplace_back("run.mcap");
  for (const std::string& name : names) {
    const fs::path out = rq.out / name;
    if (const SpecialFile kind = special_file_kind(out.string()); kind != SpecialFile::kNone) {
      throw OptionError("--out", "'" + out.string() + "' is " + special_file_name(kind) +
                                     ", not a file the run may replace");
    }
    refuse_writing_over(out, inputs, "--out", "the run's", "the run");
  }
  // the figures' folder is replaced whole: no input may lie in it, and it must be a folder
  if (!rq.figures) return;
  const fs::path figures = rq.out / "figures";
  std::error_code ec;
  const fs::file_status st = fs::status(figures, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    throw OptionError("--out", "'" + figures.string() +
                                   "' is not a folder: the run's figures would replace it");
  }
  const fs::path inside = fs::weakly_canonical(figures, ec);
  for (const auto& [what, in] : inputs) {
    const fs::path at = fs::weakly_canonical(in, ec);
    if (ec || inside.empty()) continue;
    const auto [end, rest] = std::mismatch(inside.begin(), inside.end(), at.begin(), at.end());
    if (end == inside.end()) {
      throw OptionError("--out", "the run's " + what + " (" + in + ") lies in '" +
                                     figures.string() + "', which the run's figures replace");
    }
  }
}

// a run made ready: every name, file and option checked, the output folder too when asked
struct PreparedRun {
  RunOptions options;
  Scenario scenario;
  std::string gait;
  long cycles = 0;
  std::unique_ptr<GaitPlanner> planner;
  std::unique_ptr<Simulator> simulator;
};

// The input files of a run (what each is, its path): its scenario, the scenario's command
// table, the robot file and the gait files of the run and of the scenario's gait changes.
InputFiles run_inputs(const RunRequest& rq, const Scenario& scenario) {
  InputFiles inputs = {{"scenario", rq.scenario}};
  if (!scenario.table_file.empty()) inputs.emplace_back("command table", scenario.table_file);
  const std::string robot_file = rq.robot.empty() ? scenario_robot_path(scenario) : rq.robot;
  if (!robot_file.empty()) inputs.emplace_back("robot file", robot_file);
  if (names_gait_file(rq.gait)) inputs.emplace_back("gait file", rq.gait);
  if (scenario.gait && names_gait_file(*scenario.gait)) {
    inputs.emplace_back("gait file", scenario_gait_path(scenario, *scenario.gait));
  }
  for (const GaitChange& c : scenario.gait_changes) {
    if (names_gait_file(c.gait)) inputs.emplace_back("gait file", scenario_gait_path(scenario, c.gait));
  }
  return inputs;
}

PreparedRun prepare_run(const RunRequest& rq, bool check_out) {
  // names first, then files, then the output folder: all before the run
  const SimulatorInfo& sim = require_simulator(rq.simulator);
  check_run_options(rq.options);
  PreparedRun p;
  p.options = rq.options;
  apply_planner_options(p.options, sim);
  if (sim.check) sim.check(p.options);
  p.scenario = load_scenario(rq.scenario);
  // the run's input files, which no output may write over: gathered for a run that checks its
  // outputs, before the gait changes at t = 0 are taken out of the scenario
  const InputFiles inputs = check_out ? run_inputs(rq, p.scenario) : InputFiles{};
  const Robot robot = resolve_robot(rq, p.scenario);
  check_planner_options(p.options, robot);
  RunGait run_gait = resolve_run_gait(rq, p.options, p.scenario, robot);
  p.gait = run_gait.name;
  if (rq.acceleration_bounds_given && is_registered_gait(p.gait)) {
    throw OptionError("--max-acceleration, --max-yaw-acceleration",
                      "apply to the PEDM gaits (built in or from a file) only, not to '" + p.gait +
                          "'");
  }
  p.cycles = run_cycles(p.scenario, robot.cycle_time);  // a run too long is an input error
  if (p.cycles == 0) {
    // shorter than one planner cycle: nothing to simulate, and no file worth writing
    const SourceLine& at = p.scenario.duration_source;
    throw InputError(at.file.empty() ? p.scenario.file : at.file, at.line,
                     at.field.empty() ? "duration" : at.field,
                     "the run lasts " + format_number(p.scenario.duration) +
                         " s, less than one planner cycle (" + format_number(robot.cycle_time) +
                         " s): nothing to simulate");
  }
  if (check_out) {
    prepare_output_dir(rq.out, "--out");
    check_output_files(rq, inputs);
  }
  p.planner = std::move(run_gait.planner);
  try {
    p.simulator = sim.make(p.planner->robot(), p.options);
  } catch (const ConfigError& e) {
    // a robot the simulator cannot model (the physics simulation's steps): named in its file
    throw_robot_file_error(rq.robot.empty() ? scenario_robot_path(p.scenario) : rq.robot, e,
                           rq.simulator);
  }
  return p;
}

// a run in which the planner rejected every cycle did not run
void check_not_all_rejected(const RunRequest& rq, std::size_t cycles, int rejected) {
  if (cycles > 0 && rejected == static_cast<int>(cycles)) {
    throw std::runtime_error(rq.scenario + ": every cycle of the run (" + std::to_string(rejected) +
                             ") was rejected: the command was not finite; nothing written");
  }
}

void finish_summary(RunOutcome& o, const PreparedRun& p) {
  o.summary = summary_json(o.log, o.metrics, o.cycles, o.rejected);
  // the rules of a PEDM gait (algorithm.md §15); the baselines have their own
  if (!is_registered_gait(p.gait)) o.summary["rules"] = rules_name(p.options.rules);
}

// The outputs of a run as it goes: log.csv and view.html (the same text), the figures' data, the
// metrics and the counts; nothing of a row is kept.
class OutputSink final : public RunSink {
 public:
  OutputSink(const RunRequest& rq, const Robot& robot, long cycles)
      : log_csv_(rq.out / "log.csv"), metrics_(robot), total_cycles_(cycles), quiet_(rq.quiet) {
    if (rq.mcap) mcap_path_ = rq.out / "run.mcap";
    also_ = rq.also;
    if (rq.figures) figures_ = std::make_unique<FigureWriter>(rq.out, robot, cycles);
#ifdef PEDGAIT_HAVE_VIEWER
    view_ = std::make_unique<ViewWriter>(rq.out);
    // a long run's page carries a compact copy of the log
    view_decimals_ = view_log_decimals(static_cast<std::size_t>(cycles));
    if (view_decimals_ >= 0) view_->set_log_decimals(view_decimals_);
#endif
  }

  void add(const RunLog& run, const CycleRecord& r) override {
    if (cycles_ == 0) {
      // the header once the first cycle's gait is known (the `gait` column)
      line_ = log_header(run) + '\n';
      put_text(line_);
      start_mcap(run);
    }
    if (mcap_) {
      mcap_->add(run, r);
      if (cycles_ + 1 == kMcapProbe) check_mcap_room();
    }
    line_.clear();
    append_log_row(line_, run, r);
#ifdef PEDGAIT_HAVE_VIEWER
    if (view_decimals_ >= 0) {
      log_csv_.write(line_);
      view_line_.clear();
      append_log_row(view_line_, run, r, view_decimals_);
      view_->add_log_text(view_line_);
    } else {
      put_text(line_);
    }
#else
    put_text(line_);
#endif
    metrics_.add(r);
    if (also_) also_->add(run, r);
    if (figures_) figures_->add(r);
    ++cycles_;
    rejected_ += r.out.result != Result::kOk ? 1 : 0;
    // a full disk shows early rather than after a long run
    if ((cycles_ & 1023U) == 0) log_csv_.check();
  }

  // A run of no cycle: log.csv and the page still have the header (as write_log_csv writes it).
  void finish_empty(const RunLog& run) {
    if (cycles_ == 0) {
      put_text(log_header(run) + '\n');
      start_mcap(run);
    }
  }
  // run.mcap, with --mcap
  RunMcapStream* mcap() { return mcap_.get(); }
  AtomicFile& log_csv() { return log_csv_; }
  MetricsBuilder& metrics() { return metrics_; }
  FigureWriter* figures() { return figures_.get(); }
#ifdef PEDGAIT_HAVE_VIEWER
  ViewWriter& view() { return *view_; }
#endif
  std::size_t cycles() const { return cycles_; }
  int rejected() const { return rejected_; }

 private:
  void put_text(const std::string& text) {
    log_csv_.write(text);
#ifdef PEDGAIT_HAVE_VIEWER
    view_->add_log_text(text);
#endif
  }

  // A run's MCAP grows by about 14 kB a cycle: from its first cycles, the whole file is
  // foreseen; one that the disk cannot hold stops the run now (nothing written), rather than
  // hours later, and a large one is announced.
  static constexpr std::size_t kMcapProbe = 1024;
  void check_mcap_room() const {
    if (total_cycles_ <= static_cast<long>(2 * kMcapProbe)) return;
    const double per_cycle = static_cast<double>(mcap_->size()) / kMcapProbe;
    const double whole = per_cycle * static_cast<double>(total_cycles_);
    const auto gb = [](double bytes) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2f GB", bytes / 1e9);
      return std::string(buf);
    };
    std::error_code ec;
    const fs::space_info space = fs::space(mcap_path_.parent_path(), ec);
    const double left = whole - static_cast<double>(mcap_->size());
    if (!ec && left > static_cast<double>(space.available)) {
      throw std::runtime_error(mcap_path_.string() + ": would need about " + gb(whole) + " (" +
                               std::to_string(total_cycles_) + " cycles), and the disk has " +
                               gb(static_cast<double>(space.available)) +
                               " free: nothing written (drop --mcap, or export-mcap a shorter "
                               "run)");
    }
    if (whole > 1e9 && !quiet_) {
      std::fprintf(stderr, "pedgait: %s will be about %s (%ld cycles)\n", mcap_path_.c_str(),
                   gb(whole).c_str(), total_cycles_);
    }
  }

  void start_mcap(const RunLog& run) {
    if (!mcap_path_.empty() && !mcap_) mcap_ = std::make_unique<RunMcapStream>(run, mcap_path_);
  }

  AtomicFile log_csv_;
  fs::path mcap_path_;  // empty: no MCAP
  std::unique_ptr<RunMcapStream> mcap_;
  RunSink* also_ = nullptr;
  MetricsBuilder metrics_;
  long total_cycles_ = 0;
  bool quiet_ = false;
  std::unique_ptr<FigureWriter> figures_;
#ifdef PEDGAIT_HAVE_VIEWER
  std::unique_ptr<ViewWriter> view_;
  int view_decimals_ = -1;
  std::string view_line_;
#endif
  std::string line_;
  std::size_t cycles_ = 0;
  int rejected_ = 0;
};

}  // namespace

RunOutcome simulate_run(const RunRequest& rq, bool check_out) {
  PreparedRun p = prepare_run(rq, check_out);
  // the metrics and counts on the fly, the rows kept when asked
  class MemorySink final : public RunSink {
   public:
    MemorySink(const Robot& robot, RunSink* also) : metrics(robot), also_(also) {}
    void add(const RunLog& run, const CycleRecord& r) override {
      metrics.add(r);
      ++cycles;
      rejected += r.out.result != Result::kOk ? 1 : 0;
      if (also_) also_->add(run, r);
    }
    MetricsBuilder metrics;
    std::size_t cycles = 0;
    int rejected = 0;

   private:
    RunSink* also_;
  } sink(p.planner->robot(), rq.also);
  RunOutcome o;
  {
    Progress progress(p.gait + " " + p.scenario.name, !rq.quiet);
    o.log = run_simulation(*p.planner, *p.simulator, p.scenario, p.gait, sink,
                           [&progress](double f) { progress(f); }, rq.keep_rows);
  }
  o.cycles = sink.cycles;
  o.rejected = sink.rejected;
  check_not_all_rejected(rq, o.cycles, o.rejected);
  o.metrics = sink.metrics.finish();
  finish_summary(o, p);
  return o;
}

RunOutcome execute_run(const RunRequest& rq) {
  PreparedRun p = prepare_run(rq, true);
  RunOutcome o;
  o.dir = rq.out;
  // every output is written as the run goes, under a temporary name until it is complete
  OutputSink sink(rq, p.planner->robot(), p.cycles);
  {
    Progress progress(p.gait + " " + p.scenario.name, !rq.quiet);
    o.log = run_simulation(*p.planner, *p.simulator, p.scenario, p.gait, sink,
                           [&progress](double f) { progress(f); }, rq.keep_rows);
  }
  o.cycles = sink.cycles();
  o.rejected = sink.rejected();
  check_not_all_rejected(rq, o.cycles, o.rejected);
  o.metrics = sink.metrics().finish();
  finish_summary(o, p);
  sink.finish_empty(o.log);
  // the MCAP first: its summary is the last write that may fail for want of room, and a run
  // whose MCAP fails leaves neither it nor the log and summary of the run (the log's commit
  // failing after it would leave the new run.mcap beside an older run's files)
  std::string notes;
  if (RunMcapStream* mcap = sink.mcap()) {
    mcap->commit();
    notes += ", run.mcap";
  }
  sink.log_csv().commit();
  const std::string summary = dump_json(o.summary);
  write_file_atomically(o.dir / "summary.json", [&](std::ostream& f) { f << summary << '\n'; });
  std::string failures;  // outputs that could not be written; the run is then an error
  // the outputs this run should have written and did not (failed, or not reached after a
  // failure): an earlier run's of those names are not of this run
  bool figures_stale = false, view_stale = false;
  if (FigureWriter* figures = sink.figures()) {
    std::string msg;
    switch (figures->finish(o.log, msg)) {
      case FiguresResult::kWritten:
        notes += ", figures/";
        break;
      case FiguresResult::kNoGnuplot:  // this run's data and script are there
        std::fprintf(stderr, "pedgait: %s\n", msg.c_str());
        break;
      case FiguresResult::kFailed:
        failures = msg;
        figures_stale = true;
        break;
    }
  }
#ifdef PEDGAIT_HAVE_VIEWER
  // the page not reached after a failure, where the build can write one
  if (!failures.empty()) view_stale = !find_viewer_html().empty();
  if (failures.empty()) {
    std::string msg;
    if (sink.view().finish(o.summary, msg)) {
      notes += ", view.html";
    } else if (find_viewer_html().empty()) {
      if (!rq.quiet) std::fprintf(stderr, "pedgait: %s\n", msg.c_str());
    } else {
      failures = msg;
      view_stale = true;
    }
  }
#endif
  if (!rq.keep_rows) o.log.rows.clear();
  if (!failures.empty()) {
    // the outputs of an earlier run in the folder that this one should have replaced and did
    // not are not of its log: removed, so that the folder holds one run (a run.mcap asked for
    // is written before the log)
    std::vector<std::string> removed;
    std::error_code ec;
    if (figures_stale && fs::is_directory(fs::symlink_status(o.dir / "figures", ec)) &&
        fs::remove_all(o.dir / "figures", ec) > 0 && !ec) {
      removed.emplace_back("figures/");
    }
    if (view_stale && fs::is_regular_file(fs::symlink_status(o.dir / "view.html", ec)) &&
        fs::remove(o.dir / "view.html", ec) && !ec) {
      removed.emplace_back("view.html");
    }
    std::string earlier;
    for (std::size_t k = 0; k < removed.size(); ++k) {
      earlier += (k == 0 ? "" : k + 1 == removed.size() ? " and " : ", ") + removed[k];
    }
    throw std::runtime_error(failures + " (" + (o.dir / "log.csv").string() +
                             " and summary.json were written" +
                             (earlier.empty() ? "" : "; the earlier run's " + earlier +
                                                         " were removed: they were not of this run") +
                             ")");
  }
  if (!rq.quiet) print_summary(o, notes);
  if (rq.strict && !o.log.problems.empty()) {
    throw std::runtime_error("--strict: the " + o.log.simulator + " run broke " +
                             std::to_string(o.log.problems.size()) +
                             " of its checks, first: " + o.log.problems.front() + " (see " +
                             (o.dir / "summary.json").string() + ")");
  }
  return o;
}

}  // namespace pedgait::cli
