// pedgait serve: the planner and a simulation (kinematic, or the ODE physics when built) in real
// time (one planner cycle every cycle_time), the viewer served on 127.0.0.1, commands from the
// page, the state streamed back as Server-Sent Events (one log.csv row per cycle). The HTTP server
// is cpp-httplib behind a gate that slow, large or foreign requests cannot get past
// (guarded_server.hpp).
//
// Safety: the robot is commanded to zero when no command came for command_timeout seconds, or
// when no viewer is connected (spec: a stopped or disconnected client stops the robot).
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "pedgait/sim/run_log.hpp"
#include "pedgait/sim/simulator.hpp"
#include "registry.hpp"
#include "flag_checks.hpp"
#include "run_support.hpp"
#include "viewer.hpp"

#if PEDGAIT_HAVE_HTTPLIB
#include "guarded_server.hpp"
#endif

namespace pedgait::cli {
namespace {

struct ServeOptions {
  std::string gait = "trot";
  bool gait_given = false;  // --gait was given
  std::string sim = "kinematic";
  std::string robot_file;  // empty: Chariot III
  int port = 8080;
  double duration = 0;           // [s] of serving; 0: until interrupted
  double command_timeout = 0.5;  // [s] without a command -> command zero
  PlannerRules rules = PlannerRules::kImproved;
};

using Clock = std::chrono::steady_clock;
constexpr int kMaxStreams = 4;           // viewers at once (each holds a server thread)
constexpr double kGaitSwitchWait = 3.0;  // [s] at most to come to rest before a gait switch

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) {
  g_interrupted = true;
}

// The live robot: a planner and its simulator (from the registry), stepped by the real-time
// loop, commanded and observed from the server's threads. The loop's thread alone touches the
// planner, the simulator and the text of the rows; what the server's threads read or write sits
// behind one mutex, held only for a bounded copy (a command, the latest cycle's output, a pointer
// to its row's text): neither a physics step nor a row's text is made under it.
class LiveSession {
 public:
  LiveSession(const Robot& robot, const std::string& gait, const std::string& sim,
              double command_timeout, PlannerRules rules)
      : robot_(robot), sim_name_(sim), sim_(require_simulator(sim)), timeout_(command_timeout) {
    options_.rules = rules;
    apply_planner_options(options_, sim_);
    log_.robot = robot;
    log_.simulator = sim;
    start_gait(gait);
    log_.extra_columns = simulator_->extra_columns();
    log_.gaits = {std::string(planner_->gait_name())};
    header_ = log_header(log_);
    gait_ = gait;
    publish_start();
  }

  // header of the streamed rows: the columns of log.csv
  const std::string& header() const { return header_; }

  void set_command(Twist u) {
    std::lock_guard lock(mutex_);
    requested_ = u;
    last_command_ = Clock::now();
    have_command_ = true;
  }

  // A PEDM gait (built in for the robot) is taken over by the running planner once no leg is in
  // the air, the robot moving on (algorithm.md §14); a switch to or from a baseline brings the
  // robot to rest and starts a new planner and simulator.
  bool request_gait(const std::string& name, std::string& error) {
    std::optional<GaitSpec> spec;
    try {
      if (is_registered_gait(name)) {
        make_gait(name, robot_, options_);  // the baseline can drive this robot
      } else {
        spec = builtin_gait(name, robot_);
        if (!spec) throw ConfigError("gait", "unknown gait '" + name + "'");
        validate(*spec, robot_);
      }
    } catch (const std::exception& e) {
      error = std::string(e.what()).rfind("gait: ", 0) == 0 ? std::string(e.what()).substr(6)
                                                            : std::string(e.what());
      return false;
    }
    std::lock_guard lock(mutex_);
    handed_over_ = false;  // a newer request replaces one handed over (the planner's too)
    if (name != gait_) {
      pending_gait_ = name;
      pending_spec_ = std::move(spec);
      pending_since_ = Clock::now();
    } else {
      pending_gait_.clear();  // back to the gait in force
      pending_spec_.reset();
      if (planner_changes_gait_) pending_spec_ = builtin_gait(name, robot_);
      if (pending_spec_) pending_gait_ = name;
    }
    return true;
  }

