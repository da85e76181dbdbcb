// A run as MCAP (docs/tools.md): Foxglove's schemas where one fits (/tf, /scene), pedgait's own
// JSON schemas for the rest (/command, /limited, /legs, /events, /physics), the robot's URDF as an
// attachment, one message per cycle per channel at the run's time.
#include "mcap_run.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "output_files.hpp"
#include "pedgait/sim/mcap.hpp"
#include "pedgait/support.hpp"
#include "pedgait/workspace.hpp"

#ifdef PEDGAIT_HAVE_SIM_ODE
#include "pedgait/sim_ode/model.hpp"
#include "pedgait/sim_ode/urdf.hpp"
#endif

namespace pedgait::cli {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;

json timestamp(std::uint64_t ns) {
  return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}};
}

json quaternion_about(Vec3 axis, double angle) {
  const double s = std::sin(angle / 2);
  return {{"x", axis.x * s}, {"y", axis.y * s}, {"z", axis.z * s}, {"w", std::cos(angle / 2)}};
}

json vec3(double x, double y, double z) {
  return {{"x", x}, {"y", y}, {"z", z}};
}

json color(const char* hex, double alpha = 1) {
  const auto part = [&](int k) {
    return std::stoi(std::string(hex + 1 + 2 * k, 2), nullptr, 16) / 255.0;
  };
  return {{"r", part(0)}, {"g", part(1)}, {"b", part(2)}, {"a", alpha}};
}

// the viewer's phase colours (viewer/src/colors.ts)
const char* phase_color(Phase p) {
  switch (p) {
    case Phase::kSupport:
      return "#2ca02c";
    case Phase::kLifting:
      return "#ff7f0e";
    case Phase::kSwinging:
      return "#d62728";
    case Phase::kPlacing:
      return "#9467bd";
  }
  return "#888888";
}

// JSON schemas: Foxglove's messages as far as the runs use them, and pedgait's own
const char* kTimeSchema =
    R"({"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}}})";

std::string frame_transforms_schema() {
  return std::string(
             R"({"title":"foxglove.FrameTransforms","description":"An array of FrameTransform messages","type":"object","properties":{"transforms":{"type":"array","items":{"title":"foxglove.FrameTransform","type":"object","properties":{"timestamp":)") +
         kTimeSchema +
         R"(,"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},"translation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}},"rotation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}}}}}}}})";
}

std::string scene_update_schema() {
  const std::string pose =
      R"({"type":"object","properties":{"position":{"type":"object"},"orientation":{"type":"object"}}})";
  const std::string primitive =
      R"({"type":"array","items":{"type":"object","properties":{"pose":)" + pose +
      R"(,"size":{"type":"object"},"color":{"type":"object"}}}})";
  return std::string(
             R"({"title":"foxglove.SceneUpdate","description":"An update to the entities displayed in a 3D scene","type":"object","properties":{"deletions":{"type":"array"},"entities":{"type":"array","items":{"title":"foxglove.SceneEntity","type":"object","properties":{"timestamp":)") +
         kTimeSchema + R"(,"frame_id":{"type":"string"},"id":{"type":"string"},"lifetime":)" +
         kTimeSchema +
         R"(,"frame_locked":{"type":"boolean"},"metadata":{"type":"array"},"arrows":{"type":"array"},"cubes":)" +
         primitive + R"(,"spheres":)" + primitive + R"(,"cylinders":)" + primitive +
         R"(,"lines":{"type":"array"},"triangles":{"type":"array"},"texts":{"type":"array"},"models":{"type":"array"}}}}}})";
}

std::string own_schema(const std::string& title, const std::string& description,
                       const json& properties) {
  ordered_json s;
  s["title"] = title;
  s["description"] = description;
  s["type"] = "object";
  s["properties"] = properties;
  return s.dump();
}

