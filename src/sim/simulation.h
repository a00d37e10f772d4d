#pragma once

#include <functional>
#include <vector>

#include "msgs/control_command.h"
#include "msgs/odometry.h"
#include "sim/lidar.h"
#include "sim/race_judge.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "track/track.h"

namespace slipstream {

/// What drives the ego: called at the odometry rate with the ego's localization, returns the
/// command to apply from then on. The stack implements this; so does the test driver.
class EgoDriver {
 public:
  virtual ~EgoDriver() = default;
  virtual msgs::ControlCommand Drive(const msgs::Odometry& odometry) = 0;
  /// A LiDAR scan, when the race runs with one (before the Drive call of the same instant).
  virtual void OnPointCloud(const msgs::PointCloud& /*cloud*/) {}
};

struct SimulationResult {
  RaceScore score;
  double sim_time = 0.0;  ///< s simulated
  std::vector<ContactEvent> contacts;
  int scans = 0;
  double lidar_seconds = 0.0;  ///< wall time spent ray casting
  bool interrupted = false;    ///< ended by RunOptions::stop_requested
};

/// Optional hook called after every physics step (logging, tests).
using StepObserver = std::function<void(const World&)>;

struct RunOptions {
  StepObserver observer;
  /// Scans at the sensor's rotation rate, from the ego's pose at each scan's start (the scan is
  /// delivered to the driver at that instant: the sensor's own latency is the stack's to add).
  LidarSimulator* lidar = nullptr;
  /// Called with each scan and the world it was taken in (for ground truth and logs).
  std::function<void(const LidarScan&, const World&)> on_scan;
  /// Asked before every physics step; true ends the race there (Ctrl-C in the CLI). The result
  /// then has `interrupted` set and the score as it stood.
  std::function<bool()> stop_requested;
  /// Called once with the world as the race ends (finish, time limit or a stop).
  std::function<void(const World&)> on_end;
};

/// Runs the race until the ego finishes or the time limit. Deterministic: the same scenario, seed
/// and driver give the same result bit for bit.
SimulationResult RunRace(const Track& track, const Scenario& scenario, EgoDriver& driver,
                         const RunOptions& options = {});

}  // namespace slipstream
