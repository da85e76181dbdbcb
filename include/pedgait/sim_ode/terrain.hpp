// Ground of the physics simulation: a flat plane, or seeded rough ground of cosine bumps sampled
// into a height field (issue 3: --terrain rough --seed N --bump H).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pedgait::ode {

enum class TerrainKind { kFlat, kRough };

// "flat" or "rough"; throws std::invalid_argument for any other name.
TerrainKind terrain_kind(const std::string& name);

struct TerrainOptions {
  TerrainKind kind = TerrainKind::kFlat;
  std::uint64_t seed = 1;        // rough ground: the same seed gives the same ground everywhere
  double bump_height = 0.03;     // highest bump [m]; bumps are 0.5 to 1 times this high
  double bump_radius = 0.15;     // mean radius of a bump's base [m] (0.6 to 1.4 times this)
  double bump_spacing = 0.5;     // one bump in each square cell of this side [m]
  double extent = 48;            // side of the square height field, centred on the start [m]
  double sample_spacing = 0.04;  // grid step of the height field [m]
  double flat_radius = 1.2;      // flat pad around the start, for a level initial stance [m]
};

// The analytic ground height; the height field samples it on its grid.
class TerrainShape {
 public:
  explicit TerrainShape(const TerrainOptions& options);

  // Height of the ground above z = 0 at (x, y) [m] (world frame); 0 off the height field.
  double height(double x, double y) const;
  // No point of the ground is higher [m]: the highest bump (every bump is at most bump_height).
  double max_height() const { return options_.kind == TerrainKind::kRough ? options_.bump_height : 0; }
  const TerrainOptions& options() const { return options_; }
  // Number of grid samples along one side of the height field.
  int samples() const;
  // Heights on the grid, row j (y = extent/2 - j step) by column i (x = i step - extent/2),
  // in the row-major order of ODE's height field.
  std::vector<double> sample_grid() const;

 private:
  struct Bump {
    double x = 0, y = 0;  // centre [m]
    double radius = 0;    // [m]
    double height = 0;    // [m]
  };
  TerrainOptions options_;
  int cells_ = 0;            // cells along one side
  int reach_ = 0;            // cells a bump can reach beyond its own
  std::vector<Bump> bumps_;  // one per cell (height 0 inside the flat pad)
};

}  // namespace pedgait::ode
