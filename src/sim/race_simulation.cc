#include "sim/race_simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim/sensors.h"

namespace slipstream {

std::vector<Vec2> RaceSimulation::NpcStarts(const World& world) {
  std::vector<Vec2> starts;
  for (std::size_t i = 0; i < world.NumNpcs(); ++i) starts.push_back(world.NpcPoseOf(i).position);
  return starts;
}

RaceSimulation::RaceSimulation(const Track& track, const Scenario& scenario,
                               const RaceSimulationHooks& hooks)
    : track_(&track),
      scenario_(scenario),
      hooks_(hooks),
      world_(track, scenario_),
      judge_(track, world_.EgoBaseLink(), NpcStarts(world_), scenario.contact_penalty),
      dt_(1.0 / scenario.physics_rate),
      steps_per_odometry_(
          std::max<std::int64_t>(1, std::llround(scenario.physics_rate / scenario.odometry_rate))),
      max_steps_(static_cast<std::int64_t>(std::ceil(scenario.time_limit * scenario.physics_rate))),
      steps_per_scan_(
          hooks.lidar ? std::max<std::int64_t>(1, std::llround(scenario.physics_rate /
                                                               hooks.lidar->config().rotation_rate))
                      : 0),
      odometry_rng_(scenario.seed),
      npc_positions_(world_.NumNpcs()) {
  BeginStep();
}

void RaceSimulation::BeginStep() {
  if (step_ >= max_steps_ || judge_.Finished()) {
    done_ = true;
    return;
  }
  if (hooks_.stop_requested && hooks_.stop_requested()) {
    interrupted_ = done_ = true;
    return;
  }
  if (hooks_.lidar && step_ % steps_per_scan_ == 0) {
    const auto start = std::chrono::steady_clock::now();
    ++num_scans_;
    // Each scan's noise from its own seed: the same scan whatever the driver did with the last.
    LidarScan scan = hooks_.lidar->Scan(
        world_.Time(), EgoLidarPose(world_, *track_), NpcLidarCars(world_, *track_),
        scenario_.seed ^ static_cast<std::uint64_t>(num_scans_) * 0x9E3779B97F4A7C15ull);
    lidar_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (hooks_.on_scan) hooks_.on_scan(scan, world_);
    scans_.push_back(std::move(scan));
  }
  if (step_ % steps_per_odometry_ == 0) {
    odometry_ = MakeOdometry(world_, scenario_.odometry_noise, odometry_rng_);
  }
}

void RaceSimulation::Advance(const msgs::ControlCommand& command) {
  scans_.clear();
  msgs::ControlCommand stamped = command;
  stamped.stamp = world_.Time();
  world_.SetCommand(stamped);
  do {
    const bool odometry_step = step_ % steps_per_odometry_ == 0;
    const std::vector<ContactEvent> events = world_.Step(dt_);
    int ego_contacts = 0;
    for (const ContactEvent& e : events) {
      if (e.first == 0) ++ego_contacts;
      contacts_.push_back(e);
    }
    // The NPCs' progress at the odometry rate, and at every contact (the overtakes count).
    if (odometry_step || !events.empty()) {
      for (std::size_t i = 0; i < world_.NumNpcs(); ++i)
        npc_positions_[i] = world_.NpcPoseOf(i).position;
      judge_.UpdateNpcs(npc_positions_);
    }
    judge_.Update(world_.Time(), dt_, world_.EgoBaseLink(), world_.EgoFrenet(), world_.EgoSpeed(),
                  ego_contacts);
    if (hooks_.on_step) hooks_.on_step(world_);
    ++step_;
    BeginStep();
  } while (!done_ && step_ % steps_per_odometry_ != 0);
}

}  // namespace slipstream
