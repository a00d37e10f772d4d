#include "io/ros2_messages.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

namespace slipstream::ros2 {
namespace {

// The .msg texts (ROS 2 Humble; Autoware.Auto's autoware_auto_msgs 1.0). Types from other packages
// are always written in full so that no reader has to guess a package.
constexpr std::string_view kTime = "int32 sec\nuint32 nanosec\n";
constexpr std::string_view kHeader = "builtin_interfaces/Time stamp\nstring frame_id\n";
constexpr std::string_view kPoint = "float64 x\nfloat64 y\nfloat64 z\n";
constexpr std::string_view kQuaternion = "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n";
constexpr std::string_view kPose =
    "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n";
constexpr std::string_view kPoseWithCovariance =
    "geometry_msgs/Pose pose\nfloat64[36] covariance\n";
constexpr std::string_view kTwist = "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n";
constexpr std::string_view kTwistWithCovariance =
    "geometry_msgs/Twist twist\nfloat64[36] covariance\n";
constexpr std::string_view kTransform =
    "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n";
constexpr std::string_view kTransformStamped =
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n";
constexpr std::string_view kPointField =
    "uint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\nuint8 INT32=5\nuint8 UINT32=6\n"
    "uint8 FLOAT32=7\nuint8 FLOAT64=8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n";
constexpr std::string_view kColor = "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n";
constexpr std::string_view kMarker =
    "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\n"
    "int32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\n"
    "int32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\nint32 ADD=0\n"
    "int32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n"
    "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\n"
    "geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\n"
    "builtin_interfaces/Duration lifetime\nbool frame_locked\ngeometry_msgs/Point[] points\n"
    "std_msgs/ColorRGBA[] colors\nstring text\nstring mesh_resource\n"
    "bool mesh_use_embedded_materials\n";
constexpr std::string_view kTrajectoryPoint =
    "builtin_interfaces/Duration time_from_start\ngeometry_msgs/Pose pose\n"
    "float32 longitudinal_velocity_mps\nfloat32 lateral_velocity_mps\nfloat32 acceleration_mps2\n"
    "float32 heading_rate_rps\nfloat32 front_wheel_angle_rad\nfloat32 rear_wheel_angle_rad\n";
constexpr std::string_view kLateral =
    "builtin_interfaces/Time stamp\nfloat32 steering_tire_angle\n"
    "float32 steering_tire_rotation_rate\n";
constexpr std::string_view kLongitudinal =
    "builtin_interfaces/Time stamp\nfloat32 speed\nfloat32 acceleration\nfloat32 jerk\n";

// autoware_auto_perception_msgs (tier4/autoware_auto_msgs; the .idl's fields as .msg).
constexpr std::string_view kUuid = "uint8[16] uuid\n";
constexpr std::string_view kClassification =
    "uint8 UNKNOWN=0\nuint8 CAR=1\nuint8 TRUCK=2\nuint8 BUS=3\nuint8 TRAILER=4\n"
    "uint8 MOTORCYCLE=5\nuint8 BICYCLE=6\nuint8 PEDESTRIAN=7\nuint8 label\nfloat32 probability\n";
constexpr std::string_view kShape =
    "uint8 BOUNDING_BOX=0\nuint8 CYLINDER=1\nuint8 POLYGON=2\nuint8 type\n"
    "geometry_msgs/Polygon footprint\ngeometry_msgs/Vector3 dimensions\n";
constexpr std::string_view kPolygon = "geometry_msgs/Point32[] points\n";
constexpr std::string_view kPoint32 = "float32 x\nfloat32 y\nfloat32 z\n";
constexpr std::string_view kAccelWithCovariance =
    "geometry_msgs/Accel accel\nfloat64[36] covariance\n";
constexpr std::string_view kTrackedKinematics =
    "uint8 UNAVAILABLE=0\nuint8 SIGN_UNKNOWN=1\nuint8 AVAILABLE=2\n"
    "geometry_msgs/PoseWithCovariance pose_with_covariance\nuint8 orientation_availability\n"
    "geometry_msgs/TwistWithCovariance twist_with_covariance\n"
    "geometry_msgs/AccelWithCovariance acceleration_with_covariance\nbool is_stationary\n";
constexpr std::string_view kPredictedKinematics =
    "geometry_msgs/PoseWithCovariance initial_pose_with_covariance\n"
    "geometry_msgs/TwistWithCovariance initial_twist_with_covariance\n"
    "geometry_msgs/AccelWithCovariance initial_acceleration_with_covariance\n"
    "autoware_auto_perception_msgs/PredictedPath[<=100] predicted_paths\n";
constexpr std::string_view kPredictedPath =
    "geometry_msgs/Pose[<=100] path\nbuiltin_interfaces/Duration time_step\n"
    "float32 confidence\n";

using Dependency = std::pair<std::string_view, std::string_view>;

std::string Compose(std::string_view main, std::initializer_list<Dependency> deps) {
  std::string out(main);
  for (const auto& [name, text] : deps) {
    out += std::string(80, '=');
    out += "\nMSG: ";
    out += name;
    out += "\n";
    out += text;
  }
  return out;
}

constexpr Dependency kHeaderDeps[] = {{"std_msgs/Header", kHeader},
                                      {"builtin_interfaces/Time", kTime}};

void WriteTime(CdrWriter& w, double t) {
  const RosTime time = ToRosTime(t);
  w.Int32(time.sec);
  w.Uint32(time.nanosec);
}

void WriteHeader(CdrWriter& w, double stamp, std::string_view frame_id) {
  WriteTime(w, stamp);
  w.String(frame_id);
}

void WritePose(CdrWriter& w, const Pose& p) {
  w.Float64(p.x);
  w.Float64(p.y);
  w.Float64(p.z);
  const Quaternion q = QuaternionOfYaw(p.yaw);
  w.Float64(q.x);
  w.Float64(q.y);
  w.Float64(q.z);
  w.Float64(q.w);
}

void WriteColor(CdrWriter& w, const Color& c) {
  w.Float32(c.r);
  w.Float32(c.g);
  w.Float32(c.b);
  w.Float32(c.a);
}

}  // namespace

RosTime ToRosTime(double t) {
  const double sec = std::floor(std::max(0.0, t));
  return {static_cast<std::int32_t>(sec),
          static_cast<std::uint32_t>(
              std::min(999999999.0, std::round((std::max(0.0, t) - sec) * 1e9)))};
}

double FromRosTime(RosTime time) {
  return static_cast<double>(time.sec) + 1e-9 * static_cast<double>(time.nanosec);
}

Quaternion QuaternionOfYaw(double yaw) {
  // A rotation by yaw about z: q = (0, 0, sin(ψ/2), cos(ψ/2)).
  return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

double YawOf(const Quaternion& q) {
  // The z-y-x Euler yaw of a unit quaternion.
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

MessageType PointCloud2Type() {
  return {"sensor_msgs/msg/PointCloud2",
          Compose("std_msgs/Header header\nuint32 height\nuint32 width\n"
                  "sensor_msgs/PointField[] fields\nbool is_bigendian\nuint32 point_step\n"
                  "uint32 row_step\nuint8[] data\nbool is_dense\n",
                  {kHeaderDeps[0], kHeaderDeps[1], {"sensor_msgs/PointField", kPointField}})};
}

MessageType OdometryType() {
  return {
      "nav_msgs/msg/Odometry",
      Compose("std_msgs/Header header\nstring child_frame_id\n"
              "geometry_msgs/PoseWithCovariance pose\ngeometry_msgs/TwistWithCovariance twist\n",
              {kHeaderDeps[0],
               kHeaderDeps[1],
               {"geometry_msgs/PoseWithCovariance", kPoseWithCovariance},
               {"geometry_msgs/Pose", kPose},
               {"geometry_msgs/Point", kPoint},
               {"geometry_msgs/Quaternion", kQuaternion},
               {"geometry_msgs/TwistWithCovariance", kTwistWithCovariance},
               {"geometry_msgs/Twist", kTwist},
               {"geometry_msgs/Vector3", kPoint}})};
}

MessageType TfMessageType() {
  return {"tf2_msgs/msg/TFMessage", Compose("geometry_msgs/TransformStamped[] transforms\n",
                                            {{"geometry_msgs/TransformStamped", kTransformStamped},
                                             kHeaderDeps[0],
                                             kHeaderDeps[1],
                                             {"geometry_msgs/Transform", kTransform},
                                             {"geometry_msgs/Vector3", kPoint},
                                             {"geometry_msgs/Quaternion", kQuaternion}})};
}

MessageType TrajectoryType() {
  return {"autoware_auto_planning_msgs/msg/Trajectory",
          Compose("std_msgs/Header header\nautoware_auto_planning_msgs/TrajectoryPoint[] points\n",
                  {kHeaderDeps[0],
                   kHeaderDeps[1],
                   {"autoware_auto_planning_msgs/TrajectoryPoint", kTrajectoryPoint},
                   {"builtin_interfaces/Duration", kTime},
                   {"geometry_msgs/Pose", kPose},
                   {"geometry_msgs/Point", kPoint},
                   {"geometry_msgs/Quaternion", kQuaternion}})};
}

MessageType AckermannCommandType() {
  return {"autoware_auto_control_msgs/msg/AckermannControlCommand",
          Compose("builtin_interfaces/Time stamp\n"
                  "autoware_auto_control_msgs/AckermannLateralCommand lateral\n"
                  "autoware_auto_control_msgs/LongitudinalCommand longitudinal\n",
                  {{"builtin_interfaces/Time", kTime},
                   {"autoware_auto_control_msgs/AckermannLateralCommand", kLateral},
                   {"autoware_auto_control_msgs/LongitudinalCommand", kLongitudinal}})};
}

MessageType MarkerArrayType() {
  return {"visualization_msgs/msg/MarkerArray", Compose("visualization_msgs/Marker[] markers\n",
                                                        {{"visualization_msgs/Marker", kMarker},
                                                         kHeaderDeps[0],
                                                         kHeaderDeps[1],
                                                         {"builtin_interfaces/Duration", kTime},
                                                         {"geometry_msgs/Pose", kPose},
                                                         {"geometry_msgs/Point", kPoint},
                                                         {"geometry_msgs/Quaternion", kQuaternion},
                                                         {"geometry_msgs/Vector3", kPoint},
                                                         {"std_msgs/ColorRGBA", kColor}})};
}

MessageType LaneOccupancyType() {
  return {"slipstream_msgs/msg/LaneOccupancy",
          Compose("# Non-ground points in the crop box counted per lane (the paper's l_i).\n"
                  "std_msgs/Header header\nuint32 outer\nuint32 center\nuint32 inner\n"
                  "# Perception wall time for this scan, s.\nfloat64 compute_time\n",
                  {kHeaderDeps[0], kHeaderDeps[1]})};
}

MessageType LaneDecisionType() {
  return {"slipstream_msgs/msg/LaneDecision",
          Compose("# The lane selector after one scan: outer, center, inner or optimized.\n"
                  "std_msgs/Header header\nstring selected_lane\n"
                  "# The lane the optimized line is in here (the one whose count decides).\n"
                  "string effective_lane\nstring reason\n"
                  "# The car ahead in the followed lane: gap (m) and estimated speed (m/s).\n"
                  "bool lead_present\nfloat64 lead_gap\nfloat64 lead_speed\n",
                  {kHeaderDeps[0], kHeaderDeps[1]})};
}

MessageType RaceScoreType() {
  return {"slipstream_msgs/msg/RaceScore",
          Compose("# The competition's score (RULE_EN.md): time = raw_time + penalties, s.\n"
                  "std_msgs/Header header\nfloat64 time\nfloat64 raw_time\n"
                  "float64 contact_penalty\nfloat64 track_limit_penalty\nbool has_finished\n"
                  "int32 contacts\nint32 overtakes\nint32 npcs\nfloat64 avg_speed\n"
                  "float64 peak_speed\nfloat64 distance\n",
                  {kHeaderDeps[0], kHeaderDeps[1]})};
}

namespace {

// What TrackedObject and PredictedObject share, then their own kinematics.
std::string Objects(std::string_view object_type, std::string_view kinematics_type,
                    std::string_view kinematics, bool predicted) {
  const std::string object = fmt::format(
      "unique_identifier_msgs/UUID object_id\nfloat32 existence_probability\n"
      "autoware_auto_perception_msgs/ObjectClassification[] classification\n"
      "{} kinematics\nautoware_auto_perception_msgs/Shape shape\n",
      kinematics_type);
  std::string out = fmt::format("std_msgs/Header header\n{}[] objects\n", object_type);
  const auto add = [&](std::string_view name, std::string_view text) {
    out += std::string(80, '=');
    out += fmt::format("\nMSG: {}\n{}", name, text);
  };
  add("std_msgs/Header", kHeader);
  add("builtin_interfaces/Time", kTime);
  add(object_type, object);
  add("unique_identifier_msgs/UUID", kUuid);
  add("autoware_auto_perception_msgs/ObjectClassification", kClassification);
  add(kinematics_type, kinematics);
  if (predicted) {
    add("autoware_auto_perception_msgs/PredictedPath", kPredictedPath);
    add("builtin_interfaces/Duration", kTime);
  }
  add("geometry_msgs/PoseWithCovariance", kPoseWithCovariance);
  add("geometry_msgs/Pose", kPose);
  add("geometry_msgs/Point", kPoint);
  add("geometry_msgs/Quaternion", kQuaternion);
  add("geometry_msgs/TwistWithCovariance", kTwistWithCovariance);
  add("geometry_msgs/Twist", kTwist);
  add("geometry_msgs/Vector3", kPoint);
  add("geometry_msgs/AccelWithCovariance", kAccelWithCovariance);
  add("geometry_msgs/Accel", kTwist);
  add("autoware_auto_perception_msgs/Shape", kShape);
  add("geometry_msgs/Polygon", kPolygon);
  add("geometry_msgs/Point32", kPoint32);
  return out;
}

void WriteCovariance(CdrWriter& w, double xx, double xy, double yy, double yawyaw) {
  // Row-major 6 × 6 over (x, y, z, rotation about x, y, z).
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      double v = 0.0;
      if (r == 0 && c == 0) v = xx;
      if ((r == 0 && c == 1) || (r == 1 && c == 0)) v = xy;
      if (r == 1 && c == 1) v = yy;
      if (r == 5 && c == 5) v = yawyaw;
      w.Float64(v);
    }
  }
}

// Everything of an object before its kinematics: UUID, existence, classification.
void WriteObjectHead(CdrWriter& w, const TrackedCar& car) {
  for (int b = 0; b < 16; ++b) {
    const std::uint32_t byte = b < 4 ? (car.id >> (8 * b)) & 0xffu : 0u;
    w.Uint8(static_cast<std::uint8_t>(byte));
  }
  w.Float32(1.0f);
  w.SequenceLength(1);
  w.Uint8(1);  // CAR
  w.Float32(1.0f);
}

void WritePoseTwistAccel(CdrWriter& w, const TrackedCar& car, bool with_orientation_flag) {
  WritePose(w, car.pose);
  WriteCovariance(w, car.var_x, car.cov_xy, car.var_y, car.var_yaw);
  if (with_orientation_flag) w.Uint8(2);  // AVAILABLE
  w.Float64(car.v_forward);
  w.Float64(car.v_left);
  for (int k = 0; k < 4; ++k) w.Float64(0.0);
  WriteCovariance(w, car.var_v_forward, 0.0, car.var_v_left, 0.0);
  for (int k = 0; k < 6; ++k) w.Float64(0.0);  // acceleration: not estimated
  for (int k = 0; k < 36; ++k) w.Float64(0.0);
}

void WriteShape(CdrWriter& w, const TrackedCar& car) {
  w.Uint8(0);  // BOUNDING_BOX
  w.SequenceLength(0);
  w.Float64(car.length);
  w.Float64(car.width);
  w.Float64(car.height);
}

}  // namespace

MessageType TrackedObjectsType() {
  return {
      "autoware_auto_perception_msgs/msg/TrackedObjects",
      Objects("autoware_auto_perception_msgs/TrackedObject",
              "autoware_auto_perception_msgs/TrackedObjectKinematics", kTrackedKinematics, false)};
}

MessageType PredictedObjectsType() {
  return {"autoware_auto_perception_msgs/msg/PredictedObjects",
          Objects("autoware_auto_perception_msgs/PredictedObject",
                  "autoware_auto_perception_msgs/PredictedObjectKinematics", kPredictedKinematics,
                  true)};
}

MessageType ClockType() {
  return {"rosgraph_msgs/msg/Clock",
          Compose("builtin_interfaces/Time clock\n", {{"builtin_interfaces/Time", kTime}})};
}

std::vector<MessageType> AllMessageTypes() {
  return {PointCloud2Type(),      OdometryType(),       TfMessageType(),        TrajectoryType(),
          AckermannCommandType(), MarkerArrayType(),    LaneOccupancyType(),    LaneDecisionType(),
          RaceScoreType(),        TrackedObjectsType(), PredictedObjectsType(), ClockType()};
}

namespace {

// TrackedObjects and PredictedObjects differ only in the kinematics' tail: is_stationary, or the
// predicted path.
void EncodeObjects(CdrWriter& w, double stamp, std::string_view frame_id,
                   const std::vector<TrackedCar>& cars, bool predicted) {
  w.Reset();
  WriteHeader(w, stamp, frame_id);
  w.SequenceLength(cars.size());
  for (const TrackedCar& car : cars) {
    WriteObjectHead(w, car);
    WritePoseTwistAccel(w, car, !predicted);
    if (predicted) {
      w.SequenceLength(1);
      const std::size_t n = std::min<std::size_t>(car.path.size(), 100);
      w.SequenceLength(n);
      for (std::size_t k = 0; k < n; ++k) WritePose(w, car.path[k]);
      WriteTime(w, car.time_step);
      w.Float32(1.0f);
    } else {
      w.Bool(false);  // is_stationary
    }
    WriteShape(w, car);
  }
}

}  // namespace

void EncodeTrackedObjects(CdrWriter& w, double stamp, std::string_view frame_id,
                          const std::vector<TrackedCar>& cars) {
  EncodeObjects(w, stamp, frame_id, cars, false);
}

void EncodePredictedObjects(CdrWriter& w, double stamp, std::string_view frame_id,
                            const std::vector<TrackedCar>& cars) {
  EncodeObjects(w, stamp, frame_id, cars, true);
}

void WritePointCloud2Head(CdrWriter& w, double stamp, std::string_view frame_id, std::size_t points,
                          std::span<const PointFieldSpec> fields, std::uint32_t step) {
  w.Reset();
  WriteHeader(w, stamp, frame_id);
  w.Uint32(1);
  w.Uint32(static_cast<std::uint32_t>(points));
  w.SequenceLength(fields.size());
  for (const PointFieldSpec& f : fields) {
    w.String(f.name);
    w.Uint32(f.offset);
    w.Uint8(f.datatype);
    w.Uint32(1);
  }
  w.Bool(false);
  w.Uint32(step);
  w.Uint32(static_cast<std::uint32_t>(step * points));
}

void EncodePointCloud2(CdrWriter& w, double stamp, std::string_view frame_id,
                       const std::vector<LabeledPoint>& points) {
  constexpr std::uint32_t kStep = 20;
  static_assert(sizeof(LabeledPoint) == kStep);
  constexpr PointFieldSpec kFields[] = {{"x", 0, 7},          {"y", 4, 7},     {"z", 8, 7},
                                        {"intensity", 12, 7}, {"ring", 16, 4}, {"ground", 18, 2},
                                        {"lane", 19, 2}};
  WritePointCloud2Head(w, stamp, frame_id, points.size(), kFields, kStep);
  // LabeledPoint's layout is the point layout (little endian, no padding).
  w.Bytes(reinterpret_cast<const std::uint8_t*>(points.data()), kStep * points.size());
  w.Bool(true);
}

void EncodeOdometry(CdrWriter& w, const msgs::Odometry& o, std::string_view frame_id,
                    std::string_view child_frame_id) {
  w.Reset();
  WriteHeader(w, o.stamp, frame_id);
  w.String(child_frame_id);
  WritePose(w, {o.x, o.y, o.z, o.yaw});
  for (int i = 0; i < 36; ++i) w.Float64(0.0);
  w.Float64(o.linear_x);
  w.Float64(o.linear_y);
  w.Float64(0.0);
  w.Float64(0.0);
  w.Float64(0.0);
  w.Float64(o.angular_z);
  for (int i = 0; i < 36; ++i) w.Float64(0.0);
}

void EncodeTfMessage(CdrWriter& w, const std::vector<Transform>& transforms) {
  w.Reset();
  w.SequenceLength(transforms.size());
  for (const Transform& t : transforms) {
    WriteHeader(w, t.stamp, t.parent);
    w.String(t.child);
    WritePose(w, t.pose);  // Vector3 translation + Quaternion rotation: the same eight float64
  }
}

void EncodeTrajectory(CdrWriter& w, const msgs::Trajectory& trajectory, std::string_view frame_id) {
  w.Reset();
  WriteHeader(w, trajectory.stamp, frame_id);
  w.SequenceLength(trajectory.points.size());
  double t = 0.0;
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const msgs::TrajectoryPoint& p = trajectory.points[i];
    if (i > 0) {
      // Time along the path at the mean speed of the segment (the points are `spacing` apart).
      const double v = 0.5 * (p.speed + trajectory.points[i - 1].speed);
      t += v > 0.1 ? trajectory.spacing / v : 0.0;
    }
    WriteTime(w, t);
    WritePose(w, {p.x, p.y, 0.0, p.yaw});
    w.Float32(static_cast<float>(p.speed));
    w.Float32(0.0f);
    w.Float32(static_cast<float>(p.acceleration));
    w.Float32(static_cast<float>(p.curvature * p.speed));
    w.Float32(0.0f);
    w.Float32(0.0f);
  }
}

