#include "race/faults.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace slipstream {
namespace {

bool InRange(double v, double low, double high) { return v >= low && v <= high; }

// SplitMix64's finalizer (Steele, Lea, Flood 2014): a seed per stream that shares no structure
// with its neighbours' even for seeds 1, 2, 3.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

std::string Validate(const FaultConfig& c) {
  if (!InRange(c.lidar_dropout, 0.0, 1.0)) return "lidar_dropout: must be in [0, 1]";
  if (!InRange(c.scan_loss, 0.0, 1.0)) return "scan_loss: must be in [0, 1]";
  if (!InRange(c.latency_spike, 0.0, 10.0)) return "latency_spike: must be in [0, 10] s";
  if (!InRange(c.latency_spike_probability, 0.0, 1.0)) {
    return "latency_spike_probability: must be in [0, 1]";
  }
  if (!InRange(c.odometry_noise, 0.0, 100.0)) return "odometry_noise: must be in [0, 100] m";
  if (!InRange(c.odometry_jump, 0.0, 1000.0)) return "odometry_jump: must be in [0, 1000] m";
  if (!InRange(c.odometry_jump_interval, 0.01, 1e6)) {
    return "odometry_jump_interval: must be in [0.01, 1e6] s";
  }
  if (!InRange(c.odometry_jump_duration, 0.0, 60.0)) {
    return "odometry_jump_duration: must be in [0, 60] s";
  }
  if (!InRange(c.odometry_loss, 0.0, 1e6)) return "odometry_loss: must be >= 0 s";
  if (!InRange(c.odometry_loss_earliest, 0.0, 1e6)) {
    return "odometry_loss_earliest: must be >= 0 s";
  }
  if (!InRange(c.odometry_loss_latest, c.odometry_loss_earliest, 1e6)) {
    return "odometry_loss_latest: must be >= odometry_loss_earliest";
  }
  if (c.qp_iteration_cap < 0) return "qp_iteration_cap: must be >= 0 (0: no cap)";
  if (!InRange(c.controller_nan, 0.0, 1.0)) return "controller_nan: must be in [0, 1]";
  if (c.seed < 0) return "seed: must be >= 0";
  return {};
}

bool AnyFault(const FaultConfig& c) {
  return c.lidar_dropout > 0.0 || c.scan_loss > 0.0 || c.latency_spike > 0.0 ||
         c.odometry_noise > 0.0 || c.odometry_jump > 0.0 || c.odometry_loss > 0.0 ||
         c.qp_iteration_cap > 0 || c.controller_nan > 0.0;
}

FaultInjector::FaultInjector(const FaultConfig& config, std::uint64_t scenario_seed)
    : config_(config) {
  const std::uint64_t base = Mix(static_cast<std::uint64_t>(config.seed) ^ Mix(scenario_seed));
  for (int s = 0; s < kStreams; ++s) rng_[s].seed(Mix(base + static_cast<std::uint64_t>(s)));
  loss_start_ = config.odometry_loss_earliest +
                (config.odometry_loss_latest - config.odometry_loss_earliest) * Uniform(kLoss);
  next_jump_ = -config.odometry_jump_interval * std::log1p(-Uniform(kJump));
}

double FaultInjector::Uniform(Stream s) { return static_cast<double>(rng_[s]() >> 11) * 0x1.0p-53; }

bool FaultInjector::LoseScan() {
  if (config_.scan_loss <= 0.0 || Uniform(kScanLoss) >= config_.scan_loss) return false;
  ++counts_.scans_lost;
  return true;
}

void FaultInjector::DropPoints(msgs::PointCloud& cloud) {
  if (config_.lidar_dropout <= 0.0) return;
  std::size_t kept = 0;
  for (const msgs::LidarPoint& p : cloud.points) {
    if (Uniform(kDropout) >= config_.lidar_dropout) cloud.points[kept++] = p;
  }
  counts_.points_dropped += static_cast<std::int64_t>(cloud.points.size() - kept);
  cloud.points.resize(kept);
}

double FaultInjector::ScanDelay() {
  if (config_.latency_spike <= 0.0 || Uniform(kSpike) >= config_.latency_spike_probability) {
    return 0.0;
  }
  ++counts_.scans_delayed;
  return config_.latency_spike;
}

std::optional<msgs::Odometry> FaultInjector::Odometry(msgs::Odometry o) {
  if (config_.odometry_loss > 0.0 && o.stamp >= loss_start_ &&
      o.stamp < loss_start_ + config_.odometry_loss) {
    ++counts_.odometry_lost;
    return std::nullopt;
  }
  if (config_.odometry_noise > 0.0) {
    // Box–Muller on the stream's own uniforms: the same numbers on every standard library.
    const double r = config_.odometry_noise * std::sqrt(-2.0 * std::log1p(-Uniform(kNoise)));
    const double theta = 2.0 * std::numbers::pi * Uniform(kNoise);
    o.x += r * std::cos(theta);
    o.y += r * std::sin(theta);
  }
  if (config_.odometry_jump > 0.0) {
    if (o.stamp >= next_jump_ && o.stamp >= jump_end_) {
      const double theta = 2.0 * std::numbers::pi * Uniform(kJump);
      jump_dx_ = config_.odometry_jump * std::cos(theta);
      jump_dy_ = config_.odometry_jump * std::sin(theta);
      jump_end_ = o.stamp + config_.odometry_jump_duration;
      next_jump_ = jump_end_ - config_.odometry_jump_interval * std::log1p(-Uniform(kJump));
      ++counts_.odometry_jumps;
    }
    if (o.stamp < jump_end_) {
      o.x += jump_dx_;
      o.y += jump_dy_;
    }
  }
  return o;
}

void FaultInjector::CorruptControllerOutput(msgs::ControlCommand& command) {
  if (config_.controller_nan <= 0.0 || Uniform(kNan) >= config_.controller_nan) return;
  ++counts_.controller_nans;
  command.steering_angle = std::numeric_limits<double>::quiet_NaN();
  command.acceleration = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace slipstream
