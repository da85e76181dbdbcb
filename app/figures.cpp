#include "figures.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <ostream>

#include "output_files.hpp"

namespace pedgait::cli {

namespace fs = std::filesystem;

std::string gnuplot_string(std::string_view text) {
  std::string s = "'";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'') {
      s += "''";
    } else {
      s += u < 0x20 || u == 0x7f ? ' ' : c;
    }
  }
  return s + "'";
}

bool figure_complete(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  constexpr std::streamoff kTail = 64;
  if (size <= 0) return false;
  const std::streamoff from = std::max<std::streamoff>(0, size - kTail);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.seekg(from);
  if (!in.read(tail.data(), static_cast<std::streamsize>(tail.size()))) return false;
  if (file.extension() == ".png") {
    // the IEND chunk: length 0, type, CRC (the PNG specification's last 12 bytes)
    static const std::string kEnd("\x00\x00\x00\x00IEND\xae\x42\x60\x82", 12);
    return tail.ends_with(kEnd);
  }
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r' || tail.back() == ' ')) {
    tail.pop_back();
  }
  return tail.ends_with("</svg>");
}

bool gnuplot_found() {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "/bin:/usr/bin";  // posix_spawnp's default
  while (true) {
    const std::size_t colon = dirs.find(':');
    const std::string_view dir = dirs.substr(0, colon);
    const fs::path file = fs::path(dir.empty() ? "." : std::string(dir)) / "gnuplot";
    if (access(file.c_str(), X_OK) == 0 && !fs::is_directory(file)) return true;
    if (colon == std::string_view::npos) return false;
    dirs.remove_prefix(colon + 1);
  }
}

int run_gnuplot(const fs::path& dir, const fs::path& script, const fs::path& err) {
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) return -1;
  const std::string dir_s = dir.string(), script_s = script.string();
  const std::string err_s = err.empty() ? std::string("/dev/null") : err.string();
  // the actions run in order: ERR is opened before the change of folder, so that a path
  // relative to the caller's folder means the same file
  int rc = posix_spawn_file_actions_addopen(&actions, 2, err_s.c_str(),
                                            O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (rc == 0) rc = posix_spawn_file_actions_addchdir_np(&actions, dir_s.c_str());
  pid_t pid = -1;
  if (rc == 0) {
    char* argv[] = {const_cast<char*>("gnuplot"), const_cast<char*>(script_s.c_str()), nullptr};
    rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  }
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return rc == ENOENT ? 127 : -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void NormalizedPositions::add(const CycleRecord& r, int legs, LegArray<double>& out) {
  for (int i = 0; i < legs; ++i) {
    const LegOutput& leg = r.out.legs[i];
    const Vec2 p{leg.foot.x, leg.foot.y};
    if (leg.phase == Phase::kSupport) {
      out[i] = leg.normalized_position;
      lift_norm_[i] = leg.normalized_position;
      lift_point_[i] = p;
      continue;
    }
    // in the air: falls from its lift-off value to 0 as the foot nears x_d
    const double total = norm(lift_point_[i] - leg.target_landing_point);
    const double left = norm(p - leg.target_landing_point);
    out[i] = total > 1e-9 ? lift_norm_[i] * std::min(1.0, left / total) : 0.0;
  }
}

std::vector<LegArray<double>> normalized_positions(const RunLog& log) {
  std::vector<LegArray<double>> out(log.rows.size());
  NormalizedPositions state;
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    state.add(log.rows[k], log.robot.leg_count(), out[k]);
  }
  return out;
}

