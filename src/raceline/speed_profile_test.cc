#include "raceline/speed_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "raceline/friction_only_params.h"

namespace slipstream {
namespace {

std::vector<LinePoint> Circle(double radius, double banking, int n = 360) {
  const double ds = 2.0 * std::numbers::pi * radius / n;
  return std::vector<LinePoint>(static_cast<std::size_t>(n),
                                LinePoint{ds, 1.0 / radius, banking, 0.0});
}

TEST(SpeedProfileTest, FlatCircleRunsAtTheFrictionLimit) {
  const SpeedProfileParams p = FrictionOnly(1.0);
  const SpeedProfile profile = ComputeSpeedProfile(Circle(100.0, 0.0), p);
  ASSERT_EQ(profile.status, SpeedProfileStatus::kOk) << profile.message;
  const double v = std::sqrt(p.friction * p.gravity * 100.0);  // μ g = v² / R
  for (const double speed : profile.speed) EXPECT_NEAR(speed, v, 1e-9);
  EXPECT_NEAR(profile.lap_time, 2.0 * std::numbers::pi * 100.0 / v, 1e-9);
}

// From rest on a straight 1 km "lap" (a line of zero curvature) with a drive force that gives
// a = 2 m/s² below the friction limit: uniform acceleration, t = √(2 L / a), exactly (the step
// time 2 ds / (v_i + v_{i+1}) is exact for uniform acceleration); with a 30 m/s governor, 15 s to
// reach it over 225 m, then 775 m at 30 m/s.
TEST(SpeedProfileTest, AStandingStartIsUniformAccelerationFromRest) {
  SpeedProfileParams p = FrictionOnly(1.0);
  p.max_drive_force = 2.0 * p.mass;
  const std::vector<LinePoint> straight(1000, LinePoint{1.0, 0.0, 0.0, 0.0});
  const SpeedProfile standing = ComputeSpeedProfile(straight, p, LapStart::kStanding);
  ASSERT_EQ(standing.status, SpeedProfileStatus::kOk) << standing.message;
  EXPECT_EQ(standing.speed[0], 0.0);
  EXPECT_NEAR(standing.lap_time, std::sqrt(2.0 * 1000.0 / 2.0), 1e-9);
  EXPECT_NEAR(standing.finish_speed, std::sqrt(2.0 * 2.0 * 1000.0), 1e-9);
  EXPECT_NEAR(standing.speed[500], std::sqrt(2.0 * 2.0 * 500.0), 1e-9);
  p.max_speed = 30.0;
  const SpeedProfile governed = ComputeSpeedProfile(straight, p, LapStart::kStanding);
  EXPECT_NEAR(governed.lap_time, 15.0 + 775.0 / 30.0, 1e-9);
  EXPECT_NEAR(governed.finish_speed, 30.0, 1e-12);
  // The flying lap of the same line: at the governor all the way round.
  const SpeedProfile flying = ComputeSpeedProfile(straight, p);
  EXPECT_NEAR(flying.lap_time, 1000.0 / 30.0, 1e-9);
  EXPECT_EQ(flying.finish_speed, flying.speed[0]);
}

// A standing lap brakes for the corners as a flying one does, but not for the line: on a circle
// it is the flying lap plus the time lost getting up to speed.
TEST(SpeedProfileTest, AStandingLapIsTheFlyingLapPlusTheLaunch) {
  const SpeedProfileParams p = FrictionOnly(1.0);
  const SpeedProfile flying = ComputeSpeedProfile(Circle(100.0, 0.0), p);
  const SpeedProfile standing = ComputeSpeedProfile(Circle(100.0, 0.0), p, LapStart::kStanding);
  ASSERT_EQ(standing.status, SpeedProfileStatus::kOk) << standing.message;
  EXPECT_GT(standing.lap_time, flying.lap_time);
  EXPECT_NEAR(standing.finish_speed, flying.speed[0], 1e-9);  // back at the cornering limit
  EXPECT_NEAR(standing.speed[180], flying.speed[180], 1e-9);  // up to speed by half a lap
}

TEST(SpeedProfileTest, BankedCircleMatchesTheTextbookFormula) {
  // A left turn banked into the turn by θ (TUM sign: banking = −θ): v² = g R (sin θ + μ cos θ) /
  // (cos θ − μ sin θ).
  const double theta = 0.2, mu = 0.6, radius = 150.0;
  const SpeedProfileParams p = FrictionOnly(mu);
  const SpeedProfile profile = ComputeSpeedProfile(Circle(radius, -theta), p);
  ASSERT_EQ(profile.status, SpeedProfileStatus::kOk) << profile.message;
  const double v = std::sqrt(p.gravity * radius * (std::sin(theta) + mu * std::cos(theta)) /
                             (std::cos(theta) - mu * std::sin(theta)));
  EXPECT_NEAR(profile.speed[17], v, 1e-9);
  // Banked the wrong way (the outside low) the limit falls below the flat one.
  const SpeedProfile wrong = ComputeSpeedProfile(Circle(radius, theta), p);
  EXPECT_LT(wrong.speed[0], std::sqrt(mu * p.gravity * radius));
}

TEST(SpeedProfileTest, IgnoringBankingGivesTheFlatLimit) {
  SpeedProfileParams p = FrictionOnly(0.8);
  p.use_banking = false;
  const SpeedProfile profile = ComputeSpeedProfile(Circle(120.0, -0.3), p);
  EXPECT_NEAR(profile.speed[0], std::sqrt(0.8 * p.gravity * 120.0), 1e-9);
}

TEST(SpeedProfileTest, DownforceRaisesTheLimitAsTheClosedFormSays) {
  // μ (m g + q v²) = m v² / R  →  v² = μ g R / (1 − μ q R / m).
  SpeedProfileParams p = FrictionOnly(0.5);
  p.downforce_coefficient = 1.1;
  const double radius = 200.0;
  const SpeedProfile profile = ComputeSpeedProfile(Circle(radius, 0.0), p);
  const double v = std::sqrt(0.5 * p.gravity * radius / (1.0 - 0.5 * 1.1 * radius / p.mass));
  EXPECT_NEAR(profile.speed[3], v, 1e-9);
  EXPECT_NEAR(LateralSpeedLimit(Circle(radius, 0.0)[0], p), v, 1e-9);
}

TEST(SpeedProfileTest, StraightSettlesWherePowerMeetsDragAndRolling) {
  SpeedProfileParams p;  // the AV-21 defaults
  p.max_speed = 200.0;   // no governor: power-limited
  std::vector<LinePoint> straight(4000, LinePoint{5.0, 0.0, 0.0, 0.0});
  const SpeedProfile profile = ComputeSpeedProfile(straight, p);
  ASSERT_EQ(profile.status, SpeedProfileStatus::kOk) << profile.message;
  // P / v = c_d v² + c_rr (m g + q v²), solved by bisection.
  double lo = 1.0, hi = 200.0;
  for (int i = 0; i < 100; ++i) {
    const double v = 0.5 * (lo + hi);
    const double force =
        p.drag_coefficient * v * v +
        p.rolling_resistance * (p.mass * p.gravity + p.downforce_coefficient * v * v);
    (p.max_power / v > force ? lo : hi) = v;
  }
  EXPECT_NEAR(profile.speed[2000], lo, 0.01 * lo);
}

TEST(SpeedProfileTest, GovernorCapsTheSpeed) {
  const SpeedProfileParams p;  // 48 m/s
  std::vector<LinePoint> straight(1000, LinePoint{5.0, 0.0, 0.0, 0.0});
  const SpeedProfile profile = ComputeSpeedProfile(straight, p);
  for (const double v : profile.speed) EXPECT_LE(v, p.max_speed);
  EXPECT_NEAR(profile.speed[500], p.max_speed, 1e-9);
}

TEST(SpeedProfileTest, BrakesAndAcceleratesWithinTheLimitsIntoAndOutOfACorner) {
  // A straight with one tight corner: the car slows for it and speeds up after it, never above
  // the corner's lateral limit there, with the brake limit of the friction circle.
  SpeedProfileParams p = FrictionOnly(1.0);
  p.max_speed = 60.0;
  std::vector<LinePoint> line(600, LinePoint{1.0, 0.0, 0.0, 0.0});
  for (std::size_t i = 300; i < 320; ++i) line[i].curvature = 1.0 / 30.0;
  const SpeedProfile profile = ComputeSpeedProfile(line, p);
  ASSERT_EQ(profile.status, SpeedProfileStatus::kOk) << profile.message;
  const double corner = std::sqrt(p.gravity * 30.0);
  EXPECT_NEAR(profile.speed[310], corner, 1e-9);
  EXPECT_GT(profile.speed[150], corner + 10.0);
  for (std::size_t i = 0; i < line.size(); ++i) {
    EXPECT_LE(profile.speed[i], profile.lateral_limit[i] + 1e-9);
    // On the straights all the friction may go into braking or driving: |a| ≤ μ g.
    EXPECT_LE(std::abs(profile.acceleration[i]), p.friction * p.gravity + 1e-6) << i;
  }
  double lap_time = 0.0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    lap_time += 2.0 * line[i].ds / (profile.speed[i] + profile.speed[(i + 1) % line.size()]);
  }
  EXPECT_NEAR(profile.lap_time, lap_time, 1e-9);
}

TEST(SpeedProfileTest, BrakingDistanceMatchesConstantDeceleration) {
  SpeedProfileParams p = FrictionOnly(1.2);
  p.max_speed = 50.0;
  std::vector<LinePoint> line(2000, LinePoint{0.5, 0.0, 0.0, 0.0});
  for (std::size_t i = 1000; i < 1010; ++i) line[i].curvature = 1.0 / 20.0;
  const SpeedProfile profile = ComputeSpeedProfile(line, p);
  const double v_corner = std::sqrt(1.2 * p.gravity * 20.0);
  // Brake points: v² = v_corner² + 2 μ g (distance before the corner).
  const double distance =
      (p.max_speed * p.max_speed - v_corner * v_corner) / (2.0 * 1.2 * p.gravity);
  // Halfway along the braking zone.
  const int index = 1000 - static_cast<int>(distance / 0.5 / 2.0);
  const double expected =
      std::sqrt(v_corner * v_corner + 2.0 * 1.2 * p.gravity * (1000 - index) * 0.5);
  EXPECT_NEAR(profile.speed[static_cast<std::size_t>(index)], expected, 1e-6);
}

TEST(SpeedProfileTest, ReportsAPointThatNoSpeedCanHold) {
  // A straight banked at 40° with μ = 0.5: the car slides down at any speed.
  const SpeedProfileParams p = FrictionOnly(0.5);
  std::vector<LinePoint> line(10, LinePoint{1.0, 0.0, 0.0, 0.0});
  line[4].banking = 0.7;
  const SpeedProfile profile = ComputeSpeedProfile(line, p);
  EXPECT_EQ(profile.status, SpeedProfileStatus::kInfeasible);
  EXPECT_NE(profile.message.find("point 4"), std::string::npos) << profile.message;
}

// A lap with two corners of different radii joined by straights, a banked one, a crest and a dip:
// every limit is active somewhere (the governor excepted).
std::vector<LinePoint> TwoCornerLap() {
  std::vector<LinePoint> line(400);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const double x = static_cast<double>(i) / static_cast<double>(line.size());
    line[i].ds = 5.0 + 0.5 * std::sin(7.0 * x);
    line[i].curvature = 0.012 * std::exp(-std::pow((x - 0.25) / 0.04, 2)) +
                        0.004 * std::exp(-std::pow((x - 0.7) / 0.08, 2));
    line[i].banking = -0.15 * std::exp(-std::pow((x - 0.7) / 0.1, 2));
    line[i].grade = 0.03 * std::sin(2.0 * std::numbers::pi * 3.0 * x);
  }
  return line;
}

