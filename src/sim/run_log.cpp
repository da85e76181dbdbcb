#include "pedgait/sim/run_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <span>
#include <sstream>

#include "pedgait/errors.hpp"
#include "pedgait/robot_yaml.hpp"
#include "pedgait/support.hpp"

namespace pedgait {

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0) return "0";  // also for -0
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

namespace {

// the joint angles by joint name, as in the URDF and the MCAP (docs/tools.md); logs written
// before the names were NAME_q1, NAME_q2, NAME_q3 and still read
constexpr const char* kOldJointColumns[3] = {"_q1", "_q2", "_q3"};

// the planner's own columns after the standard ones (documented in interfaces.md terms as
// "further columns"): joint angles, target landing points, C_rt, limiter scale
std::vector<std::string> planner_columns(const std::vector<std::string>& legs) {
  std::vector<std::string> c;
  for (const std::string& leg : legs) {
    for (const char* q : kJointNames) c.push_back(leg + "_" + q);
  }
  for (const std::string& leg : legs) {
    for (const char* q : {"_xdx", "_xdy"}) c.push_back(leg + q);
  }
  for (const std::string& leg : legs) c.push_back(leg + "_crt");
  c.push_back("scale");
  return c;
}

// why legs are where they are: the stability margin of the support at the end of the cycle, the
// legs that lifted in the cycle ("FL+HR"), the leg that set the lift off and the rule (empty
// without a lift)
const std::vector<std::string> kWhyColumns = {"margin", "lifted", "lift_by", "lift_why"};

LiftReason parse_lift_reason(const std::string& s, const std::string& file, int line) {
  if (s.empty()) return LiftReason::kNone;
  for (LiftReason r : {LiftReason::kChain, LiftReason::kFirstInLine, LiftReason::kAtLimit,
                       LiftReason::kMayNotWait, LiftReason::kIdle, LiftReason::kMakeRoom}) {
    if (s == lift_reason_name(r)) return r;
  }
  throw InputError(file, line, "lift_why", "unknown reason '" + s + "'");
}

constexpr int kBodyColumns = 8;  // t, cmd_v, cmd_w, v, w, x, y, yaw
constexpr const char* kLegFields[] = {"_phase", "_x", "_y", "_z", "_lnorm", "_tm"};

std::vector<std::string> standard_columns(const std::vector<std::string>& legs) {
  std::vector<std::string> c = {"t", "cmd_v", "cmd_w", "v", "w", "x", "y", "yaw"};
  for (const std::string& leg : legs) {
    for (const char* f : kLegFields) c.push_back(leg + f);
  }
  return c;
}

// x as format_rounded writes it (exact when decimals < 0), and the comma after it
void put(std::string& line, int decimals, double x) {
  line += format_rounded(x, decimals);
  line += ',';
}

}  // namespace

std::string format_rounded(double x, int decimals) {
  if (decimals < 0 || !std::isfinite(x)) return format_number(x);
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, decimals);
  // beyond 64 characters: a number this large is written exactly
  if (ec != std::errc()) return format_number(x);
  std::string_view text(buf, static_cast<std::size_t>(end - buf));
  if (text.find('.') != std::string_view::npos) {
    while (text.back() == '0') text.remove_suffix(1);
    if (text.back() == '.') text.remove_suffix(1);
  }
  if (text == "-0") text = "0";
  return std::string(text);
}

std::string round_csv_line(std::string_view line, int decimals) {
  std::string out;
  out.reserve(line.size());
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = line.find(',', from);
    const std::string_view cell =
        line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from);
    // a number written whole (shortest round-trip reads back to the same double) is rounded;
    // any other cell (a phase, a leg's name, empty, inf, nan) is kept
    double x = 0;
    const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
    if (!cell.empty() && ec == std::errc() && ptr == cell.data() + cell.size() &&
        std::isfinite(x)) {
      out += format_rounded(x, decimals);
    } else {
      out += cell;
    }
    if (comma == std::string_view::npos) break;
    out += ',';
    from = comma + 1;
  }
  return out;
}

