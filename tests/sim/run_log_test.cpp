// Tests of src/sim/run_log.cpp: the log.csv header (interfaces.md, "Run log"), format_number,
// the writer and the reader, and errors naming file, line and column.
#include "pedgait/sim/run_log.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "chariot_legs.hpp"
#include "pedgait/robot_yaml.hpp"
#include "temp_file.hpp"

namespace pedgait {
using namespace pedgait::testing_support;  // Chariot III's legs by name
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

// the standard columns, copied from interfaces.md (one line in the file)
const std::string kStandardHeader =
    "t,cmd_v,cmd_w,v,w,x,y,yaw,"
    "FL_phase,FL_x,FL_y,FL_z,FL_lnorm,FL_tm,"
    "FR_phase,FR_x,FR_y,FR_z,FR_lnorm,FR_tm,"
    "HL_phase,HL_x,HL_y,HL_z,HL_lnorm,HL_tm,"
    "HR_phase,HR_x,HR_y,HR_z,HR_lnorm,HR_tm";

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
std::string join(const std::vector<std::string>& f, char sep) {
  std::string s;
  for (std::size_t i = 0; i < f.size(); ++i) s += (i ? std::string(1, sep) : "") + f[i];
  return s;
}

// a small log with awkward numbers: every leg's phase appears, FR in the air in row 2
RunLog sample_log() {
  RunLog log;
  log.gait = "trot";
  log.scenario = "unit";
  log.robot = chariot3();
  log.extra_columns = {"contact_force", "note"};
  const Phase phases[3][kChariotLegs] = {
      {Phase::kSupport, Phase::kSupport, Phase::kSupport, Phase::kSupport},
      {Phase::kSupport, Phase::kLifting, Phase::kSwinging, Phase::kSupport},
      {Phase::kPlacing, Phase::kSwinging, Phase::kSupport, Phase::kSupport}};
  for (int k = 0; k < 3; ++k) {
    CycleRecord r;
    r.t = 0.03 * (k + 1);
    r.command = {0.1 * (k + 1), -1.0 / 3};
    r.out.limited = {0.1 + 0.2, 1e-300 * k};
    r.out.scale = 2.0 / 3;
    r.pose = {1.0 / 7, -2.5e-7, 3.141592653589793 * k};
    for (int i = 0; i < kChariotLegs; ++i) {
      LegOutput& leg = r.out.legs[i];
      leg.phase = phases[k][i];
      leg.foot = {0.6 + 0.01 * i + 1e-17 * k, -0.1 * i, leg.phase == Phase::kSupport ? 0 : 0.15};
      leg.normalized_position = 0.1 * i + 1.0 / 3;
      leg.time_to_limit = i == 3 ? kInf : 0.7 / (k + 1);
      leg.joints = {0.1 * i, -0.2 * k, 1.0 / 9};
      leg.target_landing_point = {0.88 + i, -0.62 * k};
      leg.swing_speed_factor = 1.0 - 0.125 * i;
    }
    r.extra = {9.81 * k, -0.0};
    if (k == 1) {
      // FR lifted in row 2, set off by HL's prediction (a later group's, eq. (6))
      r.out.legs[1].events = kEventLift;
      r.out.lift_trigger = 2;
      r.out.lift_reason = LiftReason::kChain;
    }
    log.rows.push_back(r);
  }
  return log;
}

std::string written(const RunLog& log) {
  std::ostringstream out;
  write_log_csv(out, log);
  return out.str();
}

// ---- header

TEST(RunLogHeader, StandardColumnsFirstExactlyAsInInterfacesMd) {
  const RunLog log = sample_log();
  const std::string h = log_header(log);
  ASSERT_GE(h.size(), kStandardHeader.size());
  EXPECT_EQ(h.substr(0, kStandardHeader.size()), kStandardHeader);
  // further columns follow the standard ones after a comma; the extra columns come last
  EXPECT_EQ(h[kStandardHeader.size()], ',');
  const std::vector<std::string> cols = split(h, ',');
  ASSERT_GE(cols.size(), 34u);
  EXPECT_EQ(cols[cols.size() - 2], "contact_force");
  EXPECT_EQ(cols.back(), "note");
  // no duplicate column names
  for (std::size_t i = 0; i < cols.size(); ++i) {
    for (std::size_t j = i + 1; j < cols.size(); ++j) EXPECT_NE(cols[i], cols[j]);
  }
  // the file's first line is the header
  const std::string text = written(log);
  EXPECT_EQ(text.substr(0, text.find('\n')), h);
}

TEST(RunLogHeader, WithoutExtraColumnsTheHeaderEndsWithoutAComma) {
  RunLog log = sample_log();
  log.extra_columns.clear();
  const std::string h = log_header(log);
  EXPECT_EQ(h.substr(0, kStandardHeader.size()), kStandardHeader);
  EXPECT_NE(h.back(), ',');
}

// ---- format_number

TEST(FormatNumber, ShortestRoundTripForms) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(0.1 + 0.2), "0.30000000000000004");  // Python's repr
  EXPECT_EQ(format_number(1.0 / 3), "0.3333333333333333");     // 16 digits suffice
  EXPECT_EQ(std::strtod(format_number(1.0 / 3).c_str(), nullptr), 1.0 / 3);
  EXPECT_EQ(format_number(3.0), "3");
  EXPECT_EQ(format_number(-0.5), "-0.5");
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(kInf), "inf");
  EXPECT_EQ(format_number(-kInf), "-inf");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(std::strtod(format_number(1e-300).c_str(), nullptr), 1e-300);
  EXPECT_EQ(std::strtod(format_number(std::numeric_limits<double>::max()).c_str(), nullptr),
            std::numeric_limits<double>::max());
  EXPECT_EQ(std::strtod(format_number(std::numeric_limits<double>::denorm_min()).c_str(), nullptr),
            std::numeric_limits<double>::denorm_min());
}