  void stream_opened() {
    std::lock_guard lock(mutex_);
    ++streams_;
  }
  void stream_closed() {
    std::lock_guard lock(mutex_);
    --streams_;
  }
  int streams() const {
    std::lock_guard lock(mutex_);
    return streams_;
  }

  // One planner cycle (the real-time loop's thread only).
  void step() {
    // what the cycle needs from the server's threads
    const Clock::time_point now = Clock::now();
    Twist u;
    bool switching = false;
    std::optional<GaitSpec> handover;  // a gait the running planner takes over
    Clock::time_point pending_since;
    {
      std::lock_guard lock(mutex_);
      // the command timeout: no fresh command, or nobody watching -> stop
      const bool fresh = have_command_ && streams_ > 0 &&
                         std::chrono::duration<double>(now - last_command_).count() <= timeout_;
      timed_out_ = !fresh;
      // a PEDM gait for a PEDM planner: handed over, the robot keeps moving
      if (!pending_gait_.empty() && pending_spec_ && planner_->changes_gait()) {
        handover = std::move(pending_spec_);
        pending_spec_.reset();
        handed_over_ = true;
      }
      switching = !pending_gait_.empty() && !handed_over_;
      u = fresh && !switching ? requested_ : Twist{};
      pending_since = pending_since_;
    }
    if (handover) planner_->request_gait(*handover);

    // the cycle, in world time and pose: both continue across gait switches (each simulator
    // starts at its origin); then its row of log.csv
    const CycleRecord& rec = loop_->step(u);
    CycleRecord& r = log_.rows.front();
    r = rec;
    // the gait in force in the cycle (the log's gait column); a gait handed over is done with
    // once the planner has made the change
    const bool changed = log_.gaits.front() != planner_->gait_name();
    if (changed) log_.gaits.front() = std::string(planner_->gait_name());
    if (changed || handover) {
      std::lock_guard lock(mutex_);
      gait_ = log_.gaits.front();
      changes_ += changed ? 1 : 0;
    }
    if (!planner_->gait_change_pending()) {
      std::lock_guard lock(mutex_);
      if (handed_over_ && !pending_spec_) {
        pending_gait_.clear();
        handed_over_ = false;
      }
    }
    r.t = t_offset_ + rec.t;
    const Vec2 p = body_to_world(pose_offset_, {rec.pose.x, rec.pose.y});
    r.pose = {p.x, p.y, pose_offset_.yaw + rec.pose.yaw};
    for (Vec2& foot : r.foot_world) foot = body_to_world(pose_offset_, foot);
    std::ostringstream text;
    write_log_csv(text, log_);
    const std::string csv = text.str();
    const std::size_t row_start = csv.find('\n') + 1;
    auto row =
        std::make_shared<const std::string>(csv.substr(row_start, csv.size() - row_start - 1));

    // publish it: the old row's text is freed after the lock
    std::shared_ptr<const std::string> old_row;
    {
      std::lock_guard lock(mutex_);
      old_row = std::exchange(row_, std::move(row));
      latest_ = {r.t, r.command, r.out, r.pose};
      ++seq_;
    }
    changed_.notify_all();

    // a switch to or from a baseline: come to rest with every foot down, then a new planner
    if (!switching) return;
    bool at_rest = r.out.limited == Twist{};
    for (const LegOutput& leg : r.out.legs) at_rest = at_rest && leg.phase == Phase::kSupport;
    if (!at_rest && std::chrono::duration<double>(now - pending_since).count() <= kGaitSwitchWait) {
      return;
    }
    std::string name;
    {
      std::lock_guard lock(mutex_);
      name = pending_gait_;
    }
    t_offset_ = r.t;
    const Pose2 at = r.pose;
    start_gait(name, at);  // outside the lock: a physics simulator settles its new robot here
    {
      std::lock_guard lock(mutex_);
      gait_ = name;
      if (pending_gait_ == name) {  // else a newer request waits
        pending_gait_.clear();
        pending_spec_.reset();
      }
      ++restarts_;
    }
    publish_start();
    std::cout << "pedgait serve: gait " << name << ", new planner and " << sim_name_
              << " simulation from x " << at.x << " m, y " << at.y << " m, yaw " << at.yaw
              << " rad (feet back at the reference points, the simulator started anew)"
              << std::endl;
  }

