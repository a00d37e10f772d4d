#include "raceline/speed_profile.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace slipstream {
namespace {

// Forces per unit mass at one point and speed, in the road plane: what cornering needs and what the
// tires have left for the longitudinal direction.
struct PointForces {
  double normal = 0.0;  // N/m: gravity and centripetal load on the road normal, + downforce
  double tire_longitudinal = 0.0;   // what the friction ellipse leaves after the lateral force
  double drive_longitudinal = 0.0;  // the same, for the driven axle only
  double resistance = 0.0;          // drag, rolling resistance and grade, > 0 slowing the car
};

PointForces Forces(const LinePoint& point, double speed_squared, const SpeedProfileParams& p) {
  const double bank = p.use_banking ? point.banking : 0.0;
  const double cos_bank = std::cos(bank), sin_bank = std::sin(bank);
  const double centripetal = point.curvature * speed_squared;
  // The tires must supply the centripetal acceleration plus support against gravity; resolved on
  // the road plane's lateral axis and its normal (y_road = (cos φ, sin φ) in the horizontal-lateral
  // / vertical plane for TUM's roll φ).
  const double lateral = centripetal * cos_bank + p.gravity * sin_bank;
  const double weight_normal = p.gravity * cos_bank - centripetal * sin_bank;
  const double downforce = p.downforce_coefficient * speed_squared / p.mass;
  PointForces f;
  f.normal = weight_normal + downforce;
  const double grip = p.friction * std::max(f.normal, 0.0);
  double remaining = 0.0;
  if (grip > 0.0 && std::abs(lateral) < grip) {
    const double used = std::pow(std::abs(lateral) / grip, p.friction_exponent);
    remaining = std::pow(1.0 - used, 1.0 / p.friction_exponent);
  }
  f.tire_longitudinal = grip * remaining;
  f.drive_longitudinal =
      p.friction *
      std::max(p.drive_weight_share * weight_normal + p.drive_downforce_share * downforce, 0.0) *
      remaining;
  const double sin_grade = point.grade / std::sqrt(1.0 + point.grade * point.grade);
  f.resistance = p.drag_coefficient * speed_squared / p.mass +
                 p.rolling_resistance * std::max(f.normal, 0.0) + p.gravity * sin_grade;
  return f;
}

// The envelope's view of a point: its bank toward the turn's inside and the lateral ratio.
struct EnvelopePoint {
  double speed = 0.0;
  double bank = 0.0;
  double ratio = 0.0;
  double gravity_along = 0.0;  // m/s², g sin(grade)
};

EnvelopePoint OnEnvelope(const LinePoint& point, double speed_squared,
                         const SpeedProfileParams& p) {
  EnvelopePoint e;
  e.speed = std::sqrt(std::max(speed_squared, 0.0));
  // TUM's banking < 0 lowers the left side, the inside of a left turn (curvature > 0).
  const double banking = p.use_banking ? point.banking : 0.0;
  e.bank = point.curvature >= 0.0 ? -banking : banking;
  const double limit = p.envelope_fraction * p.envelope->LateralMax(e.speed, e.bank);
  const double lateral = std::abs(point.curvature) * speed_squared;
  e.ratio = limit > 0.0 ? std::min(lateral / limit, 1.0) : 1.0;
  e.gravity_along = p.gravity * point.grade / std::sqrt(1.0 + point.grade * point.grade);
  return e;
}

}  // namespace

SpeedProfileParams ScaleGrip(const SpeedProfileParams& params, double scale) {
  SpeedProfileParams scaled = params;
  if (scaled.envelope) {
    scaled.envelope_fraction *= scale;
  } else {
    scaled.friction *= scale;
  }
  return scaled;
}

double AccelerationLimit(const LinePoint& point, double speed_squared,
                         const SpeedProfileParams& p) {
  if (p.envelope) {
    const EnvelopePoint e = OnEnvelope(point, speed_squared, p);
    return p.envelope->Longitudinal(e.speed, e.bank, e.ratio).max - e.gravity_along;
  }
  const PointForces f = Forces(point, speed_squared, p);
  const double speed = std::sqrt(speed_squared);
  const double machine =
      std::min(p.max_drive_force, speed > 0.0 ? p.max_power / speed : p.max_drive_force) / p.mass;
  return std::min(f.drive_longitudinal, machine) - f.resistance;
}

