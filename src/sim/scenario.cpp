// Scenarios: reading and writing command tables (CSV) and scenario files (YAML), and the command
// at a given time (interfaces.md, "Command table").
#include "pedgait/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "pedgait/errors.hpp"
#include "pedgait/gait.hpp"
#include "pedgait/number_text.hpp"
#include "pedgait/robot.hpp"
#include "pedgait/yaml_reader.hpp"

namespace pedgait {

namespace {

constexpr std::array<const char*, 3> kColumns = {"t", "v", "w"};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

std::string file_stem(const std::string& file_name) {
  return std::filesystem::path(file_name).stem().string();
}

// splits a CSV line at commas (the table has no quoted fields)
std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

// the check every table shares, whatever its source: times non-negative and non-decreasing.
// Empty when row i is fine, else what is wrong with its time.
std::string row_time_error(const std::vector<CommandBreakpoint>& table, std::size_t i) {
  std::ostringstream msg;
  if (table[i].t < 0) {
    msg << "negative time " << table[i].t;
  } else if (table[i].t > kMaxScenarioDuration) {
    msg << "time " << table[i].t << " is beyond the longest run, 86400 s (a day)";
  } else if (i > 0 && table[i].t < table[i - 1].t) {
    msg << "time " << table[i].t << " is before the previous row's " << table[i - 1].t
        << " (times must be non-decreasing)";
  }
  return msg.str();
}

// one breakpoint, written as [t, v, w] or {t:, v:, w:}, optionally with a gait change: [t, v, w,
// gait] or {t:, v:, w:, gait:}
CommandBreakpoint read_breakpoint(YamlReader& r, const YAML::Node& node, const std::string& prefix,
                                  std::vector<GaitChange>& changes) {
  std::array<double, 3> values{};
  YAML::Node gait;
  bool has_gait = false;
  if (node.IsSequence()) {
    if (node.size() != 3 && node.size() != 4) {
      r.fail(node, prefix,
             "expected [t, v, w] or [t, v, w, gait], found " + std::to_string(node.size()) +
                 " values");
    }
    for (std::size_t c = 0; c < 3; ++c) values[c] = r.number(node[c], prefix + "." + kColumns[c]);
    if (node.size() == 4) gait = node[3], has_gait = true;
  } else if (node.IsMap()) {
    r.check_keys(node, prefix, {"t", "v", "w", "gait"});
    for (std::size_t c = 0; c < 3; ++c) {
      const YAML::Node value = node[kColumns[c]];
      if (!value) r.fail(node, prefix + "." + kColumns[c], "missing");
      values[c] = r.number(value, prefix + "." + kColumns[c]);
    }
    if (node["gait"]) gait = node["gait"], has_gait = true;
  } else {
    r.fail(node, prefix, "expected [t, v, w] or {t:, v:, w:}");
  }
  if (has_gait) {
    const std::string field = prefix + ".gait";
    changes.push_back({values[0], r.string(gait, field), {r.file(), r.line(field), field}});
  }
  return {values[0], values[1], values[2]};
}

std::vector<CommandBreakpoint> read_commands(YamlReader& r, const YAML::Node& commands,
                                             std::vector<GaitChange>& changes) {
  if (!commands.IsSequence()) r.fail(commands, "commands", "expected a list of [t, v, w]");
  if (commands.size() == 0) r.fail(commands, "commands", "no command rows");
  std::vector<CommandBreakpoint> table;
  table.reserve(commands.size());
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const std::string prefix = "commands[" + std::to_string(i) + "]";
    const YAML::Node row = commands[i];
    table.push_back(read_breakpoint(r, row, prefix, changes));
    if (const std::string error = row_time_error(table, i); !error.empty()) {
      r.fail(row.IsSequence() ? row[0] : row["t"], prefix + ".t", error);
    }
  }
  return table;
}

RandomCommandOptions read_random_options(YamlReader& r, const YAML::Node& node,
                                         std::optional<double> duration) {
  if (!node.IsMap()) r.fail(node, "random", "expected a map {seed:, duration:, ...}");
  r.check_keys(node, "random",
               {"seed", "duration", "max_speed", "max_yaw_rate", "min_segment", "max_segment"});
  RandomCommandOptions o;
  if (node["seed"]) o.seed = r.unsigned_integer(node["seed"], "random.seed");
  // the generated table lasts the scenario's duration unless random.duration says otherwise
  if (duration) o.duration = *duration;
  // every bound finite; the segment lengths and the duration positive, |v| and |w| drawn up to
  // at most kMaxRandomCommand
  const NumberBounds positive{.greater_than = 0};
  const NumberBounds command{.at_least = 0, .at_most = kMaxRandomCommand};
  const struct {
    const char* key;
    double* value;
    NumberBounds bounds;
  } values[] = {{"duration", &o.duration, positive},
                {"max_speed", &o.max_speed, command},
                {"max_yaw_rate", &o.max_yaw_rate, command},
                {"min_segment", &o.min_segment, positive},
                {"max_segment", &o.max_segment, positive}};
  for (const auto& v : values) {
    if (node[v.key]) *v.value = r.number(node[v.key], std::string("random.") + v.key, v.bounds);
  }
  // the bounds of random_scenario, each named by its key (or the map when left at its default)
  const auto at = [&](const char* key) { return node[key] ? node[key] : node; };
  if (o.duration > kMaxScenarioDuration) {
    r.fail(at("duration"), "random.duration", "must be at most 86400 s (a day)");
  }
  if (o.max_segment < o.min_segment) {
    r.fail(at("max_segment"), "random.max_segment", "must be >= random.min_segment");
  }
  if (o.duration / o.min_segment > kMaxRandomSegments) {
    r.fail(at("min_segment"), "random.min_segment",
           "too short for the duration (at most 1e6 segments: min_segment >= duration / 1e6)");
  }
  return o;
}

}  // namespace

