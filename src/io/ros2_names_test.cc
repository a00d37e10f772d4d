#include "io/ros2_names.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace slipstream::ros2 {
namespace {

TEST(Ros2NamesTest, TopicGetsTheRtPrefixAndKeepsItsSlash) {
  EXPECT_EQ(DdsTopicName("/tf", "--topic"), "rt/tf");
  EXPECT_EQ(DdsTopicName("/sensing/lidar/points", "f"), "rt/sensing/lidar/points");
  EXPECT_EQ(DdsTopicName("/npc/npc_1/odometry", "f"), "rt/npc/npc_1/odometry");
}

TEST(Ros2NamesTest, RejectsNamesRosWouldNotResolveToThemselves) {
  EXPECT_EQ(TopicNameError("/a/b_2"), "");
  EXPECT_NE(TopicNameError(""), "");
  EXPECT_NE(TopicNameError("tf"), "");  // relative
  EXPECT_NE(TopicNameError("/"), "");
  EXPECT_NE(TopicNameError("/a/"), "");
  EXPECT_NE(TopicNameError("/a//b"), "");
  EXPECT_NE(TopicNameError("/a/2b"), "");
  EXPECT_NE(TopicNameError("/a-b"), "");
  EXPECT_NE(TopicNameError("/~/a"), "");
  try {
    DdsTopicName("/control//cmd", "ros2.command_topic");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "ros2.command_topic: topic '/control//cmd' has an empty token ('//')");
  }
}

TEST(Ros2NamesTest, TypeNameIsMangledAsRmwDoes) {
  EXPECT_EQ(DdsTypeName("sensor_msgs/msg/PointCloud2"), "sensor_msgs::msg::dds_::PointCloud2_");
  EXPECT_EQ(DdsTypeName("autoware_auto_control_msgs/msg/AckermannControlCommand"),
            "autoware_auto_control_msgs::msg::dds_::AckermannControlCommand_");
  EXPECT_THROW(DdsTypeName("sensor_msgs/PointCloud2"), InputError);
  EXPECT_THROW(DdsTypeName("sensor_msgs/srv/X"), InputError);
  EXPECT_THROW(DdsTypeName("/msg/X"), InputError);
  EXPECT_THROW(DdsTypeName("a/msg/"), InputError);
}

}  // namespace
}  // namespace slipstream::ros2
