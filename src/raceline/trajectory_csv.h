#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "geometry/vec2.h"
#include "raceline/line_evaluation.h"

namespace slipstream {

/// TUM's race trajectory CSV (global_racetrajectory_optimization `traj_race_cl.csv`): a `#` header
/// `s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2`, ';'-separated rows, psi in TUM's
/// convention (0 = north, i.e. +y, counter-clockwise positive, in [−π, π)), the closing point not
/// repeated.
std::string FormatTumTrajectory(const LineEvaluation& line);

/// TUM's psi (0 = north) from an ENU yaw (0 = east), wrapped to [−π, π).
double TumPsiFromYaw(double yaw);

/// A closed line read from CSV text, points in file order, with the source line of each:
/// - `x_m,y_m` (TUM's racelines/*.csv) or any ','-separated table whose header names `x_m` and
///   `y_m` (a TUM track file gives its centerline);
/// - a ';'-separated trajectory (the format above), read by its `x_m`/`y_m` columns, also as TUM's
///   tool writes it: any number of `#` lines (its run id and parameter hash) before the header, and
///   a last row that repeats the first point (dropped: the line is closed anyway).
/// Without a header the first two columns are x and y. Throws InputError naming the file and line
/// for non-numbers, ragged rows, NaN/inf, fewer than 3 points or a missing column.
struct LineCsv {
  std::vector<Vec2> points;
  std::vector<int> lines;
};
LineCsv ParseLineCsv(std::string_view text, const std::string& name);
LineCsv LoadLineCsv(const std::string& path);

}  // namespace slipstream