void EncodeAckermannCommand(CdrWriter& w, const msgs::ControlCommand& c, double steering_rate,
                            double speed) {
  w.Reset();
  WriteTime(w, c.stamp);
  WriteTime(w, c.stamp);
  w.Float32(static_cast<float>(c.steering_angle));
  w.Float32(static_cast<float>(steering_rate));
  WriteTime(w, c.stamp);
  w.Float32(static_cast<float>(speed));
  w.Float32(static_cast<float>(c.acceleration));
  w.Float32(0.0f);
}

void EncodeClock(CdrWriter& w, double stamp) {
  w.Reset();
  WriteTime(w, stamp);
}

void EncodeMarkerArray(CdrWriter& w, double stamp, std::string_view frame_id,
                       const std::vector<Marker>& markers) {
  w.Reset();
  w.SequenceLength(markers.size());
  for (const Marker& m : markers) {
    WriteHeader(w, stamp, frame_id);
    w.String(m.ns);
    w.Int32(m.id);
    w.Int32(m.type);
    w.Int32(0);  // ADD
    WritePose(w, m.pose);
    w.Float64(m.scale_x);
    w.Float64(m.scale_y);
    w.Float64(m.scale_z);
    WriteColor(w, m.color);
    WriteTime(w, 0.0);  // lifetime 0: until replaced
    w.Bool(false);
    w.SequenceLength(m.points.size());
    for (const Pose& p : m.points) {
      w.Float64(p.x);
      w.Float64(p.y);
      w.Float64(p.z);
    }
    w.SequenceLength(0);
    w.String(m.text);
    w.String("");
    w.Bool(false);
  }
}

