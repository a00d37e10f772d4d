#pragma once

#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "track/track.h"

namespace slipstream {

/// The variables of the raceline optimizations: a closed line given by lateral shifts α_i of
/// reference points r_i on the centerline along their left unit normals n_i, p_i = r_i + α_i n_i
/// (Heilmeier et al. 2019's parametrization).
struct ShiftReference {
  std::vector<double> s;       ///< m, the reference points' centerline arc length
  std::vector<Vec2> position;  ///< r_i, map frame
  std::vector<Vec2> normal;    ///< n_i
};

/// The centerline's points and normals at the arc lengths `s`.
ShiftReference MakeShiftReference(const Track& track, std::span<const double> s);

/// p_i = r_i + α_i n_i for every point.
std::vector<Vec2> ShiftedPoints(const ShiftReference& reference, std::span<const double> alpha);

/// The curvature of the shifted points at index i by central differences (x' = (p_{i+1} −
/// p_{i−1})/2, x'' = p_{i+1} − 2p_i + p_{i−1}, κ = x' × x'' / |x'|³) and its derivatives by the
/// shifts of points i−1, i and i+1: a row of the cyclic tridiagonal Jacobian dκ/dα.
struct ShiftedCurvature {
  double value = 0.0;
  double d_prev = 0.0, d_this = 0.0, d_next = 0.0;
};
ShiftedCurvature CurvatureAt(const ShiftReference& reference, std::span<const double> alpha,
                             std::size_t i);

/// The bounds hold at the reference points; the spline through them can bulge past a bound in
/// between, in tight corners. Checks the line as it will be driven (splined every quarter step,
/// at least 0.25 m) against the track limits less `keep_out`, and tightens the bound of the
/// reference point nearest to each excess by that excess. True when a bound moved.
bool TightenBoundsToSpline(const Track& track, const ShiftReference& reference,
                           std::span<const double> alpha, double keep_out, double step,
                           std::span<double> lower, std::span<double> upper);

}  // namespace slipstream
