#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "race/faults.h"
#include "sim/race_judge.h"
#include "stack/degraded_mode.h"

namespace slipstream {

/// A compute time's distribution over a race, s.
struct LatencyStats {
  double mean = 0.0, p99 = 0.0, max = 0.0;
  int samples = 0;
};

/// The mean, 99th percentile (nearest rank below) and maximum of `values`.
LatencyStats Summarize(std::vector<double> values);

/// How far the car was from what it was asked to drive over a race: the mean, 95th percentile
/// (nearest rank below) and maximum of the absolute values, one per control step.
struct ErrorStats {
  double mean = 0.0, p95 = 0.0, max = 0.0;
};
ErrorStats SummarizeAbsolute(std::vector<double> values);

/// One of the ego's contacts: when it began, with which car, where (the map frame's contact point).
struct ContactRecord {
  double time = 0.0;        ///< s
  std::string car;          ///< the NPC's scenario name
  double x = 0.0, y = 0.0;  ///< m
};

/// What a race gave: the competition's score, the free lap of the same car and stack alone, what
/// it was raced with and how its parts did. `race --json` prints it (ToJson), `sweep` reads it
/// back from its children (RaceSummaryFromJson), `race` prints it as a table (PrintRaceSummary).
struct RaceSummary {
  RaceScore score;
  std::vector<ContactRecord> contact_events;  ///< the ego's contacts, in order (score.contacts)
  bool free_lap_finished = false;
  double free_lap_time = 0.0;           ///< s; meaningful when free_lap_finished
  std::optional<bool> free_lap_cached;  ///< set when a cache was asked for
  bool no_npcs = false;                 ///< the run was the free lap alone

  // What it was raced with (from the scenario and the config).
  std::string scenario;
  std::string config;  ///< the config's name (a preset or a file)
  std::string strategy, controller, solver, lidar, mpc_model, nudge;
  double grip_scale = 0.0;
  std::string differences;  ///< the keys that differ from the paper stack's defaults

  // Perception: the latency to the planner (the configured one, or measured), the planner's scans.
  LatencyStats perception_latency;
  bool latency_measured = false;
  int lane_switches = 0;
  int blocked_scans = 0;

  // Control: the trajectory publisher's and controller's compute per step.
  LatencyStats control_latency;
  double mean_qp_iterations = 0.0;
  int qp_not_converged = 0;
  /// The true car (the simulator's base link and heading) against the trajectory the stack had
  /// last published, at every control step of the race once the car first reached 10 m/s (the
  /// launch from a grid slot beside the line is not tracking): m from its path, rad from its
  /// heading.
  ErrorStats lateral_error, heading_error;

  // Faults (race/faults.h): what was injected into the race and what the stack did about it.
  FaultCounts faults_injected;
  DegradedModeCounts faults_handled;

  double raceline_solve_time = 0.0;  ///< s of wall time (0 when the lines came from the cache)
  double sim_time = 0.0;             ///< s simulated in the race
  double wall_time = 0.0;            ///< s of wall time for the race and the free lap it ran
  double free_lap_sim_time = 0.0;    ///< s simulated in the free lap, when it was run here
  bool interrupted = false;
  std::vector<std::pair<std::string, std::string>> files;  ///< (kind, path) written

  /// race time / free lap time; 0 when the free lap did not finish.
  double TimeOverFreeLap() const;
};

/// The `race --json` object (docs/formats.md): the score keys of `sim --json`, freeLapTime,
/// timeOverFreeLap, what it was raced with, and the perception, control and faults objects.
nlohmann::ordered_json ToJson(const RaceSummary& summary);

/// Reads ToJson's object back; throws InputError naming the first key missing or of the wrong
/// type. Keys it does not know are ignored (a newer writer's).
RaceSummary RaceSummaryFromJson(const nlohmann::json& json);

/// The table `slipstream race` prints.
void PrintRaceSummary(const RaceSummary& summary);

}  // namespace slipstream
