// Figures of a run, drawn by gnuplot as PNG and SVG, like Figs. 11-12 of the paper.
#pragma once

#include <filesystem>
#include <string>

#include "pedgait/sim/run_log.hpp"

namespace pedgait::cli {

enum class FiguresResult { kWritten, kNoGnuplot, kFailed };

// Writes DIR/figures/{velocity,support,foot,path,overview}.{png,svg} and the data and script
// that drew them, all in a folder next to DIR/figures that replaces it once complete. kNoGnuplot
// when gnuplot is missing (DIR/figures then holds the data and the script), kFailed when a
// write or gnuplot fails (DIR/figures is left as it was); the message says which.
FiguresResult write_figures(const RunLog& log, const std::filesystem::path& dir,
                            std::string& message);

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
