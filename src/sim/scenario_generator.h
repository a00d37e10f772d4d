#pragma once

#include <cstdint>
#include <optional>

#include "sim/scenario_spec.h"
#include "track/track.h"

namespace slipstream {

/// The distribution of "unknown NPC" scenarios (like the competition's online evaluation, whose
/// routes the teams never saw). Every draw comes from a generator seeded with `seed`.
struct ScenarioDistribution {
  /// NPC lines, m from the centerline toward the inside (the training NPCs' measured offsets).
  double inner_offset = 4.5;
  double center_offset = 0.0;
  double outer_offset = -5.0;
  double min_speed = 30.0;  ///< m/s, uniform
  double max_speed = 48.0;
  double start_speed = 5.0;               ///< m/s at the grid, ramping up over `ramp_length`
  double ramp_length = 100.0;             ///< m
  double speed_change_probability = 0.5;  ///< one change of speed somewhere on the lap
  double lane_change_probability = 0.4;   ///< one lane change to a neighbouring line
  double lane_change_length = 150.0;      ///< m
  double laps = 1.3;                      ///< route length (the training routes: a lap + ~320 m)
  /// m, box to box: NPCs on their routes never come closer (a faster car drawn behind a slower one
  /// in its line, or a lane change into a car, would hit it, and an NPC whose front touches a car
  /// stops for good, a wreck on the racing line). A draw that breaks it is drawn again.
  double min_npc_gap = 1.0;
  int max_draws = 1000;  ///< draws before GenerateScenario gives up (throws)
};

/// Where two NPCs of a scenario first come within a gap of each other.
struct NpcMeeting {
  double time = 0.0;  ///< s from the start
  int first = 0;      ///< index into ScenarioSpec::npcs
  int second = 0;
};

/// Moves the scenario's lane-route NPCs along their routes from t = 0 as the simulator does (at
/// 50 Hz: cars at most 18 m/s apart close 0.36 m a step, under any gap of 1 m) until the last route
/// ends or `horizon` s, and returns the first time two of them come within `gap` m of each other
/// (their boxes grown by gap / 2 on every side touch), if they do. NPCs with CSV routes are
/// skipped.
std::optional<NpcMeeting> FirstNpcMeeting(const Track& track, const ScenarioSpec& spec, double gap,
                                          double horizon);

/// Five NPCs on the training grid (front row inner/center/outer 16 m ahead of the ego, rear row
/// inner/center 1.2 m ahead), each with a speed drawn from [min, max], maybe a later speed change
/// and maybe a lane change at a uniform distance in [300, 3500] m. The ego starts where it did in
/// the training scenario (outermost, rear row). Draws until the NPCs keep `min_npc_gap` apart over
/// the whole race (FirstNpcMeeting over the time limit); throws std::runtime_error after
/// `max_draws`. Same seed → same scenario.
ScenarioSpec GenerateScenario(const Track& track, std::uint64_t seed,
                              const ScenarioDistribution& dist = {});

}  // namespace slipstream
