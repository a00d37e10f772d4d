#include "raceline/speed_profile.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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

}  // namespace

double AccelerationLimit(const LinePoint& point, double speed_squared,
                         const SpeedProfileParams& p) {
  const PointForces f = Forces(point, speed_squared, p);
  const double speed = std::sqrt(speed_squared);
  const double machine =
      std::min(p.max_drive_force, speed > 0.0 ? p.max_power / speed : p.max_drive_force) / p.mass;
  return std::min(f.drive_longitudinal, machine) - f.resistance;
}

double DecelerationLimit(const LinePoint& point, double speed_squared,
                         const SpeedProfileParams& p) {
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
  return {};
}

double LateralSpeedLimit(const LinePoint& point, const SpeedProfileParams& p) {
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

SpeedProfile ComputeSpeedProfile(std::span<const LinePoint> line, const SpeedProfileParams& p,
                                 LapStart lap_start) {
  SpeedProfile profile;
  if (std::string error = Validate(p); !error.empty()) {
    profile.message = error;
    return profile;
  }
  const std::size_t n = line.size();
  if (n < 3) {
    profile.message = fmt::format("a closed line needs at least 3 points, got {}", n);
    return profile;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const LinePoint& q = line[i];
    if (!std::isfinite(q.ds) || q.ds <= 0.0 || !std::isfinite(q.curvature) ||
        !std::isfinite(q.banking) || std::abs(q.banking) >= 1.5 || !std::isfinite(q.grade)) {
      profile.message =
          fmt::format("point {}: needs ds > 0, finite curvature and grade, |banking| < 1.5 rad", i);
      return profile;
    }
  }

  std::vector<double> u(n);
  profile.lateral_limit.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    profile.lateral_limit[i] = LateralSpeedLimit(line[i], p);
    if (profile.lateral_limit[i] < 0.0) {
      profile.status = SpeedProfileStatus::kInfeasible;
      profile.message = fmt::format(
          "point {}: the tires cannot hold the car at any speed (curvature {:.4g} 1/m, banking "
          "{:.4g} rad)",
          i, line[i].curvature, line[i].banking);
      return profile;
    }
    u[i] = profile.lateral_limit[i] * profile.lateral_limit[i];
  }
  const double top = p.max_speed * p.max_speed;
  // Each step of a pass takes the known speed at one end of the segment and the road at the other
  // (the end it moves toward): the limit then changes exactly at a point where the curvature
  // steps, instead of one segment late.
  // u_end: v² at the end of the lap, point 0 again: the same node for a flying lap, the finish line
  // for a standing one.
  double u_end = u[0];
  if (lap_start == LapStart::kStanding) {
    u[0] = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      const double reachable = u[i] + 2.0 * AccelerationLimit(line[j], u[i], p) * line[i].ds;
      const double limit = j == 0 ? u_end : u[j];
      const double next = std::min({limit, std::max(reachable, 0.0), top});
      if (j == 0) {
        u_end = next;
      } else {
        u[j] = next;
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = n - 1 - k, j = i + 1;
      const double u_j = j == n ? u_end : u[j];
      const double reachable = u_j + 2.0 * DecelerationLimit(line[i], u_j, p) * line[i].ds;
      if (i > 0) u[i] = std::min(u[i], reachable);
    }
  } else {
    const std::size_t start = static_cast<std::size_t>(
        std::min_element(profile.lateral_limit.begin(), profile.lateral_limit.end()) -
        profile.lateral_limit.begin());
    for (std::size_t k = 0; k < 2 * n; ++k) {
      const std::size_t i = (start + k) % n, j = (i + 1) % n;
      const double reachable = u[i] + 2.0 * AccelerationLimit(line[j], u[i], p) * line[i].ds;
      u[j] = std::min({u[j], std::max(reachable, 0.0), top});
    }
    for (std::size_t k = 0; k < 2 * n; ++k) {
      const std::size_t j = (start + n - k % n) % n, i = (j + n - 1) % n;
      const double reachable = u[j] + 2.0 * DecelerationLimit(line[i], u[j], p) * line[i].ds;
      u[i] = std::min(u[i], reachable);
    }
    u_end = u[0];
  }

  profile.speed.resize(n);
  profile.acceleration.resize(n);
  for (std::size_t i = 0; i < n; ++i) profile.speed[i] = std::sqrt(u[i]);
  double lap_time = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double u_j = j == 0 ? u_end : u[j];
    profile.acceleration[i] = (u_j - u[i]) / (2.0 * line[i].ds);
    const double mean_speed = 0.5 * (profile.speed[i] + std::sqrt(u_j));
    if (mean_speed <= 0.0) {
      profile.status = SpeedProfileStatus::kInfeasible;
      profile.message = fmt::format("point {}: the car cannot move (speed 0 at both ends)", i);
      return profile;
    }
    lap_time += line[i].ds / mean_speed;
  }
  profile.lap_time = lap_time;
  profile.finish_speed = std::sqrt(u_end);
  profile.status = SpeedProfileStatus::kOk;
  return profile;
}

}  // namespace slipstream
