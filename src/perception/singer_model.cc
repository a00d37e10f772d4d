#include "perception/singer_model.h"

#include <cmath>

namespace slipstream {
namespace {

// Below this dt/τ the Taylor series (to y⁵, truncation < 1e-8 relative) replaces the closed
// forms, whose terms of order y⁻⁵ would cancel to a few digits.
constexpr double kSeriesBelow = 0.1;

// The transition's acceleration column, Φ = [[1, dt, c], [0, 1, b], [0, 0, e]], as b = dt·B(y),
// c = dt²·C(y), y = dt/τ.
double B(double y) {
  if (y < kSeriesBelow)
    return 1.0 - y / 2.0 + y * y / 6.0 - y * y * y / 24.0 + y * y * y * y / 120.0;
  return -std::expm1(-y) / y;
}
double C(double y) {
  if (y < kSeriesBelow)
    return 0.5 - y / 6.0 + y * y / 24.0 - y * y * y / 120.0 + y * y * y * y / 720.0;
  return (y + std::expm1(-y)) / (y * y);
}

// Q / (q dt^k) for each entry, as functions of y (derived symbolically: the integral of g gᵀ).
struct NoiseShape {
  double xx, xv, xa, vv, va, aa;
};

NoiseShape Shape(double y) {
  NoiseShape f;
  if (y < kSeriesBelow) {
    const double y2 = y * y, y3 = y2 * y, y4 = y3 * y, y5 = y4 * y;
    f.xx = 1.0 / 20 - y / 36 + 5 * y2 / 504 - y3 / 360 + 17 * y4 / 25920 - 41 * y5 / 302400;
    f.xv = 1.0 / 8 - y / 12 + 5 * y2 / 144 - y3 / 90 + 17 * y4 / 5760 - 41 * y5 / 60480;
    f.xa = 1.0 / 6 - y / 6 + 11 * y2 / 120 - 13 * y3 / 360 + 19 * y4 / 1680 - y5 / 336;
    f.vv = 1.0 / 3 - y / 4 + 7 * y2 / 60 - y3 / 24 + 31 * y4 / 2520 - y5 / 320;
    f.va = 1.0 / 2 - y / 2 + 7 * y2 / 24 - y3 / 8 + 31 * y4 / 720 - y5 / 80;
    f.aa = 1.0 - y + 2 * y2 / 3 - y3 / 3 + 2 * y4 / 15 - 2 * y5 / 45;
    return f;
  }
  const double e1 = std::exp(-y), e2 = std::exp(-2.0 * y), m1 = std::expm1(-y);
  const double y2 = y * y, y3 = y2 * y, y4 = y3 * y, y5 = y4 * y;
  f.xx = 1.0 / (3.0 * y2) - 1.0 / y3 + 1.0 / y4 - 2.0 * e1 / y4 + (1.0 - e2) / (2.0 * y5);
  f.xv = (y2 - 2.0 * y + 2.0 * (y - 1.0) * e1 + 1.0 + e2) / (2.0 * y4);
  f.xa = (1.0 - 2.0 * y * e1 - e2) / (2.0 * y3);
  f.vv = (2.0 * y - 3.0 + 4.0 * e1 - e2) / (2.0 * y3);
  f.va = m1 * m1 / (2.0 * y2);
  f.aa = -std::expm1(-2.0 * y) / (2.0 * y);
  return f;
}

}  // namespace

SingerAxis PredictSinger(const SingerAxis& s, double dt, const SingerParams& params) {
  if (!(dt > 0.0)) return s;
  const double tau = params.time_constant;
  const double y = dt / tau;
  const double b = dt * B(y), c = dt * dt * C(y), e = std::exp(-y);
  SingerAxis o;
  o.x = s.x + dt * s.v + c * s.a;
  o.v = s.v + b * s.a;
  o.a = e * s.a;
  // Φ P Φᵀ, row by row: the rows of Φ are (1, dt, c), (0, 1, b), (0, 0, e).
  const double r0p = s.pp + dt * s.pv + c * s.pa;  // (Φ P) row 0
  const double r0v = s.pv + dt * s.vv + c * s.va;
  const double r0a = s.pa + dt * s.va + c * s.aa;
  const double r1v = s.vv + b * s.va;  // (Φ P) row 1, columns v and a
  const double r1a = s.va + b * s.aa;
  o.pp = r0p + dt * r0v + c * r0a;
  o.pv = r0v + b * r0a;
  o.pa = e * r0a;
  o.vv = r1v + b * r1a;
  o.va = e * r1a;
  o.aa = e * e * s.aa;
  const double q = 2.0 * params.accel_sigma * params.accel_sigma / tau;
  const NoiseShape f = Shape(y);
  const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt, dt5 = dt4 * dt;
  o.pp += q * dt5 * f.xx;
  o.pv += q * dt4 * f.xv;
  o.pa += q * dt3 * f.xa;
  o.vv += q * dt3 * f.vv;
  o.va += q * dt2 * f.va;
  o.aa += q * dt * f.aa;
  return o;
}

void UpdateSingerPosition(SingerAxis& s, double innovation, double variance) {
  const double innovation_variance = s.pp + variance;
  const double kx = s.pp / innovation_variance, kv = s.pv / innovation_variance,
               ka = s.pa / innovation_variance;
  s.x += kx * innovation;
  s.v += kv * innovation;
  s.a += ka * innovation;
  // P − K H P, H = [1 0 0]: each entry less K_i P_0j.
  const double pp = s.pp, pv = s.pv, pa = s.pa;
  s.pp -= kx * pp;
  s.pv -= kx * pv;
  s.pa -= kx * pa;
  s.vv -= kv * pv;
  s.va -= kv * pa;
  s.aa -= ka * pa;
}

}  // namespace slipstream
