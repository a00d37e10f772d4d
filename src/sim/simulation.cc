#include "sim/simulation.h"

#include "sim/race_simulation.h"

namespace slipstream {

SimulationResult RunRace(const Track& track, const Scenario& scenario, EgoDriver& driver,
                         const RunOptions& options) {
  RaceSimulationHooks hooks;
  hooks.lidar = options.lidar;
  hooks.on_scan = options.on_scan;
  hooks.on_step = options.observer;
  hooks.stop_requested = options.stop_requested;
  RaceSimulation sim(track, scenario, hooks);
  while (!sim.Done()) {
    for (const LidarScan& scan : sim.scans()) driver.OnPointCloud(scan.cloud);
    sim.Advance(driver.Drive(sim.odometry()));
  }
  SimulationResult result;
  result.sim_time = sim.world().Time();
  result.score = sim.Score();
  result.contacts = sim.contacts();
  result.scans = sim.num_scans();
  result.lidar_seconds = sim.lidar_seconds();
  result.interrupted = sim.Interrupted();
  if (options.on_end) options.on_end(sim.world());
  return result;
}

}  // namespace slipstream
