// Gait files (algorithm.md §7): a name, the groups by leg names, the limiter policy.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pedgait/gait.hpp"
#include "pedgait/robot_yaml.hpp"

namespace pedgait {

namespace {

struct GaitReader {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const {
    throw InputError(file, node.Mark().line + 1, field, what);
  }
  std::string scalar(const YAML::Node& node, const std::string& field, const char* what) const {
    if (!node.IsScalar()) fail(node, field, std::string("must be ") + what);
    return node.Scalar();
  }
};

std::string known_legs(const Robot& robot) {
  std::string s;
  for (const LegSpec& leg : robot.legs) s += (s.empty() ? "" : ", ") + leg.name;
  return s;
}

}  // namespace

GaitSpec parse_gait_yaml(const std::string& text, const std::string& file, const Robot& robot) {
  if (const int line = second_yaml_document_line(text, file); line > 0) {
    throw InputError(file, line, "yaml",
                     "a second YAML document (a gait file holds one; '---' starts another)");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, "yaml", yaml_syntax_message(e.msg, e.mark.column));
  }
  const GaitReader rd{file};
  if (!root.IsMap()) rd.fail(root, "gait", "must be a map with name, groups and limiter");
  const std::set<std::string> allowed = {"name", "groups", "limiter", "min_stability_margin"};
  std::set<std::string> seen;
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) rd.fail(kv.first, "gait", "a key must be a plain name");
    const std::string& key = kv.first.Scalar();
    if (!allowed.count(key)) {
      rd.fail(kv.first, key, "unknown key (expected name, groups, limiter, min_stability_margin)");
    }
    if (!seen.insert(key).second) rd.fail(kv.first, key, "duplicate key");
  }
  for (const char* key : {"name", "groups", "limiter"}) {
    if (!root[key]) rd.fail(root, key, "is missing");
  }
  GaitSpec g;
  g.leg_count = robot.leg_count();
  g.name = rd.scalar(root["name"], "name", "a name");
  if (g.name.empty()) rd.fail(root["name"], "name", "must not be empty");
  if (const std::string p = text_problem(g.name); !p.empty()) rd.fail(root["name"], "name", p);

  const std::string limiter = rd.scalar(root["limiter"], "limiter", "a word");
  if (limiter == "while-returning") {
    g.limiter = LimiterPolicy::kWhileReturning;
  } else if (limiter == "every-support-group") {
    g.limiter = LimiterPolicy::kEverySupportGroup;
  } else {
    rd.fail(root["limiter"], "limiter",
            "'" + limiter + "' is not a policy (while-returning or every-support-group)");
  }
  if (const YAML::Node m = root["min_stability_margin"]) {
    rd.scalar(m, "min_stability_margin", "a number [m]");
    try {
      g.min_stability_margin = m.as<double>();
    } catch (const YAML::BadConversion&) {
      rd.fail(m, "min_stability_margin", "not a number '" + m.Scalar() + "'");
    }
    if (!(g.min_stability_margin >= 0 && g.min_stability_margin <= 1e3)) {
      rd.fail(m, "min_stability_margin", "must be a number from 0 to 1000 m");
    }
  }

  const YAML::Node groups = root["groups"];
  if (!groups.IsSequence() || groups.size() < 2) {
    rd.fail(groups, "groups", "must be a list of at least two groups, each a list of leg names");
  }
  if (groups.size() > static_cast<std::size_t>(robot.leg_count())) {
    rd.fail(groups, "groups",
            "has " + std::to_string(groups.size()) + " groups; the robot has " +
                std::to_string(robot.leg_count()) + " legs");
  }
  LegArray<int> group_line{};
  g.group_of_leg.fill(-1);
  g.group_count = static_cast<int>(groups.size());
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const std::string field = "groups." + std::to_string(k + 1);
    const YAML::Node grp = groups[k];
    group_line[k] = grp.Mark().line + 1;
    if (!grp.IsSequence() || grp.size() == 0) {
      rd.fail(grp, field, "must be a non-empty list of leg names");
    }
    for (const YAML::Node& leg : grp) {
      const std::string name = rd.scalar(leg, field, "a leg name");
      const int i = robot.leg_index(name);
      if (i < 0) {
        rd.fail(leg, field,
                "unknown leg '" + name + "' (the legs of " + robot.name + ": " + known_legs(robot) +
                    ")");
      }
      if (g.group_of_leg[i] >= 0) {
        rd.fail(leg, field,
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
  try {
    validate(g, robot);
  } catch (const ConfigError& e) {
    const std::string what = std::string(e.what()).substr(e.field().size() + 2);
    std::string field = e.field().rfind("gait.", 0) == 0 ? e.field().substr(5) : e.field();
    int line = root.Mark().line + 1;
    if (field.rfind("groups.", 0) == 0) {
      const int k = std::atoi(field.c_str() + 7) - 1;
      if (k >= 0 && k < g.group_count) line = group_line[k];
    }
    throw InputError(file, line, field, what);
  }
  return g;
}

GaitSpec load_gait_yaml(const std::string& path, const Robot& robot) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", "cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_gait_yaml(ss.str(), path, robot);
}

GaitSpec resolve_gait(const std::string& name_or_file, const Robot& robot) {
  if (auto g = builtin_gait(name_or_file, robot)) {
    validate(*g, robot);
    return *g;
  }
  const auto ends = [&](const char* s) {
    const std::string e = s;
    return name_or_file.size() > e.size() &&
           name_or_file.compare(name_or_file.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".yaml") || ends(".yml") || name_or_file.find('/') != std::string::npos) {
    return load_gait_yaml(name_or_file, robot);
  }
  std::string known;
  for (const std::string& n : builtin_gait_names(robot)) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError("gait", "unknown gait '" + name_or_file + "' for " + robot.name + " (" +
                                std::to_string(robot.leg_count()) + " legs; built in: " +
                                (known.empty() ? "none" : known) + "; or a gait file .yaml)");
}

}  // namespace pedgait
