// Gait files (algorithm.md §13): a name, the groups by leg names, the limiter policy.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "pedgait/gait.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/yaml_reader.hpp"

namespace pedgait {

namespace {

std::string known_legs(const Robot& robot) {
  std::string s;
  for (const LegSpec& leg : robot.legs) s += (s.empty() ? "" : ", ") + leg.name;
  return s;
}

// A gait file of kind free (algorithm.md §16): a name, and optionally max_returning and
// min_stability_margin; the planner chooses the legs of each return.
GaitSpec parse_free_gait(const YAML::Node& root, YamlReader& rd, const Robot& robot) {
  for (const char* key : {"groups", "limiter"}) {
    if (root[key]) {
      rd.fail(root[key], key, "is not a setting of the free gait (it chooses the legs itself)");
    }
  }
  if (!root["name"]) rd.fail(root, "name", "missing (a gait file names its name)");
  const int n = robot.leg_count();
  int max_returning = 0;
  if (const YAML::Node m = root["max_returning"]) {
    const std::int64_t v = rd.integer(m, "max_returning");
    if (v < 1 || v >= n) {
      rd.fail(m, "max_returning",
              "must be from 1 to " + std::to_string(n - 1) + " legs (" + robot.name + " has " +
                  std::to_string(n) + "), not " + std::to_string(v));
    }
    max_returning = static_cast<int>(v);
  }
  double margin = kDefaultFreeStabilityMargin;
  if (const YAML::Node m = root["min_stability_margin"]) {
    margin = rd.number(m, "min_stability_margin", {.at_least = 0.0, .at_most = 1000.0});
  }
  GaitSpec g = free_gait(robot, max_returning, margin);
  g.name = rd.string(root["name"], "name");
  try {
    validate(g, robot);
  } catch (const ConfigError& e) {
    const std::string what = std::string(e.what()).substr(e.field().size() + 2);
    const bool on_name = e.field() == "gait.name" || !root["min_stability_margin"];
    const char* field = e.field() == "gait.name" ? "name" : "min_stability_margin";
    throw InputError(rd.file(), rd.line(on_name ? "name" : "min_stability_margin"), field, what);
  }
  return g;
}

}  // namespace

GaitSpec parse_gait_yaml(const std::string& text, const std::string& file, const Robot& robot) {
  const YAML::Node root = load_one_document(text, file);
  YamlReader rd(file, "gait");
  rd.check_keys(root, "",
                {"name", "kind", "groups", "limiter", "min_stability_margin", "max_returning"});
  if (const YAML::Node kind = root["kind"]) {
    const std::string k = rd.string(kind, "kind");
    if (k != "free" && k != "groups") {
      rd.fail(kind, "kind", "'" + k + "' is not a kind of gait (groups or free)");
    }
    if (k == "free") return parse_free_gait(root, rd, robot);
  }
  if (root["max_returning"]) {
    rd.fail(root["max_returning"], "max_returning", "is a setting of the free gait (kind: free)");
  }
  for (const char* key : {"name", "groups", "limiter"}) {
    if (!root[key]) rd.fail(root, key, "missing (a gait file names its name, groups and limiter)");
  }
  GaitSpec g;
  g.leg_count = robot.leg_count();
  g.name = rd.string(root["name"], "name");

  const std::string limiter = rd.string(root["limiter"], "limiter");
  if (limiter == "while-returning") {
    g.limiter = LimiterPolicy::kWhileReturning;
  } else if (limiter == "every-support-group") {
    g.limiter = LimiterPolicy::kEverySupportGroup;
  } else {
    rd.fail(root["limiter"], "limiter",
            "'" + limiter + "' is not a policy (while-returning or every-support-group)");
  }
  if (const YAML::Node m = root["min_stability_margin"]) {
    g.min_stability_margin =
        rd.number(m, "min_stability_margin", {.at_least = 0.0, .at_most = 1000.0});
  }

  const YAML::Node groups = root["groups"];
  const std::vector<std::vector<std::string>> names = rd.string_lists(groups, "groups");
  if (names.size() < 2) rd.fail(groups, "groups", "needs at least two groups");
  if (names.size() > static_cast<std::size_t>(robot.leg_count())) {
    rd.fail(groups, "groups",
            "has " + std::to_string(names.size()) + " groups; the robot has " +
                std::to_string(robot.leg_count()) + " legs");
  }
  g.group_of_leg.fill(-1);
  g.group_count = static_cast<int>(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string field = YamlReader::entry("groups", k);
    if (names[k].empty()) rd.fail(groups[k], field, "must name at least one leg");
    for (std::size_t j = 0; j < names[k].size(); ++j) {
      const std::string& name = names[k][j];
      const int i = robot.leg_index(name);
      if (i < 0) {
        rd.fail(groups[k][j], YamlReader::entry(field, j),
                "unknown leg '" + name + "' (the legs of " + robot.name + ": " + known_legs(robot) +
                    ")");
      }
      if (g.group_of_leg[i] >= 0) {
        rd.fail(groups[k][j], YamlReader::entry(field, j),
                "leg " + name + " is in group " + std::to_string(g.group_of_leg[i] + 1) +
                    " already (a leg returns with one group)");
      }
      g.group_of_leg[i] = static_cast<int>(k);
    }
  }
  for (int i = 0; i < robot.leg_count(); ++i) {
    if (g.group_of_leg[i] < 0) {
      rd.fail(groups, "groups", "leg " + robot.legs[i].name + " is in no group");
    }
  }
  for (int i = robot.leg_count(); i < kMaxLegs; ++i) g.group_of_leg[i] = 0;  // no legs there
  try {
    validate(g, robot);
  } catch (const ConfigError& e) {
    // "gait.groups.2" (1-based) is the file's groups[1]
    const std::string what = std::string(e.what()).substr(e.field().size() + 2);
    std::string field = e.field().rfind("gait.", 0) == 0 ? e.field().substr(5) : e.field();
    int line = rd.line(field == "name" ? "name" : "groups");
    if (field.rfind("groups.", 0) == 0) {
      const int k = std::atoi(field.c_str() + 7) - 1;
      if (k >= 0 && k < g.group_count) {
        field = YamlReader::entry("groups", static_cast<std::size_t>(k));
        if (const int l = rd.line(YamlReader::entry(field, 0)); l > 0) line = l;
      }
    }
    throw InputError(file, line, field, what);
  }
  return g;
}

GaitSpec load_gait_yaml(const std::string& path, const Robot& robot) {
  return parse_gait_yaml(read_input_file(path, "a gait file (YAML)"), path, robot);
}

bool names_gait_file(const std::string& name_or_file) noexcept {
  return name_or_file.ends_with(".yaml") || name_or_file.ends_with(".yml") ||
         name_or_file.find('/') != std::string::npos;
}

GaitSpec resolve_gait(const std::string& name_or_file, const Robot& robot) {
  if (auto g = builtin_gait(name_or_file, robot)) {
    validate(*g, robot);
    return *g;
  }
  if (names_gait_file(name_or_file)) return load_gait_yaml(name_or_file, robot);
  std::string known;
  for (const std::string& n : builtin_gait_names(robot)) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("gait", "unknown gait '" + name_or_file + "' for " + robot.name + " (" +
                                std::to_string(robot.leg_count()) + " legs; built in: " +
                                (known.empty() ? "none" : known) + "; or a gait file .yaml)");
}

}  // namespace pedgait