double DecelerationLimit(const LinePoint& point, double speed_squared,
                         const SpeedProfileParams& p) {
  if (p.envelope) {
    const EnvelopePoint e = OnEnvelope(point, speed_squared, p);
    return -p.envelope_fraction * p.envelope->Longitudinal(e.speed, e.bank, e.ratio).min +
           e.gravity_along;
  }
  const PointForces f = Forces(point, speed_squared, p);
  return std::min(f.tire_longitudinal, p.max_brake_force / p.mass) + f.resistance;
}

namespace {

// Tightens [lower, upper] by a u ≤ b.
void Restrict(double a, double b, double& lower, double& upper) {
  if (a > 0.0) {
    upper = std::min(upper, b / a);
  } else if (a < 0.0) {
    lower = std::max(lower, b / a);
  } else if (b < 0.0) {
    upper = -1.0;
  }
}

}  // namespace

std::string Validate(const SpeedProfileParams& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  const auto share = [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; };
  if (!positive(p.gravity)) return "gravity: must be a positive number";
  if (!positive(p.mass)) return "mass: must be a positive number";
  if (!positive(p.friction)) return "friction: must be a positive number";
  if (!std::isfinite(p.friction_exponent) || p.friction_exponent < 1.0) {
    return "friction_exponent: must be at least 1";
  }
  if (!non_negative(p.downforce_coefficient)) return "downforce_coefficient: must be >= 0";
  if (!non_negative(p.drag_coefficient)) return "drag_coefficient: must be >= 0";
  if (!non_negative(p.rolling_resistance)) return "rolling_resistance: must be >= 0";
  if (!positive(p.max_power)) return "max_power: must be a positive number";
  if (!positive(p.max_drive_force)) return "max_drive_force: must be a positive number";
  if (!positive(p.max_brake_force)) return "max_brake_force: must be a positive number";
  if (!share(p.drive_weight_share)) return "drive_weight_share: must be in [0, 1]";
  if (!share(p.drive_downforce_share)) return "drive_downforce_share: must be in [0, 1]";
  if (!positive(p.max_speed)) return "max_speed: must be a positive number";
  if (!(p.envelope_fraction > 0.0 && p.envelope_fraction <= 1.5)) {
    return "envelope_fraction: must be in (0, 1.5]";
  }
  if (p.envelope) {
    const std::string envelope = Validate(*p.envelope);
    if (!envelope.empty()) return "envelope: " + envelope;
  }
  return {};
}

namespace {

// The largest v ≤ v_max with |κ| v² ≤ fraction × lateral_max(v, bank): lateral_max is piecewise
// linear in v between the envelope's speeds, so each cell's crossing is a quadratic's root. The
// first cell (from standstill) where the need overtakes the limit holds the answer: the need
// grows as v², the limit (downforce) no faster for any curvature the car can hold at speed.
double EnvelopeSpeedLimit(const LinePoint& point, const SpeedProfileParams& p) {
  const double banking = p.use_banking ? point.banking : 0.0;
  const double bank = point.curvature >= 0.0 ? -banking : banking;
  const double k = std::abs(point.curvature);
  const GgvEnvelope& e = *p.envelope;
  const auto limit = [&](double v) { return p.envelope_fraction * e.LateralMax(v, bank); };
  if (limit(0.0) <= 0.0 && k > 0.0) return -1.0;
  double lower = 0.0;
  for (std::size_t i = 0; i <= e.speeds.size(); ++i) {
    const double upper = i < e.speeds.size() ? std::min(e.speeds[i], p.max_speed) : p.max_speed;
    if (upper <= lower) continue;
    const double a_lower = limit(lower), a_upper = limit(upper);
    if (k * upper * upper > a_upper) {
      // On [lower, upper] the limit is a + b v: solve k v² = a + b v.
      const double b = (a_upper - a_lower) / (upper - lower);
      const double a = a_lower - b * lower;
      return std::clamp((b + std::sqrt(std::max(b * b + 4.0 * k * a, 0.0))) / (2.0 * k), lower,
                        upper);
    }
    lower = upper;
    if (lower >= p.max_speed) break;
  }
  return p.max_speed;
}

}  // namespace