  // Waits up to `timeout` for a cycle newer than `seq`; then row and gait hold it and seq is
  // updated. False on timeout or when the session stops.
  bool wait_row(std::uint64_t& seq, std::shared_ptr<const std::string>& row, std::string& gait,
                std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    const bool ready = changed_.wait_for(lock, timeout, [&] { return stopping_ || seq_ > seq; });
    if (!ready || stopping_) return false;
    seq = seq_;
    row = row_;
    gait = gait_;
    return true;
  }

  void stop() {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    changed_.notify_all();
  }
  bool stopping() const {
    std::lock_guard lock(mutex_);
    return stopping_;
  }

  nlohmann::json status() const {
    // a copy under the lock, the JSON after it
    Latest r;
    std::uint64_t cycles = 0;
    std::string gait, pending_gait;
    int restarts = 0, streams = 0, changes = 0;
    Twist requested;
    bool have_command = false, timed_out = false;
    Clock::time_point last_command;
    {
      std::lock_guard lock(mutex_);
      r = latest_;
      cycles = seq_;
      gait = gait_;
      pending_gait = pending_gait_;
      restarts = restarts_;
      changes = changes_;
      streams = streams_;
      requested = requested_;
      have_command = have_command_;
      timed_out = timed_out_;
      last_command = last_command_;
    }
    nlohmann::json phases = nlohmann::json::array();
    for (int i = 0; i < r.out.leg_count; ++i) phases.push_back(phase_name(r.out.legs[i].phase));
    nlohmann::json age = nullptr;
    if (have_command) age = std::chrono::duration<double>(Clock::now() - last_command).count();
    return {{"t", r.t},
            {"cycles", cycles},
            {"gait", gait},
            {"pending_gait", pending_gait},
            {"simulator", sim_name_},
            {"restarts", restarts},
            {"gait_changes", changes},
            {"x", r.pose.x},
            {"y", r.pose.y},
            {"yaw", r.pose.yaw},
            {"cmd_v", r.command.v},
            {"cmd_w", r.command.w},
            {"v", r.out.limited.v},
            {"w", r.out.limited.w},
            {"requested_v", requested.v},
            {"requested_w", requested.w},
            {"command_age", age},
            {"command_timeout", timeout_},
            {"timed_out", timed_out},
            {"streams", streams},
            {"phases", phases}};
  }

 private:
  // The latest cycle as the server's threads see it: fixed size, copied under the lock.
  struct Latest {
    double t = 0;
    Twist command;
    PlannerOutput out;
    Pose2 pose;
  };

  // A new planner and simulator for gait `name`, placed so that the simulator's starting pose
  // is the world pose `at` (the physics settles the robot a little off its own origin).
  // The loop's thread (or the constructor) only.
  void start_gait(const std::string& name, Pose2 at = {}) {
    std::unique_ptr<GaitPlanner> planner = make_gait(name, robot_, options_);
    if (!planner) throw std::runtime_error("--gait: unknown gait '" + name + "'");
    loop_.reset();  // holds references to the planner and the simulator
    simulator_.reset();
    planner_ = std::move(planner);
    simulator_ = sim_.make(planner_->robot(), options_);
    loop_ = std::make_unique<RunLoop>(*planner_, *simulator_);
    {
      std::lock_guard lock(mutex_);
      planner_changes_gait_ = planner_->changes_gait();
    }
    log_.gait = name;
    if (!log_.gaits.empty()) log_.gaits.front() = std::string(planner_->gait_name());
    const Pose2 start = loop_->last().pose;
    pose_offset_.yaw = at.yaw - start.yaw;
    const Vec2 turned = rotate({start.x, start.y}, pose_offset_.yaw);
    pose_offset_.x = at.x - turned.x;
    pose_offset_.y = at.y - turned.y;
    log_.rows.assign(1, loop_->last());
    log_.rows.front().t = t_offset_;
    log_.rows.front().pose = at;
  }