namespace {

void write_data_header(const Robot& robot, std::ostream& f) {
  f << "# t cmd_v v cmd_w w x y all_support";
  for (const std::string& leg : robot.leg_names())
    f << ' ' << leg << "_support " << leg << "_lnorm " << leg << "_crt";
  f << " lift_by_row\n";
}

void write_data_row(const CycleRecord& r, const LegArray<double>& lnorm, int n, std::string& line) {
  line.clear();
  bool four = true;
  for (int i = 0; i < n; ++i) four = four && r.out.legs[i].phase == Phase::kSupport;
  line += format_number(r.t) + ' ' + format_number(r.command.v) + ' ' +
          format_number(r.out.limited.v) + ' ' + format_number(r.command.w) + ' ' +
          format_number(r.out.limited.w) + ' ' + format_number(r.pose.x) + ' ' +
          format_number(r.pose.y) + ' ' + (four ? '1' : '0');
  for (int i = 0; i < n; ++i) {
    const LegOutput& leg = r.out.legs[i];
    line += ' ';
    line += leg.phase == Phase::kSupport ? '1' : '0';
    line += ' ' + format_number(lnorm[i]) + ' ' + format_number(leg.swing_speed_factor);
  }
  // the support pattern's row of the leg that set off a lift in the cycle (0: none)
  const int by = r.out.lift_trigger;
  line += ' ' + std::to_string(by >= 0 && by < n ? n - by : 0) + '\n';
}

// panels drawn both on their own and in the overview: one row per leg, the first leg on top
std::string num(double x) {
  return format_number(x);
}
const char* count_word(int n) {
  static const char* words[] = {"zero", "one", "two",   "three", "four",
                                "five", "six", "seven", "eight"};
  return n >= 0 && n <= 8 ? words[n] : "all";
}
std::string support_panel(const std::vector<std::string>& legs) {
  const int n = static_cast<int>(legs.size());
  std::string tics;
  for (int i = 0; i < n; ++i) tics += (i ? ", " : "") + gnuplot_string(legs[i]) + " " + num(n - i);
  const std::string ns = std::to_string(n);
  return "  set ylabel ''\n  set yrange [0.4:" + num(n + 0.6) + "]\n  set ytics (" + tics +
         ")\n  plot 'data.txt' u ($1-dt/2):($8>0 ? " + num((n + 1) / 2.0) +
         " : 1/0):($1-dt):1:(0.45):(" + num(n + 0.55) +
         ") w boxxyerror fs solid 0.25 noborder lc rgb '#999999' t '" + count_word(n) +
         "-leg support', for [i=1:" + ns + "] '' u 1:(column(6+3*i)>0 ? " + std::to_string(n + 1) +
         "-i : 1/0) w l lw 14 lc rgb '#2a6fba' notitle, '' u 1:(column(" +
         std::to_string(9 + 3 * n) +
         ")>0 ? column(" + std::to_string(9 + 3 * n) +
         ") : 1/0) w p pt 7 ps 0.5 lc rgb '#d62728' t 'lift set off by the leg'\n"
         "  set yrange [*:*]\n  set ytics autofreq\n";
}
std::string foot_panel(const std::vector<std::string>& legs, const std::string& data = "data.txt",
                       const char* lw = "1.5") {
  const int n = static_cast<int>(legs.size());
  std::string tics;
  for (int i = n - 1; i >= 0; --i) {
    tics += (i < n - 1 ? ", " : "") + gnuplot_string(legs[i]) + " " + num((n - 1 - i) * 1.25);
  }
  const std::string ns = std::to_string(n);
  return "  set yrange [-0.1:" + num((n - 1) * 1.25 + 1.15) + "]\n  set ytics (" + tics +
         ")\n  plot for [i=1:" + ns + "] " + gnuplot_string(data) + " u 1:((" + ns +
         "-i)*1.25 + column(7+3*i)) w l lw " + lw + " t legname(i), for [i=1:" + ns +
         "] '' u 1:((" + ns +
         "-i)*1.25 + column(8+3*i)) w l lw 1 dt 3 lc rgb '#555555' t (i==1 ? 'C_{rt}' : '')\n"
         "  set yrange [*:*]\n  set ytics autofreq\n";
}
std::string legname_words(const std::vector<std::string>& legs) {
  std::string s;
  for (const std::string& l : legs) s += (s.empty() ? "" : " ") + l;
  return s;
}

std::string terminal(int w, int h) {
  const std::string size = std::to_string(w) + "," + std::to_string(h);
  return "  if (ext eq 'png') { set terminal pngcairo size " + size +
         " font 'Sans,10' } else { set terminal svg size " + size + " font 'Sans,10' }\n";
}

// the gnuplot script: each figure drawn for both terminals
std::string script(const RunLog& log, double dt, std::size_t data_rows) {
  const std::string title = log.gait + " on " + log.scenario + " (" + log.simulator + ")";
  std::string s;
  s += "# drawn by pedgait; edit and run `gnuplot plot.gp` in this folder to restyle\n";
  s += "dt = " + format_number(dt) + "\n";
  s += "set datafile commentschars '#'\n";
  s += "set grid\nset key outside right top\n";
  const std::vector<std::string> legs = log.robot.leg_names();
  const std::string kSupportPanel = support_panel(legs), kFootPanel = foot_panel(legs);
  s += "legname(i) = word(" + gnuplot_string(legname_words(legs)) + ", i)\n";
  s += "do for [ext in 'png svg'] {\n";
  s += terminal(1200, 420);
  // (a) velocity
  s += "  set output 'velocity.'.ext\n";
  s += "  set title " + gnuplot_string(title + ": command and limited twist") + "\n";
  s += "  set xlabel 't [s]'\n  set ylabel 'v [m/s]'\n  set y2label 'w [rad/s]'\n  set y2tics\n";
  s += "  plot 'data.txt' u 1:2 w l lw 1 dt 2 lc rgb '#1f77b4' t 'command v', "
       "'' u 1:3 w l lw 2 lc rgb '#1f77b4' t 'limited v', "
       "'' u 1:4 axes x1y2 w l lw 1 dt 2 lc rgb '#d62728' t 'command w', "
       "'' u 1:5 axes x1y2 w l lw 2 lc rgb '#d62728' t 'limited w'\n";
  s += "  unset y2tics\n  unset y2label\n";
  // (b) support pattern
  s += "  set output 'support.'.ext\n";
  s += "  set title " +
       gnuplot_string(title + ": support pattern (bar: leg in support; shaded: " +
                      count_word(log.robot.leg_count()) + "-leg support)") +
       "\n";
  s += kSupportPanel;
  // (c) normalized foot positions
  s += "  set output 'foot.'.ext\n";
  s += "  set title " +
       gnuplot_string(title + ": normalized foot position l/l_max (support rises, return falls)") +
       "\n";
  s += kFootPanel;
  // (d) body path
  s += terminal(700, 700);
  s += "  set output 'path.'.ext\n";
  s += "  set title " + gnuplot_string(title + ": body path") + "\n";
  s += "  set size ratio -1\n  set xlabel 'x [m]'\n  set ylabel 'y [m]'\n";
  s +=
      "  plot 'data.txt' u 6:7 w l lw 2 t 'path', '' every ::0::0 u 6:7 w p pt 7 ps 1.5 t 'start', "
      "'' u 6:7 every ::" +
      std::to_string(data_rows == 0 ? 0 : data_rows - 1) + " w p pt 5 ps 1.5 t 'end'\n";
  s += "  set size noratio\n";
  // overview: speed, yaw rate, b and c stacked like Figs. 11-12
  s += terminal(1200, 1100);
  s += "  set output 'overview.'.ext\n";
  // the same plot width in every panel, so that their time axes line up
  s += "  set lmargin at screen 0.07\n  set rmargin at screen 0.85\n";
  s += "  set multiplot layout 4,1 title " + gnuplot_string(title) + "\n";
  s += "  set xlabel ''\n  set title 'speed'\n  set ylabel 'v [m/s]'\n";
  s += "  plot 'data.txt' u 1:2 w l dt 2 lc rgb '#1f77b4' t 'command', '' u 1:3 w l lw 2 lc rgb "
       "'#1f77b4' t 'limited'\n";
  s += "  set title 'yaw rate'\n  set ylabel 'w [rad/s]'\n";
  s += "  plot 'data.txt' u 1:4 w l dt 2 lc rgb '#d62728' t 'command', '' u 1:5 w l lw 2 lc rgb "
       "'#d62728' t 'limited'\n";
  s += "  set title 'support pattern'\n" + kSupportPanel;
  s += "  set title 'normalized foot position'\n  set xlabel 't [s]'\n" + kFootPanel;
  s += "  unset multiplot\n";
  s += "  unset lmargin\n  unset rmargin\n";
  s += "}\n";
  return s;
}

}  // namespace

