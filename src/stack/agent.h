#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "control/mpc.h"
#include "control/pure_pursuit.h"
#include "geometry/sampled_frenet.h"
#include "msgs/control_command.h"
#include "msgs/odometry.h"
#include "msgs/point_cloud.h"
#include "perception/pipeline.h"
#include "planning/perceived_scan.h"
#include "planning/planner.h"
#include "planning/predictive_planner.h"
#include "planning/race_lines.h"
#include "stack/degraded_mode.h"
#include "stack/delay_queue.h"
#include "stack/stack_params.h"
#include "track/track.h"

namespace slipstream {

struct ControlRecord {
  double stamp = 0.0;
  double compute_time = 0.0;  ///< s, trajectory + controller wall time (MPC: build + solve)
  int qp_iterations = 0;
  bool qp_converged = true;
};

/// What a log or a bridge may watch. The agent calls it synchronously with what it computed anyway;
/// every method has an empty default, so an observer overrides only what it records.
class AgentObserver {
 public:
  virtual ~AgentObserver() = default;
  /// Perception has processed `cloud` (its buffers hold the scan's points in the base frame of the
  /// ego pose `ego` the scan was taken from, their ground flags and lane labels).
  virtual void OnPerception(const msgs::PointCloud& /*cloud*/, const Pose2& /*ego*/,
                            const PerceptionPipeline& /*pipeline*/) {}
  /// The planner has decided on a delivered scan.
  virtual void OnPlan(const ScanRecord& /*record*/) {}
  /// One controller step: its input odometry and trajectory, and the command it returned.
  virtual void OnControl(const msgs::Odometry& /*odometry*/, const msgs::Trajectory& /*trajectory*/,
                         const msgs::ControlCommand& /*command*/, const ControlRecord& /*record*/) {
  }
};

/// The stack, wired: perception on each scan → (after its latency) the planner → trajectory and
/// controller at the control rate. Plain C++ on messages: the simulator (or a bridge) calls
/// OnPointCloud and OnOdometry. The decisions are the planner's (planning/planner.h); this holds
/// the executor's timing only.
class Agent {
 public:
  /// `track` and `lines` must outlive the agent.
  Agent(const Track& track, const RaceLines& lines, const StackParams& params);

  /// A scan, placed with the pose the agent believed at its stamp. Dropped (and counted) before
  /// the first odometry, when older than degraded.max_scan_age or than a scan already processed.
  void OnPointCloud(const msgs::PointCloud& cloud);
  /// A localization: believed unless it is non-finite or an outlier (DegradedModeParams); then due
  /// scans are planned on and, at the control rate, the controller runs.
  msgs::ControlCommand OnOdometry(const msgs::Odometry& odometry);
  /// The control tick of a time with no odometry: after degraded.odometry_timeout the controller
  /// runs on the pose dead-reckoned to `stamp`, braking; before it the last command holds.
  msgs::ControlCommand OnClock(double stamp);

  /// Fault injection's hook into the controller (race/faults.h): sees, and may change, each
  /// controller output before the agent's checks. Empty (the default) for none.
  using ControllerTap = std::function<void(msgs::ControlCommand&)>;
  void set_controller_tap(ControllerTap tap) { controller_tap_ = std::move(tap); }

  const std::vector<ScanRecord>& scans() const { return scans_; }
  const std::vector<ControlRecord>& controls() const { return controls_; }
  EgoLane selected_lane() const {
    return predictive_ ? predictive_->selected_line() : planner_.selected_line();
  }
  /// The predictive strategy's planner (null with the paper's rules).
  const PredictivePlanner* predictive() const { return predictive_ ? &*predictive_ : nullptr; }
  const msgs::ControlCommand& last_command() const { return command_; }
  /// The trajectory the last control step published (empty before the first).
  const msgs::Trajectory& last_trajectory() const { return trajectory_; }
  const DegradedModeCounts& degraded() const { return degraded_; }
  /// Not owned; null (the default) for none.
  void set_observer(AgentObserver* observer) { observer_ = observer; }

 private:
  // An odometry is believed (within the gate of the pose `predicted` for its stamp), rejected
  // (non-finite, or an outlier), or taken as it is (the first, or after max_outlier_time of
  // outliers: the car really is there).
  enum class OdometryVerdict { kRejected, kBelieved, kRelocated };
  OdometryVerdict Judge(const msgs::Odometry& odometry, const msgs::Odometry& predicted);
  std::optional<Pose2> PoseAt(double stamp) const;
  msgs::ControlCommand Step(double stamp, bool dead_reckoned);

  const Track* track_;
  StackParams params_;
  PerceptionPipeline perception_;
  SampledFrenet frenet_;  // the obstacle points onto the track, for the nudge
  Planner planner_;
  std::optional<PredictivePlanner> predictive_;  // planner.predictive.enabled
  MpcController mpc_;
  PurePursuitState pure_pursuit_state_;
  DelayQueue<PerceivedScan> pending_;
  msgs::Odometry odometry_;  // what the agent believes: the last odometry, or dead-reckoned
  bool have_odometry_ = false;
  double last_believed_ = 0.0;  // stamp of the last odometry believed
  std::optional<double> outliers_since_;
  std::deque<msgs::Odometry> history_;  // the last second of odometry_, oldest first
  double last_scan_stamp_ = -1e300;
  std::optional<double> last_plan_;  // when the planner last planned
  ControllerTap controller_tap_;
  int nonfinite_in_row_ = 0;
  DegradedModeCounts degraded_;
  msgs::ControlCommand command_;
  msgs::Trajectory trajectory_;
  double next_control_ = 0.0;
  std::vector<ScanRecord> scans_;
  std::vector<ControlRecord> controls_;
  AgentObserver* observer_ = nullptr;
};

}  // namespace slipstream
