// Reading a robot file (robot_yaml.hpp): the values with the YAML reader, then validate(), whose
// errors are traced back to the line and key of the file.
#include "pedgait/robot_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>

#include "pedgait/yaml_reader.hpp"

namespace pedgait {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// optional fields: apply f when present
void optional(const YAML::Node& map, const std::string& parent, const char* key,
              const std::function<void(const YAML::Node&, const std::string&)>& f) {
  const YAML::Node n = map[key];
  if (n) f(n, YamlReader::join(parent, key));
}

Vec2 vec2_of(YamlReader& rd, const YAML::Node& node, const std::string& field) {
  const std::vector<double> xy = rd.numbers(node, field, 2);
  return {xy[0], xy[1]};
}

// a leg's field as the shared one: legs.FL.workspace.x -> workspace.x ("" for other fields)
std::string shared_field(const std::string& field) {
  if (field.rfind("legs.", 0) == 0 && field.size() > 8 && field[7] == '.') return field.substr(8);
  return "";
}

// The file's name of a model's field: angles are written in degrees there
// (joint_limits.knee -> joint_limits_deg.knee, workspace.angle_min -> workspace.angle_min_deg).
std::string file_field(const std::string& field) {
  const std::string joint_limits = "joint_limits.";
  if (field.rfind(joint_limits, 0) == 0) {
    return "joint_limits_deg." + field.substr(joint_limits.size());
  }
  for (const std::string angle : {".angle_min", ".angle_max"}) {
    if (field.size() >= angle.size() &&
        field.compare(field.size() - angle.size(), angle.size(), angle) == 0) {
      return field + "_deg";
    }
  }
  return field;
}

bool has_prefix(const std::map<std::string, int>& lines, const std::string& prefix) {
  for (const auto& [name, line] : lines) {
    if (name.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// The line to blame for a field: the field itself; for a leg's field the shared one
// (legs.FL.workspace.x -> workspace.x); a field that was left at its default is wrong only
// through another key of its map, so the last key given there; else the map itself.
int line_of(const std::map<std::string, int>& lines, const std::string& field) {
  for (const std::string& f : {field, shared_field(field)}) {
    if (f.empty()) continue;
    if (auto it = lines.find(f); it != lines.end()) return it->second;
    const auto dot = f.rfind('.');
    const std::string parent = dot == std::string::npos ? "" : f.substr(0, dot + 1);
    int sibling = 0;
    for (const auto& [name, line] : lines) {
      if (!parent.empty() && name.rfind(parent, 0) == 0 &&
          name.find('.', parent.size()) == std::string::npos) {
        sibling = std::max(sibling, line);
      }
    }
    if (sibling > 0) return sibling;
  }
  for (std::string f = field;;) {
    if (auto it = lines.find(f); it != lines.end()) return it->second;
    const auto dot = f.rfind('.');
    if (dot == std::string::npos) return 0;
    f.resize(dot);
  }
}

void read_workspace(YamlReader& rd, const YAML::Node& n, const std::string& field, SectorSpec& w) {
  rd.check_keys(n, field, {"inner_radius", "outer_radius", "angle_min_deg", "angle_max_deg"});
  optional(n, field, "inner_radius", [&](auto& x, auto& f) { w.inner_radius = rd.number(x, f); });
  optional(n, field, "outer_radius", [&](auto& x, auto& f) { w.outer_radius = rd.number(x, f); });
  optional(n, field, "angle_min_deg",
           [&](auto& x, auto& f) { w.angle_min = rd.number(x, f) * kDeg; });
  optional(n, field, "angle_max_deg",
           [&](auto& x, auto& f) { w.angle_max = rd.number(x, f) * kDeg; });
}

// The leg list: each leg's name, hip and sector, angles counter-clockwise from the body's +x
// axis, the sector running counter-clockwise from from_deg to to_deg (algorithm.md §1.2).
std::vector<LegSpec> read_leg_list(YamlReader& rd, const YAML::Node& list) {
  std::vector<LegSpec> legs;
  if (list.size() > 64) rd.fail(list, "legs", "has " + std::to_string(list.size()) + " legs");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node leg = list[i];
    const std::string f = YamlReader::entry("legs", i);
    rd.check_keys(leg, f, {"name", "hip", "sector"});
    for (const char* key : {"name", "hip", "sector"}) {
      if (!leg[key])
        rd.fail(leg, YamlReader::join(f, key), "missing (a leg has name, hip, sector)");
    }
    const std::string name = rd.string(leg["name"], YamlReader::join(f, "name"));
    const Vec2 hip = vec2_of(rd, leg["hip"], YamlReader::join(f, "hip"));
    const YAML::Node s = leg["sector"];
    const std::string sf = YamlReader::join(f, "sector");
    rd.check_keys(s, sf, {"inner_radius", "outer_radius", "from_deg", "to_deg"});
    double v[4] = {};
    const char* keys[4] = {"inner_radius", "outer_radius", "from_deg", "to_deg"};
    for (int k = 0; k < 4; ++k) {
      if (!s[keys[k]]) rd.fail(s, YamlReader::join(sf, keys[k]), "missing");
      v[k] = rd.number(s[keys[k]], YamlReader::join(sf, keys[k]));
    }
    for (int k = 2; k < 4; ++k) {
      if (std::abs(v[k]) > 360) {
        rd.fail(s[keys[k]], YamlReader::join(sf, keys[k]), "must be within -360 to 360 degrees");
      }
    }
    if (v[2] == v[3]) {
      rd.fail(s["to_deg"], YamlReader::join(sf, "to_deg"),
              "must differ from from_deg (the sector runs counter-clockwise from from_deg)");
    }
    legs.push_back(leg_from_absolute_sector(name, hip, v[0], v[1], v[2], v[3]));
  }
  if (list.size() < static_cast<std::size_t>(kMinLegs) ||
      list.size() > static_cast<std::size_t>(kMaxLegs)) {
    rd.fail(list, "legs",
            "a robot has " + std::to_string(kMinLegs) + " to " + std::to_string(kMaxLegs) +
                " legs, the list has " + std::to_string(list.size()));
  }
  return legs;
}

// A validation error's field of a robot given as a leg list, as the file spells it:
// legs.L1.base -> legs[0].hip, legs.L1.workspace.inner_radius -> legs[0].sector.inner_radius,
// the sector's angles and the whole sector -> legs[0].sector, legs.3.name -> legs[2].name.
std::string leg_list_field(const Robot& r, const std::string& field) {
  if (field.rfind("legs.", 0) != 0) return file_field(field);
  const std::string rest = field.substr(5);
  const auto dot = rest.find('.');
  const std::string key = rest.substr(0, dot);
  const std::string tail = dot == std::string::npos ? "" : rest.substr(dot + 1);
  int i = r.leg_index(key);
  if (i < 0 && !key.empty() && std::all_of(key.begin(), key.end(), ::isdigit)) {
    i = std::atoi(key.c_str()) - 1;
  }
  if (i < 0) return field;
  const std::string leg = YamlReader::entry("legs", static_cast<std::size_t>(i));
  if (tail == "base") return leg + ".hip";
  if (tail == "workspace.inner_radius" || tail == "workspace.outer_radius") {
    return leg + ".sector." + tail.substr(10);
  }
  if (tail.rfind("workspace", 0) == 0) return leg + ".sector";
  return tail.empty() ? leg : leg + "." + tail;
}

Robot read_robot(YamlReader& rd, const YAML::Node& root) {
  Robot r = chariot3();
  rd.check_keys(root, "",
                {"name", "mass", "center_of_mass", "hip_height", "cycle_time", "hardware_cycle",
                 "limits", "wheels", "links", "joint_limits_deg", "leg_bases", "workspace",
                 "return", "actuators", "legs"});
  optional(root, "", "name", [&](auto& x, auto& f) { r.name = rd.string(x, f); });
  // plain numbers, one table
  const std::pair<const char*, double*> scalars[] = {{"mass", &r.mass},
                                                     {"hip_height", &r.hip_height},
                                                     {"cycle_time", &r.cycle_time},
                                                     {"hardware_cycle", &r.hardware_cycle}};
  for (const auto& [key, dst] : scalars) {
    optional(root, "", key, [&, dst = dst](auto& x, auto& f) { *dst = rd.number(x, f); });
  }
  optional(root, "", "center_of_mass",
           [&](auto& x, auto& f) { r.center_of_mass = vec2_of(rd, x, f); });
  // groups of numbers
  struct Group {
    const char* name;
    std::vector<std::pair<const char*, double*>> fields;
  };
  const Group groups[] = {
      {"limits", {{"max_speed", &r.max_speed}, {"max_yaw_rate", &r.max_yaw_rate}}},
      {"wheels",
       {{"diameter", &r.wheels.diameter},
        {"tread", &r.wheels.tread},
        {"axle_x", &r.wheels.axle_x}}},
      {"links",
       {{"hip_offset", &r.links.hip_offset}, {"thigh", &r.links.thigh}, {"shank", &r.links.shank}}},
      {"return",
       {{"lift_height", &r.ret.lift_height},
        {"lift_speed", &r.ret.lift_speed},
        {"swing_speed", &r.ret.swing_speed},
        {"place_speed", &r.ret.place_speed},
        {"margin_time", &r.ret.margin_time}}},
      {"actuators",
       {{"hip_yaw_power", &r.actuators.hip_yaw_power},
        {"hip_pitch_power", &r.actuators.hip_pitch_power},
        {"knee_power", &r.actuators.knee_power},
        {"wheel_power", &r.actuators.wheel_power}}},
  };
  // `wheels: none`: a walker
  if (const YAML::Node w = root["wheels"]; w && w.IsScalar() && w.Scalar() == "none") {
    r.wheels.present = false;
  }
  for (const Group& g : groups) {
    const YAML::Node n = root[g.name];
    if (!n || (std::string(g.name) == "wheels" && !r.wheels.present)) continue;
    std::vector<std::string> keys;
    for (const auto& [k, d] : g.fields) keys.push_back(k);
    rd.check_keys(n, g.name, keys);
    for (const auto& [k, d] : g.fields) {
      optional(n, g.name, k, [&, d = d](auto& x, auto& f) { *d = rd.number(x, f); });
    }
  }
  optional(root, "", "joint_limits_deg", [&](auto& n, auto& field) {
    rd.check_keys(n, field, {"hip_yaw", "hip_pitch", "knee"});
    const char* names[3] = {"hip_yaw", "hip_pitch", "knee"};
    for (int j = 0; j < 3; ++j) {
      optional(n, field, names[j], [&](auto& x, auto& f) {
        const Vec2 lim = vec2_of(rd, x, f);
        r.joint_limits.min[j] = lim.x * kDeg;
        r.joint_limits.max[j] = lim.y * kDeg;
      });
    }
  });
  // symmetric layout, then per-leg overrides
  double front_back = 0.92, left_right = 0.40;
  optional(root, "", "leg_bases", [&](auto& n, auto& field) {
    rd.check_keys(n, field, {"front_back", "left_right"});
    // the hips stand at half these from the centre, within the +-1000 m of every hip: checked
    // here, where the file's key and value are known (validate names each leg's base)
    const NumberBounds within{.at_least = -2 * kMaxRobotLength, .at_most = 2 * kMaxRobotLength};
    optional(n, field, "front_back",
             [&](auto& x, auto& f) { front_back = rd.number(x, f, within); });
    optional(n, field, "left_right",
             [&](auto& x, auto& f) { left_right = rd.number(x, f, within); });
  });
  SectorSpec shared;
  optional(root, "", "workspace",
           [&](auto& n, auto& field) { read_workspace(rd, n, field, shared); });
  r.legs = symmetric_legs(front_back, left_right, shared);
  // the leg list: any legs, each with its hip and sector; not with the symmetric layout
  if (const YAML::Node list = root["legs"]; list && list.IsSequence()) {
    for (const char* key : {"leg_bases", "workspace"}) {
      if (root[key]) {
        rd.fail(root[key], key,
                "not with a leg list: 'legs' gives each leg's hip and sector (remove this key)");
      }
    }
    r.legs = read_leg_list(rd, list);
    return r;
  }
  optional(root, "", "legs", [&](auto& n, auto& field) {
    rd.check_keys(n, field, {"FL", "FR", "HL", "HR"});
    for (int i = 0; i < r.leg_count(); ++i) {
      optional(n, field, r.legs[i].name.c_str(), [&](auto& leg, auto& lf) {
        rd.check_keys(leg, lf, {"base", "workspace"});
        optional(leg, lf, "base", [&](auto& x, auto& f) { r.legs[i].base = vec2_of(rd, x, f); });
        optional(leg, lf, "workspace",
                 [&](auto& x, auto& f) { read_workspace(rd, x, f, r.legs[i].workspace); });
      });
    }
  });
  return r;
}

}  // namespace

Robot parse_robot_yaml(const std::string& text, const std::string& name) {
  const YAML::Node root = load_one_document(text, name);
  YamlReader rd(name, "robot");
  Robot r;
  try {
    r = read_robot(rd, root);
  } catch (const YAML::Exception& e) {
    // a shape of YAML the reader does not expect: the line, in our words
    throw InputError(name, e.mark.line + 1, "yaml", "cannot be read as a robot file");
  }
  try {
    validate(r);
  } catch (const ConfigError& e) {
    const std::string what = std::string(e.what()).substr(e.field().size() + 2);
    // named as written in the file: angles in degrees, a leg's value that comes from the shared
    // section by the shared key
    const bool leg_list = root["legs"] && root["legs"].IsSequence();
    const std::string written = leg_list ? leg_list_field(r, e.field()) : file_field(e.field());
    std::string field = written;
    const std::string shared = shared_field(field);
    if (!shared.empty() && !has_prefix(rd.lines(), field.substr(0, 7))) field = shared;
    throw InputError(name, line_of(rd.lines(), written), field, what);
  }
  return r;
}

Robot load_robot_yaml(const std::string& path) {
  return parse_robot_yaml(read_input_file(path, "a robot file (YAML)"), path);
}

}  // namespace pedgait