double LateralSpeedLimit(const LinePoint& point, const SpeedProfileParams& p) {
  if (p.envelope) return EnvelopeSpeedLimit(point, p);
  const double bank = p.use_banking ? point.banking : 0.0;
  const double c = std::cos(bank), s = std::sin(bank);
  const double k = point.curvature, mu = p.friction, g = p.gravity;
  const double q = p.downforce_coefficient / p.mass;
  // With u = v²: lateral = k c u + g s, normal = g c + (q − k s) u; need |lateral| ≤ μ normal.
  double lower = 0.0, upper = p.max_speed * p.max_speed;
  Restrict(k * c - mu * (q - k * s), mu * g * c - g * s, lower, upper);
  Restrict(-k * c - mu * (q - k * s), mu * g * c + g * s, lower, upper);
  Restrict(k * s - q, g * c, lower, upper);
  if (upper < lower) return -1.0;
  return std::sqrt(upper);
}

namespace {

// One assignment of the passes: u[target] became min(u[target], the speed reachable from
// u[source] over the segment of length line[segment].ds on the road of line[target]). With hard
// mins only the assignments that moved a speed are recorded (keep = 0, reach = 1, or reach = 0
// when the governor or standstill set it); with a soft min every one, keep and reach being the
// soft min's weights of its two arguments.
struct PassStep {
  std::uint32_t target = 0, source = 0, segment = 0;
  double source_value = 0.0;  // u[source] when the step was taken
  double limit = 0.0;         // the acceleration (forward) or deceleration limit it used
  double keep = 0.0, reach = 1.0;
  double d_ds = 0.0;  // smoothed: ∂u[target]/∂ds through the soft min's τ = smoothing × ds
  bool forward = true;
};

// v² per slot, slot n being the end of the lap (the finish line of a standing lap; for a flying
// lap, point 0 again, whose value is copied there after the passes).
struct Passes {
  std::vector<double> u;
  std::vector<PassStep> tape;
};

// min(a, b) softened over τ: −τ log(e^{−a/τ} + e^{−b/τ}), and the weight of a in its derivative
// (b's is 1 − that).
double SoftMin(double a, double b, double tau, double& weight_a) {
  const double m = std::min(a, b);
  const double ea = std::exp(-(a - m) / tau), eb = std::exp(-(b - m) / tau);
  weight_a = ea / (ea + eb);
  return m - tau * std::log(ea + eb);
}

// ∂SoftMin/∂τ at its value `soft` = SoftMin(a, b, τ) with a's weight w: (soft − w a − (1 − w) b)/τ.
double SoftMinByTau(double soft, double a, double b, double weight_a, double tau) {
  return (soft - weight_a * a - (1.0 - weight_a) * b) / tau;
}

// The forward and backward passes of ComputeSpeedProfile on validated input, from the starting
// v² `initial` (the lateral limits squared) and the lateral limits (whose lowest point a flying
// lap starts from); records its tape when asked. `smoothing` τ > 0 replaces each min of a speed
// with the reachable one by SoftMin (m²/s²); 0 is the exact profile.
void RunPasses(std::span<const LinePoint> line, const SpeedProfileParams& p, LapStart lap_start,
               const std::vector<double>& initial, const std::vector<double>& lateral_limit,
               double smoothing, bool record, Passes& out) {
  const std::size_t n = line.size();
  std::vector<double>& u = out.u;
  u.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) u[i] = initial[i];
  u[n] = u[0];
  const double top = p.max_speed * p.max_speed;
  // u[target] = min(u[target], candidate), the candidate first clamped to [0, top] when `clamp`
  // (the forward passes: no backward step can exceed the lateral limit or go below zero).
  const auto assign = [&](std::size_t target, std::size_t source, std::size_t segment, bool forward,
                          double limit, bool clamp) {
    const double candidate = u[source] + 2.0 * limit * line[segment].ds;
    PassStep step{static_cast<std::uint32_t>(target),
                  static_cast<std::uint32_t>(source),
                  static_cast<std::uint32_t>(segment),
                  u[source],
                  limit,
                  0.0,
                  1.0,
                  0.0,
                  forward};
    double value = candidate;
    if (clamp) {
      value = std::max(candidate, 0.0);
      if (candidate <= 0.0) step.reach = 0.0;
      // Smoothed, the governor acts through the starting values alone (soft-capped there): a hard
      // cap here would be a kink wherever the car reaches its top speed.
      if (top < value && smoothing == 0.0) {
        value = top;
        step.reach = 0.0;
      }
    }
    if (smoothing > 0.0) {
      // τ per metre of the segment: the soft min's bias accumulates along a chain of near ties
      // (a corner driven at the limit) by the chain's length, not by its number of points.
      double keep = 0.0;
      const double tau = smoothing * line[segment].ds;
      const double kept = u[target];
      u[target] = SoftMin(kept, value, tau, keep);
      step.d_ds = smoothing * SoftMinByTau(u[target], kept, value, keep, tau);
      step.reach *= 1.0 - keep;
      step.keep = keep;
      if (u[target] < 0.0) {  // below standstill: a constant
        u[target] = 0.0;
        step.keep = step.reach = step.d_ds = 0.0;
      }
      if (record) out.tape.push_back(step);
    } else if (value < u[target]) {
      u[target] = value;
      if (record) out.tape.push_back(step);
    }
  };
  // Each step of a pass takes the known speed at one end of the segment and the road at the other
  // (the end it moves toward): the limit then changes exactly at a point where the curvature
  // steps, instead of one segment late.
  if (lap_start == LapStart::kStanding) {
    u[0] = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = i + 1;  // slot n is the finish
      assign(j, i, i, true, AccelerationLimit(line[j % n], u[i], p), true);
    }
    for (std::size_t i = n - 1; i > 0; --i) {
      assign(i, i + 1, i, false, DecelerationLimit(line[i], u[i + 1], p), false);
    }
    return;
  }
  // Twice round from the point of the lowest lateral limit, where the speed is known; smoothed,
  // from point 0 always: the soft min's bias depends on where the passes start, and a start that
  // jumps between corners of nearly equal limits would make the surrogate jump with it.
  const std::size_t start =
      smoothing > 0.0
          ? 0
          : static_cast<std::size_t>(std::min_element(lateral_limit.begin(), lateral_limit.end()) -
                                     lateral_limit.begin());
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const std::size_t i = (start + k) % n, j = (i + 1) % n;
    assign(j, i, i, true, AccelerationLimit(line[j], u[i], p), true);
  }
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const std::size_t j = (start + n - k % n) % n, i = (j + n - 1) % n;
    assign(i, j, i, false, DecelerationLimit(line[i], u[j], p), false);
  }
  u[n] = u[0];
}