int gait_index(RunLog& log, std::string_view name, int last) {
  if (last >= 0 && static_cast<std::size_t>(last) < log.gaits.size() &&
      log.gaits[static_cast<std::size_t>(last)] == name) {
    return last;
  }
  const auto it = std::find(log.gaits.begin(), log.gaits.end(), name);
  const int index = static_cast<int>(it - log.gaits.begin());
  if (it == log.gaits.end()) log.gaits.emplace_back(name);
  return index;
}

std::string log_header(const RunLog& log) {
  std::string h;
  const std::vector<std::string> legs = log.robot.leg_names();
  for (const auto& c : standard_columns(legs)) h += c + ",";
  for (const auto& c : planner_columns(legs)) h += c + ",";
  for (const auto& c : kWhyColumns) h += c + ",";
  for (const auto& c : log.extra_columns) h += c + ",";
  if (!log.gaits.empty()) h += "gait,";
  h.pop_back();
  return h;
}

void append_log_row(std::string& line, const RunLog& log, const CycleRecord& r, int decimals) {
  const int n = log.robot.leg_count();
  const LegOutput* legs = r.out.legs.data();
  put(line, decimals, r.t);
  put(line, decimals, r.command.v);
  put(line, decimals, r.command.w);
  put(line, decimals, r.out.limited.v);
  put(line, decimals, r.out.limited.w);
  put(line, decimals, r.pose.x);
  put(line, decimals, r.pose.y);
  put(line, decimals, r.pose.yaw);
  for (const LegOutput& leg : std::span(legs, n)) {
    line += phase_name(leg.phase);
    line += ',';
    put(line, decimals, leg.foot.x);
    put(line, decimals, leg.foot.y);
    put(line, decimals, leg.foot.z);
    // l/l_max and t_m only for a support leg: empty in the air
    if (leg.phase == Phase::kSupport) {
      put(line, decimals, leg.normalized_position);
      put(line, decimals, leg.time_to_limit);
    } else {
      line += ",,";
    }
  }
  for (const LegOutput& leg : std::span(legs, n)) {
    for (double q : leg.joints) put(line, decimals, q);
  }
  for (const LegOutput& leg : std::span(legs, n)) {
    put(line, decimals, leg.target_landing_point.x);
    put(line, decimals, leg.target_landing_point.y);
  }
  for (const LegOutput& leg : std::span(legs, n)) put(line, decimals, leg.swing_speed_factor);
  put(line, decimals, r.out.scale);
  put(line, decimals, stability_margin(log.robot, r.out));
  bool first = true;
  for (int i = 0; i < n; ++i) {
    if (!(legs[i].events & kEventLift)) continue;
    if (!first) line += '+';
    line += log.robot.legs[static_cast<std::size_t>(i)].name;
    first = false;
  }
  line += ',';
  if (r.out.lift_trigger >= 0 && r.out.lift_trigger < n) {
    line += log.robot.legs[static_cast<std::size_t>(r.out.lift_trigger)].name;
    line += ',';
    line += lift_reason_name(r.out.lift_reason);
  } else {
    line += ',';
  }
  line += ',';
  for (double e : r.extra) put(line, decimals, e);
  if (!log.gaits.empty()) {
    line += log.gaits[static_cast<std::size_t>(r.gait)];
    line += ',';
  }
  line.back() = '\n';
}

void write_log_csv(std::ostream& out, const RunLog& log) {
  out << log_header(log) << '\n';
  std::string line;
  for (const CycleRecord& r : log.rows) {
    line.clear();
    append_log_row(line, log, r);
    out << line;
  }
}

namespace {

double parse_double(const std::string& s, const std::string& file, int line,
                    const std::string& column) {
  if (s == "inf") return INFINITY;
  if (s == "-inf") return -INFINITY;
  if (s == "nan") return NAN;
  double x = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), x);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size()) {
    throw InputError(file, line, column, "not a number '" + s + "'");
  }
  return x;
}

