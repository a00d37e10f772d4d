#include "perception/singer_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace slipstream {
namespace {

SingerAxis Some() {
  SingerAxis s;
  s.x = 10.0, s.v = 30.0, s.a = 4.0;
  s.pp = 0.5, s.pv = 0.2, s.pa = 0.05, s.vv = 2.0, s.va = 0.3, s.aa = 1.5;
  return s;
}

void ExpectNear(const SingerAxis& a, const SingerAxis& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol * (1.0 + std::abs(b.x)));
  EXPECT_NEAR(a.v, b.v, tol * (1.0 + std::abs(b.v)));
  EXPECT_NEAR(a.a, b.a, tol * (1.0 + std::abs(b.a)));
  for (const auto m : {&SingerAxis::pp, &SingerAxis::pv, &SingerAxis::pa, &SingerAxis::vv,
                       &SingerAxis::va, &SingerAxis::aa})
    EXPECT_NEAR(a.*m, b.*m, tol * (1.0 + std::abs(b.*m)));
}

// The discretization is exact, so predicting in steps equals predicting at once: a wrong entry of
// Φ or Q (or the series switching in at the wrong value) breaks this.
TEST(SingerModelTest, PredictionsCompose) {
  for (const double tau : {0.5, 2.0, 20.0}) {
    const SingerParams params{3.0, tau};
    for (const double dt : {0.001, 0.05, 0.1, 0.7}) {
      SingerAxis steps = Some();
      for (int k = 0; k < 10; ++k) steps = PredictSinger(steps, dt, params);
      SCOPED_TRACE(::testing::Message() << "tau " << tau << " dt " << dt);
      ExpectNear(steps, PredictSinger(Some(), 10.0 * dt, params), 1e-9);
    }
  }
}

// Q against its defining integral q ∫ g gᵀ du, by Simpson's rule on a fine grid, on both sides of
// the series' threshold.
TEST(SingerModelTest, TheNoiseIsTheIntegralOfTheImpulseResponse) {
  for (const double tau : {0.5, 2.0}) {
    for (const double dt : {0.02, 0.1, 0.3, 5.0}) {
      const SingerParams params{2.0, tau};
      const double alpha = 1.0 / tau, q = 2.0 * params.accel_sigma * params.accel_sigma * alpha;
      const int n = 2000;
      double xx = 0, xv = 0, xa = 0, vv = 0, va = 0, aa = 0;
      for (int i = 0; i <= n; ++i) {
        const double u = dt * i / n, w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
        const double ga = std::exp(-alpha * u), gv = (1.0 - ga) / alpha,
                     gx = (alpha * u - 1.0 + ga) / (alpha * alpha);
        xx += w * gx * gx, xv += w * gx * gv, xa += w * gx * ga;
        vv += w * gv * gv, va += w * gv * ga, aa += w * ga * ga;
      }
      const double h = q * dt / n / 3.0;
      const SingerAxis p = PredictSinger(SingerAxis{}, dt, params);
      SCOPED_TRACE(::testing::Message() << "tau " << tau << " dt " << dt);
      EXPECT_NEAR(p.pp, h * xx, 1e-7 * h * xx);
      EXPECT_NEAR(p.pv, h * xv, 1e-7 * h * xv);
      EXPECT_NEAR(p.pa, h * xa, 1e-7 * h * xa);
      EXPECT_NEAR(p.vv, h * vv, 1e-7 * h * vv);
      EXPECT_NEAR(p.va, h * va, 1e-7 * h * va);
      EXPECT_NEAR(p.aa, h * aa, 1e-7 * h * aa);
    }
  }
}

TEST(SingerModelTest, TheMeanDecaysTheAccelerationOverTau) {
  const SingerParams params{3.0, 2.0};
  SingerAxis s;
  s.v = 10.0, s.a = 5.0;
  const SingerAxis p = PredictSinger(s, 2.0, params);
  EXPECT_NEAR(p.a, 5.0 * std::exp(-1.0), 1e-12);
  // v = v0 + a τ (1 − e^{−t/τ}); x = v0 t + a τ (t − τ (1 − e^{−t/τ})).
  EXPECT_NEAR(p.v, 10.0 + 5.0 * 2.0 * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(p.x, 20.0 + 5.0 * 2.0 * (2.0 - 2.0 * (1.0 - std::exp(-1.0))), 1e-12);
  // A long τ is constant acceleration.
  const SingerAxis ca = PredictSinger(s, 2.0, {3.0, 1e6});
  EXPECT_NEAR(ca.x, 20.0 + 0.5 * 5.0 * 4.0, 1e-4);
}

// A car launching at a constant 5 m/s²: the filter on its positions finds the acceleration.
TEST(SingerModelTest, TheFilterEstimatesASustainedAcceleration) {
  const SingerParams params{3.0, 2.0};
  SingerAxis s;
  s.pp = 0.16, s.vv = 64.0, s.aa = params.accel_sigma * params.accel_sigma;
  for (int k = 1; k <= 40; ++k) {
    const double t = 0.1 * k;
    s = PredictSinger(s, 0.1, params);
    UpdateSingerPosition(s, 2.5 * t * t - s.x, 0.16);
  }
  EXPECT_NEAR(s.v, 20.0, 1.0);
  EXPECT_NEAR(s.a, 5.0, 1.5);
  EXPECT_GT(s.pp, 0.0);
  EXPECT_LT(s.pp, 0.16);
}

}  // namespace
}  // namespace slipstream