// significant digits of a decimal text ("0.00120" -> 2, "1.5e+21" -> 2)
int significant_digits(const std::string& s) {
  std::string digits;
  for (char c : s) {
    if (c == 'e' || c == 'E') break;
    if (c >= '0' && c <= '9') digits += c;
  }
  const auto first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 0;
  const auto last = digits.find_last_not_of('0');
  return static_cast<int>(last - first + 1);
}

TEST(FormatNumber, RandomDoublesRoundTripWithNoDigitToSpare) {
  std::mt19937_64 rng(42);
  int checked = 0;
  for (int n = 0; n < 20000; ++n) {
    const std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string s = format_number(x);
    ASSERT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    // shortest: one significant digit fewer does not round-trip. (A large integer is written in
    // full, "218470626061754144", which is shorter in characters than any exponent form; its
    // trailing digits are exact, not spare, so integers are left out of this check.)
    const bool integer = s.find_first_of(".e") == std::string::npos;
    const int digits = significant_digits(s);
    if (digits >= 2 && !integer) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*e", digits - 2, x);
      EXPECT_NE(std::strtod(buf, nullptr), x) << s << " vs " << buf;
    }
    ++checked;
  }
  EXPECT_GT(checked, 19000);
}

// ---- writer

TEST(RunLogWriter, LegsInTheAirHaveEmptyLnormAndTm) {
  const RunLog log = sample_log();
  const std::vector<std::string> lines = split(written(log), '\n');
  ASSERT_GE(lines.size(), 4u);
  const std::vector<std::string> header = split(lines[0], ',');
  const auto col = [&](const std::string& name) {
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (header[k] == name) return k;
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  // row 2 (file line 3): FR lifting, HL swinging; FL, HR support
  const std::vector<std::string> row = split(lines[2], ',');
  ASSERT_EQ(row.size(), header.size());
  EXPECT_EQ(row[col("FR_phase")], "lifting");
  EXPECT_EQ(row[col("FR_lnorm")], "");
  EXPECT_EQ(row[col("FR_tm")], "");
  EXPECT_EQ(row[col("HL_phase")], "swinging");
  EXPECT_EQ(row[col("HL_lnorm")], "");
  EXPECT_EQ(row[col("HL_tm")], "");
  EXPECT_EQ(row[col("FL_phase")], "support");
  // FL: l/l_max = 0 + 1/3, t_m = 0.7 / 2; HR: t_m = inf
  EXPECT_EQ(row[col("FL_lnorm")], "0.3333333333333333");
  EXPECT_EQ(row[col("FL_tm")], "0.35");
  EXPECT_EQ(row[col("HR_tm")], "inf");
  // row 3: FL placing
  EXPECT_EQ(split(lines[3], ',')[col("FL_phase")], "placing");
  EXPECT_EQ(split(lines[3], ',')[col("FL_lnorm")], "");
  // standard values in their columns
  EXPECT_EQ(row[col("t")], "0.06");
  EXPECT_EQ(row[col("cmd_v")], "0.2");
  EXPECT_EQ(row[col("v")], "0.30000000000000004");
  EXPECT_EQ(row[col("FR_z")], "0.15");
  // one line per row, and a final newline
  EXPECT_EQ(lines.size(), 1 + log.rows.size() + 1);
  EXPECT_EQ(lines.back(), "");
}

// ---- reader

TEST(RunLogReader, WriteThenReadGivesBackTheSameValues) {
  TempDir dir;
  const RunLog log = sample_log();
  const std::string path = dir.write("log.csv", written(log));
  const RunLog back = read_log_csv(path);
  ASSERT_EQ(back.rows.size(), log.rows.size());
  EXPECT_EQ(back.extra_columns, log.extra_columns);
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    SCOPED_TRACE("row " + std::to_string(k));
    const CycleRecord& a = log.rows[k];
    const CycleRecord& b = back.rows[k];
    EXPECT_EQ(b.t, a.t);
    EXPECT_EQ(b.command, a.command);
    EXPECT_EQ(b.out.limited, a.out.limited);
    EXPECT_EQ(b.out.scale, a.out.scale);
    EXPECT_EQ(b.pose.x, a.pose.x);
    EXPECT_EQ(b.pose.y, a.pose.y);
    EXPECT_EQ(b.pose.yaw, a.pose.yaw);
    for (int i = 0; i < kChariotLegs; ++i) {
      SCOPED_TRACE(kChariotLegNames[i]);
      const LegOutput& la = a.out.legs[i];
      const LegOutput& lb = b.out.legs[i];
      EXPECT_EQ(lb.phase, la.phase);
      EXPECT_EQ(lb.foot, la.foot);
      if (la.phase == Phase::kSupport) {
        EXPECT_EQ(lb.normalized_position, la.normalized_position);
        EXPECT_EQ(lb.time_to_limit, la.time_to_limit);
      }
      EXPECT_EQ(lb.joints, la.joints);
      EXPECT_EQ(lb.target_landing_point, la.target_landing_point);
      EXPECT_EQ(lb.swing_speed_factor, la.swing_speed_factor);
      // the world foot from the pose: p_w = pose + R(yaw) p_b
      const double c = std::cos(a.pose.yaw), s = std::sin(a.pose.yaw);
      EXPECT_NEAR(b.foot_world[i].x, a.pose.x + c * la.foot.x - s * la.foot.y, 1e-12);
      EXPECT_NEAR(b.foot_world[i].y, a.pose.y + s * la.foot.x + c * la.foot.y, 1e-12);
    }
    EXPECT_EQ(b.extra, a.extra);
    EXPECT_EQ(b.out.lift_trigger, a.out.lift_trigger);
    EXPECT_EQ(b.out.lift_reason, a.out.lift_reason);
    for (int i = 0; i < kChariotLegs; ++i) {
      EXPECT_EQ(b.out.legs[i].events & kEventLift, a.out.legs[i].events & kEventLift) << i;
    }
  }
  // and writing what was read gives the same text
  RunLog again = back;
  EXPECT_EQ(written(again), written(log));
}