// The adjoint through the passes against central differences of the lap time itself, for every
// input of a sample of points, flying and from rest, exact and smoothed (whose lap time the
// gradient function returns).
TEST(SpeedProfileTest, LapTimeGradientMatchesFiniteDifferences) {
  const SpeedProfileParams p;  // the AV-21: power, drag, downforce, a driven axle
  for (const double smoothing : {0.0, 1.0}) {
    for (const LapStart start : {LapStart::kFlying, LapStart::kStanding}) {
      std::vector<LinePoint> line = TwoCornerLap();
      const LapTimeGradient g = ComputeLapTimeGradient(line, p, start, smoothing);
      ASSERT_EQ(g.profile.status, SpeedProfileStatus::kOk) << g.profile.message;
      const auto lap_time = [&] {
        return ComputeLapTimeGradient(line, p, start, smoothing).profile.lap_time;
      };
      if (smoothing == 0.0) {
        EXPECT_EQ(g.profile.lap_time, ComputeSpeedProfile(line, p, start).lap_time);
      } else {  // the soft min lies below the min: lower speeds, a slower surrogate
        EXPECT_GT(g.profile.lap_time, ComputeSpeedProfile(line, p, start).lap_time);
      }
      const auto central = [&](double& x, double h) {
        const double x0 = x;
        x = x0 + h;
        const double up = lap_time();
        x = x0 - h;
        const double down = lap_time();
        x = x0;
        return (up - down) / (2.0 * h);
      };
      int nonzero = 0;
      for (std::size_t i = 0; i < line.size(); i += 13) {
        const double d_ds = central(line[i].ds, 1e-6);
        const double d_curvature = central(line[i].curvature, 1e-8);
        const double d_grade = central(line[i].grade, 1e-7);
        EXPECT_NEAR(g.d_ds[i], d_ds, 1e-5 + 1e-4 * std::abs(d_ds)) << "ds, point " << i;
        EXPECT_NEAR(g.d_curvature[i], d_curvature, 1e-3 + 1e-3 * std::abs(d_curvature))
            << "curvature, point " << i;
        EXPECT_NEAR(g.d_grade[i], d_grade, 1e-5 + 1e-4 * std::abs(d_grade)) << "grade, point " << i;
        nonzero += std::abs(d_curvature) > 1e-2;
      }
      EXPECT_GT(nonzero, 5);  // the corners' points do move the lap time
    }
  }
}

TEST(SpeedProfileTest, RejectsBadPointsAndParametersByName) {
  std::vector<LinePoint> line(10, LinePoint{1.0, 0.0, 0.0, 0.0});
  line[3].ds = 0.0;
  SpeedProfile profile = ComputeSpeedProfile(line, SpeedProfileParams{});
  EXPECT_EQ(profile.status, SpeedProfileStatus::kInvalidInput);
  EXPECT_NE(profile.message.find("point 3"), std::string::npos) << profile.message;

  line[3].ds = 1.0;
  line[5].curvature = std::nan("");
  EXPECT_NE(ComputeSpeedProfile(line, SpeedProfileParams{}).message.find("point 5"),
            std::string::npos);

  SpeedProfileParams p;
  p.friction_exponent = 0.5;
  EXPECT_EQ(Validate(p), "friction_exponent: must be at least 1");
  p = {};
  p.drive_weight_share = 1.5;
  EXPECT_EQ(Validate(p), "drive_weight_share: must be in [0, 1]");
  EXPECT_EQ(Validate(SpeedProfileParams{}), "");
}

}  // namespace
}  // namespace slipstream
