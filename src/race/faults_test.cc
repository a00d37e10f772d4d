#include "race/faults.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slipstream {
namespace {

msgs::PointCloud Cloud(int n) {
  msgs::PointCloud c;
  for (int i = 0; i < n; ++i) c.points.push_back({static_cast<float>(i), 0.0f, 0.0f});
  return c;
}

msgs::Odometry At(double stamp) {
  msgs::Odometry o;
  o.stamp = stamp;
  o.x = 100.0;
  o.y = -50.0;
  return o;
}

TEST(FaultInjectorTest, NothingConfiguredChangesNothing) {
  FaultInjector f(FaultConfig{}, 7);
  msgs::PointCloud cloud = Cloud(100);
  f.DropPoints(cloud);
  EXPECT_EQ(cloud.points.size(), 100u);
  EXPECT_FALSE(f.LoseScan());
  EXPECT_EQ(f.ScanDelay(), 0.0);
  for (double t = 0.0; t < 100.0; t += 0.02) {
    const std::optional<msgs::Odometry> o = f.Odometry(At(t));
    ASSERT_TRUE(o);
    EXPECT_EQ(o->x, 100.0);
  }
  msgs::ControlCommand c{0.0, 0.1, 1.0};
  f.CorruptControllerOutput(c);
  EXPECT_EQ(c.steering_angle, 0.1);
  EXPECT_FALSE(AnyFault(FaultConfig{}));
}

TEST(FaultInjectorTest, DropoutRemovesThatFractionAndKeepsOrder) {
  FaultConfig config;
  config.lidar_dropout = 0.3;
  FaultInjector f(config, 1);
  msgs::PointCloud cloud = Cloud(100000);
  f.DropPoints(cloud);
  const double lost = 1.0 - static_cast<double>(cloud.points.size()) / 100000.0;
  EXPECT_NEAR(lost, 0.3, 0.01);  // 7 standard deviations of a binomial's share
  EXPECT_EQ(f.counts().points_dropped, 100000 - static_cast<std::int64_t>(cloud.points.size()));
  for (std::size_t i = 1; i < cloud.points.size(); ++i) {
    ASSERT_LT(cloud.points[i - 1].x, cloud.points[i].x);
  }
}

TEST(FaultInjectorTest, ScanLossAndSpikesAtTheirRates) {
  FaultConfig config;
  config.scan_loss = 0.2;
  config.latency_spike = 0.15;
  config.latency_spike_probability = 0.1;
  FaultInjector f(config, 3);
  int lost = 0, delayed = 0;
  for (int i = 0; i < 20000; ++i) {
    lost += f.LoseScan() ? 1 : 0;
    const double d = f.ScanDelay();
    EXPECT_TRUE(d == 0.0 || d == 0.15);
    delayed += d > 0.0 ? 1 : 0;
  }
  EXPECT_NEAR(lost / 20000.0, 0.2, 0.015);
  EXPECT_NEAR(delayed / 20000.0, 0.1, 0.012);
  EXPECT_EQ(f.counts().scans_lost, lost);
  EXPECT_EQ(f.counts().scans_delayed, delayed);
}

TEST(FaultInjectorTest, OdometryLossIsOneWindowOfTheLengthAsked) {
  FaultConfig config;
  config.odometry_loss = 1.5;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    FaultInjector f(config, seed);
    ASSERT_GE(f.odometry_loss_start(), 20.0);
    ASSERT_LE(f.odometry_loss_start(), 60.0);
    int missing = 0;
    double first = -1.0, last = -1.0;
    for (int k = 0; k < 5000; ++k) {  // 100 s at 50 Hz
      const double t = 0.02 * k;
      if (!f.Odometry(At(t))) {
        ++missing;
        if (first < 0.0) first = t;
        last = t;
      }
    }
    EXPECT_NEAR(missing, 75, 1) << "seed " << seed;
    EXPECT_NEAR(last - first, 1.5, 0.021 + 1e-9);
    EXPECT_EQ(f.counts().odometry_lost, missing);
  }
}