TEST(RunLogReader, LogsOfEarlierVersionsStillRead) {
  // joint columns NAME_q1..q3 and no why columns, as pedgait wrote them before
  std::vector<std::string> lines = split(written(sample_log()), '\n');
  std::vector<std::string> header = split(lines[0], ',');
  const auto why = std::find(header.begin(), header.end(), "margin") - header.begin();
  for (std::string& line : lines) {
    if (line.empty()) continue;
    std::vector<std::string> f = split(line, ',');
    f.erase(f.begin() + why, f.begin() + why + 4);
    line = join(f, ',');
  }
  header = split(lines[0], ',');
  for (std::string& c : header) {
    for (const auto& [now, before] : {std::pair<std::string, std::string>{"_hip_yaw", "_q1"},
                                      {"_hip_pitch", "_q2"},
                                      {"_knee", "_q3"}}) {
      if (c.ends_with(now)) c = c.substr(0, c.size() - now.size()) + before;
    }
  }
  EXPECT_NE(std::find(header.begin(), header.end(), "HR_q3"), header.end());
  lines[0] = join(header, ',');
  TempDir dir;
  const RunLog back = read_log_csv(dir.write("old.csv", join(lines, '\n')));
  const RunLog log = sample_log();
  ASSERT_EQ(back.rows.size(), log.rows.size());
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    for (int i = 0; i < kChariotLegs; ++i) {
      EXPECT_EQ(back.rows[k].out.legs[i].joints, log.rows[k].out.legs[i].joints);
    }
  }
  EXPECT_EQ(back.extra_columns, log.extra_columns);
}