namespace {

// x between a and b at the fraction f in [0, 1]. The difference form a + f (b - a) is the one
// of every run so far; where b - a overflows (rows of 1e308 and -1e308) the weighted form
// a (1 - f) + b f, whose terms are each at most the larger of |a| and |b|, stays finite.
double interpolate(double a, double b, double f) {
  const double span = b - a;
  if (std::isfinite(span)) return a + f * span;
  return a * (1 - f) + b * f;
}

}  // namespace

// binary search for the first row after t; the row before it holds or starts the ramp
Twist command_at(const Scenario& s, double t) {
  const auto& table = s.table;
  if (table.empty()) return {};
  const auto after = std::upper_bound(table.begin(), table.end(), t,
                                      [](double x, const CommandBreakpoint& b) { return x < b.t; });
  if (after == table.begin()) return {table.front().v, table.front().w};
  if (after == table.end()) return {table.back().v, table.back().w};
  const CommandBreakpoint& a = *(after - 1);
  const CommandBreakpoint& b = *after;
  // a.t <= t < b.t, so the span is positive and f lies in [0, 1)
  const double f = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  return {interpolate(a.v, b.v, f), interpolate(a.w, b.w, f)};
}

namespace {

// A line of a command table into `line`, false at the end of the stream. A line longer than any
// row of numbers is refused as it is read (a stream without line breaks, /dev/zero, would fill
// memory), and so are more lines than any run needs (one that never ends).
constexpr std::size_t kMaxTableLine = 65536;
constexpr int kMaxTableLines = 50'000'000;
bool read_line(std::istream& in, std::string& line, const std::string& file_name, int number) {
  line.clear();
  if (number > kMaxTableLines) {
    throw InputError(file_name, number, "file",
                     "more than " + std::to_string(kMaxTableLines) + " lines: not a command table");
  }
  int c = 0;
  while ((c = in.get()) != std::char_traits<char>::eof() && c != '\n') {
    if (line.size() == kMaxTableLine) {
      throw InputError(file_name, number, "line",
                       "longer than " + std::to_string(kMaxTableLine) +
                           " characters: not a row of a command table");
    }
    line.push_back(static_cast<char>(c));
  }
  return c == '\n' || !line.empty();
}

// The rows of a command table. The run lasts until the last row's time, which must then be > 0;
// a YAML scenario's `duration` may outlast a table whose rows all lie at t = 0
// (`table_lasts` false), as it may outlast its `commands`.
Scenario read_command_table(std::istream& in, const std::string& file_name, bool table_lasts) {
  Scenario s;
  s.name = file_stem(file_name);
  std::string line;
  int line_number = 0;
  int last_row_line = 0;
  bool have_header = false;
  std::size_t columns = 3;
  while (read_line(in, line, file_name, line_number + 1)) {
    ++line_number;
    // a UTF-8 byte-order mark before the first line (spreadsheets write one) is not content
    if (line_number == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);
    const std::string_view content = trim(line);
    // lines ended by a carriage return alone (an old Mac text file) read as one
    if (content.find('\r') != std::string_view::npos) {
      throw InputError(file_name, line_number, have_header ? "row" : "header",
                       "a line ends in a carriage return alone (an old Mac text file): save the "
                       "file with line feeds (LF or CRLF)");
    }
    if (content.empty() || content.front() == '#') continue;
    const auto fields = split_fields(content);
    // the header comes first: exactly t,v,w, or t,v,w,gait
    if (!have_header) {
      // the line itself is not repeated: the file may be anything but a command table
      const bool three =
          fields.size() >= 3 && fields[0] == "t" && fields[1] == "v" && fields[2] == "w";
      if (!three || fields.size() > 4 || (fields.size() == 4 && fields[3] != "gait")) {
        throw InputError(file_name, line_number, "header",
                         "not a command table: expected the header 't,v,w' or 't,v,w,gait' as its "
                         "first line");
      }
      columns = fields.size();
      have_header = true;
      continue;
    }
    // one breakpoint per row
    if (fields.size() != columns) {
      const char* column = fields.size() < 3 ? kColumns[fields.size()]
                           : columns == 4    ? "gait"
                                             : "w";
      throw InputError(file_name, line_number, column,
                       "expected " + std::to_string(columns) + " fields " +
                           (columns == 4 ? "t,v,w,gait" : "t,v,w") + ", found " +
                           std::to_string(fields.size()));
    }
    std::array<double, 3> values{};
    for (std::size_t c = 0; c < 3; ++c) {
      const ParsedNumber n = parse_number(fields[c]);
      if (!n.error.empty()) throw InputError(file_name, line_number, kColumns[c], n.error);
      values[c] = n.value;
    }
    s.table.push_back({values[0], values[1], values[2]});
    // a gait named in the fourth column takes over from this row's time; empty: no change
    if (columns == 4 && !trim(fields[3]).empty()) {
      const std::string gait(trim(fields[3]));
      if (const std::string problem = text_problem(gait); !problem.empty()) {
        throw InputError(file_name, line_number, "gait", problem);
      }
      s.gait_changes.push_back({values[0], gait, {file_name, line_number, "gait"}});
    }
    last_row_line = line_number;
    if (const std::string error = row_time_error(s.table, s.table.size() - 1); !error.empty()) {
      throw InputError(file_name, line_number, "t", error);
    }
  }
  if (in.bad()) throw InputError(file_name, line_number, "file", "read error");
  if (!have_header) {
    throw InputError(file_name, std::max(line_number, 1), "header", "missing header 't,v,w'");
  }
  if (s.table.empty()) throw InputError(file_name, line_number, "t", "no command rows");
  // the run lasts until the last row's time
  s.duration = s.table.back().t;
  s.file = file_name;
  s.duration_source = {file_name, last_row_line, "t"};
  if (table_lasts && s.duration <= 0) {
    throw InputError(file_name, line_number, "t",
                     "the last row's time is the run's duration and must be > 0");
  }
  return s;
}

}  // namespace

