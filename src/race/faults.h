#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "msgs/control_command.h"
#include "msgs/odometry.h"
#include "msgs/point_cloud.h"

namespace slipstream {

/// Faults injected into a race (`race --fault KIND=VALUE`, the config's `faults` section,
/// docs/faults.md): what real sensors and computers do to the stack. All off by default; every
/// draw comes from generators seeded by `seed` and the scenario's seed, one per kind of fault, so
/// a race is repeatable and turning one fault on does not change the draws of another.
struct FaultConfig {
  double lidar_dropout = 0.0;              ///< fraction of each scan's points lost, [0, 1]
  double scan_loss = 0.0;                  ///< probability that a whole scan is lost, [0, 1]
  double latency_spike = 0.0;              ///< s a spiked scan arrives late (0: none)
  double latency_spike_probability = 0.1;  ///< of each scan being spiked, when latency_spike > 0
  double odometry_noise = 0.0;  ///< m, σ per axis of Gaussian position noise on every message
  double odometry_jump = 0.0;   ///< m: the position jumps this far in a random direction (0: none)
  double odometry_jump_interval = 10.0;  ///< s between jumps on average (exponential)
  double odometry_jump_duration = 0.3;   ///< s a jump lasts before the fix is good again
  /// s without any odometry, once, from a time drawn uniformly in [odometry_loss_earliest,
  /// odometry_loss_latest] (mid-race on the oval; 0: none).
  double odometry_loss = 0.0;
  double odometry_loss_earliest = 20.0;  ///< s
  double odometry_loss_latest = 60.0;    ///< s
  int qp_iteration_cap = 0;     ///< the MPC's ADMM runs at most this many iterations (0: no cap)
  double controller_nan = 0.0;  ///< probability per control step of a NaN controller output
  int seed = 1;                 ///< with the scenario's seed, seeds every fault's generator

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("lidar_dropout", lidar_dropout);
    a.Visit("scan_loss", scan_loss);
    a.Visit("latency_spike", latency_spike);
    a.Visit("latency_spike_probability", latency_spike_probability);
    a.Visit("odometry_noise", odometry_noise);
    a.Visit("odometry_jump", odometry_jump);
    a.Visit("odometry_jump_interval", odometry_jump_interval);
    a.Visit("odometry_jump_duration", odometry_jump_duration);
    a.Visit("odometry_loss", odometry_loss);
    a.Visit("odometry_loss_earliest", odometry_loss_earliest);
    a.Visit("odometry_loss_latest", odometry_loss_latest);
    a.Visit("qp_iteration_cap", qp_iteration_cap);
    a.Visit("controller_nan", controller_nan);
    a.Visit("seed", seed);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const FaultConfig& config);

/// True when `config` injects anything.
bool AnyFault(const FaultConfig& config);

/// What was injected over a race (race --json's faults.injected).
struct FaultCounts {
  std::int64_t points_dropped = 0;
  int scans_lost = 0;
  int scans_delayed = 0;
  int odometry_jumps = 0;
  int odometry_lost = 0;  ///< messages not delivered
  int controller_nans = 0;
};

/// The faults of one race: the simulator's messages in, what the stack receives out. Not thread
/// safe; one per race.
class FaultInjector {
 public:
  FaultInjector(const FaultConfig& config, std::uint64_t scenario_seed);

  /// True when this scan is lost whole (draws once per scan when scan_loss > 0).
  bool LoseScan();
  /// Removes each point independently with probability lidar_dropout.
  void DropPoints(msgs::PointCloud& cloud);
  /// s this scan arrives late: latency_spike with latency_spike_probability, else 0.
  double ScanDelay();
  /// The odometry as the stack receives it (noise, a jump under way), or nothing while it is lost.
  std::optional<msgs::Odometry> Odometry(msgs::Odometry odometry);
  /// Replaces a controller output by NaN with probability controller_nan.
  void CorruptControllerOutput(msgs::ControlCommand& command);

  const FaultConfig& config() const { return config_; }
  double odometry_loss_start() const { return loss_start_; }  ///< s
  const FaultCounts& counts() const { return counts_; }

 private:
  enum Stream { kDropout, kScanLoss, kSpike, kNoise, kJump, kLoss, kNan, kStreams };
  double Uniform(Stream s);  // [0, 1), 53 bits of the stream's next draw

  FaultConfig config_;
  std::mt19937_64 rng_[kStreams];
  double loss_start_ = 0.0;
  double next_jump_ = 0.0, jump_end_ = -1.0;
  double jump_dx_ = 0.0, jump_dy_ = 0.0;
  FaultCounts counts_;
};

}  // namespace slipstream
