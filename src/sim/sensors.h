#pragma once

#include <cstdint>
#include <vector>

#include "msgs/odometry.h"
#include "sim/lidar.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "track/track.h"

namespace slipstream {

/// The scanning pose of the ego (base_link on the road, tilted with it) for the LiDAR.
LidarPose EgoLidarPose(const World& world, const Track& track);
/// The NPCs as boxes on the road for the LiDAR (ids 1..n, the NPCs' indices + 1).
std::vector<LidarCar> NpcLidarCars(const World& world, const Track& track);

/// The ego's localization as the competition's GNSS localizer gave it: ground truth at base_link,
/// plus the scenario's Gaussian noise drawn from `rng_state` (advanced).
msgs::Odometry MakeOdometry(const World& world, const OdometryNoise& noise,
                            std::uint64_t& rng_state);

}  // namespace slipstream
