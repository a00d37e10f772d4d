#include "cli/line_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "common/input_error.h"
#include "common/text_file.h"
#include "io/ggv_csv.h"
#include "race/vehicle_limits.h"

namespace slipstream::cli {
namespace {

// Lowest and highest planned speed of a line.
std::pair<double, double> SpeedRange(const LineEvaluation& line) {
  const auto [low, high] = std::minmax_element(line.speed.begin(), line.speed.end());
  return {*low, *high};
}

}  // namespace

void AddProfileOptions(CLI::App& app, ProfileOptions& options) {
  app.add_option("--vehicle", options.vehicle,
                 "vehicle YAML (see data/vehicles/dallara_av21.yaml) or builtin:dallara-av21 "
                 "(default)");
  app.add_flag("--ignore-banking", options.ignore_banking,
               "speed profile on a flat road, as tools without banking compute it");
  app.add_option("--friction-exponent", options.friction_exponent,
                 "exponent p of the friction ellipse (|ax|/a)^p + (|ay|/a)^p <= 1 (default 2)")
      ->check(CLI::Range(1.0, 10.0));
  app.add_option("--speed-model", options.speed_model,
                 "what the speed profile knows of the car: point-mass (a point mass on the "
                 "friction ellipse, the default) or envelope (the car's own g-g-v envelope from "
                 "its single-track model, `slipstream ggv`; --friction-exponent does not apply)")
      ->check(CLI::IsMember({"point-mass", "envelope"}));
  app.add_option("--envelope", options.envelope,
                 "plan on this g-g-v envelope instead of the vehicle's own: the table `slipstream "
                 "ggv --out` writes, or TUM's ggv.csv (with its ax_max_machines.csv beside it, "
                 "read with TUM's model and --friction-exponent); implies --speed-model envelope");
  app.add_option("--grip-scale", options.grip_scale,
                 "point-mass: the tires' friction times this; envelope: plan at this fraction of "
                 "it (default 1, the car's full grip; the stack's lines use "
                 "planning.lines.grip_scale)")
      ->check(CLI::Range(0.05, 1.5));
  app.add_option("--spacing", options.spacing,
                 "spacing of the evaluated (and written) points along the line, m (default 1)")
      ->check(CLI::Range(0.05, 50.0));
}

SpeedProfileParams ProfileParams(const ProfileOptions& options, const VehicleParams& vehicle) {
  SpeedProfileParams p = SpeedProfileParamsOf(
      vehicle, ValueOf(kSpeedModelNames, options.speed_model).value_or(SpeedModel::kPointMass));
  if (!options.envelope.empty()) {
    const std::string text = ReadTextFile(options.envelope);
    if (text.find("v_mps") != std::string::npos && text.find("speed_mps") == std::string::npos) {
      const std::string machines =
          (std::filesystem::path(options.envelope).parent_path() / "ax_max_machines.csv").string();
      p.envelope = std::make_shared<const GgvEnvelope>(
          ParseTumGgv(text, options.envelope, ReadTextFile(machines), machines, vehicle,
                      options.friction_exponent));
    } else {
      p.envelope = std::make_shared<const GgvEnvelope>(ParseEnvelopeCsv(text, options.envelope));
    }
  }
  p.use_banking = !options.ignore_banking;
  p.friction_exponent = options.friction_exponent;
  return ScaleGrip(p, options.grip_scale);
}

nlohmann::ordered_json LineJson(const LineEvaluation& line, double solve_time, int iterations) {
  nlohmann::ordered_json j;
  j["lapTime"] = line.lap_time;
  j["length"] = line.length;
  j["maxAbsKappa"] = line.max_abs_curvature;
  j["solveTime"] = solve_time;
  j["iterations"] = iterations;
  const auto [low, peak] = SpeedRange(line);
  j["averageSpeed"] = line.length / line.lap_time;
  j["peakSpeed"] = peak;
  j["minSpeed"] = low;
  j["minEdgeDistance"] = line.min_edge_distance;
  j["points"] = line.s.size();
  j["start"] = line.start == LapStart::kStanding ? "standing" : "flying";
  j["finishSpeed"] = line.finish_speed;
  return j;
}

void PrintLine(const std::string& title, const LineEvaluation& line, double solve_time,
               int iterations) {
  const auto [low, peak] = SpeedRange(line);
  fmt::print("{}\n", title);
  fmt::print("lap time       {:.3f} s\n", line.lap_time);
  fmt::print("length         {:.1f} m\n", line.length);
  fmt::print("speed          avg {:.2f}, min {:.2f}, peak {:.2f} m/s\n",
             line.length / line.lap_time, low, peak);
  fmt::print("max |kappa|    {:.5f} 1/m (min radius {:.1f} m)\n", line.max_abs_curvature,
             1.0 / line.max_abs_curvature);
  fmt::print("edge distance  {:.2f} m at the closest point\n", line.min_edge_distance);
  if (line.start == LapStart::kStanding) {
    fmt::print("start          from rest at the line's first point, over the line at {:.2f} m/s\n",
               line.finish_speed);
  }
  if (iterations > 0) {
    fmt::print("solve          {:.1f} ms, {} linearizations\n", solve_time * 1e3, iterations);
  }
}

nlohmann::ordered_json MinTimeJson(const MinTimeChoice& choice, double blend_lap_time) {
  const MinTimeResult& optimized = choice.optimized;
  return {{"status", optimized.status == MinTimeStatus::kConverged ? "converged" : "step-limit"},
          {"steps", optimized.iterations},
          {"accepted", optimized.accepted},
          {"qpIterations", optimized.qp_iterations},
          {"solveTime", optimized.solve_time},
          {"modelLapTime",
           {{"start", optimized.initial_grid_lap_time}, {"end", optimized.grid_lap_time}}},
          {"corridorExcess", optimized.max_corridor_excess},
          {"blendLapTime", blend_lap_time},
          {"kept", choice.kept_reason}};
}

void PrintMinTime(const nlohmann::ordered_json& min_time) {
  fmt::print(
      "min-time       {} steps ({} accepted, {}), {:.0f} ms; model lap {:.3f} -> {:.3f} s; "
      "blend {:.3f} s; kept: {}\n",
      min_time["steps"].get<int>(), min_time["accepted"].get<int>(),
      min_time["status"].get<std::string>(), 1e3 * min_time["solveTime"].get<double>(),
      min_time["modelLapTime"]["start"].get<double>(),
      min_time["modelLapTime"]["end"].get<double>(), min_time["blendLapTime"].get<double>(),
      min_time["kept"].get<std::string>());
}

}  // namespace slipstream::cli
