// Figures of a run, drawn by gnuplot as PNG and SVG, like Figs. 11-12 of the paper.
#pragma once

#include <filesystem>
#include <string>

#include "pedgait/sim/run_log.hpp"

namespace pedgait::cli {

// Writes DIR/figures/{velocity,support,foot,path,overview}.{png,svg} and the data and script
// that drew them. Returns false with a message when gnuplot is missing or fails.
bool write_figures(const RunLog& log, const std::filesystem::path& dir, std::string& message);

// A close-up of a run's figure data (written by write_figures) over [t0, t1]: command and limited
// twist above, normalized foot positions with C_rt below (like Fig. 14 of the paper).
bool write_window_figure(const std::filesystem::path& run_dir, double t0, double t1,
                         const std::filesystem::path& png, const std::string& title,
                         std::string& message);

// Normalized foot position per row and leg for the figures: l/l_max in support, and in the
// air the lift-off value scaled by the share of the swing still to go (falls to 0 at x_d).
std::vector<std::array<double, kLegCount>> normalized_positions(const RunLog& log);

}  // namespace pedgait::cli