TEST(RunLogReader, StandardColumnsOnlyAreEnough) {
  // a log written by another tool with just the standard columns and one row
  TempDir dir;
  const std::string path =
      dir.write("log.csv", kStandardHeader + "\n" +
                               "0.03,0.5,0,0.25,0,0.0075,0,0,"
                               "support,0.7,0.6,0,0.5,1.25,lifting,0.7,-0.6,0.02,,,"
                               "support,-0.5,0.6,0,0.25,inf,placing,-0.5,-0.6,0.1,,\n");
  const RunLog log = read_log_csv(path);
  ASSERT_EQ(log.rows.size(), 1u);
  const CycleRecord& r = log.rows[0];
  EXPECT_EQ(r.t, 0.03);
  EXPECT_EQ(r.command.v, 0.5);
  EXPECT_EQ(r.out.limited.v, 0.25);
  EXPECT_EQ(r.pose.x, 0.0075);
  EXPECT_EQ(r.out.legs[0].normalized_position, 0.5);
  EXPECT_EQ(r.out.legs[0].time_to_limit, 1.25);
  EXPECT_EQ(r.out.legs[1].phase, Phase::kLifting);
  EXPECT_EQ(r.out.legs[1].foot.z, 0.02);
  EXPECT_EQ(r.out.legs[2].time_to_limit, kInf);
  EXPECT_EQ(r.out.legs[3].phase, Phase::kPlacing);
  EXPECT_TRUE(log.extra_columns.empty());
}

// the sample log's text with field `column` of file line `line` (1-based) replaced
std::string with_field(const std::string& column, int line, const std::string& value) {
  std::vector<std::string> lines = split(written(sample_log()), '\n');
  const std::vector<std::string> header = split(lines[0], ',');
  std::vector<std::string> row = split(lines.at(line - 1), ',');
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k] == column) row[k] = value;
  }
  lines[line - 1] = join(row, ',');
  return join(lines, '\n');
}

void expect_error(const std::string& path, int line, const std::string& column) {
  try {
    read_log_csv(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), column) << e.what();
  }
}

TEST(RunLogReader, MalformedLogsNameLineAndColumn) {
  TempDir dir;
  expect_error(dir.write("a.csv", with_field("FL_x", 3, "abc")), 3, "FL_x");
  expect_error(dir.write("b.csv", with_field("t", 2, "0.03s")), 2, "t");
  expect_error(dir.write("c.csv", with_field("yaw", 4, "")), 4, "yaw");
  expect_error(dir.write("d.csv", with_field("HL_phase", 2, "flying")), 2, "HL_phase");
  // FR is lifting in file line 3: its l/l_max must be empty
  expect_error(dir.write("e.csv", with_field("FR_lnorm", 3, "0.5")), 3, "FR_lnorm");
  // a support leg needs its numbers
  expect_error(dir.write("f.csv", with_field("HR_tm", 2, "")), 2, "HR_tm");
  // an extra column must be numeric too
  expect_error(dir.write("g.csv", with_field("contact_force", 4, "x")), 4, "contact_force");
}

TEST(RunLogReader, TheWhyColumnsNameLegsAndRules) {
  const std::vector<std::string> lines = split(written(sample_log()), '\n');
  const std::vector<std::string> header = split(lines[0], ',');
  const auto at = std::find(header.begin(), header.end(), "margin");
  ASSERT_NE(at, header.end());
  // after scale, before the simulator's columns
  EXPECT_EQ(at[-1], "scale");
  EXPECT_EQ(at[1], "lifted");
  EXPECT_EQ(at[2], "lift_by");
  EXPECT_EQ(at[3], "lift_why");
  EXPECT_EQ(at[4], "contact_force");
  const std::vector<std::string> row2 = split(lines[2], ',');
  const auto k = static_cast<std::size_t>(at - header.begin());
  EXPECT_EQ(row2[k + 1], "FR");
  EXPECT_EQ(row2[k + 2], "HL");
  EXPECT_EQ(row2[k + 3], "chain");
  EXPECT_EQ(split(lines[1], ',')[k + 1], "");
  TempDir dir;
  expect_error(dir.write("a.csv", with_field("lift_by", 3, "XX")), 3, "lift_by");
  expect_error(dir.write("b.csv", with_field("lift_why", 3, "hunch")), 3, "lift_why");
  expect_error(dir.write("c.csv", with_field("lift_why", 3, "")), 3, "lift_why");
  expect_error(dir.write("d.csv", with_field("lifted", 3, "FR+XX")), 3, "lifted");
  expect_error(dir.write("e.csv", with_field("margin", 2, "wide")), 2, "margin");
}

