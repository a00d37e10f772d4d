#include "raceline/ggv_envelope.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace slipstream {
namespace {

// The cell of an ascending grid that holds x (clamped) and the weight of its upper end.
struct Cell {
  std::size_t lower = 0;
  std::size_t upper = 0;
  double weight = 0.0;
};

Cell Locate(const std::vector<double>& grid, double x) {
  if (grid.size() == 1 || x <= grid.front()) return {0, 0, 0.0};
  if (x >= grid.back()) return {grid.size() - 1, grid.size() - 1, 0.0};
  const auto it = std::upper_bound(grid.begin(), grid.end(), x);
  const std::size_t upper = static_cast<std::size_t>(it - grid.begin());
  const std::size_t lower = upper - 1;
  return {lower, upper, (x - grid[lower]) / (grid[upper] - grid[lower])};
}

double Lerp(double a, double b, double w) { return a + w * (b - a); }

bool Ascending(const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
    if (i > 0 && !(v[i] > v[i - 1])) return false;
  }
  return true;
}

}  // namespace

double GgvEnvelope::LateralMax(double speed, double bank) const {
  const Cell s = Locate(speeds, speed), b = Locate(banks, bank);
  const std::size_t nb = banks.size();
  const auto at = [&](std::size_t i, std::size_t j) { return lateral_max[i * nb + j]; };
  return Lerp(Lerp(at(s.lower, b.lower), at(s.lower, b.upper), b.weight),
              Lerp(at(s.upper, b.lower), at(s.upper, b.upper), b.weight), s.weight);
}

namespace {

// A [speed][bank][ratio] table at (speed, bank, ratio), trilinear and clamped.
double Trilinear(const GgvEnvelope& e, const std::vector<double>& table, double speed, double bank,
                 double ratio) {
  const Cell s = Locate(e.speeds, speed), b = Locate(e.banks, bank);
  const Cell r = Locate(e.lateral_ratios, std::clamp(ratio, 0.0, 1.0));
  const std::size_t nb = e.banks.size(), nr = e.lateral_ratios.size();
  const auto at = [&](std::size_t i, std::size_t j, std::size_t k) {
    return table[(i * nb + j) * nr + k];
  };
  const auto by_ratio = [&](std::size_t i, std::size_t j) {
    return Lerp(at(i, j, r.lower), at(i, j, r.upper), r.weight);
  };
  return Lerp(Lerp(by_ratio(s.lower, b.lower), by_ratio(s.lower, b.upper), b.weight),
              Lerp(by_ratio(s.upper, b.lower), by_ratio(s.upper, b.upper), b.weight), s.weight);
}

}  // namespace

GgvEnvelope::Range GgvEnvelope::Longitudinal(double speed, double bank, double ratio) const {
  return {Trilinear(*this, accel_min, speed, bank, ratio),
          Trilinear(*this, accel_max, speed, bank, ratio)};
}

double GgvEnvelope::SteadySteering(double speed, double bank, double lateral) const {
  if (steering.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double limit = LateralMax(speed, bank);
  const double ratio = limit > 0.0 ? std::abs(lateral) / limit : 1.0;
  return std::copysign(Trilinear(*this, steering, speed, bank, ratio), lateral);
}

std::string Validate(const GgvEnvelope& e) {
  if (e.speeds.size() < 2 || !Ascending(e.speeds) || e.speeds.front() < 0.0) {
    return "speeds: must be at least 2 ascending speeds >= 0";
  }
  if (e.banks.empty() || !Ascending(e.banks)) return "banks: must be at least 1 ascending angle";
  if (e.lateral_ratios.size() < 2 || !Ascending(e.lateral_ratios) ||
      e.lateral_ratios.front() != 0.0 || e.lateral_ratios.back() != 1.0) {
    return "lateral_ratios: must ascend from 0 to 1";
  }
  const std::size_t cells = e.speeds.size() * e.banks.size();
  if (e.lateral_max.size() != cells) {
    return fmt::format("lateral_max: must have {} values (speeds x banks), has {}", cells,
                       e.lateral_max.size());
  }
  for (double a : e.lateral_max) {
    if (!std::isfinite(a) || a < 0.0) return "lateral_max: must be finite and >= 0";
  }
  const std::size_t entries = cells * e.lateral_ratios.size();
  if (e.accel_max.size() != entries || e.accel_min.size() != entries) {
    return fmt::format("accel_max, accel_min: must have {} values (speeds x banks x ratios)",
                       entries);
  }
  for (std::size_t i = 0; i < entries; ++i) {
    if (!std::isfinite(e.accel_max[i]) || !std::isfinite(e.accel_min[i])) {
      return "accel_max, accel_min: must be finite";
    }
    if (e.accel_min[i] > e.accel_max[i]) return "accel_min: must be <= accel_max";
  }
  if (!e.steering.empty()) {
    if (e.steering.size() != entries) {
      return fmt::format("steering: must be empty or have {} values (speeds x banks x ratios)",
                         entries);
    }
    for (double d : e.steering) {
      if (!std::isfinite(d)) return "steering: must be finite";
    }
  }
  return {};
}

}  // namespace slipstream
