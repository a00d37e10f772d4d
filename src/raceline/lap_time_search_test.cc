#include "raceline/lap_time_search.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "track/test_tracks.h"

namespace slipstream {
namespace {

TEST(LapTimeSearchTest, ReturnsTheFastestLineItTried) {
  const Track track = fixtures::OvalTrack({.half_straight = 300.0, .radius = 100.0, .width = 8.0});
  LapTimeSearchOptions options;
  options.length_weights = {0.0, 1.0, 4.0};
  options.refinements = 3;
  const LapTimeSearchResult result =
      SearchLapTimeBlend(track, MinCurvatureOptions{}, SpeedProfileParams{}, options);
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(result.weights.size(), result.lap_times.size());
  EXPECT_GE(result.weights.size(), 3u + 3u);
  EXPECT_DOUBLE_EQ(result.evaluation.lap_time,
                   *std::min_element(result.lap_times.begin(), result.lap_times.end()));
  EXPECT_LE(result.evaluation.lap_time, result.lap_times.front());  // ≤ pure minimum curvature
  // The weight reported is the one whose lap time was the best.
  const auto best =
      std::min_element(result.lap_times.begin(), result.lap_times.end()) - result.lap_times.begin();
  EXPECT_DOUBLE_EQ(result.length_weight, result.weights[static_cast<std::size_t>(best)]);
}

// A corridor 2 cm wide on a tight oval, the lines splined through points every 5 m and the bounds
// not tightened between them: the spline of some blends bulges past the limits. Those are skipped;
// the search goes on and returns the fastest line that stays on the track.
MinCurvatureOptions BulgingLines(double step) {
  MinCurvatureOptions o;
  o.step = step;
  o.vehicle_width = 0.02;
  o.safety_margin = 0.0;
  o.bound_refinements = 0;
  return o;
}
const LineEvaluationOptions kNoEdgeTolerance{.edge_tolerance = 0.0};

TEST(LapTimeSearchTest, SkipsBlendsWhoseLineLeavesTheTrack) {
  const Track track = fixtures::OvalTrack({.half_straight = 200.0, .radius = 30.0, .width = 6.0});
  const LapTimeSearchResult result =
      SearchLapTimeBlend(track, BulgingLines(5.0), SpeedProfileParams{}, {}, kNoEdgeTolerance);
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_FALSE(result.skipped.empty());
  ASSERT_FALSE(result.weights.empty());
  for (const SkippedBlend& b : result.skipped) {
    EXPECT_NE(b.message.find("the line leaves the track"), std::string::npos) << b.message;
    EXPECT_EQ(std::count(result.weights.begin(), result.weights.end(), b.length_weight), 0);
  }
  EXPECT_EQ(result.evaluation.status, LineEvaluationStatus::kOk);
  EXPECT_GE(result.evaluation.min_edge_distance, 0.0);
  EXPECT_DOUBLE_EQ(result.evaluation.lap_time,
                   *std::min_element(result.lap_times.begin(), result.lap_times.end()));
}

TEST(LapTimeSearchTest, FailsOnlyWhenEveryBlendFails) {
  const Track track = fixtures::OvalTrack({.half_straight = 200.0, .radius = 30.0, .width = 6.0});
  const LapTimeSearchResult result =
      SearchLapTimeBlend(track, BulgingLines(10.0), SpeedProfileParams{}, {}, kNoEdgeTolerance);
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.skipped.size(), LapTimeSearchOptions{}.length_weights.size());
  EXPECT_EQ(
      result.message.rfind("every length weight failed; weight 0: the line leaves the track", 0),
      0u)
      << result.message;
}

TEST(LapTimeSearchTest, ACorridorNarrowerThanTheCarEndsTheSearch) {
  const Track track = fixtures::OvalTrack({.half_straight = 200.0, .radius = 30.0, .width = 6.0});
  MinCurvatureOptions options;
  options.vehicle_width = 14.0;
  const LapTimeSearchResult result =
      SearchLapTimeBlend(track, options, SpeedProfileParams{}, {}, {});
  EXPECT_FALSE(result.ok);
  EXPECT_TRUE(result.skipped.empty());
  EXPECT_NE(result.message.find("narrower than the car"), std::string::npos) << result.message;
}

TEST(LapTimeSearchTest, RejectsBadWeights) {
  LapTimeSearchOptions options;
  options.length_weights = {0.0, 2.0, 1.0};
  EXPECT_EQ(Validate(options), "length_weights: must be increasing");
  options.length_weights = {};
  const LapTimeSearchResult result = SearchLapTimeBlend(
      fixtures::OvalTrack({}), MinCurvatureOptions{}, SpeedProfileParams{}, options);
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.message, "length_weights: needs at least one weight");
}

}  // namespace
}  // namespace slipstream