const json kNumber = {{"type", "number"}};
const json kNullableNumber = {{"type", {"number", "null"}}};
const json kString = {{"type", "string"}};
const json kNullableString = {{"type", {"string", "null"}}};

json entity(std::uint64_t ns, const std::string& id, const char* frame) {
  return {{"timestamp", timestamp(ns)}, {"frame_id", frame},      {"id", id},
          {"lifetime", timestamp(0)},   {"frame_locked", true},   {"metadata", json::array()},
          {"arrows", json::array()},    {"cubes", json::array()}, {"spheres", json::array()},
          {"cylinders", json::array()}, {"lines", json::array()}, {"triangles", json::array()},
          {"texts", json::array()},     {"models", json::array()}};
}

json pose_at(double x, double y, double z) {
  return {{"position", vec3(x, y, z)}, {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}}};
}

// the outline of a leg's workspace on the ground, as a closed line strip
json workspace_line(const Sector& s, const LegSpec& leg) {
  json points = json::array();
  constexpr int kSteps = 6;  // segments of each arc
  for (int k = 0; k <= kSteps; ++k) {
    const double phi =
        leg.workspace.angle_min + (leg.workspace.angle_max - leg.workspace.angle_min) * k / kSteps;
    const Vec2 p = s.point_at(s.outer_radius(), phi);
    points.push_back(vec3(p.x, p.y, 0.001));
  }
  for (int k = kSteps; k >= 0; --k) {
    const double phi =
        leg.workspace.angle_min + (leg.workspace.angle_max - leg.workspace.angle_min) * k / kSteps;
    const Vec2 p = s.point_at(s.inner_radius(), phi);
    points.push_back(vec3(p.x, p.y, 0.001));
  }
  points.push_back(points.front());
  return {{"type", 0},  // LINE_STRIP
          {"pose", pose_at(0, 0, 0)},
          {"thickness", 0.01},
          {"scale_invariant", false},
          {"points", points},
          {"color", color("#777777", 0.8)},
          {"colors", json::array()},
          {"indices", json::array()}};
}

// JSON text built by appending: numbers in the shortest form that reads back exactly (as in
// log.csv), null for inf and nan
class JsonText {
 public:
  void clear() { s_.clear(); }
  JsonText& raw(std::string_view t) {
    s_ += t;
    return *this;
  }
  JsonText& num(double x) {
    if (!std::isfinite(x)) {
      s_ += "null";
    } else {
      s_ += format_number(x);
    }
    return *this;
  }
  const std::string& text() const { return s_; }

 private:
  std::string s_;
};

}  // namespace