// Checks the input and computes the lateral limits; an empty message means it may run.
std::string Prepare(std::span<const LinePoint> line, const SpeedProfileParams& p,
                    SpeedProfile& profile) {
  if (std::string error = Validate(p); !error.empty()) return error;
  const std::size_t n = line.size();
  if (n < 3) return fmt::format("a closed line needs at least 3 points, got {}", n);
  for (std::size_t i = 0; i < n; ++i) {
    const LinePoint& q = line[i];
    if (!std::isfinite(q.ds) || q.ds <= 0.0 || !std::isfinite(q.curvature) ||
        !std::isfinite(q.banking) || std::abs(q.banking) >= 1.5 || !std::isfinite(q.grade)) {
      return fmt::format("point {}: needs ds > 0, finite curvature and grade, |banking| < 1.5 rad",
                         i);
    }
  }
  profile.lateral_limit.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    profile.lateral_limit[i] = LateralSpeedLimit(line[i], p);
    if (profile.lateral_limit[i] < 0.0) {
      profile.status = SpeedProfileStatus::kInfeasible;
      return fmt::format(
          "point {}: the tires cannot hold the car at any speed (curvature {:.4g} 1/m, banking "
          "{:.4g} rad)",
          i, line[i].curvature, line[i].banking);
    }
  }
  return {};
}

