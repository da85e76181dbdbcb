#include "pedgait/robot_yaml.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace pedgait {

namespace {

// The message on one line whatever the input: control characters and bytes that are not UTF-8
// (from a file name or a value quoted from the file) written as \n, \xNN; a message longer
// than a line cut short.
std::string one_line(const std::string& text) {
  constexpr std::size_t kMaxLength = 400;
  std::string out;
  const auto hex = [&out](unsigned char c) {
    constexpr char digits[] = "0123456789abcdef";
    out += "\\x";
    out += digits[c >> 4];
    out += digits[c & 15];
  };
  std::size_t i = 0;
  while (i < text.size() && out.size() < kMaxLength) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n", ++i;
    } else if (c < 0x20 || c == 0x7F) {
      hex(c), ++i;
    } else if (c < 0x80) {
      out += static_cast<char>(c), ++i;
    } else {
      // a whole UTF-8 sequence as it is, a stray byte as \xNN
      const int n = (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 ? 4 : 1;
      const std::string seq = text.substr(i, static_cast<std::size_t>(n));
      if (n > 1 && seq.size() == static_cast<std::size_t>(n) && text_problem(seq).empty()) {
        out += seq, i += static_cast<std::size_t>(n);
      } else {
        hex(c), ++i;
      }
    }
  }
  if (i < text.size()) out += "...";
  return out;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string field, const std::string& what)
    : std::runtime_error(one_line(file + ":" + std::to_string(line) + ": " + field + ": " + what)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Reads fields of one file, remembering the line of each so that a later validation error
// can name it.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const {
    throw InputError(file_, node.Mark().line + 1, field, what);
  }

  // a map whose keys must all be plain names in `allowed`, each given once
  void expect_map(const YAML::Node& node, const std::string& field,
                  const std::set<std::string>& allowed) {
    const std::string name = field.empty() ? "robot" : field;
    if (!node.IsMap()) fail(node, name, "must be a map");
    lines_[field] = node.Mark().line + 1;
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) {
        fail(kv.first, name, "a key must be a plain name, not a list, a map or empty");
      }
      const std::string& key = kv.first.Scalar();
      if (!allowed.count(key)) {
        fail(kv.first, join(field, key), "unknown key (a typo?)");
      }
      // YAML would keep the first of two equal keys and drop the second without a word
      if (!seen.insert(key).second) fail(kv.first, join(field, key), "duplicate key");
    }
  }

  double number(const YAML::Node& node, const std::string& field) {
    lines_[field] = node.Mark().line + 1;
    if (!node.IsScalar()) fail(node, field, "must be a number");
    try {
      const double x = node.as<double>();
      if (!std::isfinite(x)) fail(node, field, "must be finite");
      return x;
    } catch (const YAML::BadConversion&) {
      fail(node, field, "not a number '" + node.Scalar() + "'");
    }
  }

  Vec2 pair(const YAML::Node& node, const std::string& field) {
    if (!node.IsSequence() || node.size() != 2) fail(node, field, "must be a list of two numbers");
    return {number(node[0], field), number(node[1], field)};
  }

  // optional fields: apply f when present
  void optional(const YAML::Node& map, const std::string& parent, const char* key,
                const std::function<void(const YAML::Node&, const std::string&)>& f) {
    const YAML::Node n = map[key];
    if (n) f(n, join(parent, key));
  }

  // The line to blame for a field: the field itself; for a leg's field the shared one
  // (legs.FL.workspace.x -> workspace.x); a field that was left at its default is wrong only
  // through another key of its map, so the last key given there; else the map itself.
  int line_of(const std::string& field) const {
    for (const std::string& f : {field, shared_field(field)}) {
      if (f.empty()) continue;
      if (auto it = lines_.find(f); it != lines_.end()) return it->second;
      const auto dot = f.rfind('.');
      const std::string parent = dot == std::string::npos ? "" : f.substr(0, dot + 1);
      int sibling = 0;
      for (const auto& [name, line] : lines_) {
        if (!parent.empty() && name.rfind(parent, 0) == 0 &&
            name.find('.', parent.size()) == std::string::npos) {
          sibling = std::max(sibling, line);
        }
      }
      if (sibling > 0) return sibling;
    }
    for (std::string f = field;;) {
      if (auto it = lines_.find(f); it != lines_.end()) return it->second;
      const auto dot = f.rfind('.');
      if (dot == std::string::npos) return 0;
      f.resize(dot);
    }
  }
  bool has_prefix(const std::string& prefix) const {
    for (const auto& [name, line] : lines_) {
      if (name.rfind(prefix, 0) == 0) return true;
    }
    return false;
  }
  static std::string shared_field(const std::string& field) {
    if (field.rfind("legs.", 0) == 0 && field.size() > 8 && field[7] == '.') return field.substr(8);
    return "";
  }
  const std::string& file() const { return file_; }

  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

 private:
  std::string file_;
  std::map<std::string, int> lines_;
};

