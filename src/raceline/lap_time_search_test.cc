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
