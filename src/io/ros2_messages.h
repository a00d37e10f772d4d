#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/cdr_writer.h"
#include "msgs/control_command.h"
#include "msgs/odometry.h"
#include "msgs/trajectory.h"

namespace slipstream::ros2 {

/// A ROS 2 message type as MCAP's `ros2msg` schema encoding wants it: the type's .msg text followed
/// by every type it uses, each after a line of 80 '=' and "MSG: package/Type" (the layout rosbag2
/// writes). Field names, types and order are those of ROS 2 Humble and Autoware.Auto, so Foxglove
/// and `ros2 bag` decode the CDR below with the definitions they already know.
struct MessageType {
  std::string_view name;  ///< e.g. "sensor_msgs/msg/PointCloud2"
  std::string definition;
};

MessageType PointCloud2Type();
MessageType OdometryType();
MessageType TfMessageType();
MessageType TrajectoryType();        ///< autoware_auto_planning_msgs/msg/Trajectory
MessageType AckermannCommandType();  ///< autoware_auto_control_msgs/msg/AckermannControlCommand
MessageType MarkerArrayType();
/// slipstream_msgs/msg/LaneOccupancy: the points counted per lane in one scan.
MessageType LaneOccupancyType();
/// slipstream_msgs/msg/LaneDecision: the lane selector's output for one scan.
MessageType LaneDecisionType();
/// slipstream_msgs/msg/RaceScore: the competition's score fields.
MessageType RaceScoreType();
/// autoware_auto_perception_msgs/msg/TrackedObjects (tier4/autoware_auto_msgs, the fields in
/// ../shared/reference/ros2-dds-interop.md §9).
MessageType TrackedObjectsType();
/// autoware_auto_perception_msgs/msg/PredictedObjects: the same objects with predicted paths.
MessageType PredictedObjectsType();
/// rosgraph_msgs/msg/Clock: the sim time, for `use_sim_time` nodes (live topics only).
MessageType ClockType();
/// Every type above, in the order declared (for the IDL of a DDS peer, io/ros2_idl.h).
std::vector<MessageType> AllMessageTypes();

/// One LiDAR return with its perception labels, as a PointCloud2 point of 20 bytes: x, y, z,
/// intensity (FLOAT32), ring (UINT16), ground (UINT8: 1 = the ray-ground filter's ground) and lane
/// (UINT8: bit 0 outer, bit 1 center, bit 2 inner; 0 outside the crop box or in no lane; the
/// paper's method may set several bits).
struct LabeledPoint {
  float x = 0.0f, y = 0.0f, z = 0.0f, intensity = 0.0f;
  std::uint16_t ring = 0;
  std::uint8_t ground = 0;
  std::uint8_t lane = 0;
};

/// A planar pose with a height, for transforms and markers.
struct Pose {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
};

struct Transform {
  double stamp = 0.0;
  std::string parent, child;
  Pose pose;
};

struct Color {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};

/// visualization_msgs/Marker, the fields Foxglove draws.
struct Marker {
  enum Type : std::int32_t { kCube = 1, kLineStrip = 4, kText = 9 };
  std::string ns;
  std::int32_t id = 0;
  Type type = kCube;
  Pose pose;
  double scale_x = 1.0, scale_y = 1.0, scale_z = 1.0;
  Color color;
  std::vector<Pose> points;  ///< line strips: the vertices (yaw unused)
  std::string text;
};

/// One tracked car, for TrackedObjects and PredictedObjects, in the message's frame.
struct TrackedCar {
  std::uint32_t id = 0;  ///< the tracker's id, in the UUID's first four bytes (little endian)
  Pose pose;             ///< the box's centre (z: half its height) and heading
  /// The position's covariance in the plane (m²) and the heading's variance (rad²).
  double var_x = 0.0, cov_xy = 0.0, var_y = 0.0, var_yaw = 0.0;
  /// m/s, in the box's frame (x forward along its heading, y left), as Autoware's twists are.
  double v_forward = 0.0, v_left = 0.0;
  double var_v_forward = 0.0, var_v_left = 0.0;
  double length = 0.0, width = 0.0, height = 0.0;  ///< m
  /// PredictedObjects only: one path, `time_step` apart from the stamp + time_step.
  std::vector<Pose> path;
  double time_step = 0.1;
};

struct Score {
  double time = 0.0, raw_time = 0.0, contact_penalty = 0.0, track_limit_penalty = 0.0;
  bool has_finished = false;
  std::int32_t contacts = 0, overtakes = 0, npcs = 0;
  double avg_speed = 0.0, peak_speed = 0.0, distance = 0.0;
};

// Encoders: each resets `w` and leaves one whole message in it. Stamps are seconds since the start
// of the race.
void EncodePointCloud2(CdrWriter& w, double stamp, std::string_view frame_id,
                       const std::vector<LabeledPoint>& points);
void EncodeOdometry(CdrWriter& w, const msgs::Odometry& odometry, std::string_view frame_id,
                    std::string_view child_frame_id);
void EncodeTfMessage(CdrWriter& w, const std::vector<Transform>& transforms);
void EncodeTrajectory(CdrWriter& w, const msgs::Trajectory& trajectory, std::string_view frame_id);
void EncodeAckermannCommand(CdrWriter& w, const msgs::ControlCommand& command, double steering_rate,
                            double speed);
void EncodeMarkerArray(CdrWriter& w, double stamp, std::string_view frame_id,
                       const std::vector<Marker>& markers);
void EncodeLaneOccupancy(CdrWriter& w, double stamp, const std::array<int, 3>& counts,
                         double compute_time);
void EncodeLaneDecision(CdrWriter& w, double stamp, std::string_view selected,
                        std::string_view effective, std::string_view reason, bool lead_present,
                        double lead_gap, double lead_speed);
void EncodeRaceScore(CdrWriter& w, double stamp, const Score& score);
/// Cars classified CAR with probability 1, existence 1, a BOUNDING_BOX shape.
void EncodeTrackedObjects(CdrWriter& w, double stamp, std::string_view frame_id,
                          const std::vector<TrackedCar>& cars);
/// The same with each car's path as its one PredictedPath (confidence 1; at most 100 poses).
void EncodePredictedObjects(CdrWriter& w, double stamp, std::string_view frame_id,
                            const std::vector<TrackedCar>& cars);

void EncodeClock(CdrWriter& w, double stamp);

/// One sensor_msgs/PointField (count 1); datatype as PointField's constants (2 UINT8, 4 UINT16,
/// 7 FLOAT32).
struct PointFieldSpec {
  std::string_view name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
};
/// Resets `w` and writes a PointCloud2 up to its data: the header, height 1 and width `points`,
/// the fields, little endian, `step` bytes a point and the row's size. The caller writes the data
/// (Bytes) and is_dense.
void WritePointCloud2Head(CdrWriter& w, double stamp, std::string_view frame_id, std::size_t points,
                          std::span<const PointFieldSpec> fields, std::uint32_t step);

/// builtin_interfaces/Time of a stamp in seconds since the race's start (negative: 0), and back.
struct RosTime {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
};
RosTime ToRosTime(double t);
double FromRosTime(RosTime time);

struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};
/// The orientation of a planar pose as messages carry it, and the yaw of an orientation.
Quaternion QuaternionOfYaw(double yaw);
double YawOf(const Quaternion& q);

/// Seconds → nanoseconds for MCAP log times (negative times clamp to 0).
std::uint64_t Nanoseconds(double seconds);

}  // namespace slipstream::ros2