// The MCAP of a run as it goes: the schemas, channels, URDF and metadata when it is made, one
// message per channel per cycle as the cycles come (constant memory), the summary at commit.
class RunMcapStream::Impl {
 public:
  Impl(const RunLog& log, const std::filesystem::path& path)
      : file(path),
        w(file.stream(), "", "pedgait"),
        robot(log.robot),
        n(robot.leg_count()),
        legs(robot.leg_names()) {
    const auto own = [&](const std::string& name, const std::string& description,
                         const json& properties) {
      return w.add_schema(name, "jsonschema", own_schema(name, description, properties));
    };
    tf = w.add_channel(
        w.add_schema("foxglove.FrameTransforms", "jsonschema", frame_transforms_schema()), "/tf",
        "json");
    scene = w.add_channel(w.add_schema("foxglove.SceneUpdate", "jsonschema", scene_update_schema()),
                          "/scene", "json");
    command = w.add_channel(
        own("pedgait.Command", "The operator's command of the cycle (log.csv cmd_v, cmd_w)",
            {{"t", kNumber}, {"v", kNumber}, {"w", kNumber}}),
        "/command", "json");
    limited = w.add_channel(
        own("pedgait.Limited",
            "The limited twist executed in the cycle and the limiter's scale s (log.csv v, w, "
            "scale) and the body pose (x, y, yaw)",
            {{"t", kNumber},
             {"v", kNumber},
             {"w", kNumber},
             {"scale", kNullableNumber},
             {"x", kNumber},
             {"y", kNumber},
             {"yaw", kNumber}}),
        "/limited", "json");
    const json leg_props = {{"name", kString},
                            {"phase", kString},
                            {"x", kNumber},
                            {"y", kNumber},
                            {"z", kNumber},
                            {"lnorm", kNullableNumber},
                            {"tm", kNullableNumber},
                            {"crt", kNullableNumber},
                            {"target_x", kNumber},
                            {"target_y", kNumber},
                            {"joints", {{"type", "object"}}}};
    legs_ch = w.add_channel(
        own("pedgait.Legs",
            "Per leg: phase, foot target (body frame), l/l_max and t_m in support (null in the "
            "air; t_m null without a limit), C_rt, target landing point, joint angles by joint "
            "name; the support's stability margin",
            {{"t", kNumber},
             {"margin", kNullableNumber},
             {"legs",
              {{"type", "array"}, {"items", {{"type", "object"}, {"properties", leg_props}}}}}}),
        "/legs", "json");
    events = w.add_channel(
        own("pedgait.Events",
            "The cycle's lift (the legs, the leg that set it off and the rule, log.csv lifted, "
            "lift_by, lift_why), the legs whose phase changed, and the gait in force",
            {{"t", kNumber},
             {"lifted", {{"type", "array"}, {"items", kString}}},
             {"lift_by", kNullableString},
             {"lift_why", kNullableString},
             {"phase_changes", {{"type", "array"}}},
             {"gait", kNullableString}}),
        "/events", "json");
    if (!log.extra_columns.empty()) {
      json props = {{"t", kNumber}};
      for (const std::string& c : log.extra_columns) props[c] = kNullableNumber;
      physics =
          w.add_channel(own("pedgait.Physics",
                            "The " + log.simulator + " simulation's own columns of log.csv", props),
                        "/physics", "json");
    }

    // the leg links' frames from the physics model (joint anchors and axes at zero angles)
    offsets.resize(static_cast<std::size_t>(n));
    axes.resize(static_cast<std::size_t>(n));
#ifdef PEDGAIT_HAVE_SIM_ODE
    try {
      const ode::OdeModelParams params;
      for (int i = 0; i < n; ++i) {
        const ode::LegModel m = ode::leg_model(robot, params, i, {0, 0, 0});
        Vec3 at{0, 0, 0};
        for (int j = 0; j < 3; ++j) {
          const Vec3 a = m.joints[static_cast<std::size_t>(j)].anchor;
          offsets[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = {
              a.x - at.x, a.y - at.y, a.z - at.z};
          axes[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
              m.joints[static_cast<std::size_t>(j)].axis;
          at = a;
        }
        offsets[static_cast<std::size_t>(i)][3] = {m.foot_centre.x - at.x, m.foot_centre.y - at.y,
                                                   m.foot_centre.z - at.z};
      }
      links = true;
      // the wheels on their continuous joints (the URDF's wheel_left, wheel_right)
      for (const ode::WheelModel& wheel :
           ode::build_model_spec(robot, params, ode::reference_stance(robot)).wheels) {
        wheels.push_back({wheel.centre, wheel.radius, 0.0});
      }
      const std::string urdf = ode::robot_urdf(robot, params);
      w.add_attachment("robot.urdf", "application/xml", 0, 0, urdf);
    } catch (const ConfigError&) {
      links = false;  // a robot the physics model cannot build: the body frame only
    }
#endif
    w.add_metadata("pedgait", {{"gait", log.gait},
                               {"scenario", log.scenario},
                               {"simulator", log.simulator},
                               {"robot", robot.name},
                               {"legs", [&] {
                                  std::string s;
                                  for (const auto& l : legs) s += (s.empty() ? "" : ",") + l;
                                  return s;
                                }()}});

    std::vector<Sector> sectors;
    for (int i = 0; i < n; ++i) sectors.emplace_back(robot.legs[static_cast<std::size_t>(i)]);
    double reach_x = 0, reach_y = 0;
    for (const LegSpec& leg : robot.legs) {
      reach_x = std::max(reach_x, std::abs(leg.base.x));
      reach_y = std::max(reach_y, std::abs(leg.base.y));
    }
    // the constant part of the scene (body, wheels, workspaces in base_link), written once
    {
      json body = entity(0, "body", "base_link");
      body["cubes"].push_back({{"pose", pose_at(0, 0, robot.hip_height)},
                               {"size", vec3(2 * reach_x + 0.12, 2 * reach_y + 0.12, 0.12)},
                               {"color", color("#4a6fa5", 0.6)}});
      if (robot.wheel_count() > 0) {
        const auto wheels = robot.wheel_contacts();
        for (int s = 0; s < robot.wheel_count(); ++s) {
          body["cylinders"].push_back(
              {{"pose",
                {{"position", vec3(wheels[s].x, wheels[s].y, robot.wheels.diameter / 2)},
                 {"orientation", quaternion_about({1, 0, 0}, std::numbers::pi / 2)}}},
               {"size", vec3(robot.wheels.diameter, robot.wheels.diameter, 0.06)},
               {"bottom_scale", 1},
               {"top_scale", 1},
               {"color", color("#333333", 0.9)}});
        }
      }
      for (int i = 0; i < n; ++i) {
        body["lines"].push_back(workspace_line(sectors[static_cast<std::size_t>(i)],
                                               robot.legs[static_cast<std::size_t>(i)]));
      }
      body.erase("timestamp");
      constant = body.dump();  // {"arrows":...}: the timestamp goes in front, per cycle
      constant.erase(0, 1);
    }
  }

  void add(const RunLog& log, const CycleRecord& r) {
    const auto ns = static_cast<std::uint64_t>(std::llround(r.t * 1e9));
    const std::string stamp = "{\"sec\":" + std::to_string(ns / 1000000000u) +
                              ",\"nsec\":" + std::to_string(ns % 1000000000u) + "}";
    // /tf: world -> base_link, and the leg links from the joint angles
    j.clear();
    j.raw("{\"transforms\":[");
    const auto transform = [&](const std::string& parent, const std::string& child, Vec3 at,
                               Vec3 axis, double angle, bool first) {
      if (!first) j.raw(",");
      const double sn = std::sin(angle / 2), cs = std::cos(angle / 2);
      j.raw("{\"timestamp\":" + stamp + ",\"parent_frame_id\":\"");
      j.raw(parent);
      j.raw("\",\"child_frame_id\":\"");
      j.raw(child);
      j.raw("\",\"translation\":{\"x\":")
          .num(at.x)
          .raw(",\"y\":")
          .num(at.y)
          .raw(",\"z\":")
          .num(at.z);
      j.raw("},\"rotation\":{\"x\":").num(axis.x * sn).raw(",\"y\":").num(axis.y * sn);
      j.raw(",\"z\":").num(axis.z * sn).raw(",\"w\":").num(cs).raw("}}");
    };
    transform("world", "base_link", {r.pose.x, r.pose.y, 0}, {0, 0, 1}, r.pose.yaw, true);
    if (links) {
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        std::string parent = "base_link";
        for (int q = 0; q < 4; ++q) {
          const std::string child = legs[k] + link_suffix[q];
          transform(parent, child, offsets[k][static_cast<std::size_t>(q)],
                    q < 3 ? axes[k][static_cast<std::size_t>(q)] : Vec3{0, 0, 1},
                    q < 3 ? r.out.legs[k].joints[static_cast<std::size_t>(q)] : 0.0, false);
          parent = child;
        }
      }
    }
    // the wheels' spin: rolling without slip at the cycle's limited twist, the wheel's point
    // on the axle moving at v - w y
    for (std::size_t s = 0; s < wheels.size(); ++s) {
      Wheel& wh = wheels[s];
      wh.angle += (r.out.limited.v - r.out.limited.w * wh.centre.y) * robot.cycle_time / wh.radius;
      transform("base_link", s == 0 ? "wheel_left" : "wheel_right", wh.centre, {0, 1, 0},
                wh.angle, false);
    }
    j.raw("]}");
    w.add_message(tf, ns, ns, j.text());

    // /scene: body, wheels and workspaces, feet by phase, target landing points
    j.clear();
    j.raw("{\"deletions\":[],\"entities\":[{\"timestamp\":" + stamp + ",");
    j.raw(constant);
    const auto spheres = [&](const char* id, bool feet) {
      j.raw(",{\"timestamp\":" + stamp + ",\"frame_id\":\"base_link\",\"id\":\"");
      j.raw(id);
      j.raw(
          "\",\"lifetime\":{\"sec\":0,\"nsec\":0},\"frame_locked\":true,\"metadata\":[],"
          "\"arrows\":[],\"cubes\":[],\"spheres\":[");
      for (int i = 0; i < n; ++i) {
        const LegOutput& leg = r.out.legs[static_cast<std::size_t>(i)];
        if (i > 0) j.raw(",");
        const Vec3 p =
            feet ? leg.foot : Vec3{leg.target_landing_point.x, leg.target_landing_point.y, 0.005};
        j.raw("{\"pose\":{\"position\":{\"x\":").num(p.x).raw(",\"y\":").num(p.y);
        j.raw(",\"z\":").num(p.z).raw("},\"orientation\":{\"x\":0,\"y\":0,\"z\":0,\"w\":1}},");
        j.raw(feet ? "\"size\":{\"x\":0.06,\"y\":0.06,\"z\":0.06},\"color\":"
                   : "\"size\":{\"x\":0.04,\"y\":0.04,\"z\":0.01},\"color\":");
        j.raw(feet ? color(phase_color(leg.phase)).dump() : color("#d62728", 0.5).dump());
        j.raw("}");
      }
      j.raw("],\"cylinders\":[],\"lines\":[],\"triangles\":[],\"texts\":[],\"models\":[]}");
    };
    spheres("feet", true);
    spheres("targets", false);
    j.raw("]}");
    w.add_message(scene, ns, ns, j.text());

    j.clear();
    j.raw("{\"t\":").num(r.t).raw(",\"v\":").num(r.command.v).raw(",\"w\":").num(r.command.w);
    j.raw("}");
    w.add_message(command, ns, ns, j.text());
    j.clear();
    j.raw("{\"t\":").num(r.t).raw(",\"v\":").num(r.out.limited.v).raw(",\"w\":");
    j.num(r.out.limited.w).raw(",\"scale\":").num(r.out.scale).raw(",\"x\":").num(r.pose.x);
    j.raw(",\"y\":").num(r.pose.y).raw(",\"yaw\":").num(r.pose.yaw).raw("}");
    w.add_message(limited, ns, ns, j.text());

    j.clear();
    j.raw("{\"t\":").num(r.t).raw(",\"margin\":").num(stability_margin(robot, r.out));
    j.raw(",\"legs\":[");
    std::string lifted = "[", changes = "[";
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const LegOutput& leg = r.out.legs[k];
      const bool support = leg.phase == Phase::kSupport;
      if (i > 0) j.raw(",");
      j.raw("{\"name\":\"");
      j.raw(legs[k]);
      j.raw("\",\"phase\":\"");
      j.raw(phase_name(leg.phase));
      j.raw("\",\"x\":").num(leg.foot.x).raw(",\"y\":").num(leg.foot.y).raw(",\"z\":");
      j.num(leg.foot.z).raw(",\"lnorm\":").num(support ? leg.normalized_position : NAN);
      j.raw(",\"tm\":").num(support ? leg.time_to_limit : NAN).raw(",\"crt\":");
      j.num(leg.swing_speed_factor).raw(",\"target_x\":").num(leg.target_landing_point.x);
      j.raw(",\"target_y\":").num(leg.target_landing_point.y).raw(",\"joints\":{");
      for (int q = 0; q < 3; ++q) {
        j.raw(q ? ",\"" : "\"");
        j.raw(joint_name(robot, i, q));
        j.raw("\":").num(leg.joints[static_cast<std::size_t>(q)]);
      }
      j.raw("}}");
      if (leg.events & kEventLift) lifted += (lifted.size() > 1 ? ",\"" : "\"") + legs[k] + "\"";
      const Phase before = before_[k];
      before_[k] = leg.phase;
      if (before != leg.phase) {
        changes += std::string(changes.size() > 1 ? "," : "") + "{\"leg\":\"" + legs[k] +
                   "\",\"from\":\"" + phase_name(before) + "\",\"to\":\"" + phase_name(leg.phase) +
                   "\"}";
      }
    }
    j.raw("]}");
    w.add_message(legs_ch, ns, ns, j.text());
    const int by = r.out.lift_trigger;
    j.clear();
    j.raw("{\"t\":").num(r.t).raw(",\"lifted\":").raw(lifted + "]");
    j.raw(",\"lift_by\":");
    j.raw(by >= 0 && by < n ? json(legs[static_cast<std::size_t>(by)]).dump() : "null");
    j.raw(",\"lift_why\":");
    j.raw(r.out.lift_reason == LiftReason::kNone
              ? std::string("null")
              : "\"" + std::string(lift_reason_name(r.out.lift_reason)) + "\"");
    j.raw(",\"phase_changes\":").raw(changes + "]").raw(",\"gait\":");
    j.raw(json(log.gaits.empty() ? log.gait : log.gaits[static_cast<std::size_t>(r.gait)]).dump());
    j.raw("}");
    w.add_message(events, ns, ns, j.text());
    if (physics != 0) {
      j.clear();
      j.raw("{\"t\":").num(r.t);
      for (std::size_t c = 0; c < log.extra_columns.size() && c < r.extra.size(); ++c) {
        j.raw(",").raw(json(log.extra_columns[c]).dump()).raw(":").num(r.extra[c]);
      }
      j.raw("}");
      w.add_message(physics, ns, ns, j.text());
    }
    // a full disk shows early rather than after a long run
    if ((++cycles & 1023U) == 0) file.check();
  }

