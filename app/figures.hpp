// Figures of a run, drawn by gnuplot as PNG and SVG, like Figs. 11-12 of the paper.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "pedgait/sim/run_log.hpp"

namespace pedgait::cli {

enum class FiguresResult { kWritten, kNoGnuplot, kFailed };

// `text` as a single-quoted gnuplot string: a quote in it doubled and a control character (a line
// break would end gnuplot's command) written as a space, so that no name or path can end the
// string; in single quotes gnuplot substitutes no backquoted command.
std::string gnuplot_string(std::string_view text);

// Whether a PNG or SVG file that gnuplot wrote is whole: a PNG ends with its IEND chunk, an SVG
// with its closing tag (gnuplot does not always fail when the disk fills under it).
bool figure_complete(const std::filesystem::path& file);

// Whether an executable gnuplot is on PATH (as posix_spawnp looks for it); for callers that
// must know before they write anything (run_gnuplot itself returns 127 without it).
bool gnuplot_found();

// Runs `gnuplot SCRIPT` in DIR, with no shell between (no name or path is ever parsed as a
// command), its standard error written to ERR (discarded when ERR is empty). Returns gnuplot's
// exit status; 127 when gnuplot is not found, -1 when it could not be run or did not exit.
int run_gnuplot(const std::filesystem::path& dir, const std::filesystem::path& script,
                const std::filesystem::path& err);

// Writes DIR/figures/{velocity,support,foot,path,overview}.{png,svg} and the data and script
// that drew them, all in a folder next to DIR/figures that replaces it once complete. kNoGnuplot
// when gnuplot is missing (DIR/figures then holds the data and the script), kFailed when a
// write or gnuplot fails (DIR/figures is left as it was); the message says which.
FiguresResult write_figures(const RunLog& log, const std::filesystem::path& dir,
                            std::string& message);

// The figures of a run as it goes: figures/data.txt written row by row in a folder staged next
// to DIR/figures, then the script and gnuplot (as write_figures). A run longer than kFigureRows
// cycles is drawn from every k-th row (the fewest that leave at most kFigureRows), so that its
// figures take the time of a short run's; data.txt says so in a comment. Never throws: a failure
// is reported by finish().
inline constexpr long kFigureRows = 2000;

// Normalized foot position per leg, row by row (see normalized_positions).
class NormalizedPositions {
 public:
  void add(const CycleRecord& r, int legs, LegArray<double>& out);

 private:
  LegArray<double> lift_norm_{};
  LegArray<Vec2> lift_point_{};
};

class FigureWriter {
 public:
  // `cycles`: the run's length (known before it starts)
  FigureWriter(const std::filesystem::path& dir, const Robot& robot, long cycles);
  ~FigureWriter();
  FigureWriter(const FigureWriter&) = delete;
  FigureWriter& operator=(const FigureWriter&) = delete;

  void add(const CycleRecord& record);
  // `run`: the run's gait, scenario, simulator and robot (its rows are not read)
  FiguresResult finish(const RunLog& run, std::string& message);

 private:
  std::filesystem::path fig_, staged_;
  int legs_ = 0;
  long stride_ = 1, cycles_ = 0, rows_ = 0;
  std::size_t written_ = 0;
  double first_t_ = 0, second_t_ = 0;
  std::ofstream data_;
  std::string line_, error_;
  NormalizedPositions positions_;
  LegArray<double> lnorm_{};
  bool finished_ = false;
};

// A close-up of a run's figure data (written by write_figures) over [t0, t1]: command and limited
// twist above, normalized foot positions with C_rt below (like Fig. 14 of the paper).
bool write_window_figure(const std::filesystem::path& run_dir, const std::vector<std::string>& legs,
                         double t0, double t1, const std::filesystem::path& png,
                         const std::string& title, std::string& message);

// The free gait against speed (pedgait reproduce): from `data` (three blocks, free, creep and
// trot: speed, cycles, share of cycles with 0, 1, 2 legs in the air, duty factor) the shares of
// the free gait above and the three duty factors below, as `png`.
bool write_speed_figure(const std::filesystem::path& data, const std::filesystem::path& png,
                        const std::string& robot_name, std::string& message);

// Normalized foot position per row and leg for the figures: l/l_max in support, and in the
// air the lift-off value scaled by the share of the swing still to go (falls to 0 at x_d).
std::vector<LegArray<double>> normalized_positions(const RunLog& log);

}  // namespace pedgait::cli
