#include "raceline/ggv_envelope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "raceline/friction_only_params.h"
#include "raceline/speed_profile.h"

namespace slipstream {
namespace {

// A friction-only point mass of μ (no aero, no drag, endless power and brakes) written as an
// envelope: a_y,max = μ g at every speed; at ratio r of it, ±μ g √(1 − r²) (the circle).
GgvEnvelope FrictionCircle(double mu, int ratios) {
  GgvEnvelope e;
  e.speeds = {0.0, 100.0};
  e.banks = {0.0};
  for (int k = 0; k <= ratios; ++k) e.lateral_ratios.push_back(static_cast<double>(k) / ratios);
  e.lateral_ratios.back() = 1.0;
  for (double v : e.speeds) {
    (void)v;
    e.lateral_max.push_back(mu * 9.81);
    for (double r : e.lateral_ratios) {
      const double a = mu * 9.81 * std::sqrt(std::max(0.0, 1.0 - r * r));
      e.accel_max.push_back(a);
      e.accel_min.push_back(-a);
    }
  }
  return e;
}

TEST(GgvEnvelopeTest, InterpolatesAndClampsToTheGrid) {
  GgvEnvelope e;
  e.speeds = {0.0, 10.0};
  e.banks = {0.0, 0.2};
  e.lateral_ratios = {0.0, 1.0};
  e.lateral_max = {4.0, 6.0, 8.0, 10.0};  // [speed][bank]
  // [speed][bank][ratio]
  e.accel_max = {3.0, 0.0, 3.0, 0.0, 5.0, 1.0, 5.0, 1.0};
  e.accel_min = {-6.0, -2.0, -6.0, -2.0, -8.0, -4.0, -8.0, -4.0};
  ASSERT_EQ(Validate(e), "");
  EXPECT_DOUBLE_EQ(e.LateralMax(5.0, 0.1), 7.0);
  EXPECT_DOUBLE_EQ(e.LateralMax(-1.0, 0.0), 4.0);   // below the grid: its first speed
  EXPECT_DOUBLE_EQ(e.LateralMax(20.0, 0.5), 10.0);  // above: its last
  const GgvEnvelope::Range r = e.Longitudinal(5.0, 0.0, 0.5);
  EXPECT_DOUBLE_EQ(r.max, 0.5 * (1.5 + 3.0));
  EXPECT_DOUBLE_EQ(r.min, 0.5 * (-4.0 - 6.0));
  EXPECT_DOUBLE_EQ(e.Longitudinal(10.0, 0.2, 7.0).max, 1.0);  // ratio clamped to 1
}

TEST(GgvEnvelopeTest, ValidateNamesTheField) {
  GgvEnvelope e = FrictionCircle(1.0, 4);
  ASSERT_EQ(Validate(e), "");
  e.lateral_ratios.back() = 0.9;
  EXPECT_EQ(Validate(e), "lateral_ratios: must ascend from 0 to 1");
  e = FrictionCircle(1.0, 4);
  e.lateral_max[1] = std::nan("");
  EXPECT_EQ(Validate(e), "lateral_max: must be finite and >= 0");
  e = FrictionCircle(1.0, 4);
  e.accel_min[0] = 99.0;
  EXPECT_EQ(Validate(e), "accel_min: must be <= accel_max");
  e = FrictionCircle(1.0, 4);
  e.accel_max.pop_back();
  EXPECT_EQ(Validate(e), "accel_max, accel_min: must have 10 values (speeds x banks x ratios)");
}

SpeedProfileParams PointMass(double mu) {
  SpeedProfileParams p = FrictionOnly(mu);
  p.max_speed = 90.0;
  p.use_banking = false;
  return p;
}

// A stadium: two straights and two half circles, 1 m apart.
std::vector<LinePoint> Stadium(double radius, double straight) {
  std::vector<LinePoint> line;
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i < static_cast<int>(straight); ++i) line.push_back({1.0, 0.0, 0.0, 0.0});
    const int arc = static_cast<int>(std::numbers::pi * radius);
    for (int i = 0; i < arc; ++i) line.push_back({1.0, 1.0 / radius, 0.0, 0.0});
  }
  return line;
}

TEST(GgvEnvelopeTest, ProfileOnTheFrictionCircleIsThePointMassProfile) {
  const SpeedProfileParams point_mass = PointMass(1.0);
  SpeedProfileParams envelope = point_mass;
  envelope.envelope = std::make_shared<const GgvEnvelope>(FrictionCircle(1.0, 200));
  ASSERT_EQ(Validate(envelope), "");
  const LinePoint turn{1.0, 1.0 / 150.0, 0.0, 0.0};
  // The lateral limit is exact (a_y,max constant in v): √(μ g R).
  EXPECT_NEAR(LateralSpeedLimit(turn, envelope), std::sqrt(9.81 * 150.0), 1e-9);
  EXPECT_NEAR(LateralSpeedLimit(turn, envelope), LateralSpeedLimit(turn, point_mass), 1e-9);
  // The longitudinal limits to the ratio grid's interpolation of the circle.
  for (double v : {10.0, 25.0, 35.0}) {
    EXPECT_NEAR(AccelerationLimit(turn, v * v, envelope),
                AccelerationLimit(turn, v * v, point_mass), 0.02);
    EXPECT_NEAR(DecelerationLimit(turn, v * v, envelope),
                DecelerationLimit(turn, v * v, point_mass), 0.02);
  }
  const std::vector<LinePoint> line = Stadium(150.0, 400.0);
  const SpeedProfile a = ComputeSpeedProfile(line, point_mass);
  const SpeedProfile b = ComputeSpeedProfile(line, envelope);
  ASSERT_EQ(b.status, SpeedProfileStatus::kOk) << b.message;
  EXPECT_NEAR(b.lap_time, a.lap_time, 1e-3 * a.lap_time);
}

TEST(GgvEnvelopeTest, FractionScalesTheLateralLimitAndGradeStillApplies) {
  SpeedProfileParams p = PointMass(1.0);
  p.envelope = std::make_shared<const GgvEnvelope>(FrictionCircle(1.0, 50));
  const LinePoint turn{1.0, 1.0 / 150.0, 0.0, 0.0};
  const SpeedProfileParams scaled = ScaleGrip(p, 0.81);
  EXPECT_DOUBLE_EQ(scaled.friction, p.friction);  // the envelope's fraction, not the point mass's
  EXPECT_DOUBLE_EQ(scaled.envelope_fraction, 0.81);
  EXPECT_NEAR(LateralSpeedLimit(turn, scaled), 0.9 * LateralSpeedLimit(turn, p), 1e-9);
  // On a straight at any speed: the envelope's full acceleration; uphill, less by g sin(grade).
  const LinePoint straight{1.0, 0.0, 0.0, 0.0}, uphill{1.0, 0.0, 0.0, 0.1};
  EXPECT_NEAR(AccelerationLimit(straight, 400.0, scaled), 9.81, 1e-9);
  EXPECT_NEAR(AccelerationLimit(uphill, 400.0, scaled), 9.81 - 9.81 * 0.1 / std::sqrt(1.01), 1e-9);
  // Braking with the fraction as margin.
  EXPECT_NEAR(DecelerationLimit(straight, 400.0, scaled), 0.81 * 9.81, 1e-9);
  SpeedProfileParams bad = p;
  bad.envelope_fraction = 0.0;
  EXPECT_EQ(Validate(bad), "envelope_fraction: must be in (0, 1.5]");
}

}  // namespace
}  // namespace slipstream