  AtomicFile file;
  McapWriter w;
  const Robot robot;
  const int n;
  const std::vector<std::string> legs;
  std::uint16_t tf = 0, scene = 0, command = 0, limited = 0, legs_ch = 0, events = 0, physics = 0;
  // the leg links' frames from the physics model (joint anchors and axes at zero angles)
  std::vector<std::array<Vec3, 4>> offsets;
  std::vector<std::array<Vec3, 3>> axes;
  bool links = false;
  struct Wheel {
    Vec3 centre;  // base_link
    double radius = 0;
    double angle = 0;  // [rad] about +y since the run's start
  };
  std::vector<Wheel> wheels;
  static constexpr const char* link_suffix[4] = {"_hip", "_thigh", "_shank", "_foot"};
  std::string constant;  // the constant part of the scene
  JsonText j;
  LegArray<Phase> before_{};  // the phases of the cycle before (support before the first)
  std::size_t cycles = 0;
};

RunMcapStream::RunMcapStream(const RunLog& run, const std::filesystem::path& file)
    : impl_(std::make_unique<Impl>(run, file)) {}
RunMcapStream::~RunMcapStream() = default;
void RunMcapStream::add(const RunLog& run, const CycleRecord& r) {
  impl_->add(run, r);
}
std::uint64_t RunMcapStream::size() const { return impl_->w.size(); }
void RunMcapStream::commit() {
  impl_->w.finish();
  impl_->file.commit();
}