Phase parse_phase(const std::string& s, const std::string& file, int line,
                  const std::string& column) {
  for (Phase p : {Phase::kSupport, Phase::kLifting, Phase::kSwinging, Phase::kPlacing}) {
    if (s == phase_name(p)) return p;
  }
  throw InputError(file, line, column, "unknown phase '" + s + "'");
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      f.push_back(cur);
      cur.clear();
    } else if (ch != '\r') {
      cur += ch;
    }
  }
  f.push_back(cur);
  return f;
}

// The reader of log.csv (read_log_csv): with `keep`, the rows go into the log; without, they are
// checked and counted only (check_log_csv: a long run's log in constant memory). `rows` is their
// number.
RunLog read_log(const std::string& path, bool keep, std::size_t& rows) {
  refuse_folder(path, "a run log (log.csv)");
  // a device never ends (/dev/zero) and a log may be of any length: refused, not read for ever
  if (special_file_kind(path) == SpecialFile::kDevice) {
    throw InputError(path, 0, "file", "is a device, not a run log (log.csv)");
  }
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", "cannot be opened");
  RunLog log;
  std::string text;
  if (!std::getline(in, text)) throw InputError(path, 1, "header", "empty file");
  // a UTF-8 byte-order mark (a log saved again by a spreadsheet) is not part of the header
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
  const std::vector<std::string> header = split(text);
  // the legs, from their columns: NAME_phase, NAME_x, ... after the body's
  std::vector<std::string> leg_names;
  for (std::size_t k = kBodyColumns; k < header.size(); k += 6) {
    const std::string& c = header[k];
    const std::string suffix = kLegFields[0];
    if (c.size() <= suffix.size() || c.compare(c.size() - suffix.size(), suffix.size(), suffix)) {
      break;
    }
    leg_names.push_back(c.substr(0, c.size() - suffix.size()));
  }
  if (leg_names.size() < static_cast<std::size_t>(kMinLegs) ||
      leg_names.size() > static_cast<std::size_t>(kMaxLegs)) {
    throw InputError(path, 1, "header",
                     "needs the columns of 2 to 8 legs (NAME_phase, NAME_x, NAME_y, NAME_z, "
                     "NAME_lnorm, NAME_tm) after t,cmd_v,cmd_w,v,w,x,y,yaw; found " +
                         std::to_string(leg_names.size()));
  }
  // Chariot III's legs when the names are its; else legs known by name only
  log.robot = chariot3();
  if (log.robot.leg_names() != leg_names) {
    log.robot.legs.resize(leg_names.size());
    for (std::size_t i = 0; i < leg_names.size(); ++i) log.robot.legs[i].name = leg_names[i];
  }
  const int n_legs = static_cast<int>(leg_names.size());
  const std::vector<std::string> standard = standard_columns(leg_names);
  for (std::size_t k = 0; k < standard.size(); ++k) {
    if (k >= header.size() || header[k] != standard[k]) {
      throw InputError(path, 1, "header",
                       "column " + std::to_string(k + 1) + " must be '" + standard[k] + "'");
    }
  }
  // optional planner columns, by name
  std::map<std::string, std::size_t> index;
  for (std::size_t k = standard.size(); k < header.size(); ++k) index[header[k]] = k;
  // joint columns of older logs under today's names
  for (const std::string& leg : leg_names) {
    for (int j = 0; j < 3; ++j) {
      const auto old = index.find(leg + kOldJointColumns[j]);
      const std::string now = leg + "_" + kJointNames[j];
      if (old != index.end() && !index.count(now)) {
        index[now] = old->second;
      }
    }
  }
  // the planner's columns: all of them or none
  const std::vector<std::string> planner = planner_columns(leg_names);
  std::size_t planner_found = 0;
  for (const std::string& c : planner) planner_found += index.count(c);
  const bool has_planner = planner_found == planner.size();
  if (planner_found > 0 && !has_planner) {
    for (const std::string& c : planner) {
      if (!index.count(c)) {
        throw InputError(path, 1, "header",
                         "column '" + c + "' is missing (the planner's columns come all or none)");
      }
    }
  }
  std::set<std::string> names;
  for (const std::string& c : header) {
    if (!names.insert(c).second) {
      throw InputError(path, 1, "header", "column '" + c + "' is given twice");
    }
  }
  std::size_t first_extra = standard.size() + (has_planner ? planner.size() : 0);
  // the why columns: all three, after the planner's, or none (logs of older versions)
  std::size_t why_found = 0;
  for (const std::string& c : kWhyColumns) why_found += index.count(c);
  const bool has_why = has_planner && why_found == kWhyColumns.size();
  if (why_found > 0) {
    for (std::size_t k = 0; k < kWhyColumns.size(); ++k) {
      const std::size_t at = first_extra + k;
      if (!has_planner || at >= header.size() || header[at] != kWhyColumns[k]) {
        throw InputError(path, 1, "header",
                         "column " + std::to_string(at + 1) + " must be '" + kWhyColumns[k] +
                             "' (margin, lifted, lift_by and lift_why come together after scale)");
      }
    }
    first_extra += kWhyColumns.size();
  }
  // the gait of each cycle, by name, after the simulator's columns; columns after it are of a
  // later version (interfaces.md: new columns come at the end) and are not read
  const auto gait_column = std::find(header.begin() + static_cast<std::ptrdiff_t>(
                                         std::min(first_extra, header.size())),
                                     header.end(), "gait");
  const bool has_gait = gait_column != header.end();
  const std::size_t end_extra =
      has_gait ? static_cast<std::size_t>(gait_column - header.begin()) : header.size();
  for (std::size_t k = first_extra; k < end_extra; ++k) log.extra_columns.push_back(header[k]);

  int line_no = 1;
  int current_gait = 0;
  double last_t = 0;  // the previous row's time (rows > 0)
  rows = 0;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.empty()) continue;
    const std::vector<std::string> f = split(text);
    if (f.size() != header.size()) {
      throw InputError(path, line_no, "row",
                       "has " + std::to_string(f.size()) + " fields, the header has " +
                           std::to_string(header.size()));
    }
    const auto num = [&](std::size_t k) { return parse_double(f[k], path, line_no, header[k]); };
    // the time, the executed twist, where the robot and its feet are: finite in every log a run
    // writes (a NaN or infinity in an edited log would reach view.html and run.mcap)
    const auto finite = [&](std::size_t k) {
      const double x = num(k);
      if (!std::isfinite(x)) throw InputError(path, line_no, header[k], "not finite");
      return x;
    };
    CycleRecord r;
    // one row per cycle: times finite and increasing, the executed twist finite
    r.t = finite(0);
    // no run writes a time near the range of the clocks the log is exported to (MCAP's
    // nanoseconds end after 5.8e8 years): beyond 1e9 s (32 years) the log was edited
    if (r.t > 1e9) throw InputError(path, line_no, "t", "beyond 1e9 s: longer than any run");
    if (rows > 0 && !(r.t > last_t)) {
      throw InputError(path, line_no, "t",
                       "time " + format_number(r.t) + " is not after the previous row's " +
                           format_number(last_t));
    }
    last_t = r.t;
    r.command = {num(1), num(2)};
    r.out.limited = {finite(3), finite(4)};
    r.pose = {finite(5), finite(6), finite(7)};
    r.out.leg_count = n_legs;
    for (int i = 0; i < n_legs; ++i) {
      const std::size_t b = 8 + 6 * static_cast<std::size_t>(i);
      LegOutput& leg = r.out.legs[i];
      leg.phase = parse_phase(f[b], path, line_no, header[b]);
      leg.foot = {finite(b + 1), finite(b + 2), finite(b + 3)};
      if (leg.phase == Phase::kSupport) {
        leg.normalized_position = finite(b + 4);
        // t_m is inf where there is no limit, never NaN or -inf
        leg.time_to_limit = num(b + 5);
        if (std::isnan(leg.time_to_limit) || leg.time_to_limit == -INFINITY) {
          throw InputError(path, line_no, header[b + 5], "must be a number or inf");
        }
      } else if (!f[b + 4].empty() || !f[b + 5].empty()) {
        throw InputError(path, line_no, header[b + 4], "must be empty for a leg in the air");
      }
    }
    if (has_planner) {
      for (int i = 0; i < n_legs; ++i) {
        const std::string& leg = leg_names[i];
        for (int j = 0; j < 3; ++j) {
          r.out.legs[i].joints[j] = finite(index.at(leg + "_" + kJointNames[j]));
        }
        r.out.legs[i].target_landing_point = {finite(index.at(leg + "_xdx")),
                                              finite(index.at(leg + "_xdy"))};
        r.out.legs[i].swing_speed_factor = finite(index.at(leg + "_crt"));
      }
      r.out.scale = finite(index.at("scale"));
    }
    if (has_why) {
      // recomputed from the feet when needed; -inf where fewer than three points support
      const double margin = num(index.at("margin"));
      if (std::isnan(margin) || margin == INFINITY) {
        throw InputError(path, line_no, "margin", "must be a number or -inf");
      }
      // the legs that lifted, by name: their lift events
      const std::string& lifted = f[index.at("lifted")];
      for (std::size_t a = 0; !lifted.empty() && a <= lifted.size();) {
        const std::size_t b = std::min(lifted.find('+', a), lifted.size());
        const std::string leg = lifted.substr(a, b - a);
        const auto it = std::find(leg_names.begin(), leg_names.end(), leg);
        if (it == leg_names.end()) {
          throw InputError(path, line_no, "lifted", "names no leg of the log: '" + leg + "'");
        }
        r.out.legs[static_cast<std::size_t>(it - leg_names.begin())].events |= kEventLift;
        a = b + 1;
      }
      const std::string& by = f[index.at("lift_by")];
      const std::string& why = f[index.at("lift_why")];
      if (by.empty() != why.empty()) {
        throw InputError(path, line_no, by.empty() ? "lift_by" : "lift_why",
                         "lift_by and lift_why are both given or both empty");
      }
      if (!by.empty()) {
        const auto leg = std::find(leg_names.begin(), leg_names.end(), by);
        if (leg == leg_names.end()) {
          throw InputError(path, line_no, "lift_by", "names no leg of the log: '" + by + "'");
        }
        r.out.lift_trigger = static_cast<int>(leg - leg_names.begin());
        r.out.lift_reason = parse_lift_reason(why, path, line_no);
      }
    }
    for (std::size_t k = first_extra; k < end_extra; ++k) r.extra.push_back(num(k));
    if (has_gait) {
      const std::string& g = f[end_extra];
      if (g.empty() || !text_problem(g).empty()) {
        throw InputError(path, line_no, "gait", "must name the gait of the cycle");
      }
      current_gait = gait_index(log, g, current_gait);
      r.gait = current_gait;
    }
    for (int i = 0; i < n_legs; ++i) {
      const Vec3& ft = r.out.legs[i].foot;
      r.foot_world[i] = body_to_world(r.pose, {ft.x, ft.y});
    }
    ++rows;
    if (keep) log.rows.push_back(std::move(r));
  }
  return log;
}

}  // namespace

RunLog read_log_csv(const std::string& path) {
  std::size_t rows = 0;
  return read_log(path, true, rows);
}

std::size_t check_log_csv(const std::string& path) {
  std::size_t rows = 0;
  (void)read_log(path, false, rows);
  return rows;
}

}  // namespace pedgait