FigureWriter::FigureWriter(const fs::path& dir, const Robot& robot, long cycles)
    : fig_(dir / "figures"),
      staged_(temporary_path(fig_)),
      legs_(robot.leg_count()),
      stride_(cycles > kFigureRows ? (cycles + kFigureRows - 1) / kFigureRows : 1),
      cycles_(cycles) {
  std::error_code ec;
  fs::remove_all(staged_, ec);
  fs::create_directories(staged_, ec);
  if (ec) {
    error_ = fig_.string() + ": cannot be written (" + ec.message() + ")";
    return;
  }
  data_.open(staged_ / "data.txt", std::ios::binary | std::ios::trunc);
  if (!data_) {
    error_ = (fig_ / "data.txt").string() + ": cannot be written";
    return;
  }
  write_data_header(robot, data_);
  if (stride_ > 1) {
    data_ << "# every " << stride_ << "th cycle of the run's " << cycles
          << " (the figures of a run longer than " << kFigureRows
          << " cycles are drawn from so many rows; log.csv has every cycle)\n";
  }
}

FigureWriter::~FigureWriter() {
  if (finished_) return;
  data_.close();
  std::error_code ec;
  fs::remove_all(staged_, ec);
}

void FigureWriter::add(const CycleRecord& r) {
  if (!error_.empty()) return;
  // the normalized positions follow every cycle; the rows written are every stride-th and the
  // last
  positions_.add(r, legs_, lnorm_);
  if (rows_ == 0) first_t_ = r.t;
  if (rows_ == 1) second_t_ = r.t;
  const long k = rows_++;
  if (k % stride_ == 0 || k + 1 == cycles_) {
    write_data_row(r, lnorm_, legs_, line_);
    data_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
    ++written_;
  }
}

