#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "io/cdr_writer.h"
#include "msgs/control_command.h"
#include "msgs/odometry.h"
#include "msgs/point_cloud.h"

namespace slipstream::ros2 {

// The messages between a simulator and a driving stack, both ways over ROS 2 (`race --driver
// ros2`, `stack --ros2`): the car's odometry and LiDAR going to the stack, its command coming
// back. Decoders throw InputError naming `what` (the topic) for a message they cannot read.

/// The sensor cloud as a driver gets it: x, y, z, intensity, time (FLOAT32 at 0, 4, 8, 12, 16;
/// time: s after the stamp, the point's firing time) and ring (UINT16 at 20), 24 bytes a point.
void EncodeSensorPointCloud2(CdrWriter& w, const msgs::PointCloud& cloud);
/// Any PointCloud2 with FLOAT32 x, y, z; intensity (FLOAT32), ring (UINT16) and time (FLOAT32)
/// are read when present (0 otherwise), so AWSIM's and Autoware's layouts read too.
msgs::PointCloud DecodePointCloud2(const std::vector<std::uint8_t>& cdr, std::string_view what);
/// nav_msgs/Odometry: the pose (yaw from the quaternion) and the twist's linear x, y and angular z.
msgs::Odometry DecodeOdometry(const std::vector<std::uint8_t>& cdr, std::string_view what);
/// autoware_auto_control_msgs/AckermannControlCommand: the message's stamp, the lateral
/// command's steering_tire_angle and the longitudinal command's acceleration.
msgs::ControlCommand DecodeAckermannCommand(const std::vector<std::uint8_t>& cdr,
                                            std::string_view what);

// What a value is once it has been through its message (encoded, then decoded): stamps at
// ROS 2's nanosecond resolution, the yaw through its quaternion, the command's floats in
// float32. The in-process race gives its stack these, so that a stack across ROS 2 sees the
// same numbers bit for bit and races the same race.
double OverTheWire(double stamp);
msgs::Odometry OverTheWire(const msgs::Odometry& odometry);
msgs::ControlCommand OverTheWire(const msgs::ControlCommand& command);

}  // namespace slipstream::ros2