void read_workspace(Reader& rd, const YAML::Node& n, const std::string& field, SectorSpec& w) {
  rd.expect_map(n, field, {"inner_radius", "outer_radius", "angle_min_deg", "angle_max_deg"});
  rd.optional(n, field, "inner_radius",
              [&](auto& x, auto& f) { w.inner_radius = rd.number(x, f); });
  rd.optional(n, field, "outer_radius",
              [&](auto& x, auto& f) { w.outer_radius = rd.number(x, f); });
  rd.optional(n, field, "angle_min_deg",
              [&](auto& x, auto& f) { w.angle_min = rd.number(x, f) * kDeg; });
  rd.optional(n, field, "angle_max_deg",
              [&](auto& x, auto& f) { w.angle_max = rd.number(x, f) * kDeg; });
}

Robot read_robot(Reader& rd, const YAML::Node& root) {
  Robot r = chariot3();
  rd.expect_map(root, "",
                {"name", "mass", "center_of_mass", "hip_height", "cycle_time", "hardware_cycle",
                 "limits", "wheels", "links", "joint_limits_deg", "leg_bases", "workspace",
                 "return", "actuators", "legs"});
  rd.optional(root, "", "name", [&](auto& x, auto& f) {
    if (!x.IsScalar()) rd.fail(x, f, "must be a string");
    if (const std::string problem = text_problem(x.Scalar()); !problem.empty()) {
      rd.fail(x, f, problem);
    }
    r.name = x.Scalar();
  });
  // plain numbers, one table
  const std::pair<const char*, double*> scalars[] = {{"mass", &r.mass},
                                                     {"hip_height", &r.hip_height},
                                                     {"cycle_time", &r.cycle_time},
                                                     {"hardware_cycle", &r.hardware_cycle}};
  for (const auto& [key, dst] : scalars) {
    rd.optional(root, "", key, [&, dst = dst](auto& x, auto& f) { *dst = rd.number(x, f); });
  }
  rd.optional(root, "", "center_of_mass",
              [&](auto& x, auto& f) { r.center_of_mass = rd.pair(x, f); });
  // groups of numbers
  struct Group {
    const char* name;
    std::vector<std::pair<const char*, double*>> fields;
  };
  const Group groups[] = {
      {"limits", {{"max_speed", &r.max_speed}, {"max_yaw_rate", &r.max_yaw_rate}}},
      {"wheels", {{"diameter", &r.wheels.diameter}, {"tread", &r.wheels.tread}}},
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
  for (const Group& g : groups) {
    const YAML::Node n = root[g.name];
    if (!n) continue;
    std::set<std::string> keys;
    for (const auto& [k, d] : g.fields) keys.insert(k);
    rd.expect_map(n, g.name, keys);
    for (const auto& [k, d] : g.fields) {
      rd.optional(n, g.name, k, [&, d = d](auto& x, auto& f) { *d = rd.number(x, f); });
    }
  }
  rd.optional(root, "", "joint_limits_deg", [&](auto& n, auto& field) {
    rd.expect_map(n, field, {"hip_yaw", "hip_pitch", "knee"});
    const char* names[3] = {"hip_yaw", "hip_pitch", "knee"};
    for (int j = 0; j < 3; ++j) {
      rd.optional(n, field, names[j], [&](auto& x, auto& f) {
        const Vec2 lim = rd.pair(x, f);
        r.joint_limits.min[j] = lim.x * kDeg;
        r.joint_limits.max[j] = lim.y * kDeg;
      });
    }
  });
  // symmetric layout, then per-leg overrides
  double front_back = 0.92, left_right = 0.40;
  rd.optional(root, "", "leg_bases", [&](auto& n, auto& field) {
    rd.expect_map(n, field, {"front_back", "left_right"});
    rd.optional(n, field, "front_back", [&](auto& x, auto& f) { front_back = rd.number(x, f); });
    rd.optional(n, field, "left_right", [&](auto& x, auto& f) { left_right = rd.number(x, f); });
  });
  SectorSpec shared;
  rd.optional(root, "", "workspace",
              [&](auto& n, auto& field) { read_workspace(rd, n, field, shared); });
  r.legs = symmetric_legs(front_back, left_right, shared);
  rd.optional(root, "", "legs", [&](auto& n, auto& field) {
    rd.expect_map(n, field, {"FL", "FR", "HL", "HR"});
    for (int i = 0; i < r.leg_count(); ++i) {
      rd.optional(n, field, r.legs[i].name.c_str(), [&](auto& leg, auto& lf) {
        rd.expect_map(leg, lf, {"base", "workspace"});
        rd.optional(leg, lf, "base", [&](auto& x, auto& f) { r.legs[i].base = rd.pair(x, f); });
        rd.optional(leg, lf, "workspace",
                    [&](auto& x, auto& f) { read_workspace(rd, x, f, r.legs[i].workspace); });
      });
    }
  });
  return r;
}

}  // namespace