void write_run_mcap(const RunLog& log, const std::filesystem::path& file) {
  RunMcapStream mcap(log, file);
  for (const CycleRecord& r : log.rows) mcap.add(log, r);
  mcap.commit();
}

}  // namespace pedgait::cli

// ---- pedgait export-mcap RUN_DIR [--robot FILE]: the MCAP of a run written before

#include <iostream>

#include "flag_checks.hpp"
#include "registry.hpp"
#include "run_support.hpp"

namespace pedgait::cli {
namespace {

struct ExportRequest {
  std::string dir;
  std::string robot;
  std::string out;  // empty: DIR/run.mcap
};

void export_mcap(const ExportRequest& rq) {
  namespace fs = std::filesystem;
  const fs::path dir(rq.dir);
  const fs::path log_path = dir / "log.csv";
  // --out naming the run's own log or summary would put the MCAP in its place: the run is lost
  const fs::path out = rq.out.empty() ? dir / "run.mcap" : fs::path(rq.out);
  refuse_writing_over(
      out, {{"log.csv", log_path.string()}, {"summary.json", (dir / "summary.json").string()}},
      "--out", "the run's", "the MCAP");
  refuse_writing_over(out, {{"robot file", rq.robot}}, "--out", "the", "the MCAP");
  RunLog log = read_run_log(dir);
  const std::vector<std::string> names = log.robot.leg_names();
  const Robot robot = load_robot_or_default(rq.robot);
  if (robot.leg_names() != names) {
    throw std::runtime_error(log_path.string() + ": its legs (" + known_names(names) +
                             ") are not those of " + robot.name + " (" +
                             known_names(robot.leg_names()) +
                             "); name the run's robot with --robot");
  }
  log.robot = robot;
  // the run's names from its summary, when it has one: a missing one, one nested too deep or
  // one that is not JSON is left out
  std::string problem;
  if (const std::optional<nlohmann::json> summary = read_summary_json(dir, problem)) {
    const nlohmann::json& s = *summary;
    if (s.is_object()) {
      if (s.contains("gait") && s["gait"].is_string()) log.gait = s["gait"];
      if (s.contains("scenario") && s["scenario"].is_string()) log.scenario = s["scenario"];
      if (s.contains("simulator") && s["simulator"].is_string()) log.simulator = s["simulator"];
      // a robot with the same legs that is not the run's would describe another machine in the
      // MCAP's metadata and URDF
      const auto run_robot = s.find("robot");
      if (run_robot != s.end() && run_robot->is_object() && run_robot->contains("name") &&
          (*run_robot)["name"].is_string() &&
          (*run_robot)["name"].get<std::string>() != robot.name) {
        throw std::runtime_error(
            (dir / "summary.json").string() + ": the run's robot is " +
            dump_json((*run_robot)["name"]) + ", not " + robot.name +
            (rq.robot.empty() ? " (the built-in robot)" : " (--robot " + rq.robot + ")") +
            "; name the run's robot with --robot");
      }
    }
  }
  write_run_mcap(log, out);
  note_stream(out) << "wrote " << out.string() << '\n';
}

void add_export(CLI::App& app) {
  auto rq = std::make_shared<ExportRequest>();
  auto* sub = app.add_subcommand("export-mcap", "an existing run folder's log as MCAP");
  sub->add_option("dir", rq->dir, "the run folder (with log.csv)")->required();
  sub->add_option("--robot", rq->robot, "the run's robot file (default: built-in Chariot III)")
      ->check(non_empty());
  sub->add_option("--out", rq->out, "the MCAP file (default: DIR/run.mcap)")->check(non_empty());
  sub->callback([rq] {
    try {
      export_mcap(*rq);
    } catch (const std::exception& e) {
      throw CLI::RuntimeError(report_error(e));
    }
  });
}

const Registration export_cmd(55, add_export);

}  // namespace
}  // namespace pedgait::cli
