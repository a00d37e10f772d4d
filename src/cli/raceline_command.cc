// `slipstream raceline`: optimize a minimum-curvature line (blended with the shortest path for
// the lowest lap time), or from that blend the minimum-time line, and its speed profile; write
// TUM's trajectory CSV.
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/line_output.h"
#include "cli/number_validators.h"
#include "cli/track_source.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "io/vehicle_yaml.h"
#include "raceline/lap_time_search.h"
#include "raceline/min_curvature.h"
#include "raceline/min_time.h"
#include "raceline/trajectory_csv.h"

namespace slipstream::cli {
namespace {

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
  int min_time_steps = 40;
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
  std::vector<SkippedBlend> skipped;
  nlohmann::ordered_json min_time;
  if (state.objective == "lap-time" || state.objective == "min-time") {
    LapTimeSearchResult found = SearchLapTimeBlend(track, options, profile, {}, evaluation);
    if (!found.ok) {
      throw InputError(fmt::format("track '{}': {}", track.name(), found.message));
    }
    for (std::size_t i = 0; i < found.weights.size(); ++i) {
      search.push_back({{"lengthWeight", found.weights[i]}, {"lapTime", found.lap_times[i]}});
    }
    skipped = std::move(found.skipped);
    result = std::move(found.line);
    line = std::move(found.evaluation);
    solve_time = found.solve_time;
    iterations = found.iterations;
    length_weight = found.length_weight;
    if (state.objective == "min-time") {
      // From the fastest blend, within its corridor (bounds already tightened where its spline
      // bulged); kept only if the splined line is on the track and faster under the same
      // evaluation as every other line.
      MinTimeOptions min_time_options;
      min_time_options.max_steps_per_stage = state.min_time_steps;
      min_time_options.max_iterations = state.min_time_steps * min_time_options.smoothing_stages;
      MinTimeChoice choice = OptimizeMinimumTimeFromBlend(track, options, result, line, profile,
                                                          min_time_options, evaluation);
      const MinTimeResult& optimized = choice.optimized;
      if (optimized.status == MinTimeStatus::kInvalidInput ||
          optimized.status == MinTimeStatus::kSolverFailed) {
        throw std::runtime_error("min-time optimization failed: " + optimized.message);
      }
      min_time = MinTimeJson(choice, line.lap_time);
      solve_time += optimized.solve_time;
      if (choice.kept) {
        result.offset = optimized.offset;
        result.points = optimized.points;
        result.lower = optimized.lower;
        result.upper = optimized.upper;
        line = std::move(choice.evaluation);
      }
    }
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
  if (state.objective == "min-curvature") {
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
    if (!min_time.empty()) j["minTime"] = min_time;
    if (state.objective != "min-curvature") {
      nlohmann::ordered_json left_out = nlohmann::ordered_json::array();
      for (const SkippedBlend& b : skipped) {
        left_out.push_back({{"lengthWeight", b.length_weight}, {"reason", b.message}});
      }
      j["skipped"] = left_out;
    }
    j["out"] = state.out;
    std::cout << j.dump(2) << "\n";
  } else {
    PrintLine(fmt::format("{} line of {} -> {}", state.objective, track.name(), state.out), line,
              solve_time, iterations);
    if (state.objective != "min-curvature") {
      fmt::print("length weight  {:.3f} (best of {} tried)\n", length_weight, search.size());
      for (const SkippedBlend& b : skipped) {
        fmt::print("skipped        length weight {}: {}\n", b.length_weight, b.message);
      }
    }
    if (!min_time.empty()) PrintMinTime(min_time);
  }
  return 0;
}

}  // namespace

Command AddRacelineCommand(CLI::App& app) {
  auto state = std::make_shared<RacelineState>();
  CLI::App* cmd = app.add_subcommand(
      "raceline",
      "Optimize a raceline: minimum curvature (sequential QP over lateral shifts, Heilmeier et "
      "al. 2019) blended with the shortest path for the lowest lap time, or the minimum-time line "
      "(lap time minimized over the shifts by trust-region SQP), and its speed profile "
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
      ->check(NonNegativeNumber());
  cmd->add_option("--vehicle-width", state->vehicle_width,
                  "car width for the bounds, m (default: the vehicle file's width)")
      ->check(PositiveNumber());
  cmd->add_option("--objective", state->objective,
                  "lap-time (default): the fastest blend of minimum curvature and shortest path "
                  "under the speed profile; min-time: from that blend, the lap time of the speed "
                  "profile minimized directly over the line (kept only if faster); "
                  "min-curvature: minimum curvature alone (with --length-weight, one fixed blend)")
      ->check(CLI::IsMember({"lap-time", "min-time", "min-curvature"}));
  cmd->add_option("--length-weight", state->length_weight,
                  "with --objective min-curvature: weight of the path-length term (0 = pure "
                  "minimum curvature, 1 = as much as the curvature on the centerline)")
      ->check(NonNegativeNumber());
  cmd->add_option("--min-time-steps", state->min_time_steps,
                  "with --objective min-time: trust-region steps per smoothing stage, 4 stages "
                  "(default 40; more is slower and a little faster a lap)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--json", state->json, "print the result as JSON");
  return {cmd, [state] { return RunRaceline(*state); }};
}

}  // namespace slipstream::cli
