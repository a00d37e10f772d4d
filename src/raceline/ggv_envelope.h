#pragma once

#include <string>
#include <vector>

namespace slipstream {

/// A car's g-g-v envelope on a grid: at each speed and bank angle, the largest centripetal
/// acceleration it holds at constant speed, and at each fraction of that, the range of path
/// accelerations it holds (net of drag, rolling resistance and what cornering costs; the
/// powertrain's force, power and governor and the brakes included). Computed from a vehicle model
/// by quasi-steady-state analysis (sim/steady_state.h `ComputeGgvEnvelope`) or read from TUM's
/// ggv.csv (io/ggv_csv.h). Flat road along the path; grade is the speed profile's to add.
struct GgvEnvelope {
  std::vector<double> speeds;          ///< m/s, ascending, ≥ 2 points
  std::vector<double> banks;           ///< rad toward the turn's inside, ascending, ≥ 1 point
  std::vector<double> lateral_ratios;  ///< of lateral_max, ascending from 0 to 1, ≥ 2 points
  /// m/s², [speed][bank] row-major: the steady centripetal acceleration limit.
  std::vector<double> lateral_max;
  /// m/s², [speed][bank][ratio]: the most (accel_max) and least (accel_min, < 0 braking) path
  /// acceleration at lateral_ratios[k] × lateral_max.
  std::vector<double> accel_max;
  std::vector<double> accel_min;
  /// rad, [speed][bank][ratio], or empty: the front wheel angle that holds lateral_ratios[k] ×
  /// lateral_max at constant speed (a left turn's, > 0), from the same analysis. Not in the CSV
  /// formats (io/ggv_csv.h): an envelope read from a file has none.
  std::vector<double> steering;

  /// Bilinear in speed and bank, clamped to the grid.
  double LateralMax(double speed, double bank) const;
  /// Trilinear, clamped; `ratio` of LateralMax(speed, bank), clamped to [0, 1].
  struct Range {
    double min = 0.0;
    double max = 0.0;
  };
  Range Longitudinal(double speed, double bank, double ratio) const;
  /// The steady steering at `lateral` m/s² (a left turn's > 0; a right turn's is its mirror,
  /// with `bank` still toward the turn's inside), trilinear and clamped to the grid (beyond the
  /// limit: the limit's). NaN when the envelope has no steering table.
  double SteadySteering(double speed, double bank, double lateral) const;
};

/// Empty when valid, else "FIELD: RULE" for the first field that breaks its rule (sizes, order,
/// finiteness, lateral_max ≥ 0, accel_min ≤ accel_max).
std::string Validate(const GgvEnvelope& envelope);

}  // namespace slipstream
