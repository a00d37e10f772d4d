#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "io/scenario_yaml.h"
#include "msgs/odometry.h"
#include "msgs/point_cloud.h"
#include "perception/pipeline.h"
#include "race/race_config.h"
#include "sim/lidar.h"
#include "sim/race_simulation.h"

namespace slipstream {

/// The default reward: metres of race progress per step, less `penalty_weight` metres per
/// second of penalty earned in the step (a contact's 5 s, time outside the track limits), so
/// that one contact costs what 5 s at 40 m/s would have gained.
struct RaceEnvReward {
  double progress_weight = 1.0;  ///< per metre of progress along the centerline
  double penalty_weight = 40.0;  ///< per second of penalty
};

/// What a race environment is built from (python/slipstream's RaceEnv keyword arguments).
struct RaceEnvOptions {
  /// A built-in scenario name or a scenario file (as `race --scenario`); "generated": a
  /// generated scenario on the built-in IMS map per reset, drawn from the reset's seed (as
  /// `scenario generate --seed`).
  std::string scenario = "aichallenge2021-train";
  /// A scenario file's text instead of `scenario` (its references resolve from the working
  /// directory); `scenario` then only names it in messages.
  std::string scenario_yaml;
  /// A config (builtin:NAME or a file) for the sensor preset and the perception parameters;
  /// empty: RaceConfig's defaults.
  std::string config;
  /// "": no LiDAR; "config": the config's; else a preset (competition, vlp32, os128).
  std::string lidar;
  /// The paper's perception on each scan (lane counts and occupancy); needs a LiDAR.
  bool perception = false;
  bool no_npcs = false;  ///< the scenario's NPCs left out (a free lap)
  RaceEnvReward reward;
  /// How much a reset without a seed advances the last seed (a vector env of n: n, so that its
  /// environments never draw the same episode).
  std::uint64_t seed_stride = 1;
};

/// The action, one per control tick (the odometry rate): what msgs::ControlCommand carries.
struct RaceEnvAction {
  double acceleration = 0.0;    ///< m/s², requested along the car's x axis
  double steering_angle = 0.0;  ///< rad, front wheel, > 0 left
};

/// What one step gave.
struct RaceEnvStep {
  double reward = 0.0;
  bool terminated = false;  ///< the ego finished its lap
  bool truncated = false;   ///< the race's time limit passed first
};

/// The race as a reinforcement-learning environment (the Gymnasium protocol, without Python):
/// Reset(seed) starts a race, Step(action) applies one command for one control tick. The scenario
/// and its LiDAR are built once; a reset builds only the world. Deterministic: the same seed and
/// actions give the same observations and rewards bit for bit. Not thread-safe; distinct
/// environments are independent (VectorRaceEnv steps them on threads).
class RaceEnv {
 public:
  /// Throws InputError for a bad scenario, config or option.
  explicit RaceEnv(const RaceEnvOptions& options);
  ~RaceEnv();
  RaceEnv(const RaceEnv&) = delete;
  RaceEnv& operator=(const RaceEnv&) = delete;

  /// Starts a race: with `seed`, the scenario's seed (its odometry and LiDAR noise; for
  /// "generated", the scenario drawn), else the last seed + seed_stride (the first reset
  /// without a seed: the scenario's own).
  void Reset(std::optional<std::uint64_t> seed = std::nullopt);
  /// One control tick. Throws InputError naming the field for a non-finite or out-of-range
  /// action (nothing is applied), std::logic_error before Reset or after the race ended.
  RaceEnvStep Step(const RaceEnvAction& action);

  /// The action's bounds: the car's steering travel, its brakes' and drive's force over its mass.
  RaceEnvAction ActionLow() const;
  RaceEnvAction ActionHigh() const;
  /// The action moved into its bounds (for drivers that do not know them).
  RaceEnvAction Clamp(const RaceEnvAction& action) const;
  /// "action.steering_angle = 0.5: must be within [-0.279, 0.279] rad" or empty.
  std::string CheckAction(const RaceEnvAction& action) const;

  bool Done() const { return !sim_ || sim_->Done(); }
  bool simulation_started() const { return sim_ != nullptr; }
  const msgs::Odometry& odometry() const { return sim_->odometry(); }
  /// The newest scan (empty before the first; with no LiDAR always) and whether it arrived in the
  /// last step (or the reset). Shared, so that a view of its points (Python's numpy array) can
  /// outlive the step without a copy.
  const msgs::PointCloud& lidar() const { return *latest_scan_; }
  std::shared_ptr<const msgs::PointCloud> lidar_shared() const { return latest_scan_; }
  bool lidar_new() const { return lidar_new_; }
  /// The newest scan's lane counts and occupancy (outer, center, inner), with perception on.
  std::array<int, 3> lane_counts() const { return perception_result_.occupancy.counts; }
  std::array<bool, 3> lane_occupied() const { return perception_result_.occupancy.occupied; }

  bool has_lidar() const { return lidar_ != nullptr; }
  bool perception() const { return options_.perception; }
  double control_period() const { return 1.0 / scenario_.odometry_rate; }
  double time_limit() const { return scenario_.time_limit; }
  double time() const { return sim_->world().Time(); }
  double progress() const { return sim_->judge().EgoProgress(); }  ///< m since the start
  std::uint64_t seed() const { return seed_; }
  RaceScore Score() const { return sim_->Score(); }
  const Track& track() const { return track_; }
  const Scenario& scenario() const { return scenario_; }
  const RaceSimulation& simulation() const { return *sim_; }

 private:
  void TakeScans();
  Scenario Generated(std::uint64_t seed) const;  // the generated scenario of a seed, on track_

  RaceEnvOptions options_;
  RaceConfig config_;
  bool generated_ = false;
  Track track_;
  Scenario scenario_;
  std::unique_ptr<LidarSimulator> lidar_;
  std::optional<PerceptionPipeline> pipeline_;
  LaneLayout layout_;
  std::unique_ptr<RaceSimulation> sim_;
  std::uint64_t seed_ = 0;
  bool seeded_ = false;
  std::shared_ptr<const msgs::PointCloud> latest_scan_ = std::make_shared<msgs::PointCloud>();
  bool lidar_new_ = false;
  PerceptionResult perception_result_;
  double last_progress_ = 0.0, last_penalty_ = 0.0;
};

}  // namespace slipstream
