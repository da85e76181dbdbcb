#include "pedgait/sim_ode/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pedgait::ode {

TerrainKind terrain_kind(const std::string& name) {
  if (name == "flat") return TerrainKind::kFlat;
  if (name == "rough") return TerrainKind::kRough;
  throw std::invalid_argument("--terrain: unknown terrain '" + name + "' (flat or rough)");
}

namespace {

// splitmix64: a portable, seedable generator (the standard distributions differ between
// libraries, so the ground is drawn from raw bits)
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // uniform in [0, 1)
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

}  // namespace

TerrainShape::TerrainShape(const TerrainOptions& options) : options_(options) {
  if (!(options.extent > 0) || !(options.sample_spacing > 0) || !(options.bump_spacing > 0) ||
      !(options.bump_radius >= 0) || !(options.bump_height >= 0) ||
      !std::isfinite(options.bump_height)) {
    throw std::invalid_argument("terrain: sizes and the bump height must be finite and >= 0");
  }
  if (options.kind != TerrainKind::kRough) return;
  cells_ = static_cast<int>(std::ceil(options.extent / options.bump_spacing));
  // a bump reaches at most this many cells beyond its own
  reach_ = static_cast<int>(std::ceil(1.4 * options.bump_radius / options.bump_spacing));
  bumps_.resize(static_cast<std::size_t>(cells_) * static_cast<std::size_t>(cells_));
  SplitMix64 rng{options.seed};
  const double half = options.extent / 2;
  // one bump per cell, drawn in a fixed order: centre, radius, height
  for (int j = 0; j < cells_; ++j) {
    for (int i = 0; i < cells_; ++i) {
      Bump& b = bumps_[static_cast<std::size_t>(j) * cells_ + i];
      b.x = -half + (i + rng.uniform()) * options.bump_spacing;
      b.y = -half + (j + rng.uniform()) * options.bump_spacing;
      b.radius = options.bump_radius * (0.6 + 0.8 * rng.uniform());
      b.height = options.bump_height * (0.5 + 0.5 * rng.uniform());
      // keep the start pad flat
      if (std::hypot(b.x, b.y) < options.flat_radius + b.radius) b.height = 0;
    }
  }
}

double TerrainShape::height(double x, double y) const {
  if (options_.kind != TerrainKind::kRough) return 0.0;
  const double half = options_.extent / 2;
  if (std::abs(x) > half || std::abs(y) > half) return 0.0;
  // the highest of the cosine bumps of this cell and of the neighbours they can reach
  const int ci = static_cast<int>(std::floor((x + half) / options_.bump_spacing));
  const int cj = static_cast<int>(std::floor((y + half) / options_.bump_spacing));
  double h = 0;
  for (int j = std::max(0, cj - reach_); j <= std::min(cells_ - 1, cj + reach_); ++j) {
    for (int i = std::max(0, ci - reach_); i <= std::min(cells_ - 1, ci + reach_); ++i) {
      const Bump& b = bumps_[static_cast<std::size_t>(j) * cells_ + i];
      const double d2 = (x - b.x) * (x - b.x) + (y - b.y) * (y - b.y);
      if (d2 < b.radius * b.radius) {
        const double d = std::sqrt(d2);
        h = std::max(h, b.height * 0.5 * (1 + std::cos(std::numbers::pi * d / b.radius)));
      }
    }
  }
  return h;
}

int TerrainShape::samples() const {
  return static_cast<int>(std::lround(options_.extent / options_.sample_spacing)) + 1;
}

std::vector<double> TerrainShape::sample_grid() const {
  const int n = samples();
  const double step = options_.extent / (n - 1);
  const double half = options_.extent / 2;
  std::vector<double> grid(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      grid[static_cast<std::size_t>(j) * n + i] = height(i * step - half, half - j * step);
    }
  }
  return grid;
}

}  // namespace pedgait::ode
