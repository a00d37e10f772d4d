#include "io/ros2_idl.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace slipstream::ros2 {
namespace {

std::size_t Find(const std::string& idl, const std::string& what) {
  const std::size_t at = idl.find(what);
  EXPECT_NE(at, std::string::npos) << what << " not in:\n" << idl;
  return at;
}

TEST(Ros2IdlTest, OdometryNestsItsTypesInTheDdsModulesAfterWhatTheyContain) {
  const std::string idl = DdsIdl({OdometryType()});
  const std::size_t time = Find(idl, "struct Time_ {\n  int32 sec;\n  uint32 nanosec;\n};");
  const std::size_t header = Find(
      idl, "struct Header_ {\n  builtin_interfaces::msg::dds_::Time_ stamp;\n  string frame_id;\n");
  const std::size_t pose = Find(idl,
                                "struct PoseWithCovariance_ {\n"
                                "  geometry_msgs::msg::dds_::Pose_ pose;\n"
                                "  double covariance[36];\n};");
  const std::size_t odometry = Find(idl,
                                    "module nav_msgs { module msg { module dds_ {\n"
                                    "@final struct Odometry_ {\n"
                                    "  std_msgs::msg::dds_::Header_ header;\n"
                                    "  string child_frame_id;\n");
  EXPECT_LT(time, header);
  EXPECT_LT(header, odometry);
  EXPECT_LT(pose, odometry);
}

TEST(Ros2IdlTest, SequencesBoundsAndPrimitivesMapAsRosidlMapsThem) {
  const std::string idl = DdsIdl({PointCloud2Type(), PredictedObjectsType()});
  Find(idl, "  sequence<sensor_msgs::msg::dds_::PointField_> fields;\n  boolean is_bigendian;\n");
  Find(idl, "  sequence<uint8> data;\n");
  Find(idl, "  sequence<geometry_msgs::msg::dds_::Pose_, 100> path;\n");
  Find(idl, "  float confidence;\n");
  Find(idl, "  uint8 uuid[16];\n");
  // Constants stay out; PointField keeps its four fields.
  EXPECT_EQ(idl.find("INT8"), std::string::npos);
  Find(idl,
       "struct PointField_ {\n  string name;\n  uint32 offset;\n  uint8 datatype;\n"
       "  uint32 count;\n};");
}

TEST(Ros2IdlTest, EachStructOnceWhenTypesShareThem) {
  const std::string idl = DdsIdl(AllMessageTypes());
  const std::size_t first = Find(idl, "struct Header_ {");
  EXPECT_EQ(idl.find("struct Header_ {", first + 1), std::string::npos);
  Find(idl, "struct Clock_ {\n  builtin_interfaces::msg::dds_::Time_ clock;\n};");
  Find(idl, "struct AckermannControlCommand_ {");
}

TEST(Ros2IdlTest, UnreadableDefinitionsNameTheTypeAndLine) {
  try {
    DdsIdl({{"my_msgs/msg/Bad", "float64 x\nfloat64[x] y\n"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "my_msgs/msg/Bad definition line 2: 'float64[x]' has a bound that is not a "
                 "number");
  }
  EXPECT_THROW(DdsIdl({{"my_msgs/msg/Bad", "float64\n"}}), InputError);
  EXPECT_THROW(DdsIdl({{"my_msgs/msg/Bad", "wstring w\n"}}), InputError);
  EXPECT_THROW(DdsIdl({{"my_msgs/msg/Bad", "my_msgs/Missing m\n"}}), InputError);
}

}  // namespace
}  // namespace slipstream::ros2