// The stability margin is a number, or -inf where fewer than three points support the body; a
// NaN there reached view.html
TEST(RunLogReader, TheMarginIsANumberOrMinusInfinity) {
  TempDir dir;
  expect_error(dir.write("a.csv", with_field("margin", 2, "nan")), 2, "margin");
  expect_error(dir.write("b.csv", with_field("margin", 3, "inf")), 3, "margin");
  EXPECT_EQ(read_log_csv(dir.write("c.csv", with_field("margin", 2, "-inf"))).rows.size(), 3u);
}

// Columns after the gait's, as a later version may add (interfaces.md: new columns come at the
// end), are not read: the gait of each row and the simulator's columns are as written.
TEST(RunLogReader, ColumnsAfterTheGaitsAreLeftUnread) {
  RunLog log = sample_log();
  log.gaits = {"trot", "pace"};
  log.rows[2].gait = 1;
  std::vector<std::string> lines = split(written(log), '\n');
  ASSERT_TRUE(lines[0].ends_with(",gait")) << lines[0];
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (!lines[k].empty()) lines[k] += k == 0 ? ",future,notes" : ",x,a note";
  }
  TempDir dir;
  const RunLog back = read_log_csv(dir.write("later.csv", join(lines, '\n')));
  ASSERT_EQ(back.rows.size(), 3u);
  EXPECT_EQ(back.extra_columns, log.extra_columns);
  ASSERT_EQ(back.gaits.size(), 2u);
  EXPECT_EQ(back.gaits[static_cast<std::size_t>(back.rows[0].gait)], "trot");
  EXPECT_EQ(back.gaits[static_cast<std::size_t>(back.rows[2].gait)], "pace");
  EXPECT_EQ(back.rows[1].extra, log.rows[1].extra);
}

TEST(RunLogReader, TimesFiniteAndIncreasingTheTwistFinite) {
  // issue 11: compare gave K_s = 0 for a log whose times were NaN
  TempDir dir;
  expect_error(dir.write("a.csv", with_field("t", 3, "nan")), 3, "t");
  expect_error(dir.write("b.csv", with_field("t", 2, "inf")), 2, "t");
  // row 2 at t = 0.06 after row 1's 0.06: not after it
  expect_error(dir.write("c.csv", with_field("t", 2, "0.06")), 3, "t");
  expect_error(dir.write("d.csv", with_field("t", 4, "0.01")), 4, "t");
  expect_error(dir.write("e.csv", with_field("v", 3, "nan")), 3, "v");
  expect_error(dir.write("f.csv", with_field("w", 2, "-inf")), 2, "w");
}

TEST(RunLogReader, ThePoseTheFeetAndThePlannersNumbersFinite) {
  // an edited log with x = nan gave "x": null in run.mcap and NaN in view.html
  TempDir dir;
  expect_error(dir.write("a.csv", with_field("x", 2, "nan")), 2, "x");
  expect_error(dir.write("b.csv", with_field("yaw", 3, "inf")), 3, "yaw");
  expect_error(dir.write("c.csv", with_field("HL_y", 2, "-inf")), 2, "HL_y");
  expect_error(dir.write("d.csv", with_field("FL_lnorm", 2, "nan")), 2, "FL_lnorm");
  expect_error(dir.write("e.csv", with_field("FL_tm", 2, "nan")), 2, "FL_tm");
  expect_error(dir.write("f.csv", with_field("FL_tm", 2, "-inf")), 2, "FL_tm");
  expect_error(dir.write("g.csv", with_field("FR_knee", 4, "nan")), 4, "FR_knee");
  expect_error(dir.write("h.csv", with_field("HR_xdy", 2, "inf")), 2, "HR_xdy");
  expect_error(dir.write("i.csv", with_field("FL_crt", 3, "nan")), 3, "FL_crt");
  expect_error(dir.write("j.csv", with_field("scale", 2, "nan")), 2, "scale");
  // t_m is inf where there is no limit
  EXPECT_EQ(read_log_csv(dir.write("k.csv", with_field("FL_tm", 2, "inf"))).rows[0]
                .out.legs[0]
                .time_to_limit,
            kInf);
}