  // the state a new planner and simulator start in, for status
  void publish_start() {
    const CycleRecord& r = log_.rows.front();
    std::lock_guard lock(mutex_);
    latest_ = {r.t, r.command, r.out, r.pose};
  }

  const Robot robot_;
  const std::string sim_name_;
  const SimulatorInfo& sim_;
  const double timeout_;
  RunOptions options_;  // the planner's and the simulator's (set in the constructor)
  std::string header_;  // set in the constructor

  // the loop's thread only
  std::unique_ptr<GaitPlanner> planner_;
  std::unique_ptr<Simulator> simulator_;
  std::unique_ptr<RunLoop> loop_;
  RunLog log_;  // one row: the latest cycle, in world time and pose
  double t_offset_ = 0;
  Pose2 pose_offset_;

  // shared with the server's threads, behind mutex_
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  Latest latest_;
  std::shared_ptr<const std::string> row_;  // the latest cycle's row of log.csv
  std::uint64_t seq_ = 0;                   // cycles so far
  std::string gait_;
  std::string pending_gait_;
  Clock::time_point pending_since_;
  std::optional<GaitSpec> pending_spec_;  // the pending gait when the planner can take it over
  int restarts_ = 0;  // gait switches with a new planner and simulator (to or from a baseline)
  int changes_ = 0;   // gait changes the running planner made
  bool handed_over_ = false;           // the pending gait was given to the running planner
  bool planner_changes_gait_ = false;  // the running planner changes gaits itself
  Twist requested_;
  Clock::time_point last_command_;
  bool have_command_ = false;
  bool timed_out_ = true;
  int streams_ = 0;
  bool stopping_ = false;
};

#if PEDGAIT_HAVE_HTTPLIB

// A request from a page of this server only: Host is our loopback address (no DNS rebinding); an
// Origin, when sent (other sites' pages send theirs, on every method and on the event stream), is
// this server; and a browser's Sec-Fetch-Site, when sent for the API, says it comes from this
// server's page or from the user (an <img> or <script> of another site sends no Origin).
std::optional<Refusal> foreign_request(const RequestHead& head, int port) {
  const std::string p = port == 80 ? "" : ":" + std::to_string(port);
  const std::string* host = head.header("host");
  if (!host || (*host != "127.0.0.1" + p && *host != "localhost" + p))
    return Refusal{403, "forbidden: Host is not this server\n"};
  const std::string* origin = head.header("origin");
  if (origin && *origin != "http://127.0.0.1" + p && *origin != "http://localhost" + p)
    return Refusal{403, "forbidden: not from this server's page\n"};
  const std::string* site = head.header("sec-fetch-site");
  if (site && head.path.starts_with("/api/") && *site != "same-origin" && *site != "none")
    return Refusal{403, "forbidden: not from this server's page\n"};
  return std::nullopt;
}

// The worker threads by path: the operator's commands and status never wait behind a page
// download or the event streams (each of which holds its worker while it lasts).
std::vector<LaneSpec> serve_lanes() {
  return {{"control", {"/api/command", "/api/gait", "/api/status"}, 2, 32, false, "server busy\n"},
          {"stream", {"/api/stream"}, kMaxStreams, 0, true, "too many viewers\n"},
          {"page", {}, 2, 16, false, "server busy\n"}};
}

std::string page_html() {
  const std::filesystem::path page = find_viewer_html();
  std::ifstream in(page, std::ios::binary);
  if (!page.empty() && in) {
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  return "<!doctype html><meta charset=utf-8><title>pedgait serve</title><p>" +
         viewer_not_built_message() +
         ".</p><p>The server runs: <a href=api/status>api/status</a>, api/stream, POST "
         "api/command.</p>";
}

void add_routes(httplib::Server& svr, LiveSession& session, const nlohmann::json& info) {
  const std::string html = page_html();
  svr.Get("/", [html](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(html, "text/html; charset=utf-8");
  });
  svr.Get("/api/info", [info](const httplib::Request&, httplib::Response& res) {
    res.set_content(info.dump(), "application/json");
  });
  svr.Get("/api/status", [&session](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(session.status().dump(), "application/json");
  });
  svr.Post("/api/command", [&session](const httplib::Request& req, httplib::Response& res) {
    const JsonBody parsed = parse_json_body(req.body);
    if (!parsed.error.empty()) {
      res.status = 400;
      res.set_content(parsed.error + " (expected {\"v\": number, \"w\": number})\n",
                      "text/plain");
      return;
    }
    const nlohmann::json& body = parsed.value;
    const bool ok = body.is_object() && body.contains("v") && body.contains("w") &&
                    body["v"].is_number() && body["w"].is_number();
    const Twist u = ok ? Twist{body["v"].get<double>(), body["w"].get<double>()} : Twist{};
    if (!ok || !std::isfinite(u.v) || !std::isfinite(u.w)) {
      res.status = 400;
      res.set_content("expected {\"v\": number, \"w\": number}\n", "text/plain");
      return;
    }
    session.set_command(u);
    res.status = 204;
  });
  svr.Post("/api/gait", [&session](const httplib::Request& req, httplib::Response& res) {
    const JsonBody parsed = parse_json_body(req.body);
    const nlohmann::json& body = parsed.value;
    std::string error = "expected {\"gait\": name}";
    if (!parsed.error.empty()) {
      error = parsed.error + " (" + error + ")";
    } else if (body.is_object() && body.contains("gait") && body["gait"].is_string() &&
        session.request_gait(body["gait"].get<std::string>(), error)) {
      res.set_content(session.status().dump(), "application/json");
      return;
    }
    res.status = 400;
    res.set_content(error + "\n", "text/plain");
  });
  svr.Get("/api/stream", [&session](const httplib::Request&, httplib::Response& res) {
    if (session.streams() >= kMaxStreams) {
      res.status = 503;
      res.set_content("too many viewers\n", "text/plain");
      return;
    }
    session.stream_opened();
    res.set_header("Cache-Control", "no-store");
    auto seq = std::make_shared<std::uint64_t>(0);
    auto sent_gait = std::make_shared<std::string>();
    res.set_chunked_content_provider(
        "text/event-stream",
        [&session, seq, sent_gait](std::size_t, httplib::DataSink& sink) {
          std::shared_ptr<const std::string> row;
          std::string gait;
          if (!session.wait_row(*seq, row, gait, std::chrono::milliseconds(1000))) {
            if (session.stopping()) {
              sink.done();
              return true;
            }
            static constexpr std::string_view ping = ": ping\n\n";
            return sink.write(ping.data(), ping.size());
          }
          std::string message;
          if (gait != *sent_gait) {
            message += "event: gait\ndata: " + gait + "\n\n";
            *sent_gait = gait;
          }
          message += "data: " + *row + "\n\n";
          // a failed write means the viewer is gone: the stream ends, the robot stops
          return sink.write(message.data(), message.size());
        },
        [&session](bool) { session.stream_closed(); });
  });
}

int serve(const ServeOptions& opt) {
  try {
    require_simulator(opt.sim);
  } catch (const std::runtime_error& e) {
    std::cerr << "pedgait serve: " << e.what() << '\n';
    return 2;
  }
  const Robot robot = load_robot_or_default(opt.robot_file);
  // the default gait, trot, for a robot that has it; else the robot's first built-in gait
  std::string gait = opt.gait;
  if (!opt.gait_given && !builtin_gait(gait, robot) && !builtin_gait_names(robot).empty()) {
    gait = builtin_gait_names(robot).front();
  }
  // a gait that does not fit the robot is named with the flag or the robot file that chose it
  std::unique_ptr<LiveSession> live;
  try {
    live = std::make_unique<LiveSession>(robot, gait, opt.sim, opt.command_timeout, opt.rules);
  } catch (const ConfigError& e) {
    throw std::runtime_error(
        (opt.gait_given ? "--gait " + opt.gait
                        : "the default gait " + gait + " of --robot " + opt.robot_file) +
        ": " + e.what());
  }
  LiveSession& session = *live;
  const nlohmann::json info = {{"gait", gait},
                               {"gaits", gait_names(robot)},
                               {"simulator", opt.sim},
                               {"cycle_time", robot.cycle_time},
                               {"command_timeout", opt.command_timeout},
                               {"header", session.header()},
                               {"robot", robot_json(robot)}};

  const int port = opt.port;
  GuardedServer svr(
      ServerLimits{}, serve_lanes(),
      [port](const RequestHead& head) { return foreign_request(head, port); },
      [](const std::string& notice) { std::cout << "pedgait serve: " << notice << std::endl; });
  add_routes(svr, session, info);
  if (const int error = svr.bind_with_backlog("127.0.0.1", opt.port); error != 0) {
    const std::string reason = std::strerror(error);
    std::cerr << "pedgait serve: cannot listen on 127.0.0.1:" << opt.port << ": "
              << (error == EADDRINUSE ? "the port is in use (" + reason + "); try another --port"
                                      : reason)
              << '\n';
    return 1;
  }
  std::atomic<bool> listen_returned{false};
  std::thread server([&svr, &listen_returned] {
    svr.listen_after_bind();
    listen_returned = true;
  });
  // stop() does nothing before listening has begun: a session that ends at once (a short
  // --duration, an early Ctrl-C) would wait for the server thread for ever
  while (!svr.is_running() && !listen_returned) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::cout << "pedgait serve: http://127.0.0.1:" << opt.port << "/  (gait " << gait << ", "
            << opt.sim << " simulation, " << robot.cycle_time * 1000 << " ms cycle; Ctrl-C to stop)"
            << std::endl;
  if (find_viewer_html().empty())
    std::cerr << "pedgait serve: " << viewer_not_built_message() << '\n';

  // the real-time loop: one cycle per period, never a burst to catch up after a delay
  g_interrupted = false;
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(robot.cycle_time));
  const Clock::time_point start = Clock::now();
  const Clock::time_point end = opt.duration > 0
                                    ? start + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(opt.duration))
                                    : Clock::time_point::max();
  Clock::time_point next = start;
  long late = 0;
  while (!g_interrupted && Clock::now() < end) {
    session.step();
    next += period;
    const Clock::time_point now = Clock::now();
    if (now > next + period) {
      ++late;
      next = now;
    }
    std::this_thread::sleep_until(next);
  }
  session.stop();
  svr.stop();
  server.join();
  svr.shutdown();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const nlohmann::json status = session.status();
  std::cout << "pedgait serve: stopped after " << status["cycles"].get<std::uint64_t>()
            << " cycles (" << late << " late)" << std::endl;
  return 0;
}

