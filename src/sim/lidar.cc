#include "sim/lidar.h"

#include <embree3/rtcore.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "common/check.h"
#include "geometry/angles.h"

namespace slipstream {
namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

// Body-to-world rotation: yaw about z, then nose-up pitch, then roll (right-hand about x).
Mat3 Rotation(double yaw, double pitch, double roll) {
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double cp = std::cos(-pitch), sp = std::sin(-pitch);  // nose up = negative about +y
  const double cr = std::cos(roll), sr = std::sin(roll);
  return {{{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
           {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
           {-sp, cp * sr, cp * cr}}};
}

Vec3 Apply(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

Vec3 ApplyTransposed(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
          m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
          m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
}

Mat3 Multiply(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

void Check(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  SLIPSTREAM_DEMAND(error == RTC_ERROR_NONE, "Embree error {} in {}", static_cast<int>(error),
                    what);
}

// Reflectivity of each surface kind, for the intensity (× the cosine of incidence).
constexpr float kReflectivity[4] = {0.25f, 0.35f, 0.6f, 0.85f};

}  // namespace

struct LidarSimulator::Embree {
  RTCDevice device = nullptr;
  RTCScene world = nullptr;  // static triangles
  RTCScene box = nullptr;    // unit box [-0.5, 0.5]^3
  RTCScene top = nullptr;    // world instance + car instances
  unsigned world_instance = 0;
  std::vector<unsigned> car_instances;
  std::vector<bool> car_enabled;
  std::vector<RTCRayHit> rays;  // scratch, reused across scans

  ~Embree() {
    if (top) rtcReleaseScene(top);
    if (box) rtcReleaseScene(box);
    if (world) rtcReleaseScene(world);
    if (device) rtcReleaseDevice(device);
  }
};

LidarSimulator::LidarSimulator(const Track& track, const LidarConfig& config,
                               const WorldMeshParams& mesh_params, int max_cars)
    : config_(config), embree_(std::make_unique<Embree>()), max_cars_(max_cars) {
  Embree& e = *embree_;
  // One thread: the scan is measured on one core, and the simulator parallelises over races.
  e.device = rtcNewDevice("threads=1");
  Check(e.device, "rtcNewDevice");

  const TriangleMesh mesh = BuildWorldMesh(track, mesh_params);
  kinds_ = mesh.kinds;
  e.world = rtcNewScene(e.device);
  RTCGeometry geom = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    vertices[3 * i] = static_cast<float>(mesh.vertices[i].x);
    vertices[3 * i + 1] = static_cast<float>(mesh.vertices[i].y);
    vertices[3 * i + 2] = static_cast<float>(mesh.vertices[i].z);
  }
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int j = 0; j < 3; ++j)
      indices[3 * i + static_cast<std::size_t>(j)] = mesh.triangles[i][static_cast<std::size_t>(j)];
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(e.world, geom);
  rtcReleaseGeometry(geom);
  rtcSetSceneBuildQuality(e.world, RTC_BUILD_QUALITY_HIGH);
  rtcCommitScene(e.world);

  // The unit box: 8 corners, 12 triangles.
  e.box = rtcNewScene(e.device);
  RTCGeometry cube = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* cv = static_cast<float*>(rtcSetNewGeometryBuffer(cube, RTC_BUFFER_TYPE_VERTEX, 0,
                                                         RTC_FORMAT_FLOAT3, 3 * sizeof(float), 8));
  for (int i = 0; i < 8; ++i) {
    cv[3 * i] = (i & 1) ? 0.5f : -0.5f;
    cv[3 * i + 1] = (i & 2) ? 0.5f : -0.5f;
    cv[3 * i + 2] = (i & 4) ? 0.5f : -0.5f;
  }
  constexpr unsigned kFaces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                      {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                      {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  auto* ci = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      cube, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 12));
  for (int f = 0; f < 12; ++f)
    for (int j = 0; j < 3; ++j) ci[3 * f + j] = kFaces[f][j];
  rtcCommitGeometry(cube);
  rtcAttachGeometry(e.box, cube);
  rtcReleaseGeometry(cube);
  rtcCommitScene(e.box);

  e.top = rtcNewScene(e.device);
  rtcSetSceneFlags(e.top, RTC_SCENE_FLAG_DYNAMIC);
  RTCGeometry world_instance = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(world_instance, e.world);
  const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  rtcSetGeometryTransform(world_instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
  rtcCommitGeometry(world_instance);
  e.world_instance = rtcAttachGeometry(e.top, world_instance);
  rtcReleaseGeometry(world_instance);
  for (int i = 0; i < max_cars; ++i) {
    RTCGeometry inst = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, e.box);
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
    rtcCommitGeometry(inst);
    e.car_instances.push_back(rtcAttachGeometry(e.top, inst));
    rtcDisableGeometry(inst);
    rtcReleaseGeometry(inst);
    e.car_enabled.push_back(false);
  }
  rtcCommitScene(e.top);
  Check(e.device, "building the LiDAR scene");
}

LidarSimulator::~LidarSimulator() = default;

LidarScan LidarSimulator::Scan(double stamp, const LidarPose& pose,
                               const std::vector<LidarCar>& cars, std::uint64_t seed) {
  Embree& e = *embree_;
  // Move the car boxes: scale to size, tilt with the road, stand them on it.
  const std::size_t used = std::min<std::size_t>(cars.size(), static_cast<std::size_t>(max_cars_));
  for (std::size_t i = 0; i < e.car_instances.size(); ++i) {
    RTCGeometry inst = rtcGetGeometry(e.top, e.car_instances[i]);
    if (i < used) {
      const LidarCar& car = cars[i];
      const Mat3 r = Rotation(car.yaw, car.pitch, car.roll);
      const Vec3 up = Apply(r, {0.0, 0.0, 1.0});
      const Vec3 c{car.position.x + up.x * 0.5 * car.height,
                   car.position.y + up.y * 0.5 * car.height,
                   car.position.z + up.z * 0.5 * car.height};
      const double scale[3] = {car.length, car.width, car.height};
      float xfm[12];
      for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row)
          xfm[col * 3 + row] = static_cast<float>(r[row][col] * scale[col]);
      xfm[9] = static_cast<float>(c.x);
      xfm[10] = static_cast<float>(c.y);
      xfm[11] = static_cast<float>(c.z);
      rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
      rtcCommitGeometry(inst);
      if (!e.car_enabled[i]) rtcEnableGeometry(inst);
      e.car_enabled[i] = true;
    } else if (e.car_enabled[i]) {
      rtcDisableGeometry(inst);
      e.car_enabled[i] = false;
    }
  }
  rtcCommitScene(e.top);

  LidarScan scan;
  scan.cloud.stamp = stamp;
  const int channels = config_.NumChannels();
  const int columns = config_.measurements_per_rotation;
  scan.rays = channels * columns;
  scan.cloud.points.reserve(static_cast<std::size_t>(scan.rays));
  scan.truth.reserve(static_cast<std::size_t>(scan.rays));

  std::vector<double> sin_el(static_cast<std::size_t>(channels)),
      cos_el(static_cast<std::size_t>(channels));
  for (int ch = 0; ch < channels; ++ch) {
    const double el = DegToRad(config_.channel_elevations_deg[static_cast<std::size_t>(ch)]);
    sin_el[static_cast<std::size_t>(ch)] = std::sin(el);
    cos_el[static_cast<std::size_t>(ch)] = std::cos(el);
  }
  const SensorMount& m = config_.mount;
  const Mat3 r_base_sensor = Rotation(m.yaw, m.pitch, m.roll);
  const auto sensor_pose = [&](double dt, Mat3& r_world_sensor, Vec3& origin) {
    const double yaw = pose.yaw + pose.yaw_rate * dt;
    const double travelled = pose.speed * dt;
    const Vec3 base{pose.position.x + travelled * std::cos(pose.yaw + 0.5 * pose.yaw_rate * dt),
                    pose.position.y + travelled * std::sin(pose.yaw + 0.5 * pose.yaw_rate * dt),
                    pose.position.z};
    const Mat3 r_world_base = Rotation(yaw, pose.pitch, pose.roll);
    r_world_sensor = Multiply(r_world_base, r_base_sensor);
    const Vec3 offset = Apply(r_world_base, {m.x, m.y, m.z});
    origin = {base.x + offset.x, base.y + offset.y, base.z + offset.z};
  };
  Mat3 r0;
  Vec3 o0;
  sensor_pose(0.0, r0, o0);

  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool noisy = config_.range_noise > 0.0 || config_.dropout > 0.0;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Rays of neighbouring columns are coherent: Embree traces them as packets.
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const double period = 1.0 / config_.rotation_rate;
  // Columns are cast in batches through the stream API, then read back in firing order (so noise
  // draws stay in the same order whatever the batch size).
  constexpr int kBatchColumns = 64;
  std::vector<RTCRayHit>& rays = embree_->rays;
  std::vector<Mat3> column_rotation(kBatchColumns);
  std::vector<Vec3> column_origin(kBatchColumns);
  for (int first = 0; first < columns; first += kBatchColumns) {
    const int batch = std::min(kBatchColumns, columns - first);
    rays.resize(static_cast<std::size_t>(batch * channels));
    for (int b = 0; b < batch; ++b) {
      const int col = first + b;
      Mat3& r = column_rotation[static_cast<std::size_t>(b)];
      Vec3& o = column_origin[static_cast<std::size_t>(b)];
      r = r0;
      o = o0;
      if (config_.motion_distortion) sensor_pose(period * col / columns, r, o);
      const double az = kTwoPi * col / columns;
      const double ca = std::cos(az), sa = std::sin(az);
      for (int ch = 0; ch < channels; ++ch) {
        const auto uch = static_cast<std::size_t>(ch);
        const Vec3 d = Apply(r, {cos_el[uch] * ca, cos_el[uch] * sa, sin_el[uch]});
        RTCRayHit& rh = rays[static_cast<std::size_t>(b * channels + ch)];
        rh.ray.org_x = static_cast<float>(o.x);
        rh.ray.org_y = static_cast<float>(o.y);
        rh.ray.org_z = static_cast<float>(o.z);
        rh.ray.dir_x = static_cast<float>(d.x);
        rh.ray.dir_y = static_cast<float>(d.y);
        rh.ray.dir_z = static_cast<float>(d.z);
        rh.ray.tnear = static_cast<float>(config_.min_range);
        rh.ray.tfar = static_cast<float>(config_.max_range);
        rh.ray.mask = 0xFFFFFFFFu;
        rh.ray.flags = 0;
        rh.ray.time = 0.0f;
        rh.ray.id = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      }
    }
    rtcIntersect1M(e.top, &context, rays.data(), static_cast<unsigned>(rays.size()),
                   sizeof(RTCRayHit));
    for (int b = 0; b < batch; ++b) {
      const int col = first + b;
      const double t_col = period * col / columns;
      const Vec3& o = column_origin[static_cast<std::size_t>(b)];
      for (int ch = 0; ch < channels; ++ch) {
        const RTCRayHit& rh = rays[static_cast<std::size_t>(b * channels + ch)];
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
        double range = rh.ray.tfar;
        if (noisy) {
          if (config_.dropout > 0.0 && unit(rng) < config_.dropout) continue;
          range += config_.range_noise * noise(rng);
          if (range < config_.min_range || range > config_.max_range) continue;
        }
        PointTruth truth;
        if (rh.hit.instID[0] == e.world_instance) {
          truth.kind = static_cast<PointTruth::Kind>(kinds_[rh.hit.primID]);
        } else {
          truth.kind = PointTruth::Kind::kCar;
          for (std::size_t i = 0; i < used; ++i) {
            if (e.car_instances[i] == rh.hit.instID[0]) truth.car_id = cars[i].id;
          }
        }
        const Vec3 d{rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z};
        const Vec3 hit{o.x + d.x * range, o.y + d.y * range, o.z + d.z * range};
        // In the sensor frame at the scan's start (with distortion, the points of later columns
        // carry the car's motion, as a real uncompensated sensor's do).
        const Vec3 p = ApplyTransposed(r0, {hit.x - o0.x, hit.y - o0.y, hit.z - o0.z});
        const double n_len = std::sqrt(rh.hit.Ng_x * rh.hit.Ng_x + rh.hit.Ng_y * rh.hit.Ng_y +
                                       rh.hit.Ng_z * rh.hit.Ng_z);
        const double cos_incidence =
            n_len > 0.0
                ? std::abs((rh.hit.Ng_x * d.x + rh.hit.Ng_y * d.y + rh.hit.Ng_z * d.z) / n_len)
                : 1.0;
        msgs::LidarPoint point;
        point.x = static_cast<float>(p.x);
        point.y = static_cast<float>(p.y);
        point.z = static_cast<float>(p.z);
        point.intensity =
            kReflectivity[static_cast<int>(truth.kind)] * static_cast<float>(cos_incidence);
        point.ring = static_cast<std::uint16_t>(ch);
        point.time = static_cast<float>(t_col);
        scan.cloud.points.push_back(point);
        scan.truth.push_back(truth);
      }
    }
  }
  return scan;
}

}  // namespace slipstream