void EncodeLaneOccupancy(CdrWriter& w, double stamp, const std::array<int, 3>& counts,
                         double compute_time) {
  w.Reset();
  WriteHeader(w, stamp, "base_link");
  for (const int c : counts) w.Uint32(static_cast<std::uint32_t>(std::max(0, c)));
  w.Float64(compute_time);
}

void EncodeLaneDecision(CdrWriter& w, double stamp, std::string_view selected,
                        std::string_view effective, std::string_view reason, bool lead_present,
                        double lead_gap, double lead_speed) {
  w.Reset();
  WriteHeader(w, stamp, "base_link");
  w.String(selected);
  w.String(effective);
  w.String(reason);
  w.Bool(lead_present);
  w.Float64(lead_gap);
  w.Float64(lead_speed);
}

void EncodeRaceScore(CdrWriter& w, double stamp, const Score& s) {
  w.Reset();
  WriteHeader(w, stamp, "map");
  w.Float64(s.time);
  w.Float64(s.raw_time);
  w.Float64(s.contact_penalty);
  w.Float64(s.track_limit_penalty);
  w.Bool(s.has_finished);
  w.Int32(s.contacts);
  w.Int32(s.overtakes);
  w.Int32(s.npcs);
  w.Float64(s.avg_speed);
  w.Float64(s.peak_speed);
  w.Float64(s.distance);
}

std::uint64_t Nanoseconds(double seconds) {
  return seconds <= 0.0 ? 0 : static_cast<std::uint64_t>(std::llround(seconds * 1e9));
}

}  // namespace slipstream::ros2
