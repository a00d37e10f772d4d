#pragma once

#include <array>
#include <string>

#include "common/enum_names.h"
#include "perception/lane_classifier.h"
#include "planning/lane_path.h"
#include "raceline/speed_profile.h"
#include "track/track.h"

namespace slipstream {

/// How the optimized line is made (`slipstream raceline --objective`).
enum class RacelineObjective {
  kLapTime,  ///< the fastest minimum-curvature / shortest-path blend
  kMinTime,  ///< from that blend, the lap time minimized over the line (kept only if faster)
};
inline constexpr EnumNames<RacelineObjective, 2> kRacelineObjectiveNames{
    {{RacelineObjective::kLapTime, "lap-time"}, {RacelineObjective::kMinTime, "min-time"}}};

/// What a line's speed profile knows of the car.
enum class SpeedModel {
  kPointMass,  ///< a point mass on the friction ellipse (raceline/speed_profile.h)
  kEnvelope,   ///< the car's own g-g-v envelope, from its single-track model (sim/steady_state.h)
};
inline constexpr EnumNames<SpeedModel, 2> kSpeedModelNames{
    {{SpeedModel::kPointMass, "point-mass"}, {SpeedModel::kEnvelope, "envelope"}}};

/// How the planner's four lines are made from the track and the car.
struct RaceLinesParams {
  SpeedModel speed_model = SpeedModel::kPointMass;
  /// Each line's speed profile uses the tires' grip times this: with the point mass its friction,
  /// cornering headroom for what the point mass does not know (per-axle saturation, the side
  /// slip's drag, the controller's tracking error); with the envelope the fraction of it the plan
  /// uses (SpeedProfileParams::envelope_fraction). The straights still reach the top speed.
  double grip_scale = 0.8;
  /// The planned speed is each line's profile times this.
  double speed_scale = 1.0;
  /// m the optimized line keeps from the lane corridor's edges, beyond half the car's width.
  double raceline_margin = 1.0;
  RacelineObjective raceline_objective = RacelineObjective::kLapTime;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("speed_model", speed_model, kSpeedModelNames);
    a.Visit("grip_scale", grip_scale);
    a.Visit("speed_scale", speed_scale);
    a.Visit("raceline_margin", raceline_margin);
    a.Visit("raceline_objective", raceline_objective, kRacelineObjectiveNames);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const RaceLinesParams& params);

/// The four lines the planner chooses from (indexed by EgoLane: outer, center, inner, optimized)
/// with their speed profiles, and the lane layout perception classifies points against.
struct RaceLines {
  std::array<LanePath, 4> paths;
  LaneLayout layout;
  double raceline_solve_time = 0.0;  ///< s, the optimized line's search
  /// The limits the lines' speed profiles were computed with (the car's, friction × grip_scale)
  /// and the scale on their speeds: a planner that bends a line uses them for the bent one.
  SpeedProfileParams profile;
  double speed_scale = 1.0;
};

/// The limits a line's speed profile is computed with: the car's, with its friction × grip_scale.
SpeedProfileParams LineLimits(const SpeedProfileParams& limits, const RaceLinesParams& params);

/// The winning entry's three lanes and a lap-time raceline for `track` and the car's limits.
/// Throws InputError when a line is not drivable.
RaceLines BuildRaceLines(const Track& track, const SpeedProfileParams& limits, double vehicle_width,
                         const RaceLinesParams& params);

}  // namespace slipstream