TEST(RunLogReader, ATimeBeyondAnyRunIsRefused) {
  // t = 1e308 in the last row gave run.mcap timestamps out of range (llround of infinity)
  TempDir dir;
  expect_error(dir.write("a.csv", with_field("t", 4, "1e308")), 4, "t");
  expect_error(dir.write("b.csv", with_field("t", 4, "2e9")), 4, "t");
}

TEST(RunLogReader, AByteOrderMarkBeforeTheHeaderIsNotContent) {
  // a log saved again by a spreadsheet: the same rows as the log itself
  TempDir dir;
  const std::string text = written(sample_log());
  const RunLog plain = read_log_csv(dir.write("a.csv", text));
  const RunLog marked = read_log_csv(dir.write("b.csv", "\xEF\xBB\xBF" + text));
  ASSERT_EQ(marked.rows.size(), plain.rows.size());
  EXPECT_EQ(written(marked), written(plain));
}

TEST(RunLogReader, ThePlannersColumnsComeAllOrNone) {
  // issue 11: a log missing FL_q2 (now FL_hip_pitch) but keeping the others and scale gave
  // std::map::at's text
  TempDir dir;
  std::vector<std::string> lines = split(written(sample_log()), '\n');
  const std::vector<std::string> header = split(lines[0], ',');
  const auto drop = std::find(header.begin(), header.end(), "FL_hip_pitch") - header.begin();
  for (std::string& line : lines) {
    if (line.empty()) continue;
    std::vector<std::string> f = split(line, ',');
    f.erase(f.begin() + drop);
    line = join(f, ',');
  }
  const std::string path = dir.write("a.csv", join(lines, '\n'));
  expect_error(path, 1, "header");
  try {
    read_log_csv(path);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'FL_hip_pitch' is missing"), std::string::npos)
        << e.what();
  }
  // a column given twice
  std::string twice = written(sample_log());
  twice.replace(twice.find("note"), 4, "contact_force");
  expect_error(dir.write("b.csv", twice), 1, "header");
}

TEST(RunLogReader, RowWithTheWrongNumberOfFields) {
  TempDir dir;
  std::vector<std::string> lines = split(written(sample_log()), '\n');
  lines[2] += ",1";
  expect_error(dir.write("a.csv", join(lines, '\n')), 3, "row");
  lines = split(written(sample_log()), '\n');
  lines[3] = lines[3].substr(0, lines[3].rfind(','));
  expect_error(dir.write("b.csv", join(lines, '\n')), 4, "row");
}

TEST(RunLogReader, BadHeaderEmptyAndMissingFiles) {
  TempDir dir;
  // standard columns out of order
  std::string text = written(sample_log());
  const auto at = text.find("FL_y,FL_z");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 9, "FL_z,FL_y");
  expect_error(dir.write("a.csv", text), 1, "header");
  // a header missing the standard columns at the end
  expect_error(dir.write("b.csv", "t,cmd_v,cmd_w\n0,0,0\n"), 1, "header");
  expect_error(dir.write("c.csv", ""), 1, "header");
  const std::string missing = (fs::temp_directory_path() / "pedgait_no_such_log.csv").string();
  try {
    read_log_csv(missing);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing);
    EXPECT_EQ(e.line(), 0);
  }
  // a device never ends: refused at once (it was read until memory ran out), checked or read
  const std::string endless = dir.write("log.csv", "");
  fs::remove(endless);
  fs::create_symlink("/dev/zero", endless);
  for (const bool keep : {true, false}) {
    try {
      if (keep) {
        (void)read_log_csv(endless);
      } else {
        (void)check_log_csv(endless);
      }
      ADD_FAILURE() << "accepted /dev/zero";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), endless);
      EXPECT_EQ(std::string(e.what()), endless + ": file: is a device, not a run log (log.csv)");
    }
  }
}

}  // namespace
}  // namespace pedgait

