#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "control/mpc.h"
#include "control/pure_pursuit.h"
#include "geometry/sampled_frenet.h"
#include "msgs/control_command.h"
#include "msgs/odometry.h"
#include "msgs/point_cloud.h"
#include "perception/pipeline.h"
#include "planning/lane_path.h"
#include "planning/lane_selector.h"
#include "planning/lateral_nudge.h"
#include "planning/trajectory_publisher.h"
#include "raceline/speed_profile.h"
#include "stack/delay_queue.h"
#include "track/track.h"

namespace slipstream {

enum class ControllerKind { kMpc, kPurePursuit };

/// Everything the stack is configured by.
struct StackParams {
  PerceptionParams perception;
  LaneSelectorParams selector;
  TrajectoryPublisherParams publisher;
  LateralNudgeParams nudge;
  LanePathOptions lanes;
  ControllerKind controller = ControllerKind::kMpc;
  MpcParams mpc;
  PurePursuitParams pure_pursuit;
  /// Perception's output reaches the planner this long after the scan, s. Negative: the measured
  /// compute time of each scan (then the race is no longer bit-for-bit repeatable). Default: the
  /// paper's ~20 ms.
  double perception_latency = 0.02;
  double control_rate = 50.0;  ///< Hz; the controller runs on odometry ticks at most this often
  /// The optimized line keeps this far from the lane corridor's edges (beyond half the car).
  double raceline_margin = 1.0;
};

std::string Validate(const StackParams& params);

/// The four lines the stack drives on (indexed by EgoLane: outer, center, inner, optimized) with
/// their speed profiles, and the lane layout perception classifies points against.
struct StackLanes {
  std::array<LanePath, 4> paths;
  LaneLayout layout;
  double raceline_solve_time = 0.0;
};

/// The winning entry's three lanes and a lap-time raceline for `track` and the car's limits.
/// Throws InputError when a line is not drivable.
StackLanes BuildStackLanes(const Track& track, const SpeedProfileParams& limits,
                           double vehicle_width, const StackParams& params);

/// One perception + planning cycle, as logged.
struct ScanRecord {
  double stamp = 0.0;         ///< the scan's time
  double delivered = 0.0;     ///< when the planner got it
  double compute_time = 0.0;  ///< s, perception wall time
  std::array<int, 3> counts{};
  EgoLane selected = EgoLane::kOuter;
  EgoLane effective = EgoLane::kOuter;
  LaneDecisionReason reason = LaneDecisionReason::kKeep;
  bool lead_present = false;
  double lead_gap = 0.0, lead_speed = 0.0;
  NudgeStatus nudge = NudgeStatus::kClear;
  double nudge_offset = 0.0;  ///< m, the path's shift to the left of the selected line
};

struct ControlRecord {
  double stamp = 0.0;
  double compute_time = 0.0;  ///< s, controller wall time (MPC: build + solve)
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
  /// The lane selector has decided on a delivered scan.
  virtual void OnPlan(const ScanRecord& /*record*/) {}
  /// One controller step: its input odometry and trajectory, and the command it returned.
  virtual void OnControl(const msgs::Odometry& /*odometry*/, const msgs::Trajectory& /*trajectory*/,
                         const msgs::ControlCommand& /*command*/, const ControlRecord& /*record*/) {
  }
};

/// The paper's stack, wired: perception on each scan → (after its latency) lane selector →
/// trajectory publisher → controller at its rate. Plain C++ on messages: the simulator (or a
/// bridge) calls OnPointCloud and OnOdometry.
class Agent {
 public:
  Agent(const Track& track, const StackLanes& lanes, const StackParams& params);

  void OnPointCloud(const msgs::PointCloud& cloud);
  msgs::ControlCommand OnOdometry(const msgs::Odometry& odometry);

  const std::vector<ScanRecord>& scans() const { return scans_; }
  const std::vector<ControlRecord>& controls() const { return controls_; }
  EgoLane selected_lane() const { return selector_state_.lane; }
  const msgs::ControlCommand& last_command() const { return command_; }
  /// Not owned; null (the default) for none.
  void set_observer(AgentObserver* observer) { observer_ = observer; }

 private:
  /// A non-ground point in the crop box: its distance ahead in the base frame and its place on
  /// the track, for the gap keeping and the nudge after the latency.
  struct ObstaclePoint {
    double x_base = 0.0;
    FrenetPoint track;
  };
  struct PerceptionOutput {
    ScanRecord record;
    std::array<double, 3> nearest_ahead{};  // m, per lane; +inf when none
    double ego_x = 0.0, ego_y = 0.0;        // the ego when the scan was taken (map)
    double ego_s = 0.0;                     // and along the track
    std::vector<ObstaclePoint> obstacles;   // only with the nudge enabled
  };
  void Plan(const PerceptionOutput& output);
  /// The nudge against one of the four lines (relative_ and ego_lateral_ are left against it;
  /// ego_now_ must be this scan's).
  NudgeResult NudgeAgainst(std::size_t line, const PerceptionOutput& output, double previous);
  /// The shift of the selected line's path as the controller is given it now.
  PathShift PublishedShift() const;
  /// LaneSelectorInput::held_up for the line NudgeAgainst last ran against.
  bool HeldUp(const PerceptionOutput& output, EgoLane line) const;
  /// The gap to the nearest obstacle point ahead in the published path's corridor (+inf: none).
  double LeadGap(const PerceptionOutput& output) const;

  const Track* track_;
  const StackLanes* lanes_;
  StackParams params_;
  PerceptionPipeline perception_;
  SampledFrenet frenet_;  // the obstacle points onto the track, for the nudge
  MpcController mpc_;
  PurePursuitState pure_pursuit_state_;
  LaneSelectorState selector_state_;
  DelayQueue<PerceptionOutput> pending_;
  msgs::Odometry odometry_;
  bool have_odometry_ = false;
  LeadVehicle lead_;
  double lead_stamp_ = -1.0;
  EgoLane lead_lane_ = EgoLane::kOuter;
  double nudge_target_ = 0.0;  // m, from the latest scan
  double nudge_at_ego_ = 0.0;  // m, moving toward the target at the lateral rate
  double last_control_stamp_ = 0.0;
  bool changing_lanes_ = false;  // the shift ramps from the car to a new line
  std::array<long, 4> nudge_hints_{-1, -1, -1, -1};
  std::array<bool, 4> previous_no_room_{};
  std::vector<double> window_ahead_, window_d_;  // NudgeAgainst's scratch
  std::vector<PathPoint> relative_;
  FrenetPoint ego_now_;       // the car on the track when the latest scan was planned
  double ego_lateral_ = 0.0;  // the car's offset from the line NudgeAgainst last used, now
  double ego_ahead_ = 0.0;    // and how far it has come since the scan, along the track
  std::array<long, 4> path_hints_{-1, -1, -1, -1};
  msgs::ControlCommand command_;
  double next_control_ = 0.0;
  std::vector<ScanRecord> scans_;
  std::vector<ControlRecord> controls_;
  AgentObserver* observer_ = nullptr;
};

}  // namespace slipstream
