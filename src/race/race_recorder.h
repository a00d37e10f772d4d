#pragma once

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/cdr_writer.h"
#include "io/mcap_writer.h"
#include "io/message_sink.h"
#include "io/ros2_messages.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim/world.h"
#include "stack/agent.h"
#include "track/track.h"

namespace slipstream {

/// Where `slipstream race` writes what happened; an empty path writes nothing of that kind.
struct RaceLogPaths {
  std::string mcap;       ///< ROS 2 topics for Foxglove / ros2 bag
  std::string report;     ///< self-contained HTML
  std::string ego_csv;    ///< one row per odometry tick
  std::string scans_csv;  ///< one row per planned scan
  McapCompression compression = McapCompression::kZstd;
  bool Any() const {
    return !mcap.empty() || !report.empty() || !ego_csv.empty() || !scans_csv.empty();
  }
};

/// The logs of `race --out DIR --log F --report F --trace F`: DIR (created) fills in the paths not
/// given (race.mcap, report.html, ego.csv) and adds scans.csv. Throws InputError naming the option
/// for a directory that cannot be made or a --log / --report of another extension.
RaceLogPaths ResolveLogPaths(const std::string& out_dir, RaceLogPaths given);

/// Records one race from both sides of the boundary — the world after each physics step (ground
/// truth, sampled at the odometry rate) and the agent's perception, plans and commands — into an
/// MCAP log, CSV tables and the data of the HTML report. The MCAP file is written as the race
/// runs (chunk by chunk), so an interrupted race still leaves a valid log once Finish runs.
/// With a `live` sink every message of the log also goes there as it is made (`race --ros2`),
/// the same bytes on the same topics; the log's static track markers go live on a latched topic
/// of their own, /markers/track.
class RaceRecorder : public AgentObserver {
 public:
  RaceRecorder(const Track& track, const Scenario& scenario, const RaceLines& lanes,
               const RaceLogPaths& paths, MessageSink* live = nullptr);
  ~RaceRecorder() override;

  /// RunOptions::observer.
  void OnStep(const World& world);
  void OnPerception(const msgs::PointCloud& cloud, const Pose2& ego,
                    const PerceptionPipeline& pipeline) override;
  void OnPlan(const ScanRecord& record) override;
  void OnControl(const msgs::Odometry& odometry, const msgs::Trajectory& trajectory,
                 const msgs::ControlCommand& command, const ControlRecord& record) override;

  /// Writes the score, closes the log, writes the CSVs and the report. `meta` and `summary` are
  /// shown in the report (the scenario, stack and options; the `race --json` object).
  void Finish(const SimulationResult& result, const nlohmann::ordered_json& meta,
              const nlohmann::ordered_json& summary);

  /// What was written, for the command's output: (kind, path, size in bytes).
  const std::vector<std::tuple<std::string, std::string, std::uint64_t>>& written() const {
    return written_;
  }

 private:
  // A topic in the log (mcap: its channel id) and live (live: the sink's id, -1 for none).
  struct Channel {
    std::uint16_t mcap = 0;
    int live = -1;
  };
  Channel AddChannel(std::string_view topic, const ros2::MessageType& type, QosProfile qos);
  /// Writes the message in cdr_ to the channel's log and live topic.
  void Emit(const Channel& channel, double t);
  bool Recording() const { return mcap_ || live_; }
  void AddReportScan(const ScanRecord& record, const std::string& reason);
  void WriteStaticMarkers();

  const Track* track_;
  const Scenario* scenario_;
  const RaceLines* lanes_;
  RaceLogPaths paths_;
  std::unique_ptr<McapWriter> mcap_;
  std::map<std::string, std::uint16_t, std::less<>> schemas_;  // the log's, by type name
  MessageSink* live_ = nullptr;
  CdrWriter cdr_;
  struct Channels {
    Channel points, odometry, tf, occupancy, decision, trajectory, command, markers, score;
    Channel track_markers;  // the log's /markers at t = 0; live: /markers/track, latched
    std::vector<Channel> npc_odometry;
    // Created on the first scan perceived with lanes.method tracks.
    Channel tracked_objects, predicted_objects;
    bool objects = false;
  } ch_{};
  std::vector<ros2::TrackedCar> cars_tracked_;  // the last scan's confirmed tracks
  nlohmann::json tracks_;                       // the report's: {t: [], cars: [[...], ...]}
  void BuildTrackedCars(const PerceptionPipeline& pipeline);
  void WriteObjects(double stamp);
  void AddReportTracks(double stamp);
  long long step_ = 0;
  long long steps_per_sample_ = 1;
  long long samples_ = 0;
  double next_trajectory_ = 0.0;
  double last_s_ = 0.0, progress_ = 0.0;
  std::vector<ros2::LabeledPoint> points_;

  // The latest controller output, attached to the next ego sample.
  double planned_speed_ = 0.0, lateral_error_ = 0.0, command_steering_ = 0.0, command_accel_ = 0.0;
  std::string ego_rows_, scan_rows_;
  nlohmann::json cars_, ego_, scans_, control_;
  std::vector<nlohmann::json> scan_points_;  // per perceived scan: ego x, y and packed points
  std::vector<double> scan_point_stamps_;
  std::vector<std::tuple<std::string, std::string, std::uint64_t>> written_;
};

}  // namespace slipstream
