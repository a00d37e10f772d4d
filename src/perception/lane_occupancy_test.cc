#include "perception/lane_occupancy.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

TEST(LaneOccupancy, HysteresisRules) {
  const OccupancyParams p;  // occupied when > 6, empty when <= 2
  LaneOccupancy s;
  s = UpdateOccupancy(s, {7, 6, 0}, p);
  EXPECT_TRUE(s.occupied[0]);   // 7 > 6
  EXPECT_FALSE(s.occupied[1]);  // 6 is in between: keeps "empty"
  s = UpdateOccupancy(s, {3, 3, 3}, p);
  EXPECT_TRUE(s.occupied[0]);  // in between: stays occupied
  EXPECT_FALSE(s.occupied[1]);
  s = UpdateOccupancy(s, {2, 9, 3}, p);
  EXPECT_FALSE(s.occupied[0]);  // 2 <= 2: empty
  EXPECT_TRUE(s.occupied[1]);
  EXPECT_EQ(s.previous_counts[0], 3);
  EXPECT_EQ(s.counts[1], 9);
}

TEST(LaneOccupancy, PaperThresholdsThird) {
  // The paper's θ_e = θ_o / 3 with θ_o = 9: occupied above 9, empty at most 3.
  const OccupancyParams p{9, 3};
  LaneOccupancy s = UpdateOccupancy({}, {10, 0, 0}, p);
  s = UpdateOccupancy(s, {4, 0, 0}, p);
  EXPECT_TRUE(s.occupied[0]);
  s = UpdateOccupancy(s, {3, 0, 0}, p);
  EXPECT_FALSE(s.occupied[0]);
  EXPECT_NE(Validate(OccupancyParams{1, 2}), "");
}

}  // namespace
}  // namespace slipstream
