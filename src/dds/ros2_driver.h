#pragma once

#include <string>

#include "dds/ros_participant.h"
#include "io/cdr_writer.h"
#include "msgs/control_command.h"
#include "sim/simulation.h"

namespace slipstream::dds {

/// The topics between the simulator and a driving stack (Autoware's names by default).
struct DriverTopics {
  std::string command = "/control/command/control_cmd";      ///< AckermannControlCommand, in
  std::string odometry = "/localization/kinematic_state";    ///< nav_msgs/Odometry, out
  std::string points = "/sensing/lidar/top/pointcloud_raw";  ///< sensor_msgs/PointCloud2, out
  std::string score = "/race/score";  ///< slipstream_msgs/RaceScore, out at the end
};

struct DriverOptions {
  DriverTopics topics;
  /// Lockstep: the longest wait for the command answering an odometry message, s.
  double timeout = 10.0;
  /// 0: lockstep (the simulation waits for each command; reproducible). F > 0: the race runs at
  /// F × wall time and each tick uses the latest command that has arrived (zero before the
  /// first), for stacks that expect wall-clock time.
  double realtime = 0.0;
};

/// `race --driver ros2`: the ego is driven by whatever publishes AckermannControlCommand on the
/// command topic. Each odometry tick publishes /clock and the odometry; each LiDAR scan, the cloud
/// (EncodeSensorPointCloud2), and in lockstep waits until every reliable subscriber has
/// acknowledged it, so that a stack has the scan before the odometry of the same instant, as the
/// in-process stack does. In lockstep Drive then waits for the command stamped with the
/// odometry's stamp (older ones are skipped). A missing or unreadable command fails the driver:
/// it returns its last command, failed() turns true and error() says why, for the race to stop.
class Ros2Driver : public EgoDriver {
 public:
  Ros2Driver(RosParticipant& participant, const DriverOptions& options);
  msgs::ControlCommand Drive(const msgs::Odometry& odometry) override;
  void OnPointCloud(const msgs::PointCloud& cloud) override;

  /// Waits up to `timeout` s for a stack: a writer of commands and readers of the odometry and
  /// the cloud. False when it did not come (error() says which part is missing).
  bool WaitForStack(double timeout);
  /// Publishes the race's end (the stack can exit) and waits for it to be acknowledged.
  void PublishScore(const ros2::Score& score, double stamp);

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  long long commands() const { return commands_; }

 private:
  void Pace(double stamp);
  /// Decodes a command into last_; false (and the error set) when it cannot be read.
  bool Accept(const std::vector<std::uint8_t>& message);

  RosParticipant* participant_;
  DriverOptions options_;
  int clock_, odometry_, points_, score_, command_;
  CdrWriter cdr_;
  msgs::ControlCommand last_{};
  std::string error_;
  long long commands_ = 0;
  bool started_ = false;
  double start_wall_ = 0.0;
};

}  // namespace slipstream::dds