Scenario parse_command_table(std::istream& in, const std::string& file_name) {
  return read_command_table(in, file_name, true);
}

namespace {

Scenario read_scenario(YamlReader& r, const YAML::Node& root, const std::string& file_name) {
  // an empty file or one of comments only has no line of its own: its first
  if (!root.IsMap()) {
    throw InputError(file_name, std::max(root.Mark().line + 1, 1), "yaml", "expected a map");
  }
  r.check_keys(root, "", {"name", "duration", "commands", "table", "gait", "robot", "random"});

  Scenario s;
  s.name = file_stem(file_name);
  s.file = file_name;

  // the run lasts `duration`, or until the last breakpoint
  const YAML::Node duration = root["duration"];
  std::optional<double> given_duration;
  if (duration) {
    given_duration = r.number(duration, "duration", {.greater_than = 0});
    if (*given_duration > kMaxScenarioDuration) {
      r.fail(duration, "duration", "must be at most 86400 s (a day)");
    }
  }

  // the table: exactly one of commands, table, random
  constexpr std::array<const char*, 3> sources = {"commands", "table", "random"};
  const char* source = nullptr;
  SourceLine table_duration_source;
  for (const char* key : sources) {
    if (!root[key]) continue;
    if (source) {
      r.fail(root[key], key,
             std::string("give only one of 'commands', 'table' and 'random' ('") + source +
                 "' is given too)");
    }
    source = key;
  }
  if (!source) r.fail(root, "commands", "missing (give one of 'commands', 'table' and 'random')");
  if (source == sources[0]) {
    s.table = read_commands(r, root["commands"], s.gait_changes);
  } else if (source == sources[1]) {
    // a CSV command table, relative to the YAML file; its errors name the CSV file
    const YAML::Node table = root["table"];
    const auto path = std::filesystem::path(file_name).parent_path() / r.string(table, "table");
    if (const std::string problem = input_file_problem(path.string()); !problem.empty()) {
      r.fail(table, "table", "'" + path.string() + "' " + problem + ", not a CSV command table");
    }
    std::ifstream in(path);
    if (!in) r.fail(table, "table", "cannot open '" + path.string() + "'");
    Scenario csv = read_command_table(in, path.string(), !given_duration);
    s.table_file = path.string();
    s.table = std::move(csv.table);
    s.gait_changes = std::move(csv.gait_changes);
    table_duration_source = csv.duration_source;
  } else {
    // a generated table carries its seed in its name unless the file names it
    const Scenario generated =
        random_scenario(read_random_options(r, root["random"], given_duration));
    s.table = generated.table;
    s.name = generated.name;
  }

  // name, gait and robot are plain strings; the robot path is kept as written
  if (root["name"]) s.name = r.string(root["name"], "name");
  if (root["gait"]) {
    s.gait = r.string(root["gait"], "gait");
    s.gait_source = {file_name, r.line("gait"), "gait"};
  }
  if (root["robot"]) {
    s.robot_file = r.string(root["robot"], "robot");
    s.robot_source = {file_name, r.line("robot"), "robot"};
  }

  s.duration = given_duration.value_or(s.table.back().t);
  if (duration) {
    s.duration_source = {file_name, r.line("duration"), "duration"};
  } else if (source == sources[0]) {
    const std::string last = "commands[" + std::to_string(s.table.size() - 1) + "].t";
    s.duration_source = {file_name, r.line(last), last};
  } else if (source == sources[1]) {
    s.duration_source = table_duration_source;
  } else {
    // the key when given, else the map
    const int line = r.line("random.duration");
    s.duration_source = {file_name, line > 0 ? line : r.line("random"), "random.duration"};
  }

  if (s.duration <= 0) {
    r.fail(root, "duration", "the last breakpoint's time must be > 0 (or give 'duration')");
  }
  return s;
}

}  // namespace