namespace pedgait {
namespace {

// A record's row of log.csv as written with every digit and rounded to `decimals` (Chariot III,
// trot), each with its newline.
std::pair<std::string, std::string> exact_and_rounded(const CycleRecord& r, int decimals) {
  RunLog log;
  log.robot = chariot3();
  log.gaits = {"trot"};
  std::string exact, rounded;
  append_log_row(exact, log, r);
  append_log_row(rounded, log, r, decimals);
  return {exact, rounded};
}

TEST(LogRows, ARowRoundedToDecimalsHasTheExactRowsCellsRounded) {
  CycleRecord r;
  r.t = 12.345678901;
  r.command = {0.123456789, -0.000001};
  r.out.limited = {1e20, -2.5e-6};
  r.pose = {std::numeric_limits<double>::infinity(), -1.0000049, 3.999996};
  for (int i = 0; i < 4; ++i) {
    r.out.legs[i].phase = Phase::kSupport;
    r.out.legs[i].foot = {0.61300906, -0.62286, 0};
    r.out.legs[i].time_to_limit = std::numeric_limits<double>::infinity();
  }
  const auto [exact, rounded] = exact_and_rounded(r, 5);
  const auto cells = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line.substr(0, line.size() - 1));
    for (std::string c; std::getline(in, c, ',');) out.push_back(c);
    return out;
  };
  const auto e = cells(exact), c = cells(rounded);
  ASSERT_EQ(e.size(), c.size());
  EXPECT_EQ(c[0], "12.34568");
  EXPECT_EQ(c[1], "0.12346");
  EXPECT_EQ(c[2], "0");  // -0.000001 rounds to zero, written without a sign
  EXPECT_EQ(c[3], "100000000000000000000");
  EXPECT_EQ(c[4], "0");  // -2.5e-6 too
  EXPECT_EQ(c[5], "inf");
  EXPECT_EQ(c[6], "-1");
  EXPECT_EQ(c[7], "4");
  // every other cell: text the same, numbers within half a unit of the fifth decimal
  for (std::size_t i = 8; i < e.size(); ++i) {
    char* end = nullptr;
    const double x = std::strtod(e[i].c_str(), &end);
    if (e[i].empty() || *end != '\0' || !std::isfinite(x)) {
      EXPECT_EQ(c[i], e[i]) << i;
    } else {
      EXPECT_NEAR(std::strtod(c[i].c_str(), nullptr), x, 0.5e-5 + 1e-15) << i << ": " << c[i];
    }
  }
}

TEST(LogRows, RoundingAWrittenLineGivesTheRoundedRow) {
  // the compact copy made from log.csv's text (pedgait view) is the row rounded when written
  CycleRecord r;
  r.t = 0.09;
  r.command = {0.123456789, -1e-7};
  r.out.limited = {0.0999999, 3.14159265358979};
  r.pose = {1234.567891234, -0.5, std::numeric_limits<double>::quiet_NaN()};
  for (int i = 0; i < 4; ++i) {
    r.out.legs[i].phase = i % 2 ? Phase::kSwinging : Phase::kSupport;
    r.out.legs[i].foot = {0.61300906 * (i + 1), -0.62286, 0.0149999999};
    r.out.legs[i].time_to_limit = std::numeric_limits<double>::infinity();
    r.out.legs[i].events = i == 0 ? kEventLift : 0;
  }
  r.out.lift_trigger = 0;
  r.out.lift_reason = LiftReason::kChain;
  auto [exact, rounded] = exact_and_rounded(r, 5);
  exact.pop_back();
  rounded.pop_back();
  EXPECT_EQ(round_csv_line(exact, 5), rounded);
  EXPECT_EQ(round_csv_line("t,FL_phase,lifted", 5), "t,FL_phase,lifted");
  EXPECT_EQ(round_csv_line("0.123456,,inf,nan,-0.000001,support,1e400", 5),
            "0.12346,,inf,nan,0,support,1e400");
  EXPECT_EQ(format_rounded(2.5e-6, 5), "0");
  EXPECT_EQ(format_rounded(-2.5e-5, 5), "-0.00003");  // ties of the binary value, to nearest
  EXPECT_EQ(format_rounded(10.0, 5), "10");
  EXPECT_EQ(format_rounded(0.1, -1), "0.1");
}

}  // namespace
}  // namespace pedgait
