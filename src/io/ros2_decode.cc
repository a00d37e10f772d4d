#include "io/ros2_decode.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "common/input_error.h"
#include "io/cdr_reader.h"
#include "io/ros2_messages.h"

namespace slipstream::ros2 {
namespace {

constexpr std::uint8_t kUint16 = 4, kFloat32 = 7;

double ReadTime(CdrReader& r) {
  RosTime t;
  t.sec = r.Int32();
  t.nanosec = r.Uint32();
  return FromRosTime(t);
}

}  // namespace

void EncodeSensorPointCloud2(CdrWriter& w, const msgs::PointCloud& cloud) {
  constexpr std::uint32_t kStep = 24;
  constexpr PointFieldSpec kFields[] = {{"x", 0, kFloat32},     {"y", 4, kFloat32},
                                        {"z", 8, kFloat32},     {"intensity", 12, kFloat32},
                                        {"time", 16, kFloat32}, {"ring", 20, kUint16}};
  WritePointCloud2Head(w, cloud.stamp, cloud.frame_id, cloud.points.size(), kFields, kStep);
  std::vector<std::uint8_t> data(kStep * cloud.points.size(), 0);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const msgs::LidarPoint& p = cloud.points[i];
    std::uint8_t* at = data.data() + kStep * i;
    std::memcpy(at + 0, &p.x, 4);
    std::memcpy(at + 4, &p.y, 4);
    std::memcpy(at + 8, &p.z, 4);
    std::memcpy(at + 12, &p.intensity, 4);
    std::memcpy(at + 16, &p.time, 4);
    std::memcpy(at + 20, &p.ring, 2);
  }
  w.Bytes(data.data(), data.size());
  w.Bool(true);
}

msgs::PointCloud DecodePointCloud2(const std::vector<std::uint8_t>& cdr, std::string_view what) {
  CdrReader r(cdr.data(), cdr.size(), what);
  msgs::PointCloud cloud;
  cloud.stamp = ReadTime(r);
  cloud.frame_id = r.String();
  const std::uint32_t height = r.Uint32(), width = r.Uint32();
  struct Field {
    std::uint32_t offset = 0;
    std::uint8_t datatype = 0;
  };
  std::optional<Field> x, y, z, intensity, ring, time;
  const std::size_t fields = r.SequenceLength(4 + 4 + 1 + 4);
  for (std::size_t i = 0; i < fields; ++i) {
    const std::string name = r.String();
    Field f;
    f.offset = r.Uint32();
    f.datatype = r.Uint8();
    r.Uint32();  // count
    if (name == "x") x = f;
    if (name == "y") y = f;
    if (name == "z") z = f;
    if (name == "intensity") intensity = f;
    if (name == "ring") ring = f;
    if (name == "time" || name == "t") time = f;
  }
  if (r.Bool()) throw InputError(fmt::format("{}: a big-endian cloud (is_bigendian)", what));
  const std::uint32_t step = r.Uint32();
  r.Uint32();  // row_step
  const std::size_t size = r.SequenceLength(1);
  const std::uint8_t* data = r.Take(size);
  const auto need = [&](const std::optional<Field>& f, std::uint8_t type, std::string_view name,
                        std::uint32_t bytes) {
    if (!f) return;
    if (f->datatype != type || f->offset + bytes > step) {
      throw InputError(fmt::format("{}: field '{}' is not {} within point_step {}", what, name,
                                   type == kFloat32 ? "FLOAT32" : "UINT16", step));
    }
  };
  if (!x || !y || !z) throw InputError(fmt::format("{}: a cloud without x, y and z", what));
  need(x, kFloat32, "x", 4);
  need(y, kFloat32, "y", 4);
  need(z, kFloat32, "z", 4);
  need(intensity, kFloat32, "intensity", 4);
  need(ring, kUint16, "ring", 2);
  need(time, kFloat32, "time", 4);
  const std::size_t n = static_cast<std::size_t>(height) * width;
  if (step == 0 || n > size / step) {
    throw InputError(fmt::format("{}: {} x {} points of {} bytes in {} bytes of data", what, height,
                                 width, step, size));
  }
  cloud.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* at = data + step * i;
    msgs::LidarPoint& p = cloud.points[i];
    std::memcpy(&p.x, at + x->offset, 4);
    std::memcpy(&p.y, at + y->offset, 4);
    std::memcpy(&p.z, at + z->offset, 4);
    if (intensity) std::memcpy(&p.intensity, at + intensity->offset, 4);
    if (ring) std::memcpy(&p.ring, at + ring->offset, 2);
    if (time) std::memcpy(&p.time, at + time->offset, 4);
  }
  return cloud;
}

msgs::Odometry DecodeOdometry(const std::vector<std::uint8_t>& cdr, std::string_view what) {
  CdrReader r(cdr.data(), cdr.size(), what);
  msgs::Odometry o;
  o.stamp = ReadTime(r);
  r.String();  // frame_id
  r.String();  // child_frame_id
  o.x = r.Float64();
  o.y = r.Float64();
  o.z = r.Float64();
  Quaternion q;
  q.x = r.Float64();
  q.y = r.Float64();
  q.z = r.Float64();
  q.w = r.Float64();
  o.yaw = YawOf(q);
  for (int i = 0; i < 36; ++i) r.Float64();
  o.linear_x = r.Float64();
  o.linear_y = r.Float64();
  r.Float64();
  r.Float64();
  r.Float64();
  o.angular_z = r.Float64();
  for (int i = 0; i < 36; ++i) r.Float64();
  if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.yaw) ||
      !std::isfinite(o.linear_x) || !std::isfinite(o.linear_y) || !std::isfinite(o.angular_z)) {
    throw InputError(fmt::format("{}: odometry with a value that is not finite", what));
  }
  return o;
}

msgs::ControlCommand DecodeAckermannCommand(const std::vector<std::uint8_t>& cdr,
                                            std::string_view what) {
  CdrReader r(cdr.data(), cdr.size(), what);
  msgs::ControlCommand c;
  c.stamp = ReadTime(r);
  ReadTime(r);  // lateral.stamp
  c.steering_angle = r.Float32();
  r.Float32();  // steering_tire_rotation_rate
  ReadTime(r);  // longitudinal.stamp
  r.Float32();  // speed
  c.acceleration = r.Float32();
  r.Float32();  // jerk
  return c;
}

double OverTheWire(double stamp) { return FromRosTime(ToRosTime(stamp)); }

msgs::Odometry OverTheWire(const msgs::Odometry& odometry) {
  msgs::Odometry o = odometry;
  o.stamp = OverTheWire(o.stamp);
  o.yaw = YawOf(QuaternionOfYaw(o.yaw));
  return o;
}

msgs::ControlCommand OverTheWire(const msgs::ControlCommand& command) {
  msgs::ControlCommand c = command;
  c.stamp = OverTheWire(c.stamp);
  c.steering_angle = static_cast<float>(c.steering_angle);
  c.acceleration = static_cast<float>(c.acceleration);
  return c;
}

}  // namespace slipstream::ros2
