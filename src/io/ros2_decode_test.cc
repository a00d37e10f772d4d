#include "io/ros2_decode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "io/ros2_messages.h"

namespace slipstream::ros2 {
namespace {

TEST(Ros2DecodeTest, OdometryDecodesToWhatItCarriesOverTheWire) {
  msgs::Odometry o;
  o.stamp = 0.1 + 0.2;  // 0.30000000000000004: not a whole number of nanoseconds
  o.x = -1234.5678;
  o.y = 9.87654321;
  o.z = 0.25;
  o.yaw = 2.0 * M_PI / 3.0 + 1e-12;
  o.linear_x = 45.1;
  o.linear_y = -0.3;
  o.angular_z = 0.02;
  CdrWriter w;
  EncodeOdometry(w, o, "map", "base_link");
  const msgs::Odometry d = DecodeOdometry(w.buffer(), "/odom");
  const msgs::Odometry expected = OverTheWire(o);
  // Bit for bit: what the in-process race hands its stack is what a ROS 2 stack decodes.
  EXPECT_EQ(d.stamp, expected.stamp);
  EXPECT_NEAR(d.stamp, 0.3, 1e-15);
  EXPECT_EQ(d.yaw, expected.yaw);
  EXPECT_NEAR(d.yaw, o.yaw, 1e-15);
  EXPECT_EQ(d.x, o.x);
  EXPECT_EQ(d.y, o.y);
  EXPECT_EQ(d.z, o.z);
  EXPECT_EQ(d.linear_x, o.linear_x);
  EXPECT_EQ(d.linear_y, o.linear_y);
  EXPECT_EQ(d.angular_z, o.angular_z);
}

TEST(Ros2DecodeTest, CommandCarriesFloat32AsTheMessageDoes) {
  msgs::ControlCommand c{12.345, 0.123456789, -7.654321};
  CdrWriter w;
  EncodeAckermannCommand(w, c, 0.0, 40.0);
  const msgs::ControlCommand d = DecodeAckermannCommand(w.buffer(), "/cmd");
  const msgs::ControlCommand expected = OverTheWire(c);
  EXPECT_EQ(d.steering_angle, expected.steering_angle);
  EXPECT_EQ(d.acceleration, expected.acceleration);
  EXPECT_EQ(d.stamp, expected.stamp);
  EXPECT_NE(d.steering_angle, c.steering_angle);  // float32 is coarser
  EXPECT_NEAR(d.steering_angle, c.steering_angle, 1e-7);
}

TEST(Ros2DecodeTest, SensorCloudRoundTripsEveryField) {
  msgs::PointCloud cloud;
  cloud.stamp = 3.1;
  cloud.frame_id = "lidar_front";
  cloud.points = {{1.5f, -2.25f, 0.125f, 0.5f, 7, 0.0123f},
                  {100.0f, 0.0f, -1.0f, 1.0f, 15, 0.099f}};
  CdrWriter w;
  EncodeSensorPointCloud2(w, cloud);
  const msgs::PointCloud d = DecodePointCloud2(w.buffer(), "/points");
  EXPECT_EQ(d.stamp, OverTheWire(cloud.stamp));
  EXPECT_EQ(d.frame_id, "lidar_front");
  ASSERT_EQ(d.points.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(d.points[i].x, cloud.points[i].x);
    EXPECT_EQ(d.points[i].y, cloud.points[i].y);
    EXPECT_EQ(d.points[i].z, cloud.points[i].z);
    EXPECT_EQ(d.points[i].intensity, cloud.points[i].intensity);
    EXPECT_EQ(d.points[i].ring, cloud.points[i].ring);
    EXPECT_EQ(d.points[i].time, cloud.points[i].time);
  }
}

TEST(Ros2DecodeTest, OtherLayoutsReadByFieldName) {
  // The log's labelled cloud (x y z intensity ring ground lane, no time) reads too.
  std::vector<LabeledPoint> points = {{1.0f, 2.0f, 3.0f, 0.5f, 9, 1, 2}};
  CdrWriter w;
  EncodePointCloud2(w, 1.0, "base_link", points);
  const msgs::PointCloud d = DecodePointCloud2(w.buffer(), "/points");
  ASSERT_EQ(d.points.size(), 1u);
  EXPECT_EQ(d.points[0].z, 3.0f);
  EXPECT_EQ(d.points[0].ring, 9);
  EXPECT_EQ(d.points[0].time, 0.0f);
}

TEST(Ros2DecodeTest, TruncatedAndCorruptMessagesAreErrorsNamingTheTopic) {
  msgs::Odometry o;
  CdrWriter w;
  EncodeOdometry(w, o, "map", "base_link");
  std::vector<std::uint8_t> bytes = w.buffer();
  bytes.resize(bytes.size() - 1);
  try {
    DecodeOdometry(bytes, "/localization/kinematic_state");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/localization/kinematic_state: message ends at byte"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DecodeOdometry({0x01, 0x00, 0x00, 0x00}, "t"), InputError);  // big endian
  EXPECT_THROW(DecodeOdometry({}, "t"), InputError);
  o.x = std::numeric_limits<double>::quiet_NaN();
  EncodeOdometry(w, o, "map", "base_link");
  EXPECT_THROW(DecodeOdometry(w.buffer(), "t"), InputError);
  // A cloud claiming more points than its data holds.
  msgs::PointCloud cloud;
  cloud.points.resize(3);
  EncodeSensorPointCloud2(w, cloud);
  std::vector<std::uint8_t> cut = w.buffer();
  cut.resize(cut.size() - 30);
  EXPECT_THROW(DecodePointCloud2(cut, "t"), InputError);
  // A sequence count larger than the message.
  EXPECT_THROW(DecodePointCloud2(
                   {0x00, 0x01, 0x00, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff, 0xff, 0x7f}, "t"),
               InputError);
}

}  // namespace
}  // namespace slipstream::ros2
