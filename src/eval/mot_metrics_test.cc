#include "eval/mot_metrics.h"

#include <gtest/gtest.h>

#include <vector>

namespace slipstream {
namespace {

TEST(MotAccumulatorTest, CountsMissesFalsePositivesSwitchesAndFragmentations) {
  MotAccumulator mot(2.0);
  // Frame 1: truth 1 matched by hypothesis 10 (0.5 m off); a false positive far away.
  mot.Update(std::vector<MotObject>{{1, {0.0, 0.0}}},
             std::vector<MotObject>{{10, {0.5, 0.0}}, {11, {50.0, 0.0}}});
  // Frame 2: truth 1 unmatched (a miss): the only hypothesis is 3 m away, beyond the gate.
  mot.Update(std::vector<MotObject>{{1, {4.0, 0.0}}}, std::vector<MotObject>{{10, {7.0, 0.0}}});
  // Frame 3: matched again, by another hypothesis: a switch and a fragmentation.
  mot.Update(std::vector<MotObject>{{1, {8.0, 0.0}}}, std::vector<MotObject>{{12, {8.0, 1.0}}});
  const MotSummary& s = mot.summary();
  EXPECT_EQ(s.truths, 3);
  EXPECT_EQ(s.matches, 2);
  EXPECT_EQ(s.misses, 1);
  EXPECT_EQ(s.false_positives, 2);  // 11 in frame 1, 10 in frame 2
  EXPECT_EQ(s.switches, 1);
  EXPECT_EQ(s.fragmentations, 1);
  EXPECT_DOUBLE_EQ(s.Mota(), 1.0 - (1.0 + 2.0 + 1.0) / 3.0);
  EXPECT_DOUBLE_EQ(s.Motp(), 0.75);
  EXPECT_DOUBLE_EQ(s.PositionRmse(), std::sqrt((0.25 + 1.0) / 2.0));
}

// The last frame's pair is kept while it holds, even where swapping would be cheaper (CLEAR MOT
// step 1): no switch for two cars passing close.
TEST(MotAccumulatorTest, AHeldPairIsKeptOverACheaperSwap) {
  MotAccumulator mot(2.0);
  mot.Update(std::vector<MotObject>{{1, {0.0, 0.0}}, {2, {0.0, 3.0}}},
             std::vector<MotObject>{{10, {0.0, 0.0}}, {20, {0.0, 3.0}}});
  // Now hypothesis 20 is nearer truth 1 than 10 is, but 10 is still within the gate.
  const auto pairs = mot.Update(std::vector<MotObject>{{1, {0.0, 1.4}}, {2, {0.0, 1.6}}},
                                std::vector<MotObject>{{10, {0.0, 0.2}}, {20, {0.0, 1.5}}});
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(mot.summary().switches, 0);
  for (const auto& [g, h] : pairs) EXPECT_EQ(g, h) << "truth 1 stays with 10, 2 with 20";
}

}  // namespace
}  // namespace slipstream