Scenario parse_scenario_yaml(const std::string& text, const std::string& file_name) {
  const YAML::Node root = load_one_document(text, file_name);
  YamlReader r(file_name, "scenario");
  try {
    return read_scenario(r, root, file_name);
  } catch (const YAML::Exception& e) {
    // a shape of YAML the reader does not expect: the line, in our words
    throw InputError(file_name, e.mark.line + 1, "yaml", "cannot be read as a scenario");
  }
}

Scenario load_scenario(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".yaml" || ext == ".yml") {
    return parse_scenario_yaml(read_input_file(path, "a YAML scenario"), path);
  }
  refuse_folder(path, "a scenario file (a YAML scenario or a CSV command table)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "file", "cannot be opened");
  return parse_command_table(in, path);
}

long run_cycles(const Scenario& s, double cycle_time) {
  const double cycles = std::floor(s.duration / cycle_time + 1e-9);
  if (!(cycles <= static_cast<double>(kMaxRunCycles))) {
    std::ostringstream msg;
    msg << "a run of " << s.duration << " s at a cycle time of " << cycle_time << " s has "
        << cycles << " cycles, more than the " << kMaxRunCycles << " one run may have";
    const SourceLine& at = s.duration_source;
    throw InputError(at.file.empty() ? s.file : at.file, at.line,
                     at.field.empty() ? "duration" : at.field, msg.str());
  }
  return std::max(0L, std::lround(cycles));
}

std::string scenario_robot_path(const Scenario& s) {
  if (!s.robot_file) return {};
  const std::filesystem::path robot(*s.robot_file);
  if (robot.is_absolute() || s.file.empty()) return robot.string();
  return (std::filesystem::path(s.file).parent_path() / robot).string();
}

std::string scenario_gait_path(const Scenario& s, const std::string& gait) {
  if (!names_gait_file(gait) || std::filesystem::path(gait).is_absolute() || s.file.empty()) {
    return gait;
  }
  return (std::filesystem::path(s.file).parent_path() / gait).string();
}

void write_command_table(std::ostream& out, const Scenario& s) {
  // shortest round-trip form: parse_command_table reads back the same doubles
  const auto put = [&out](double x) {
    std::array<char, 32> buf{};
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
    out.write(buf.data(), ec == std::errc() ? end - buf.data() : 0);
  };
  // gait changes in a fourth column, on the rows they came from (the first rows of their times)
  const bool gaits = !s.gait_changes.empty();
  out << (gaits ? "t,v,w,gait\n" : "t,v,w\n");
  std::size_t next = 0;
  for (const CommandBreakpoint& b : s.table) {
    put(b.t);
    out << ',';
    put(b.v);
    out << ',';
    put(b.w);
    if (gaits) {
      out << ',';
      if (next < s.gait_changes.size() && s.gait_changes[next].t == b.t) {
        out << s.gait_changes[next++].gait;
      }
    }
    out << '\n';
  }
}

}  // namespace pedgait
