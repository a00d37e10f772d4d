#include "planning/race_lines.h"

#include "common/input_error.h"
#include "raceline/lap_time_search.h"
#include "raceline/min_time.h"
#include "track/lane.h"

namespace slipstream {

std::string Validate(const RaceLinesParams& p) {
  if (!(p.grip_scale > 0.0 && p.grip_scale <= 1.5)) return "grip_scale: must be in (0, 1.5]";
  if (!(p.speed_scale > 0.0 && p.speed_scale <= 1.5)) return "speed_scale: must be in (0, 1.5]";
  if (!(p.raceline_margin >= 0.0 && p.raceline_margin <= 10.0)) {
    return "raceline_margin: must be in [0, 10] m";
  }
  return {};
}

SpeedProfileParams LineLimits(const SpeedProfileParams& limits, const RaceLinesParams& params) {
  return ScaleGrip(limits, params.grip_scale);
}

RaceLines BuildRaceLines(const Track& track, const SpeedProfileParams& limits, double vehicle_width,
                         const RaceLinesParams& params) {
  RaceLines out;
  const LanePathOptions profile{.grip_scale = params.grip_scale, .speed_scale = params.speed_scale};
  const ThreeLaneOffsets offsets = WinningEntryLaneOffsets();
  out.layout = MakeLaneLayout(track, offsets);
  const std::array<Lane, 3> lanes = MakeThreeLanes(track, offsets);
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<Vec2> points;
    for (const LanePoint& p : lanes[i].Sample(track, 1.0)) points.push_back(p.position);
    out.paths[i] = MakeLanePath(track, ToString(static_cast<LaneId>(i)), points, limits, profile);
  }
  MinCurvatureOptions line;
  line.vehicle_width = vehicle_width;
  line.safety_margin = params.raceline_margin;
  const LapTimeSearchResult raceline = SearchLapTimeBlend(track, line, limits);
  if (!raceline.ok) throw InputError("optimized line: " + raceline.message);
  out.raceline_solve_time = raceline.solve_time;
  std::vector<Vec2> points = raceline.line.points;
  if (params.raceline_objective == RacelineObjective::kMinTime) {
    // Optimized for the car's full limits, as `raceline` does; the line's speed profile below is
    // then scaled by grip_scale like every other line's.
    MinTimeChoice choice =
        OptimizeMinimumTimeFromBlend(track, line, raceline.line, raceline.evaluation, limits);
    out.raceline_solve_time += choice.optimized.solve_time;
    if (choice.kept) points = std::move(choice.optimized.points);
  }
  out.paths[3] = MakeLanePath(track, "optimized", points, limits, profile);
  out.profile = LineLimits(limits, params);
  out.speed_scale = params.speed_scale;
  return out;
}

}  // namespace slipstream
