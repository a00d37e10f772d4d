#include "perception/lane_classifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/angles.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

// A straight-sided oval, lanes at +4, 0, -4 m toward the inside (left).
struct Fixture {
  Track track = fixtures::OvalTrack({.half_straight = 300.0, .radius = 100.0, .width = 8.0});
  LaneLayout layout = MakeLaneLayout(track, ThreeLaneOffsets{4.0, 0.0, -4.0});
  // The ego on the lower straight at x = -200 heading +x, on the centerline.
  Pose2 ego{-200.0, -100.0, 0.0};
};

TEST(LaneClassifier, PointsInEachLane) {
  Fixture f;
  for (const LaneMethod method : {LaneMethod::kPaper, LaneMethod::kFrenet}) {
    LaneClassifier classifier(f.track, f.layout, {.method = method});
    // Base frame: y > 0 is left = inside. Two points in the inner lane, one center, three outer.
    const std::vector<Vec3> points = {{20, 4.0, 0.5},  {30, 4.2, 0.5},  {15, 0.1, 0.5},
                                      {25, -4.0, 0.5}, {26, -3.9, 0.5}, {27, -4.1, 0.5}};
    std::vector<std::uint8_t> mask;
    const auto counts = classifier.Classify(points, f.ego, mask);
    EXPECT_EQ(counts[static_cast<int>(LaneId::kInner)], 2) << static_cast<int>(method);
    EXPECT_EQ(counts[static_cast<int>(LaneId::kCenter)], 1);
    EXPECT_EQ(counts[static_cast<int>(LaneId::kOuter)], 3);
    EXPECT_EQ(mask[2], 1u << static_cast<int>(LaneId::kCenter));
  }
}

TEST(LaneClassifier, BorderPointCountsTwiceForThePaperOnceForFrenet) {
  Fixture f;
  // Halfway between the center (0) and inner (+4) lanes is 2 m: within 1.4 m of neither. At 1.3 m
  // from the center lane and 2.7 m from the inner: the paper counts it for the center only; and a
  // layout with lanes 2.6 m apart puts a point at 1.3 m within 1.4 m of both.
  f.layout = MakeLaneLayout(f.track, ThreeLaneOffsets{2.6, 0.0, -2.6});
  const std::vector<Vec3> points = {{20, 1.3, 0.5}};
  std::vector<std::uint8_t> mask;
  LaneClassifier paper(f.track, f.layout, {.method = LaneMethod::kPaper});
  const auto p = paper.Classify(points, f.ego, mask);
  EXPECT_EQ(p[static_cast<int>(LaneId::kInner)] + p[static_cast<int>(LaneId::kCenter)], 2);
  LaneClassifier frenet(f.track, f.layout, {.method = LaneMethod::kFrenet});
  const auto q = frenet.Classify(points, f.ego, mask);
  EXPECT_EQ(q[0] + q[1] + q[2], 1);
}

TEST(LaneClassifier, WindowLimitsAlongTheTrack) {
  Fixture f;
  const std::vector<Vec3> points = {{-8.0, 0.0, 0.5}, {70.0, 0.0, 0.5}, {3.0, 0.0, 0.5}};
  for (const LaneMethod method : {LaneMethod::kPaper, LaneMethod::kFrenet}) {
    LaneClassifier classifier(f.track, f.layout, {.method = method});
    std::vector<std::uint8_t> mask;
    const auto counts = classifier.Classify(points, f.ego, mask);
    // 5 samples (5 m) behind to 60 ahead: only the point 3 m ahead counts.
    EXPECT_EQ(counts[static_cast<int>(LaneId::kCenter)], 1) << static_cast<int>(method);
  }
}

TEST(LaneClassifier, NearestLaneOfTheEgo) {
  Fixture f;
  LaneClassifier classifier(f.track, f.layout, {});
  EXPECT_EQ(classifier.NearestLane({-200.0, -96.5, 0.0}), LaneId::kInner);
  EXPECT_EQ(classifier.NearestLane({-200.0, -100.5, 0.0}), LaneId::kCenter);
  EXPECT_EQ(classifier.NearestLane({-200.0, -103.0, 0.0}), LaneId::kOuter);
}

}  // namespace
}  // namespace slipstream