FiguresResult FigureWriter::finish(const RunLog& run, std::string& message) {
  finished_ = true;
  std::error_code ec;
  const auto failed = [&](const std::string& what) {
    data_.close();
    fs::remove_all(staged_, ec);
    message = what;
    return FiguresResult::kFailed;
  };
  if (!error_.empty()) return failed(error_);
  data_.flush();
  data_.close();
  if (data_.fail()) return failed((fig_ / "data.txt").string() + ": cannot be written");
  // the cycle time from the first rows, as the data has it; the shading of the support pattern
  // spans the rows drawn
  const double dt = rows_ >= 2 ? second_t_ - first_t_ : run.robot.cycle_time;
  try {
    write_file_atomically(staged_ / "plot.gp", [&](std::ostream& f) {
      f << script(run, dt * static_cast<double>(stride_), written_);
    });
  } catch (const std::runtime_error& e) {
    return failed(e.what());
  }
  const fs::path& staged = staged_;
  const fs::path& fig = fig_;
  if (const int rc = run_gnuplot(staged, "plot.gp", staged / "gnuplot.err");
      rc == 127 && !gnuplot_found()) {
    // no gnuplot: the data and the script are kept, to be drawn later
    fs::remove(staged / "gnuplot.err", ec);
    try {
      replace_dir(staged, fig);
    } catch (const std::runtime_error& e) {
      return failed(e.what());
    }
    message =
        "gnuplot not found (apt-get install gnuplot-nox): figures skipped, data and script in " +
        fig.string();
    return FiguresResult::kNoGnuplot;
  } else if (rc != 0) {
    return failed(fig.string() + ": gnuplot failed: figures not written");
  }
  // gnuplot does not always fail on a full disk: every figure must be there and whole
  for (const char* name : {"velocity", "support", "foot", "path", "overview"}) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path file = staged / (std::string(name) + ext);
      if (!figure_complete(file)) {
        return failed((fig / file.filename()).string() +
                      ": not written by gnuplot (a full disk?): figures not written");
      }
    }
  }
  fs::remove(staged / "gnuplot.err", ec);
  try {
    replace_dir(staged, fig);
  } catch (const std::runtime_error& e) {
    return failed(e.what());
  }
  message = "figures in " + fig.string();
  return FiguresResult::kWritten;
}

