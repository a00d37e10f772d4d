#include "raceline/min_curvature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "raceline/line_evaluation.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

double PolylineLength(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    length += Norm(points[(i + 1) % points.size()] - points[i]);
  }
  return length;
}

TEST(MinCurvatureTest, OnACircleTheLineIsTheOuterMostCircle) {
  // Every closed curve in the annulus turns by 2π; the largest circle spreads that thinnest, so
  // the optimum sits on the outer (right, for a counter-clockwise track) bound everywhere.
  const Track track = fixtures::CircleTrack({.radius = 100.0, .width = 8.0, .points = 360});
  MinCurvatureOptions options;
  options.vehicle_width = 2.0;
  options.safety_margin = 0.5;
  const MinCurvatureResult result = OptimizeMinimumCurvature(track, options);
  ASSERT_EQ(result.status, MinCurvatureStatus::kConverged) << result.message;
  EXPECT_GE(result.iterations, options.min_iterations);
  EXPECT_LT(result.curvature_error, options.curvature_error_tolerance);
  for (std::size_t i = 0; i < result.offset.size(); ++i) {
    EXPECT_NEAR(result.offset[i], -(8.0 - 1.5), 1e-6) << i;
    EXPECT_NEAR(Norm(result.points[i]), 100.0 + 6.5, 1e-3) << i;
  }
}

TEST(MinCurvatureTest, OnAnOvalItBeatsEveryFeasibleCandidateWeTry) {
  // The optimum of a convex-looking but nonlinear problem: it must be at least as good as any
  // feasible line on the same reference points — the centerline, constant offsets to either
  // bound, and a swing from the outside on the straights to the inside in the turns.
  const Track track = fixtures::OvalTrack({.half_straight = 300.0, .radius = 100.0, .width = 8.0});
  const MinCurvatureResult result = OptimizeMinimumCurvature(track);
  ASSERT_EQ(result.status, MinCurvatureStatus::kConverged) << result.message;
  EXPECT_NEAR(result.sum_squared_curvature, SumSquaredCurvature(result.points), 1e-15);
  const double bound = 8.0 - (0.5 * 1.9 + 0.5);
  const auto candidate = [&](auto offset) {
    std::vector<Vec2> points;
    for (const double s : result.s_reference) points.push_back(track.ToMap(s, offset(s)));
    return SumSquaredCurvature(points);
  };
  const double length = track.Length();
  const double optimum = result.sum_squared_curvature;
  EXPECT_LT(optimum, candidate([](double) { return 0.0; }));
  EXPECT_LE(optimum, candidate([&](double) { return -bound; }));
  EXPECT_LE(optimum, candidate([&](double) { return bound; }));
  EXPECT_LE(optimum, candidate([&](double s) {
              return -bound * std::cos(4.0 * std::numbers::pi * s / length);
            }));
  for (std::size_t i = 0; i < result.offset.size(); ++i) {
    EXPECT_GE(result.offset[i], result.lower[i] - 1e-12);
    EXPECT_LE(result.offset[i], result.upper[i] + 1e-12);
  }
  // Its speed profile is faster than the centerline's.
  std::vector<Vec2> centerline;
  for (const double s : result.s_reference) centerline.push_back(track.ToMap(s, 0.0));
  const LineEvaluation line = EvaluateLine(track, result.points, SpeedProfileParams{});
  const LineEvaluation center = EvaluateLine(track, centerline, SpeedProfileParams{});
  ASSERT_EQ(line.status, LineEvaluationStatus::kOk) << line.message;
  EXPECT_LT(line.lap_time, center.lap_time);
}

TEST(MinCurvatureTest, TheSplinedLineKeepsTheMarginBetweenReferencePoints) {
  // A tight circle at a coarse step: chords between reference points on the inner bound would cut
  // inside it, so the refinement must move them until the spline keeps the car's half-width.
  const Track track = fixtures::OvalTrack({.half_straight = 150.0, .radius = 25.0, .width = 6.0});
  MinCurvatureOptions options;
  options.step = 6.0;
  const MinCurvatureResult result = OptimizeMinimumCurvature(track, options);
  ASSERT_EQ(result.status, MinCurvatureStatus::kConverged) << result.message;
  const LineEvaluation line = EvaluateLine(track, result.points, SpeedProfileParams{});
  ASSERT_EQ(line.status, LineEvaluationStatus::kOk) << line.message;
  EXPECT_GT(line.min_edge_distance, 0.5 * options.vehicle_width + options.safety_margin - 0.01);

  options.bound_refinements = 0;
  const MinCurvatureResult raw = OptimizeMinimumCurvature(track, options);
  const LineEvaluation raw_line = EvaluateLine(track, raw.points, SpeedProfileParams{});
  EXPECT_LT(raw_line.min_edge_distance, line.min_edge_distance);
}

TEST(MinCurvatureTest, CoarseStartFindsTheSameOptimum) {
  const Track track = fixtures::OvalTrack({});
  MinCurvatureOptions options;
  options.bound_refinements = 0;
  const MinCurvatureResult warm = OptimizeMinimumCurvature(track, options);
  options.coarsening = 1;
  const MinCurvatureResult cold = OptimizeMinimumCurvature(track, options);
  ASSERT_EQ(warm.status, MinCurvatureStatus::kConverged);
  ASSERT_EQ(cold.status, MinCurvatureStatus::kConverged);
  // Both stop at the same curvature-error tolerance, so they agree to its order, not to rounding.
  EXPECT_NEAR(warm.sum_squared_curvature, cold.sum_squared_curvature,
              1e-4 * cold.sum_squared_curvature);
  EXPECT_LT(warm.qp_iterations, cold.qp_iterations);
}

TEST(MinCurvatureTest, TheLengthWeightShortensTheLine) {
  const Track track = fixtures::OvalTrack({});
  MinCurvatureOptions options;
  const MinCurvatureResult curvature_only = OptimizeMinimumCurvature(track, options);
  options.length_weight = 20.0;
  const MinCurvatureResult blended = OptimizeMinimumCurvature(track, options);
  ASSERT_EQ(blended.status, MinCurvatureStatus::kConverged) << blended.message;
  EXPECT_LT(PolylineLength(blended.points), PolylineLength(curvature_only.points) - 1.0);
  EXPECT_GT(blended.sum_squared_curvature, curvature_only.sum_squared_curvature);
}

TEST(MinCurvatureTest, ATrackNarrowerThanTheCarIsReportedWithItsPlace) {
  const Track track = fixtures::CircleTrack({.radius = 100.0, .width = 1.0});
  const MinCurvatureResult result = OptimizeMinimumCurvature(track);
  EXPECT_EQ(result.status, MinCurvatureStatus::kTrackTooNarrow);
  EXPECT_NE(result.message.find("at s = 0.0 m is 2.00 m wide, narrower than the car"),
            std::string::npos)
      << result.message;
}

TEST(MinCurvatureTest, RejectsBadOptionsByName) {
  MinCurvatureOptions options;
  options.step = 0.0;
  EXPECT_EQ(Validate(options), "step: must be a positive number of metres");
  options = {};
  options.max_iterations = 2;
  EXPECT_EQ(Validate(options), "max_iterations: must be >= min_iterations");
  options = {};
  options.length_weight = -1.0;
  const MinCurvatureResult result = OptimizeMinimumCurvature(fixtures::OvalTrack({}), options);
  EXPECT_EQ(result.status, MinCurvatureStatus::kInvalidOptions);
  EXPECT_EQ(result.message, "length_weight: must be >= 0");
}

}  // namespace
}  // namespace slipstream
