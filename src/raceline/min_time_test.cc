#include "raceline/min_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include "raceline/lap_time_search.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

std::vector<double> EvenlySpaced(const Track& track, std::size_t n) {
  std::vector<double> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = track.Length() * static_cast<double>(i) / static_cast<double>(n);
  }
  return s;
}

// The chained gradient (adjoint of the passes, then curvature, segment lengths and the banked
// road's height) against central differences of the grid lap time, on a wavy line round a banked
// circle and round an oval with braking zones.
TEST(MinTimeTest, GridLapTimeGradientMatchesFiniteDifferences) {
  const Track circle = fixtures::CircleTrack({.radius = 150.0, .width = 8.0, .banking = -0.2});
  const Track oval = fixtures::OvalTrack({.half_straight = 300.0, .radius = 60.0, .width = 8.0});
  for (const Track* track : {&circle, &oval}) {
    const ShiftReference ref = MakeShiftReference(*track, EvenlySpaced(*track, 300));
    std::vector<double> alpha(300);
    for (std::size_t i = 0; i < alpha.size(); ++i) {
      alpha[i] = 2.0 * std::sin(6.0 * std::numbers::pi * static_cast<double>(i) / 300.0);
    }
    // The exact profile on the reference points, flying and standing; the smoothed one on the
    // line splined 3 times finer, as the optimizer uses it. (The exact lap time of the finer line
    // has kinks closer together than a finite difference can step over; so has the circle, driven
    // at the friction limit all round, where the longitudinal grip left, √(1 − (a_y/a_max)²), has
    // an unbounded derivative.)
    for (const auto& [start, subdivisions, smoothing] :
         {std::tuple{LapStart::kFlying, 1, 0.0}, std::tuple{LapStart::kStanding, 1, 0.0},
          std::tuple{LapStart::kFlying, 3, 1.0}, std::tuple{LapStart::kStanding, 3, 1.0}}) {
      if (subdivisions > 1 && track == &circle) continue;
      const auto m = static_cast<std::size_t>(subdivisions);
      const double tau = smoothing;
      const GridLapTime g =
          ComputeGridLapTime(*track, ref, alpha, SpeedProfileParams{}, start, true, m, tau);
      ASSERT_TRUE(g.ok) << g.message;
      ASSERT_EQ(g.gradient.size(), alpha.size());
      int nonzero = 0;
      for (std::size_t i = 0; i < alpha.size(); i += 19) {
        const double a0 = alpha[i], h = 1e-6;
        alpha[i] = a0 + h;
        const double up =
            ComputeGridLapTime(*track, ref, alpha, SpeedProfileParams{}, start, false, m, tau)
                .lap_time;
        alpha[i] = a0 - h;
        const double down =
            ComputeGridLapTime(*track, ref, alpha, SpeedProfileParams{}, start, false, m, tau)
                .lap_time;
        alpha[i] = a0;
        const double fd = (up - down) / (2.0 * h);
        EXPECT_NEAR(g.gradient[i], fd, 1e-6 + 1e-3 * std::abs(fd))
            << "point " << i << ", " << track->Length() << " m, subdivisions " << m;
        nonzero += std::abs(fd) > 1e-4;
      }
      EXPECT_GT(nonzero, 5);
    }
  }
}

// On an oval with tight corners and long straights the blend of minimum curvature and shortest
// path is not the fastest line: the optimizer, started from it, finds a faster one under the same
// speed profile and corridor, and says how it got there.
TEST(MinTimeTest, BeatsTheLapTimeBlendOnAnOval) {
  const Track track = fixtures::OvalTrack({.half_straight = 250.0, .radius = 40.0, .width = 6.0});
  const MinCurvatureOptions corridor;
  const SpeedProfileParams params;
  const LapTimeSearchResult blend = SearchLapTimeBlend(track, corridor, params);
  ASSERT_TRUE(blend.ok) << blend.message;
  const MinTimeResult result = OptimizeMinimumTime(track, corridor, blend.line, params);
  ASSERT_TRUE(result.status == MinTimeStatus::kConverged ||
              result.status == MinTimeStatus::kMaxIterations)
      << result.message;
  EXPECT_GT(result.accepted, 0);
  EXPECT_GE(result.iterations, result.accepted);
  EXPECT_LT(result.grid_lap_time, result.initial_grid_lap_time);
  EXPECT_LT(result.max_corridor_excess, 0.02);
  ASSERT_EQ(result.offset.size(), blend.line.offset.size());
  for (std::size_t i = 0; i < result.offset.size(); ++i) {
    ASSERT_GE(result.offset[i], result.lower[i] - 1e-9) << i;
    ASSERT_LE(result.offset[i], result.upper[i] + 1e-9) << i;
  }
  // Splined and evaluated as `laptime` does: on the track and faster than the blend.
  const LineEvaluation line = EvaluateLine(track, result.points, params);
  ASSERT_EQ(line.status, LineEvaluationStatus::kOk) << line.message;
  EXPECT_LT(line.lap_time, blend.evaluation.lap_time - 0.05);
  // Deterministic: the same input gives the same line, bit for bit.
  const MinTimeResult again = OptimizeMinimumTime(track, corridor, blend.line, params);
  EXPECT_EQ(again.offset, result.offset);
}

TEST(MinTimeTest, RejectsBadOptionsAndStartsByName) {
  MinTimeOptions o;
  EXPECT_EQ(Validate(o), "");
  o.max_steps_per_stage = 0;
  EXPECT_EQ(Validate(o), "max_steps_per_stage: must be at least 1");
  o = {};
  o.smoothing = std::nan("");
  EXPECT_EQ(Validate(o), "smoothing: must be a positive fraction of the top speed squared");
  o = {};
  o.corridor_penalty = -1.0;
  EXPECT_EQ(Validate(o), "corridor_penalty: must be >= 0");

  const Track track = fixtures::OvalTrack({});
  MinCurvatureResult start;  // no reference points
  MinTimeResult result = OptimizeMinimumTime(track, {}, start, SpeedProfileParams{});
  EXPECT_EQ(result.status, MinTimeStatus::kInvalidInput);
  EXPECT_NE(result.message.find("at least 8 reference points"), std::string::npos)
      << result.message;
  o = {};
  o.tolerance = 0.0;
  result = OptimizeMinimumTime(track, {}, start, SpeedProfileParams{}, o);
  EXPECT_EQ(result.message, "tolerance: must be a positive number of seconds");
}

}  // namespace
}  // namespace slipstream
