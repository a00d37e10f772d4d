#include "sim/sensors.h"

#include <cmath>
#include <random>

namespace slipstream {

LidarPose EgoLidarPose(const World& world, const Track& track) {
  const Vec2 base = world.EgoBaseLink();
  const FrenetPoint& f = world.EgoFrenet();
  const RoadAngles road = world.EgoRoad();
  LidarPose pose;
  pose.position = {base.x, base.y, track.SurfaceHeight(f.s, f.d)};
  pose.yaw = world.Ego().yaw;
  pose.roll = road.roll;
  pose.pitch = road.pitch;
  pose.speed = world.Ego().vx;
  pose.yaw_rate = world.Ego().yaw_rate;
  return pose;
}

std::vector<LidarCar> NpcLidarCars(const World& world, const Track& track) {
  std::vector<LidarCar> cars;
  cars.reserve(world.NumNpcs());
  for (std::size_t i = 0; i < world.NumNpcs(); ++i) {
    const NpcPose& pose = world.NpcPoseOf(i);
    const OrientedBox box = world.NpcBox(i);
    // At a crossing the hint keeps the car on its own pass (and level).
    const FrenetPoint f = track.crossings().empty()
                              ? track.ToFrenet(pose.position)
                              : track.ToFrenet(pose.position, world.NpcTrackS(i));
    const RoadAngles road = RoadUnder(track, f.s, pose.yaw);
    LidarCar car;
    car.position = {pose.position.x, pose.position.y, track.SurfaceHeight(f.s, f.d)};
    car.yaw = pose.yaw;
    car.roll = road.roll;
    car.pitch = road.pitch;
    car.length = 2.0 * box.half_length;
    car.width = 2.0 * box.half_width;
    car.id = static_cast<int>(i) + 1;
    cars.push_back(car);
  }
  return cars;
}

msgs::Odometry MakeOdometry(const World& world, const OdometryNoise& noise,
                            std::uint64_t& rng_state) {
  const Vec2 base = world.EgoBaseLink();
  const VehicleState& ego = world.Ego();
  msgs::Odometry odom;
  odom.stamp = world.Time();
  odom.x = base.x;
  odom.y = base.y;
  odom.yaw = ego.yaw;
  // base_link's velocity: the CG's minus the yaw rate times the lever arm lr.
  odom.linear_x = ego.vx;
  odom.linear_y = ego.vy - ego.yaw_rate * world.EgoParams().cg_to_rear_axle;
  odom.angular_z = ego.yaw_rate;
  if (noise.position > 0.0 || noise.yaw > 0.0 || noise.speed > 0.0) {
    // A fresh generator from the carried state per message: deterministic, independent of how many
    // numbers a distribution happens to draw.
    std::mt19937_64 rng(rng_state);
    rng_state = rng();
    std::normal_distribution<double> unit(0.0, 1.0);
    odom.x += noise.position * unit(rng);
    odom.y += noise.position * unit(rng);
    odom.yaw += noise.yaw * unit(rng);
    odom.linear_x += noise.speed * unit(rng);
  }
  return odom;
}

}  // namespace slipstream