#else

int serve(const ServeOptions&) {
  std::cerr << "pedgait serve: built without cpp-httplib (apt-get install libcpp-httplib-dev, "
               "then reconfigure)\n";
  return 2;
}

#endif

const Registration serve_command(50, [](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "serve", "Drive the robot live in the browser: planner and simulation in real time");
  auto opt = std::make_shared<ServeOptions>();
  sub->add_option("--gait", opt->gait,
                  "Gait to start with: a name built in for the robot or a gait file (default: "
                  "trot, or the robot's first built-in gait)")
      ->each([opt](const std::string&) { opt->gait_given = true; });
  sub->add_option("--sim", opt->sim, "Simulator: " + known_names(simulator_names()))
      ->capture_default_str();
  add_rules_option(*sub, opt->rules);
  sub->add_option("--port", opt->port, "Port on 127.0.0.1")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  sub->add_option("--robot", opt->robot_file, "Robot YAML file (default: Chariot III)")
      ->check(CLI::ExistingFile);
  // finite and within the clock's range (a steady_clock in ns reaches 292 years): CLI11's
  // NonNegativeNumber let NaN through (served until Ctrl-C) and 1e308 overflowed the deadline
  sub->add_option("--duration", opt->duration, "Stop after this many seconds (0: run until Ctrl-C)")
      ->check(finite_range(0, 1e9, "s"));
  sub->add_option("--command-timeout", opt->command_timeout,
                  "Seconds without a command before the robot is stopped")
      ->check(finite_range(0.001, 1e9, "s"))
      ->capture_default_str();
  sub->callback([opt] {
    int code = 0;
    try {
      code = serve(*opt);
    } catch (const std::exception& e) {
      code = report_error(e);
    }
    if (code != 0) throw CLI::RuntimeError(code);
  });
});

}  // namespace
}  // namespace pedgait::cli
