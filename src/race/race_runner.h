#pragma once

#include <functional>
#include <string>
#include <vector>

#include "io/scenario_yaml.h"
#include "planning/race_lines.h"
#include "race/race_config.h"
#include "race/race_recorder.h"
#include "race/race_summary.h"
#include "sim/simulation.h"
#include "stack/agent.h"

namespace slipstream {

/// One run of the stack through a scenario, and what its parts did.
struct StackRun {
  SimulationResult result;
  LatencyStats perception, control;
  int lane_switches = 0;
  int blocked_scans = 0;
  int qp_not_converged = 0;
  double mean_qp_iterations = 0.0;
  ErrorStats lateral_error, heading_error;  ///< the true car against its published trajectory
  FaultCounts injected;                     ///< the faults the run had
  DegradedModeCounts degraded;              ///< what the stack did about them
  double wall = 0.0;                        ///< s
};

/// What may watch a run: the agent's side (the recorder, a benchmark's recorder), the world after
/// every physics step, and a stop request (Ctrl-C) asked before every step.
struct StackRunHooks {
  AgentObserver* observer = nullptr;
  StepObserver on_step;
  std::function<bool()> stop_requested;
};

/// Races `scenario` with the stack (`params` on `lines`) driving the ego through the simulator's
/// sensors, a LiDAR of `lidar` (shared by the runs of one race, built once), with `faults`
/// injected between the simulator and the stack (seeded with the scenario's seed).
StackRun RunStack(const Track& track, const Scenario& scenario, const RaceLines& lines,
                  const StackParams& params, LidarSimulator& lidar, const StackRunHooks& hooks = {},
                  const FaultConfig& faults = {});

/// Races `scenario` with `driver` (not the stack) driving the ego: an external stack
/// (`race --driver ros2`). The result and wall time only; the hooks' on_step and stop as above.
StackRun RunDriver(const Track& track, const Scenario& scenario, EgoDriver& driver,
                   LidarSimulator& lidar, const StackRunHooks& hooks = {});

/// The stack's lines for a race with `config` (as RunRaceWithFreeLap makes them without a
/// cache): what `stack --ros2` plans on, so that it drives as the in-process stack does.
RaceLines RaceLinesFor(const LoadedScenario& loaded, const RaceConfig& config);

/// How `slipstream race` runs a race beside its free lap.
struct RaceOptions {
  /// The scenario: a built-in name or a file (its references resolve beside it).
  std::string scenario = "aichallenge2021-train";
  bool no_npcs = false;  ///< the free lap alone (with its logs)
  /// A directory of free laps and lines shared with other races (empty: none). Not used for the
  /// free lap with no_npcs (it is the run, with its logs) or a measured latency (not repeatable).
  std::string cache_dir;
  RaceLogPaths logs;
  /// Where the logged run's messages also go as they are made (`race --ros2`); none when null.
  MessageSink* live = nullptr;
  /// Drives the race (with no_npcs: the free lap, which is then the run) instead of the stack;
  /// the free lap beside a race stays the configured stack's. Faults are not injected into it.
  EgoDriver* driver = nullptr;
  std::function<bool()> stop_requested;
};

/// Races the scenario with `config` and runs (or reads from the cache) the free lap of the same
/// car and stack alone from the same start; the logs record the race (the free lap with
/// no_npcs). The config's faults are the race's; the free lap runs without them (it is the
/// reference their cost is measured against), but for no_npcs, where it is the run. Throws
/// InputError for a line that is not drivable or a log that cannot be written.
RaceSummary RunRaceWithFreeLap(const LoadedScenario& loaded, const RaceConfig& config,
                               const RaceOptions& options);

}  // namespace slipstream
