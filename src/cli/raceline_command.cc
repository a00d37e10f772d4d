// `slipstream raceline` (optimize a minimum-curvature line and its speed profile) and
// `slipstream laptime` (evaluate any line with the same speed profile, so that lines compare on
// equal terms).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/track_source.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "io/vehicle_yaml.h"
#include "race/vehicle_limits.h"
#include "raceline/lap_time_search.h"
#include "raceline/line_evaluation.h"
#include "raceline/min_curvature.h"
#include "raceline/trajectory_csv.h"
#include "track/lane.h"

namespace slipstream::cli {
namespace {

struct ProfileOptions {
  std::string vehicle = "builtin:dallara-av21";
  bool ignore_banking = false;
  double friction_exponent = 2.0;
  double spacing = 1.0;
};

void AddProfileOptions(CLI::App& app, ProfileOptions& options) {
  app.add_option("--vehicle", options.vehicle,
                 "vehicle YAML (see data/vehicles/dallara_av21.yaml) or builtin:dallara-av21 "
                 "(default)");
  app.add_flag("--ignore-banking", options.ignore_banking,
               "speed profile on a flat road, as tools without banking compute it");
  app.add_option("--friction-exponent", options.friction_exponent,
                 "exponent p of the friction ellipse (|ax|/a)^p + (|ay|/a)^p <= 1 (default 2)")
      ->check(CLI::Range(1.0, 10.0));
  app.add_option("--spacing", options.spacing,
                 "spacing of the evaluated (and written) points along the line, m (default 1)")
      ->check(CLI::Range(0.05, 50.0));
}

SpeedProfileParams ProfileParams(const ProfileOptions& options, const VehicleParams& vehicle) {
  SpeedProfileParams p = SpeedProfileParamsOf(vehicle);
  p.use_banking = !options.ignore_banking;
  p.friction_exponent = options.friction_exponent;
  return p;
}

// Lowest and highest planned speed of a line.
std::pair<double, double> SpeedRange(const LineEvaluation& line) {
  const auto [low, high] = std::minmax_element(line.speed.begin(), line.speed.end());
  return {*low, *high};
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
  if (iterations > 0) {
    fmt::print("solve          {:.1f} ms, {} linearizations\n", solve_time * 1e3, iterations);
  }
}

struct RacelineState {
  TrackSourceOptions source;
  ProfileOptions profile;
  std::string out;
  bool json = false;
  double step = 3.0;
  double margin = 0.5;
  double vehicle_width = 0.0;
  double length_weight = 0.0;
  std::string objective = "lap-time";
};

int RunRaceline(const RacelineState& state) {
  const Track track = LoadSelectedTrack(state.source);
  const VehicleParams vehicle = LoadVehicle(state.profile.vehicle);
  const SpeedProfileParams profile = ProfileParams(state.profile, vehicle);
  MinCurvatureOptions options;
  options.step = state.step;
  options.safety_margin = state.margin;
  options.vehicle_width = state.vehicle_width > 0.0 ? state.vehicle_width : vehicle.width;
  options.length_weight = state.length_weight;
  if (std::string error = Validate(options); !error.empty()) throw InputError(error);
  const LineEvaluationOptions evaluation{.spacing = state.profile.spacing};

  MinCurvatureResult result;
  LineEvaluation line;
  double solve_time = 0.0, length_weight = state.length_weight;
  int iterations = 0;
  nlohmann::ordered_json search = nlohmann::ordered_json::array();
  if (state.objective == "lap-time") {
    LapTimeSearchResult found = SearchLapTimeBlend(track, options, profile, {}, evaluation);
    if (!found.ok) {
      throw InputError(fmt::format("track '{}': {}", track.name(), found.message));
    }
    for (std::size_t i = 0; i < found.weights.size(); ++i) {
      search.push_back({{"lengthWeight", found.weights[i]}, {"lapTime", found.lap_times[i]}});
    }
    result = std::move(found.line);
    line = std::move(found.evaluation);
    solve_time = found.solve_time;
    iterations = found.iterations;
    length_weight = found.length_weight;
  } else {
    result = OptimizeMinimumCurvature(track, options);
    solve_time = result.solve_time;
    iterations = result.iterations;
  }
  if (result.status == MinCurvatureStatus::kTrackTooNarrow ||
      result.status == MinCurvatureStatus::kInvalidOptions) {
    throw InputError(result.message);
  }
  if (result.status == MinCurvatureStatus::kSolverFailed) {
    throw std::runtime_error("raceline optimization failed: " + result.message);
  }
  if (result.status == MinCurvatureStatus::kMaxIterations) {
    fmt::print(stderr, "slipstream: warning: {}\n", result.message);
  }
  if (state.objective != "lap-time") {
    line = EvaluateLine(track, result.points, profile, evaluation);
    if (line.status != LineEvaluationStatus::kOk) {
      throw InputError(
          fmt::format("track '{}': the optimized line: {}", track.name(), line.message));
    }
  }
  WriteTextFile(state.out, FormatTumTrajectory(line));
  if (state.json) {
    nlohmann::ordered_json j;
    j["track"] = track.name();
    j["objective"] = state.objective;
    j["status"] = result.status == MinCurvatureStatus::kConverged ? "converged" : "max-iterations";
    j.update(LineJson(line, solve_time, iterations));
    j["lengthWeight"] = length_weight;
    j["curvatureError"] = result.curvature_error;
    j["qpIterations"] = result.qp_iterations;
    if (!search.empty()) j["search"] = search;
    j["out"] = state.out;
    std::cout << j.dump(2) << "\n";
  } else {
    PrintLine(fmt::format("{} line of {} -> {}", state.objective, track.name(), state.out), line,
              solve_time, iterations);
    if (state.objective == "lap-time") {
      fmt::print("length weight  {:.3f} (best of {} tried)\n", length_weight, search.size());
    }
  }
  return 0;
}

struct LaptimeState {
  TrackSourceOptions source;
  ProfileOptions profile;
  std::string line;
  std::string out;
  double edge_tolerance = 0.02;
  bool json = false;
};

// A built-in line of the track (`centerline`, `lane:inner|center|outer` at the winning entry's
// offsets), or nothing when `name` is a file.
std::optional<std::vector<Vec2>> BuiltinLine(const Track& track, const std::string& name) {
  if (name == "centerline") {
    std::vector<Vec2> points(track.NumKnots());
    for (std::size_t k = 0; k < points.size(); ++k) points[k] = track.ToMap(track.KnotS(k), 0.0);
    return points;
  }
  if (name.rfind("lane:", 0) != 0) return std::nullopt;
  const std::string lane = name.substr(5);
  const std::array<Lane, 3> lanes = MakeThreeLanes(track, WinningEntryLaneOffsets());
  const int index = lane == "outer" ? 0 : lane == "center" ? 1 : lane == "inner" ? 2 : -1;
  if (index < 0) {
    throw InputError(
        fmt::format("--line '{}': unknown lane (lane:inner, lane:center, lane:outer)", name));
  }
  std::vector<Vec2> points;
  for (const LanePoint& p : lanes[static_cast<std::size_t>(index)].Sample(track, 1.0)) {
    points.push_back(p.position);
  }
  return points;
}

int RunLaptime(const LaptimeState& state) {
  const Track track = LoadSelectedTrack(state.source);
  const VehicleParams vehicle = LoadVehicle(state.profile.vehicle);
  std::vector<Vec2> points;
  std::vector<int> lines;
  if (auto builtin = BuiltinLine(track, state.line)) {
    points = std::move(*builtin);
  } else {
    LineCsv csv = LoadLineCsv(state.line);
    points = std::move(csv.points);
    lines = std::move(csv.lines);
    // Name the file line of the first given point outside the limits.
    double hint = track.ToFrenet(points.front()).s;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const FrenetPoint f = track.ToFrenet(points[i], hint);
      hint = f.s;
      if (f.d > track.WidthLeft(f.s) + state.edge_tolerance ||
          -f.d > track.WidthRight(f.s) + state.edge_tolerance) {
        throw InputError(fmt::format(
            "{}:{}: point ({:.2f}, {:.2f}) is {:.2f} m outside the {} limit of track '{}' (s = "
            "{:.1f} m)",
            state.line, lines[i], points[i].x, points[i].y,
            f.d > 0.0 ? f.d - track.WidthLeft(f.s) : -f.d - track.WidthRight(f.s),
            f.d > 0.0 ? "left" : "right", track.name(), f.s));
      }
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const LineEvaluation line =
      EvaluateLine(track, points, ProfileParams(state.profile, vehicle),
                   {.spacing = state.profile.spacing, .edge_tolerance = state.edge_tolerance});
  const double eval_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (line.status != LineEvaluationStatus::kOk) {
    throw InputError(fmt::format("{}: {}", state.line, line.message));
  }
  if (!state.out.empty()) WriteTextFile(state.out, FormatTumTrajectory(line));
  if (state.json) {
    nlohmann::ordered_json j;
    j["track"] = track.name();
    j["line"] = state.line;
    j.update(LineJson(line, eval_time, 0));
    std::cout << j.dump(2) << "\n";
  } else {
    PrintLine(fmt::format("{} on {}", state.line, track.name()), line, eval_time, 0);
  }
  return 0;
}

}  // namespace

Command AddRacelineCommand(CLI::App& app) {
  auto state = std::make_shared<RacelineState>();
  CLI::App* cmd = app.add_subcommand(
      "raceline",
      "Optimize a raceline: minimum curvature (sequential QP over lateral shifts, Heilmeier et "
      "al. 2019) blended with the shortest path for the lowest lap time, and its speed profile "
      "(friction ellipse, downforce, banking, drag, "
      "power); write TUM's trajectory CSV: s_m; x_m; y_m; psi_rad (0 = north); kappa_radpm; "
      "vx_mps; ax_mps2");
  AddTrackSourceOptions(*cmd, state->source);
  AddProfileOptions(*cmd, state->profile);
  cmd->add_option("--out", state->out, "trajectory CSV to write")->required();
  cmd->add_option("--step", state->step,
                  "spacing of the optimized reference points, m (default 3, TUM's stepsize_reg)")
      ->check(CLI::Range(0.5, 50.0));
  cmd->add_option("--margin", state->margin,
                  "safety margin between the car's side and the lane corridor's edge, m "
                  "(default 0.5)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--vehicle-width", state->vehicle_width,
                  "car width for the bounds, m (default: the vehicle file's width)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--objective", state->objective,
                  "lap-time (default): the fastest blend of minimum curvature and shortest path "
                  "under the speed profile; min-curvature: minimum curvature alone (with "
                  "--length-weight, one fixed blend)")
      ->check(CLI::IsMember({"lap-time", "min-curvature"}));
  cmd->add_option("--length-weight", state->length_weight,
                  "with --objective min-curvature: weight of the path-length term (0 = pure "
                  "minimum curvature, 1 = as much as the curvature on the centerline)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", state->json, "print the result as JSON");
  return {cmd, [state] { return RunRaceline(*state); }};
}

Command AddLaptimeCommand(CLI::App& app) {
  auto state = std::make_shared<LaptimeState>();
  CLI::App* cmd = app.add_subcommand(
      "laptime",
      "Lap time of a given line with the same speed profile as `raceline`, so lines compare on "
      "equal terms: the line is re-splined and evaluated every --spacing metres");
  AddTrackSourceOptions(*cmd, state->source);
  AddProfileOptions(*cmd, state->profile);
  cmd->add_option("--line", state->line,
                  "the line: an x_m,y_m CSV (TUM racelines/*.csv), a trajectory CSV (s_m; x_m; "
                  "y_m; ...), `centerline`, or lane:inner|center|outer (the winning entry's "
                  "lanes)")
      ->required();
  cmd->add_option("--edge-tolerance", state->edge_tolerance,
                  "how far past a track limit the line may go and still count as on the track, m "
                  "(default 0.02)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", state->out,
                  "also write the evaluated line as a trajectory CSV (the format `raceline` "
                  "writes)");
  cmd->add_flag("--json", state->json, "print the result as JSON");
  return {cmd, [state] { return RunLaptime(*state); }};
}

}  // namespace slipstream::cli