TEST(FaultInjectorTest, JumpsHaveTheSizeAndDurationAsked) {
  FaultConfig config;
  config.odometry_jump = 4.0;
  config.odometry_jump_interval = 5.0;
  config.odometry_jump_duration = 0.3;
  FaultInjector f(config, 11);
  int jumped = 0;
  for (int k = 0; k < 50000; ++k) {  // 1000 s
    const std::optional<msgs::Odometry> o = f.Odometry(At(0.02 * k));
    ASSERT_TRUE(o);
    const double offset = std::hypot(o->x - 100.0, o->y + 50.0);
    if (offset > 0.0) {
      ASSERT_NEAR(offset, 4.0, 1e-9);
      ++jumped;
    }
  }
  // About 1000 / 5.3 jumps of 15 messages each.
  EXPECT_NEAR(f.counts().odometry_jumps, 1000.0 / 5.3, 40.0);
  // 15 messages in 0.3 s at 50 Hz; a 16th when the end's rounding falls after the message.
  EXPECT_GE(jumped, 15 * f.counts().odometry_jumps);
  EXPECT_LE(jumped, 16 * f.counts().odometry_jumps);
}

TEST(FaultInjectorTest, NoiseHasTheSigmaAsked) {
  FaultConfig config;
  config.odometry_noise = 0.5;
  FaultInjector f(config, 5);
  double sum = 0.0, squares = 0.0;
  const int n = 40000;
  for (int k = 0; k < n; ++k) {
    const double dx = f.Odometry(At(0.02 * k))->x - 100.0;
    sum += dx;
    squares += dx * dx;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(squares / n), 0.5, 0.01);
}

TEST(FaultInjectorTest, ControllerNanAtItsRate) {
  FaultConfig config;
  config.controller_nan = 0.05;
  FaultInjector f(config, 9);
  int nans = 0;
  for (int k = 0; k < 20000; ++k) {
    msgs::ControlCommand c{0.0, 0.1, 1.0};
    f.CorruptControllerOutput(c);
    if (std::isnan(c.steering_angle)) {
      EXPECT_TRUE(std::isnan(c.acceleration));
      ++nans;
    }
  }
  EXPECT_NEAR(nans / 20000.0, 0.05, 0.006);
  EXPECT_EQ(f.counts().controller_nans, nans);
}

TEST(FaultInjectorTest, SeededRepeatableAndEachFaultItsOwnStream) {
  FaultConfig dropout;
  dropout.lidar_dropout = 0.5;
  FaultConfig both = dropout;
  both.scan_loss = 0.5;
  FaultInjector a(dropout, 42), b(both, 42), c(dropout, 43);
  msgs::PointCloud ca = Cloud(1000), cb = Cloud(1000), cc = Cloud(1000);
  b.LoseScan();  // draws from the scan loss stream only
  a.DropPoints(ca);
  b.DropPoints(cb);
  c.DropPoints(cc);
  ASSERT_EQ(ca.points.size(), cb.points.size());
  for (std::size_t i = 0; i < ca.points.size(); ++i) EXPECT_EQ(ca.points[i].x, cb.points[i].x);
  EXPECT_NE(ca.points.size(), cc.points.size());  // another scenario seed, other draws
}

TEST(FaultConfigTest, ValidateNamesTheField) {
  EXPECT_EQ(Validate(FaultConfig{}), "");
  FaultConfig c;
  c.scan_loss = 1.5;
  EXPECT_EQ(Validate(c).rfind("scan_loss:", 0), 0u);
  c = {};
  c.lidar_dropout = std::nan("");
  EXPECT_EQ(Validate(c).rfind("lidar_dropout:", 0), 0u);
  c = {};
  c.odometry_loss_latest = 10.0;  // before the earliest, 20
  EXPECT_EQ(Validate(c).rfind("odometry_loss_latest:", 0), 0u);
  c = {};
  c.qp_iteration_cap = -1;
  EXPECT_EQ(Validate(c).rfind("qp_iteration_cap:", 0), 0u);
}

}  // namespace
}  // namespace slipstream
