#pragma once

#include <span>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "optim/box_qp.h"
#include "raceline/line_evaluation.h"
#include "raceline/min_curvature.h"
#include "raceline/shifted_line.h"
#include "raceline/speed_profile.h"
#include "track/track.h"

namespace slipstream {

struct MinTimeOptions {
  /// Trust-region steps over all stages, accepted or not (each one box QP).
  int max_iterations = 200;
  /// Steps of one smoothing stage at most. The lap time keeps falling past this on road courses
  /// (Monza: 177.733 s at 40 per stage, 177.500 s at 80, from the blend's 178.900 s): the budget
  /// trades solve time for the last tenths.
  int max_steps_per_stage = 40;
  /// A stage ends once the step's model predicts less than this gain, s.
  double tolerance = 1e-4;
  /// Weight of the path-length metric in the step's metric against the curvature metric (scaled
  /// to a unit mean diagonal): it moves the shifts that do not bend the line, which the curvature
  /// metric leaves free. 0.01 was the best of 0.0001–0.2 on Monza and Budapest.
  double length_metric = 0.01;
  /// Ridge of the step metric, relative to its unit mean diagonal: keeps each QP strictly convex.
  double ridge = 1e-4;
  /// The corridor is a bound at the reference points; between them the splined line is held in
  /// it by this quadratic penalty on its excursions, s/m² (100: 1 cm out costs 10 ms).
  double corridor_penalty = 100.0;
  /// Spacing of the line the lap time is computed on, m: the reference grid's step divided into
  /// round(step / this) spline intervals (1 m: EvaluateLine's default).
  double evaluation_spacing = 1.0;
  /// The surrogate's first smoothing (ComputeLapTimeGradient's τ over one reference step), as a
  /// fraction of the top speed squared (0.01: 23 m²/s² for 48 m/s, about 0.24 m/s at that speed),
  /// and how many stages of continuation, each with a quarter of the last one's; after each, the
  /// exact lap time (plus the corridor penalty) decides whether its line is the best so far.
  double smoothing = 0.01;
  int smoothing_stages = 4;
  /// Flying lap or from rest at the first reference point.
  LapStart start = LapStart::kFlying;
  BoxQpOptions qp;
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const MinTimeOptions& options);

enum class MinTimeStatus { kConverged, kMaxIterations, kInvalidInput, kSolverFailed };

struct MinTimeResult {
  MinTimeStatus status = MinTimeStatus::kInvalidInput;
  std::string message;
  std::vector<double> s_reference;   ///< m, as the start's
  std::vector<double> offset;        ///< α, m
  std::vector<double> lower, upper;  ///< the bounds at the reference points (the start's)
  std::vector<Vec2> points;          ///< the line, map frame
  int iterations = 0;                ///< trust-region steps (QPs solved)
  int accepted = 0;                  ///< steps that lowered the lap time
  int qp_iterations = 0;             ///< active-set iterations over all QPs
  /// Lap time of the speed profile on the reference grid itself (one point per reference
  /// point): the objective, s. EvaluateLine's lap time (splined at 1 m) differs by the
  /// discretization.
  double initial_grid_lap_time = 0.0;
  double grid_lap_time = 0.0;
  /// m, how far the splined line strays past the corridor between reference points (the penalty
  /// keeps it to millimetres).
  double max_corridor_excess = 0.0;
  double solve_time = 0.0;  ///< s, wall clock
};

/// The objective of OptimizeMinimumTime: the lap time of the speed profile on the line through the
/// shifted points, splined (a periodic cubic spline of the shifts on the uniform reference grid)
/// `subdivisions` times finer — one profile point per fine point: curvature by central
/// differences, segment lengths, the road's banking under the reference and its height under the
/// shifted point — and its gradient by the reference grid's shifts when asked for. The reference
/// points must be evenly spaced from s[0] round the track, as MinCurvatureResult's are.
/// `smoothing` > 0: the smooth surrogate of ComputeLapTimeGradient (m²/s² per metre).
struct GridLapTime {
  bool ok = false;
  std::string message;  ///< the speed profile's, when not ok
  double lap_time = 0.0;
  std::vector<double> gradient;  ///< ∂T/∂α_i, s/m
};
GridLapTime ComputeGridLapTime(const Track& track, const ShiftReference& reference,
                               std::span<const double> offset, const SpeedProfileParams& params,
                               LapStart start, bool with_gradient, std::size_t subdivisions = 1,
                               double smoothing = 0.0);

/// Minimum-time line of a closed track: the lateral shifts α of the reference points (within the
/// corridor of `start`, a minimum-curvature or lap-time-blend result on the same grid, and from
/// its shifts) that minimize the lap time of the speed profile itself — the point-mass g-g-v
/// model with banking, grade, power and brakes that `laptime` uses (ComputeSpeedProfile) — rather
/// than a proxy for it.
///
/// Reduced-space formulation: for a fixed path the profile's forward and backward passes are the
/// fastest speeds, so the only variables are the n shifts under box bounds, where Christ et al.
/// 2019 ("Time-optimal trajectory planning for a race car considering variable tyre-road friction
/// coefficients", Vehicle System Dynamics 59(4)) pose path and speeds as one NLP. The lap time is
/// computed on the line splined to ~1 m (ComputeGridLapTime) and its gradient by the adjoint of the
/// passes (ComputeLapTimeGradient) chained through curvature, segment lengths, grade and the
/// spline. That lap time is piecewise smooth with kinks micrometres apart, so the descent runs on
/// the smoothed surrogate, its smoothing shrunk in stages (continuation).
///
/// Each step solves a box QP  min gᵀΔ + ½ ρ Δᵀ M Δ,  M = Jᵀ W J + w L + εI: J = dκ/dα, W the lap
/// time's sensitivity to each point's curvature over that curvature (a Gauss–Newton-like curvature
/// cost, heavy in the corners driven at the limit — with W = I the steps on the IMS oval stalled at
/// 0.1 mm), L the path-length Hessian. ρ is a trust region (Levenberg–Marquardt): a step is taken
/// when the surrogate falls by more than a tenth of the predicted gain, ρ halves above three
/// quarters, doubles below a quarter and quadruples on a rejection. The result is a local optimum
/// near the start; the caller keeps it only if `EvaluateLine` finds it on the track and faster.
MinTimeResult OptimizeMinimumTime(const Track& track, const MinCurvatureOptions& corridor,
                                  const MinCurvatureResult& start, const SpeedProfileParams& params,
                                  const MinTimeOptions& options = {});

/// OptimizeMinimumTime from a lap-time blend, then the check every caller makes: its line is kept
/// only when EvaluateLine finds it on the track and no slower than the blend's evaluation.
struct MinTimeChoice {
  MinTimeResult optimized;
  LineEvaluation evaluation;  ///< of the optimized line (status says whether it left the track)
  bool kept = false;
  /// "min-time", or "blend (...)" with the reason the optimized line was not kept.
  std::string kept_reason;
};
MinTimeChoice OptimizeMinimumTimeFromBlend(const Track& track, const MinCurvatureOptions& corridor,
                                           const MinCurvatureResult& blend,
                                           const LineEvaluation& blend_evaluation,
                                           const SpeedProfileParams& params,
                                           const MinTimeOptions& options = {},
                                           const LineEvaluationOptions& evaluation = {});

}  // namespace slipstream
