#pragma once

#include <cstdint>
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

/// What may watch a race as it runs (all optional).
struct RaceSimulationHooks {
  /// The LiDAR, when the race has one: a scan at the sensor's rotation rate from the ego's pose at
  /// the scan's start (the sensor's own latency is the driver's to add). Not owned.
  LidarSimulator* lidar = nullptr;
  /// Each scan with the world it was taken in (ground truth, logs).
  std::function<void(const LidarScan&, const World&)> on_scan;
  /// The world after every physics step.
  std::function<void(const World&)> on_step;
  /// Asked before every physics step; true ends the race there (Ctrl-C in the CLI).
  std::function<bool()> stop_requested;
};

/// A race in the simulator, one control tick at a time, for drivers that are not called back
/// (a Python environment, a lockstep bridge). A tick is the odometry period: at each tick the
/// driver reads the scans taken since the last one and the odometry, then Advance()s with its
/// command, which runs the physics to the next tick. RunRace is this loop with an EgoDriver.
///
/// Deterministic: the same scenario (seed included) and the same commands give the same race bit
/// for bit. Holds references to the track and the hooks' LiDAR, which must outlive it.
class RaceSimulation {
 public:
  RaceSimulation(const Track& track, const Scenario& scenario,
                 const RaceSimulationHooks& hooks = {});

  /// The race is over: the ego finished, the time limit passed, or a stop was requested. Then
  /// there is no odometry to answer and Advance must not be called.
  bool Done() const { return done_; }
  bool Interrupted() const { return interrupted_; }

  /// The odometry of the current tick (the scenario's noise included), as a localizer gives it.
  const msgs::Odometry& odometry() const { return odometry_; }
  /// The scans taken since the last Advance, oldest first (each delivered before the odometry of
  /// its instant, as the competition's sensors did). Valid until the next Advance.
  const std::vector<LidarScan>& scans() const { return scans_; }

  /// Applies `command` (stamped with the current time) and runs the physics to the next tick, or
  /// to the end of the race.
  void Advance(const msgs::ControlCommand& command);

  const World& world() const { return world_; }
  const RaceJudge& judge() const { return judge_; }
  /// The score so far (the final one once Done).
  RaceScore Score() const { return judge_.Score(world_.Time()); }
  const std::vector<ContactEvent>& contacts() const { return contacts_; }
  int num_scans() const { return num_scans_; }
  double lidar_seconds() const { return lidar_seconds_; }  ///< wall time spent ray casting
  std::int64_t step() const { return step_; }              ///< physics steps run

 private:
  static std::vector<Vec2> NpcStarts(const World& world);
  // The start of physics step step_: ends the race or takes the scan and odometry due then.
  void BeginStep();

  const Track* track_;
  Scenario scenario_;
  RaceSimulationHooks hooks_;
  World world_;
  RaceJudge judge_;
  double dt_;
  std::int64_t steps_per_odometry_, max_steps_, steps_per_scan_;
  std::int64_t step_ = 0;
  std::uint64_t odometry_rng_;
  bool done_ = false, interrupted_ = false;
  msgs::Odometry odometry_;
  std::vector<LidarScan> scans_;
  std::vector<ContactEvent> contacts_;
  std::vector<Vec2> npc_positions_;
  int num_scans_ = 0;
  double lidar_seconds_ = 0.0;
};

}  // namespace slipstream
