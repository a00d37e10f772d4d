#include "raceline/line_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "track/test_tracks.h"

namespace slipstream {
namespace {

std::vector<Vec2> CirclePoints(double radius, int n, bool clockwise = false) {
  std::vector<Vec2> points;
  for (int k = 0; k < n; ++k) {
    const double a = (clockwise ? -2.0 : 2.0) * std::numbers::pi * k / n;
    points.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return points;
}

SpeedProfileParams Grip(double mu) {
  SpeedProfileParams p;
  p.friction = mu;
  p.downforce_coefficient = 0.0;
  p.drag_coefficient = 0.0;
  p.rolling_resistance = 0.0;
  p.max_speed = 200.0;
  return p;
}

TEST(LineEvaluationTest, CircleLapTimeMatchesTheClosedForm) {
  const Track track = fixtures::CircleTrack({.radius = 100.0, .width = 10.0});
  const LineEvaluation line = EvaluateLine(track, CirclePoints(104.0, 90), Grip(1.0));
  ASSERT_EQ(line.status, LineEvaluationStatus::kOk) << line.message;
  EXPECT_NEAR(line.length, 2.0 * std::numbers::pi * 104.0, 0.01);
  EXPECT_NEAR(line.max_abs_curvature, 1.0 / 104.0, 1e-4);
  const double v = std::sqrt(9.81 * 104.0);
  EXPECT_NEAR(line.lap_time, line.length / v, 0.05);
  EXPECT_NEAR(line.min_edge_distance, 6.0, 0.01);
  for (const double d : line.track_d) EXPECT_NEAR(d, -4.0, 0.01);
}

TEST(LineEvaluationTest, UsesTheTracksBanking) {
  const Track flat = fixtures::CircleTrack({.radius = 100.0, .width = 10.0});
  const Track banked = fixtures::CircleTrack({.radius = 100.0, .width = 10.0, .banking = -0.15});
  const auto points = CirclePoints(100.0, 90);
  const LineEvaluation on_flat = EvaluateLine(flat, points, Grip(1.0));
  const LineEvaluation on_bank = EvaluateLine(banked, points, Grip(1.0));
  ASSERT_EQ(on_bank.status, LineEvaluationStatus::kOk) << on_bank.message;
  EXPECT_LT(on_bank.lap_time, on_flat.lap_time * 0.95);
}

TEST(LineEvaluationTest, ALineOffTheTrackIsReportedWithItsPlace) {
  const Track track = fixtures::CircleTrack({.radius = 100.0, .width = 5.0});
  const LineEvaluation line = EvaluateLine(track, CirclePoints(106.0, 90), Grip(1.0));
  EXPECT_EQ(line.status, LineEvaluationStatus::kLeavesTrack);
  EXPECT_NE(line.message.find("leaves the track 1.00 m beyond the right limit at line s = 0.0 m"),
            std::string::npos)
      << line.message;
}

TEST(LineEvaluationTest, ALineDrivenTheWrongWayIsRejected) {
  const Track track = fixtures::CircleTrack({.radius = 100.0, .width = 5.0});
  const LineEvaluation line =
      EvaluateLine(track, CirclePoints(100.0, 90, /*clockwise=*/true), Grip(1.0));
  EXPECT_EQ(line.status, LineEvaluationStatus::kInvalidLine);
  EXPECT_NE(line.message.find("the same way as the track"), std::string::npos) << line.message;
}

TEST(LineEvaluationTest, NeedsThreeDistinctFinitePoints) {
  const Track track = fixtures::CircleTrack({});
  const std::vector<Vec2> two = {{100, 0}, {0, 100}, {100, 0}};
  EXPECT_NE(EvaluateLine(track, two, Grip(1.0)).message.find("at least 3 distinct points, got 2"),
            std::string::npos);
  std::vector<Vec2> bad = CirclePoints(100.0, 10);
  bad[4].y = std::nan("");
  EXPECT_EQ(EvaluateLine(track, bad, Grip(1.0)).message, "the line has a non-finite coordinate");
}

}  // namespace
}  // namespace slipstream