FiguresResult write_figures(const RunLog& log, const fs::path& dir, std::string& message) {
  FigureWriter writer(dir, log.robot, static_cast<long>(log.rows.size()));
  for (const CycleRecord& r : log.rows) writer.add(r);
  return writer.finish(log, message);
}

bool write_window_figure(const fs::path& run_dir, const std::vector<std::string>& legs, double t0,
                         double t1, const fs::path& png, const std::string& title,
                         std::string& message) {
  const fs::path data = fs::absolute(run_dir / "figures" / "data.txt");
  const fs::path script = fs::path(fs::absolute(png)).replace_extension(".gp");
  {
    std::ofstream f(script);
    f << "set terminal pngcairo size 1100,700 font 'Sans,10'\n"
      << "set output " << gnuplot_string(fs::absolute(png).string()) << "\n"
      << "set datafile commentschars '#'\nset grid\nset key outside right top\n"
      << "set xrange [" << t0 << ":" << t1 << "]\n"
      << "set multiplot layout 2,1 title " << gnuplot_string(title) << "\n"
      << "set ylabel 'v [m/s], w [rad/s]'\n"
      << "plot " << gnuplot_string(data.string()) << " u 1:2 w l dt 2 lc rgb '#1f77b4' t 'command v', "
      << "'' u 1:3 w l lw 2 lc rgb '#1f77b4' t 'limited v', "
      << "'' u 1:4 w l dt 2 lc rgb '#d62728' t 'command w', "
      << "'' u 1:5 w l lw 2 lc rgb '#d62728' t 'limited w'\n"
      << "set xlabel 't [s]'\nset ylabel 'l/l_{max} (offset per leg), C_{rt}'\n"
      << "legname(i) = word(" << gnuplot_string(legname_words(legs)) << ", i)\n"
      << foot_panel(legs, data.string(), "2") << "unset multiplot\n";
  }
  if (run_gnuplot(script.parent_path(), script.filename(), {}) != 0) {
    message = "gnuplot failed on " + script.string();
    return false;
  }
  return true;
}

bool write_speed_figure(const fs::path& data, const fs::path& png, const std::string& robot_name,
                        std::string& message) {
  const fs::path script = fs::path(png).replace_extension(".gp");
  {
    std::ofstream f(script);
    f << "set terminal pngcairo size 1000,700 font 'Sans,10'\n"
      << "set output " << gnuplot_string(fs::absolute(png).string()) << "\n"
      << "set datafile commentschars '#'\nset grid\nset key outside right top\n"
      << "set multiplot layout 2,1 title "
      << gnuplot_string("free gait on " + robot_name +
                        " under a slowly rising straight command (paper-fig11)")
      << "\n"
      << "set ylabel 'share of cycles'\nset yrange [0:1.05]\n"
      << "plot " << gnuplot_string(fs::absolute(data).string()) << " index 0 u 1:3 w p pt 7 ps 0.8 t 'no leg in the air', "
      << "'' index 0 u 1:4 w p pt 7 ps 0.8 t 'one leg', '' index 0 u 1:5 w p pt 7 ps 0.8 "
         "t 'two legs'\n"
      << "set xlabel 'limited speed |v| [m/s]'\nset ylabel 'duty factor {/Symbol b}'\n"
      << "set yrange [0.45:1.02]\n"
      << "plot '' index 0 u 1:6 w p pt 7 ps 0.9 t 'free', '' index 1 u 1:6 w p pt 6 ps 0.8 "
         "t 'creep', '' index 2 u 1:6 w p pt 4 ps 0.8 t 'trot'\n"
      << "unset multiplot\n";
    if (!f) {
      message = "cannot write " + script.string();
      return false;
    }
  }
  // the script names its files by absolute paths: gnuplot runs in the script's folder
  if (const int rc = run_gnuplot(fs::absolute(script).parent_path(), script.filename(), {});
      rc != 0) {
    message = rc == 127 && !gnuplot_found() ? "gnuplot not found (apt-get install gnuplot-nox)"
                        : "gnuplot failed on " + script.string();
    return false;
  }
  return true;
}

}  // namespace pedgait::cli
