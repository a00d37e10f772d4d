#include "sim/simulation.h"

#include <chrono>
#include <cmath>
#include <random>

#include "sim/sensors.h"

namespace slipstream {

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

SimulationResult RunRace(const Track& track, const Scenario& scenario, EgoDriver& driver,
                         const RunOptions& options) {
  World world(track, scenario);
  std::vector<Vec2> npc_starts;
  for (std::size_t i = 0; i < world.NumNpcs(); ++i)
    npc_starts.push_back(world.NpcPoseOf(i).position);
  RaceJudge judge(track, world.EgoBaseLink(), npc_starts, scenario.contact_penalty);

  const double dt = 1.0 / scenario.physics_rate;
  const auto steps_per_odometry =
      std::max<long long>(1, std::llround(scenario.physics_rate / scenario.odometry_rate));
  const auto max_steps =
      static_cast<long long>(std::ceil(scenario.time_limit * scenario.physics_rate));
  std::uint64_t rng_state = scenario.seed;
  SimulationResult result;
  std::vector<Vec2> npc_positions(world.NumNpcs());
  const long long steps_per_scan =
      options.lidar
          ? std::max<long long>(
                1, std::llround(scenario.physics_rate / options.lidar->config().rotation_rate))
          : 0;
  for (long long step = 0; step < max_steps && !judge.Finished(); ++step) {
    if (options.stop_requested && options.stop_requested()) {
      result.interrupted = true;
      break;
    }
    if (options.lidar && step % steps_per_scan == 0) {
      const auto start = std::chrono::steady_clock::now();
      const LidarScan scan = options.lidar->Scan(
          world.Time(), EgoLidarPose(world, track), NpcLidarCars(world, track),
          scenario.seed ^ static_cast<std::uint64_t>(result.scans + 1) * 0x9E3779B97F4A7C15ull);
      result.lidar_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ++result.scans;
      if (options.on_scan) options.on_scan(scan, world);
      driver.OnPointCloud(scan.cloud);
    }
    if (step % steps_per_odometry == 0) {
      msgs::ControlCommand command =
          driver.Drive(MakeOdometry(world, scenario.odometry_noise, rng_state));
      command.stamp = world.Time();
      world.SetCommand(command);
    }
    const std::vector<ContactEvent> events = world.Step(dt);
    int ego_contacts = 0;
    for (const ContactEvent& e : events) {
      if (e.first == 0) ++ego_contacts;
      result.contacts.push_back(e);
    }
    if (step % steps_per_odometry == 0 || !events.empty()) {
      for (std::size_t i = 0; i < world.NumNpcs(); ++i)
        npc_positions[i] = world.NpcPoseOf(i).position;
      judge.UpdateNpcs(npc_positions);
    }
    judge.Update(world.Time(), dt, world.EgoBaseLink(), world.EgoFrenet(), world.EgoSpeed(),
                 ego_contacts);
    if (options.observer) options.observer(world);
  }
  result.sim_time = world.Time();
  result.score = judge.Score(world.Time());
  if (options.on_end) options.on_end(world);
  return result;
}

}  // namespace slipstream