namespace {

// Sees the documents of a YAML stream go by, keeping where each starts.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

std::string yaml_syntax_message(const std::string& m, int column) {
  const auto has = [&](const char* w) { return m.find(w) != std::string::npos; };
  const char* what = has("sequence flow")     ? "a list '[ ... ]' is not closed"
                     : has("map flow")        ? "a mapping '{ ... }' is not closed"
                     : has("end of sequence") ? "a list is not closed"
                     : has("end of map")      ? "a mapping is not closed"
                     : has("tab")             ? "a tab where indentation is expected (use spaces)"
                     : has("escape")          ? "an unknown escape in a quoted string"
                     : has("quote") || has("EOF")    ? "a quoted string or a block is not closed"
                     : has("block entry")            ? "a list entry '-' where none can stand"
                     : has("map value")              ? "a ':' where no value can stand"
                     : has("key")                    ? "a key where none can stand"
                     : has("anchor") || has("alias") ? "an anchor or alias that is not valid"
                     : has("tag")                    ? "a tag that is not valid"
                     : has("directive")              ? "a directive that is not valid"
                                                     : "the text does not parse";
  return "not valid YAML at column " + std::to_string(column + 1) + ": " + what;
}

int second_yaml_document_line(const std::string& text, const std::string& name) {
  // YAML::LoadAll is not used: on some malformed text (a leading ',') the parser hands out one
  // empty document after another without reading on, and LoadAll never returns
  std::istringstream in(text);
  DocumentStarts documents;
  try {
    YAML::Parser parser(in);
    while (documents.starts.size() < 2 && parser.HandleNextDocument(documents)) {
      const auto& s = documents.starts;
      if (s.size() == 2 && s[1].pos <= s[0].pos) {
        throw InputError(name, s[0].line + 1, "yaml", "not valid YAML (the parser stops here)");
      }
    }
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line + 1, "yaml", yaml_syntax_message(e.msg, e.mark.column));
  }
  return documents.starts.size() >= 2 ? documents.starts[1].line + 1 : 0;
}

Robot parse_robot_yaml(const std::string& text, const std::string& name) {
  Reader rd(name);
  if (const int line = second_yaml_document_line(text, name); line > 0) {
    throw InputError(name, line, "yaml",
                     "a second YAML document (a robot file holds one; '---' starts another)");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line + 1, "yaml", yaml_syntax_message(e.msg, e.mark.column));
  }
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
    // a leg's value that comes from the shared section is named as written in the file
    std::string field = e.field();
    const std::string shared = Reader::shared_field(field);
    if (!shared.empty() && !rd.has_prefix(field.substr(0, 7))) field = shared;
    throw InputError(name, rd.line_of(e.field()), field, what);
  }
  return r;
}

Robot load_robot_yaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", "cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_robot_yaml(ss.str(), path);
}

}  // namespace pedgait