// The profile's speeds, accelerations and lap time from the passes' v².
void Finish(std::span<const LinePoint> line, const std::vector<double>& u, SpeedProfile& profile) {
  const std::size_t n = line.size();
  profile.speed.resize(n);
  profile.acceleration.resize(n);
  for (std::size_t i = 0; i < n; ++i) profile.speed[i] = std::sqrt(u[i]);
  double lap_time = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    profile.acceleration[i] = (u[i + 1] - u[i]) / (2.0 * line[i].ds);
    const double mean_speed = 0.5 * (profile.speed[i] + std::sqrt(u[i + 1]));
    if (mean_speed <= 0.0) {
      profile.status = SpeedProfileStatus::kInfeasible;
      profile.message = fmt::format("point {}: the car cannot move (speed 0 at both ends)", i);
      return;
    }
    lap_time += line[i].ds / mean_speed;
  }
  profile.lap_time = lap_time;
  profile.finish_speed = std::sqrt(u[n]);
  profile.status = SpeedProfileStatus::kOk;
}

// Step of the central differences of the limits by curvature, 1/m (the limits change by
// v² h ≈ 2e-4 m/s² at 45 m/s).
constexpr double kCurvatureStep = 1e-7;

// Central difference of a scalar function at x with step h.
template <typename F>
double Derivative(F&& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

}  // namespace

SpeedProfile ComputeSpeedProfile(std::span<const LinePoint> line, const SpeedProfileParams& p,
                                 LapStart lap_start) {
  SpeedProfile profile;
  profile.message = Prepare(line, p, profile);
  if (!profile.message.empty()) return profile;
  std::vector<double> initial(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    initial[i] = profile.lateral_limit[i] * profile.lateral_limit[i];
  }
  Passes passes;
  RunPasses(line, p, lap_start, initial, profile.lateral_limit, 0.0, false, passes);
  Finish(line, passes.u, profile);
  return profile;
}

struct LapTimeGradientWorkspace::Buffers {
  Passes passes;
};
LapTimeGradientWorkspace::LapTimeGradientWorkspace() : buffers_(std::make_unique<Buffers>()) {}
LapTimeGradientWorkspace::~LapTimeGradientWorkspace() = default;
LapTimeGradientWorkspace::LapTimeGradientWorkspace(LapTimeGradientWorkspace&&) noexcept = default;
LapTimeGradientWorkspace& LapTimeGradientWorkspace::operator=(LapTimeGradientWorkspace&&) noexcept =
    default;

