#pragma once

namespace slipstream {

/// One axis of a manoeuvring target under Singer's model (R. A. Singer, "Estimating optimal
/// tracking filter performance for manned maneuvering targets", IEEE Trans. AES-6(4), 1970): the
/// acceleration is a zero-mean first-order Gauss–Markov process, ȧ = −a/τ + w, whose stationary
/// σ is `accel_sigma` (the white noise w has spectral density q = 2 σ² / τ). A car's launch or
/// braking is a sustained acceleration that the filter estimates and the prediction carries,
/// decaying over τ, where the constant-velocity model lags it; for τ → ∞ it is the
/// constant-acceleration (white-jerk) model, for τ → 0 constant velocity.
struct SingerAxis {
  double x = 0.0, v = 0.0, a = 0.0;  ///< m, m/s, m/s²
  /// The symmetric covariance of (x, v, a).
  double pp = 0.0, pv = 0.0, pa = 0.0, vv = 0.0, va = 0.0, aa = 0.0;
};

struct SingerParams {
  double accel_sigma = 3.0;    ///< m/s², σ of the acceleration
  double time_constant = 2.0;  ///< s, τ: how long an acceleration persists
};

/// The exact discretization over `dt` ≥ 0 (the transition Φ(dt) and the process noise
/// Q(dt) = q ∫₀^dt g(u) g(u)ᵀ du with g(u) = Φ(u) [0 0 1]ᵀ), in closed form, and by its Taylor
/// series where dt/τ is small enough for the closed form to cancel. Exact means that two
/// predictions over dt₁ and dt₂ equal one over dt₁ + dt₂.
SingerAxis PredictSinger(const SingerAxis& axis, double dt, const SingerParams& params);

/// The Kalman update by a measurement of the position with variance `variance`; `innovation` is
/// the measured minus the predicted position.
void UpdateSingerPosition(SingerAxis& axis, double innovation, double variance);

}  // namespace slipstream
