#include "geometry/sampled_frenet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/angles.h"

namespace slipstream {
namespace {

// A 250 m-radius oval like a speedway's turns: two 400 m straights joined by semicircles.
ClosedCurve Oval() {
  std::vector<Vec2> points;
  const double r = 250.0;
  for (double x = 0.0; x < 200.0; x += 4.0) points.push_back({x, -r});
  for (int k = 0; k < 180; ++k) {
    const double a = -kPi / 2 + kPi * k / 180.0;
    points.push_back({200.0 + r * std::cos(a), r * std::sin(a)});
  }
  for (double x = 200.0; x > -200.0; x -= 4.0) points.push_back({x, r});
  for (int k = 0; k < 180; ++k) {
    const double a = kPi / 2 + kPi * k / 180.0;
    points.push_back({-200.0 + r * std::cos(a), r * std::sin(a)});
  }
  for (double x = -200.0; x < 0.0; x += 4.0) points.push_back({x, -r});
  return ClosedCurve::FromPoints(points, {.knot_spacing = 2.0});
}

TEST(SampledFrenet, AgreesWithTheSplineProjectionFromANearbyHint) {
  const FrenetFrame frame(Oval(), {.tube_radius = 15.0});
  const SampledFrenet sampled(frame);
  EXPECT_DOUBLE_EQ(sampled.Length(), frame.Length());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> s_dist(0.0, frame.Length());
  std::uniform_real_distribution<double> d_dist(-10.0, 10.0);
  std::uniform_real_distribution<double> hint_dist(-40.0, 40.0);
  for (int i = 0; i < 5000; ++i) {
    const double s = s_dist(rng), d = d_dist(rng);
    const Vec2 p = frame.ToMap(s, d);
    const std::optional<FrenetPoint> q = sampled.Project(p, s + hint_dist(rng));
    ASSERT_TRUE(q.has_value()) << s << " " << d;
    // Within the bend over half a sample (millimetres at 10 m off the line).
    EXPECT_NEAR(std::remainder(q->s - s, frame.Length()), 0.0, 0.005) << s << " " << d;
    EXPECT_NEAR(q->d, d, 0.005) << s << " " << d;
  }
}

TEST(SampledFrenet, WrapsAroundTheSeamAndGivesUpFarFromTheHint) {
  const FrenetFrame frame(Oval(), {.tube_radius = 15.0});
  const SampledFrenet sampled(frame);
  // Just before the seam, hinted from just after it (and a negative hint).
  const Vec2 p = frame.ToMap(frame.Length() - 3.0, 2.0);
  for (const double hint : {5.0, -1.0}) {
    const std::optional<FrenetPoint> q = sampled.Project(p, hint);
    ASSERT_TRUE(q.has_value());
    EXPECT_NEAR(q->s, frame.Length() - 3.0, 0.005);
    EXPECT_NEAR(q->d, 2.0, 0.005);
  }
  // 300 m along from the hint: beyond the walk's 64 samples.
  EXPECT_FALSE(sampled.Project(frame.ToMap(300.0, 0.0), 0.0).has_value());
  EXPECT_FALSE(sampled.Project(p, NAN).has_value());
}

}  // namespace
}  // namespace slipstream