LapTimeGradient ComputeLapTimeGradient(std::span<const LinePoint> line, const SpeedProfileParams& p,
                                       LapStart lap_start, double smoothing,
                                       LapTimeGradientWorkspace* workspace) {
  LapTimeGradient out;
  SpeedProfile& profile = out.profile;
  if (!std::isfinite(smoothing) || smoothing < 0.0) {
    profile.message = "smoothing: must be >= 0 m²/s²";
    return out;
  }
  profile.message = Prepare(line, p, profile);
  if (!profile.message.empty()) return out;
  // The starting v²: the lateral limit squared; smoothed, the governor's cap on it softened too
  // (the grip limit without the governor, soft-min'd with the top speed squared).
  const double top = p.max_speed * p.max_speed;
  SpeedProfileParams ungoverned = p;
  ungoverned.max_speed = 1e6;
  std::vector<double> initial(line.size()), initial_weight(line.size(), 1.0);
  std::vector<double> initial_d_ds(line.size(), 0.0);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const double v = profile.lateral_limit[i];
    initial[i] = v * v;
    if (smoothing > 0.0) {
      const double grip = LateralSpeedLimit(line[i], ungoverned);
      const double tau = smoothing * line[i].ds;
      initial[i] = SoftMin(grip * grip, top, tau, initial_weight[i]);
      initial_d_ds[i] =
          smoothing * SoftMinByTau(initial[i], grip * grip, top, initial_weight[i], tau);
    }
  }
  Passes local;
  Passes& passes = workspace != nullptr ? workspace->buffers_->passes : local;
  passes.tape.clear();
  RunPasses(line, p, lap_start, initial, profile.lateral_limit, smoothing, true, passes);
  Finish(line, passes.u, profile);
  if (profile.status != SpeedProfileStatus::kOk) return out;

  const std::size_t n = line.size();
  const std::vector<double>& u = passes.u;
  out.d_ds.assign(n, 0.0);
  out.d_curvature.assign(n, 0.0);
  out.d_grade.assign(n, 0.0);
  // Adjoint of each slot's v²: T = Σ ds_i / (½ (√u_i + √u_{i+1})).
  std::vector<double> adjoint(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::sqrt(u[i]), b = std::sqrt(u[i + 1]);
    const double mean = 0.5 * (a + b);
    out.d_ds[i] += 1.0 / mean;
    const double d_mean = -line[i].ds / (mean * mean);
    if (a > 0.0) adjoint[i] += d_mean * 0.25 / a;
    if (b > 0.0) adjoint[i + 1] += d_mean * 0.25 / b;
  }
  const bool flying = lap_start == LapStart::kFlying;
  if (flying) {  // slot n is a copy of point 0 after the passes
    adjoint[0] += adjoint[n];
    adjoint[n] = 0.0;
  }
  // Back through the passes: each recorded step overwrote its target, so the target's adjoint
  // moves to what the value was computed from, the limit's inputs included.
  const auto slot_point = [n](std::size_t slot) { return slot % n; };
  for (auto step = passes.tape.rbegin(); step != passes.tape.rend(); ++step) {
    const double a = adjoint[step->target];
    adjoint[step->target] = a * step->keep;
    out.d_ds[step->segment] += a * step->d_ds;
    // A soft min far from a tie gives the reachable speed a weight of e^{-30} or less: skip it.
    if (step->reach < 1e-13 || a == 0.0) continue;
    // Flying: slot n is filled after the passes and never a target; standing: it is the finish,
    // whose road is point 0's.
    const std::size_t road_index = slot_point(step->target);
    const LinePoint& road = line[road_index];
    const double ds = line[step->segment].ds;
    const double us = step->source_value;
    const auto limit = [&](const LinePoint& q, double speed_squared) {
      return step->forward ? AccelerationLimit(q, speed_squared, p)
                           : DecelerationLimit(q, speed_squared, p);
    };
    const double h_u = 1e-6 * std::max(us, 1.0);
    const double d_u = Derivative([&](double x) { return limit(road, x); }, std::max(us, h_u), h_u);
    const double d_curvature = Derivative(
        [&](double k) {
          LinePoint q = road;
          q.curvature = k;
          return limit(q, us);
        },
        road.curvature, kCurvatureStep);
    // The grade enters both limits only through gravity along the road, ∓g sin(atan grade).
    const double secant_squared = 1.0 + road.grade * road.grade;
    const double d_sin_grade = 1.0 / (secant_squared * std::sqrt(secant_squared));
    const double d_grade = (step->forward ? -p.gravity : p.gravity) * d_sin_grade;
    const double r = a * step->reach;
    adjoint[step->source] += r * (1.0 + 2.0 * ds * d_u);
    out.d_ds[step->segment] += r * 2.0 * step->limit;
    out.d_curvature[road_index] += r * 2.0 * ds * d_curvature;
    out.d_grade[road_index] += r * 2.0 * ds * d_grade;
  }
  // What is left sits on the starting values, the lateral limits squared (a standing lap's point 0
  // starts from rest; its lateral limit is the finish slot's start).
  const SpeedProfileParams& start_params = smoothing > 0.0 ? ungoverned : p;
  for (std::size_t slot = flying ? 0 : 1; slot < (flying ? n : n + 1); ++slot) {
    if (adjoint[slot] == 0.0) continue;
    const std::size_t i = slot_point(slot);
    const double d_start = Derivative(
        [&](double k) {
          LinePoint q = line[i];
          q.curvature = k;
          const double v = LateralSpeedLimit(q, start_params);
          return v * v;
        },
        line[i].curvature, kCurvatureStep);
    out.d_curvature[i] += adjoint[slot] * initial_weight[i] * d_start;
    out.d_ds[i] += adjoint[slot] * initial_d_ds[i];
  }
  return out;
}

}  // namespace slipstream
