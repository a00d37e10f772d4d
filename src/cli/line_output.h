#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "planning/race_lines.h"
#include "raceline/line_evaluation.h"
#include "raceline/min_time.h"
#include "raceline/speed_profile.h"
#include "sim/vehicle_params.h"

namespace slipstream::cli {

/// The speed-profile options `raceline` and `laptime` share, so that lines compare on equal terms.
struct ProfileOptions {
  std::string vehicle = "builtin:dallara-av21";
  bool ignore_banking = false;
  double friction_exponent = 2.0;
  double spacing = 1.0;
  std::string speed_model = "point-mass";
  std::string envelope;  ///< a g-g-v file to use instead of the vehicle's own envelope
  double grip_scale = 1.0;
};

void AddProfileOptions(CLI::App& app, ProfileOptions& options);

/// The vehicle's speed-profile limits with the options applied.
SpeedProfileParams ProfileParams(const ProfileOptions& options, const VehicleParams& vehicle);

/// A line's figures as `raceline --json` and `laptime --json` print them.
nlohmann::ordered_json LineJson(const LineEvaluation& line, double solve_time, int iterations);

/// The same as a table under `title`.
void PrintLine(const std::string& title, const LineEvaluation& line, double solve_time,
               int iterations);

/// `raceline --objective min-time`'s JSON of the optimization from the blend (`minTime`), and its
/// line in the text output.
nlohmann::ordered_json MinTimeJson(const MinTimeChoice& choice, double blend_lap_time);
void PrintMinTime(const nlohmann::ordered_json& min_time);

}  // namespace slipstream::cli
