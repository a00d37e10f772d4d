#include "geometry/smoothing_spline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/angles.h"

namespace slipstream {
namespace {

TEST(SmoothingSpline, ZeroAlphaInterpolates) {
  const std::vector<double> knots = {0, 1, 2, 3, 4}, values = {1, 3, 2, 5, 4};
  EXPECT_EQ(SmoothPeriodic(knots, values, 5.0, 0.0), values);
}

TEST(SmoothingSpline, LargeAlphaTendsToTheMean) {
  // The penalty's null space on periodic splines is the constants.
  const std::vector<double> knots = {0, 1, 2, 3, 4}, values = {1, 3, 2, 5, 4};
  for (double g : SmoothPeriodic(knots, values, 5.0, 1e9)) EXPECT_NEAR(g, 3.0, 1e-4);
}

TEST(SmoothingSpline, PreservesTheMeanAndReducesNoise) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  const std::size_t n = 200;
  std::vector<double> knots(n), clean(n), noisy(n);
  for (std::size_t k = 0; k < n; ++k) {
    knots[k] = static_cast<double>(k);
    clean[k] = std::sin(kTwoPi * knots[k] / 200.0);
    noisy[k] = clean[k] + noise(rng);
  }
  const auto smooth = SmoothPeriodic(knots, noisy, 200.0, 50.0);
  double err_noisy = 0, err_smooth = 0, mean_noisy = 0, mean_smooth = 0;
  for (std::size_t k = 0; k < n; ++k) {
    err_noisy += std::pow(noisy[k] - clean[k], 2);
    err_smooth += std::pow(smooth[k] - clean[k], 2);
    mean_noisy += noisy[k];
    mean_smooth += smooth[k];
  }
  EXPECT_LT(err_smooth, 0.25 * err_noisy);
  EXPECT_NEAR(mean_smooth, mean_noisy, 1e-8);
}

TEST(SmoothingSpline, ClosedPolylineStaysWithinTolerance) {
  std::vector<Vec2> square;  // a square with rounded-off corners wanted
  for (int i = 0; i < 40; ++i) square.push_back({static_cast<double>(i), 0.0});
  for (int i = 0; i < 40; ++i) square.push_back({40.0, static_cast<double>(i)});
  for (int i = 0; i < 40; ++i) square.push_back({40.0 - i, 40.0});
  for (int i = 0; i < 40; ++i) square.push_back({0.0, 40.0 - i});
  const auto smooth = SmoothClosedPolyline(square, 0.2);
  double max_dev = 0.0;
  for (std::size_t k = 0; k < square.size(); ++k)
    max_dev = std::max(max_dev, Distance(smooth[k], square[k]));
  EXPECT_LE(max_dev, 0.2);
  EXPECT_GT(max_dev, 0.1);  // it did smooth, up to the tolerance
}

// A point given twice in a row, or the loop closed by repeating the first point, smooths like the
// points without the repeats (the repeat gets its original's position), and stays finite.
TEST(SmoothingSpline, RepeatedPointsSmoothLikeTheDistinctOnes) {
  std::vector<Vec2> circle;
  for (int i = 0; i < 60; ++i) {
    const double a = 0.1047197551196598 * i;
    circle.push_back({50.0 * std::cos(a) + 0.3 * std::sin(7.0 * i), 50.0 * std::sin(a)});
  }
  const auto clean = SmoothClosedPolyline(circle, 0.2);
  std::vector<Vec2> repeated = circle;
  repeated.insert(repeated.begin() + 10, circle[10]);
  repeated.push_back(circle.front());
  const auto smooth = SmoothClosedPolyline(repeated, 0.2);
  ASSERT_EQ(smooth.size(), repeated.size());
  for (std::size_t k = 0; k < smooth.size(); ++k) {
    ASSERT_TRUE(IsFinite(smooth[k])) << k;
  }
  EXPECT_NEAR(Distance(smooth[0], clean[0]), 0.0, 1e-9);
  EXPECT_NEAR(Distance(smooth[10], clean[10]), 0.0, 1e-9);
  EXPECT_NEAR(Distance(smooth[11], clean[10]), 0.0, 1e-9);  // the repeat
  EXPECT_NEAR(Distance(smooth[30], clean[29]), 0.0, 1e-9);
  EXPECT_NEAR(Distance(smooth.back(), clean[0]), 0.0, 1e-9);  // the closing repeat
}

}  // namespace
}  // namespace slipstream
