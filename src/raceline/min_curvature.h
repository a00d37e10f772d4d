#pragma once

#include <span>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "optim/box_qp.h"
#include "track/track.h"

namespace slipstream {

struct MinCurvatureOptions {
  /// Spacing of the reference points along the centerline, m (TUM's `stepsize_reg`, 3 m).
  double step = 3.0;
  /// The car's width, m; the line keeps half of it plus the margin from each edge of the lane
  /// corridor (TUM's `width_opt` is the width plus twice the margin).
  double vehicle_width = 1.9;
  double safety_margin = 0.5;  ///< m
  /// Sequential QP: at least this many linearizations, then stop once the linearized curvature of
  /// the new line is within the tolerance of its true curvature (TUM's iqp: 3 and 0.01 rad/m).
  int min_iterations = 3;
  int max_iterations = 20;
  double curvature_error_tolerance = 0.01;  ///< rad/m
  /// Levenberg–Marquardt damping of each step, relative to the mean diagonal of the Hessian: keeps
  /// the QP strictly convex where the curvature does not depend on the shift (straights).
  double damping = 0.0;
  /// Weight w of a path-length term: the objective is Σ κ_i² + w (K₀ / S₀) Σ |p_{i+1} − p_i|²,
  /// K₀ and S₀ being both sums on the centerline, so that w = 1 weighs them alike there. The
  /// second sum is TUM's shortest-path objective (exactly quadratic in α); blending it with the
  /// curvature is the race-driver line of Braghin et al. 2008 ("Race driver model", Computers &
  /// Structures 86). 0 gives the pure minimum-curvature line.
  double length_weight = 0.0;
  /// Start from the solution on a grid this many times coarser (1: from the centerline). Same
  /// optimum, found with a fraction of the active-set iterations.
  int coarsening = 4;
  /// Passes that check the splined line between the reference points and tighten the bounds
  /// where it bulges past them (0: the bounds hold at the reference points only).
  int bound_refinements = 3;
  BoxQpOptions qp;
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const MinCurvatureOptions& options);

enum class MinCurvatureStatus {
  kConverged,
  kMaxIterations,
  kTrackTooNarrow,
  kSolverFailed,
  kInvalidOptions
};

struct MinCurvatureResult {
  MinCurvatureStatus status = MinCurvatureStatus::kInvalidOptions;
  std::string message;
  std::vector<double> s_reference;   ///< m, the reference points' arc length on the centerline
  std::vector<double> offset;        ///< α, m, along the centerline's left normal
  std::vector<double> lower, upper;  ///< the bounds on α
  std::vector<Vec2> points;          ///< the line, map frame: centerline(s) + α n(s)
  int iterations = 0;                ///< linearizations (QPs solved)
  int qp_iterations = 0;             ///< projected-Newton iterations over all QPs
  double curvature_error = 0.0;      ///< rad/m, of the last linearization at its solution
  double sum_squared_curvature = 0.0;
  double solve_time = 0.0;  ///< s, wall clock of the optimization
};

/// Minimum-curvature line of a closed track (Heilmeier et al. 2019, "Minimum curvature trajectory
/// planning and control for an autonomous race car", Vehicle System Dynamics 58(10)): the lateral
/// shifts α_i of reference points on the centerline that minimise Σ κ_i², each α_i within the
/// lane corridor less half the car and the margin.
///
/// κ_i is the curvature of the shifted points by central differences (x' = (p_{i+1} − p_{i−1})/2,
/// x'' = p_{i+1} − 2p_i + p_{i−1}, κ = x' × x'' / |x'|³), so it depends on three neighbouring
/// shifts only: its Jacobian J is cyclic tridiagonal and the Gauss–Newton Hessian JᵀJ cyclic
/// pentadiagonal. Each iteration linearizes κ at the current line (the first at the centerline,
/// TUM's single QP) and solves the box-constrained QP by projected Newton with a sparse LDLᵀ of
/// that banded matrix — O(N) per factorization where TUM inverts a dense 4N × 4N spline system.
/// Re-linearizing is TUM's iterative variant, without re-interpolating the track: the reference and
/// its bounds stay fixed, only the linearization point moves.
///
/// `initial_offset`, when given, is a start (one α per reference point, e.g. the offsets of an
/// earlier result with other weights) in place of the coarse-grid solution.
MinCurvatureResult OptimizeMinimumCurvature(const Track& track,
                                            const MinCurvatureOptions& options = {},
                                            std::span<const double> initial_offset = {});

/// The objective of any closed polyline: Σ κ_i² with κ_i by the central differences above, for
/// comparing lines on one grid (the optimizer's sum_squared_curvature is this of its points).
double SumSquaredCurvature(std::span<const Vec2> closed_points);

}  // namespace slipstream
