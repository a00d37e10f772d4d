#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "io/ros2_messages.h"

namespace slipstream {

/// The ROS 2 QoS profile a topic is offered with (../shared/reference/ros2-dds-interop.md §4):
/// what a ROS 2 subscriber with the usual profile for such a topic matches.
enum class QosProfile {
  kDefault,     ///< rmw_qos_profile_default: reliable, volatile, keep last 10
  kSensorData,  ///< rclcpp::SensorDataQoS: best effort, volatile, keep last 5
  kClock,       ///< rclcpp::ClockQoS: best effort, volatile, keep last 1
  kTf,          ///< tf2_ros::DynamicBroadcasterQoS: reliable, volatile, keep last 100
  kTfStatic,    ///< tf2_ros::StaticBroadcasterQoS: reliable, transient local, keep last 1
};

/// Where a race's ROS 2 messages go live as they are made (`race --ros2`): the recorder encodes
/// each message once (CDR, io/ros2_messages.h) and hands the same bytes to the MCAP log and to
/// this sink. Implemented over DDS by dds/; the recorder knows only this interface.
class MessageSink {
 public:
  virtual ~MessageSink() = default;
  /// Declares a topic (an absolute ROS name, "/tf") of `type`; returns its id for Publish.
  virtual int Advertise(std::string_view topic, const ros2::MessageType& type, QosProfile qos) = 0;
  /// One message, `cdr` with its 4-byte encapsulation header, made at sim time `stamp` (s).
  virtual void Publish(int topic, double stamp, const std::vector<std::uint8_t>& cdr) = 0;
};

}  // namespace slipstream
