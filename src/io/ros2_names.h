#pragma once

#include <string>
#include <string_view>

namespace slipstream::ros2 {

/// Why `name` is not an absolute ROS 2 topic name ("" when it is one): a leading '/', tokens of
/// [A-Za-z0-9_] that do not start with a digit, separated by single '/', no trailing '/'
/// (design.ros2.org "Topic and Service name mapping"; relative names and `~` are resolved by
/// the caller, as ../shared/reference/ros2-dds-interop.md §1 says to).
std::string TopicNameError(std::string_view name);

/// The DDS topic a ROS 2 node's topic travels on: "rt" glued to the absolute name ("/tf" →
/// "rt/tf"), as both rmw_fastrtps and rmw_cyclonedds name it. Throws InputError naming `field`
/// and the rule for a name TopicNameError rejects.
std::string DdsTopicName(std::string_view ros_name, std::string_view field);

/// The DDS type name ROS 2 registers for a message type: "sensor_msgs/msg/PointCloud2" →
/// "sensor_msgs::msg::dds_::PointCloud2_" (interop note §2). Throws InputError for a name that is
/// not PACKAGE/msg/TYPE.
std::string DdsTypeName(std::string_view ros_type);

}  // namespace slipstream::ros2
