// `slipstream laptime`: evaluate any line with the same speed profile as `raceline`, so that
// lines compare on equal terms.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/line_output.h"
#include "cli/number_validators.h"
#include "cli/track_source.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "geometry/angles.h"
#include "io/vehicle_yaml.h"
#include "raceline/trajectory_csv.h"
#include "track/lane.h"

namespace slipstream::cli {
namespace {

struct LaptimeState {
  TrackSourceOptions source;
  ProfileOptions profile;
  std::string line;
  std::string out;
  double edge_tolerance = 0.02;
  bool standing_start = false;
  double start_s = -1.0;  ///< m of track s to start from; < 0: the line's first point
  bool json = false;
};

// The line turned so that it begins at its point nearest (along the track) to track s = start_s.
std::vector<Vec2> StartingAt(const Track& track, std::vector<Vec2> points, double start_s) {
  std::size_t best = 0;
  double best_gap = INFINITY;
  double hint = track.ToFrenet(points.front()).s;
  for (std::size_t i = 0; i < points.size(); ++i) {
    hint = track.ToFrenet(points[i], hint).s;
    const double gap = std::abs(PeriodicDifference(hint, start_s, track.Length()));
    if (gap < best_gap) {
      best_gap = gap;
      best = i;
    }
  }
  std::rotate(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(best), points.end());
  return points;
}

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
  if (state.start_s >= 0.0) {
    if (!state.standing_start) throw InputError("--start-s needs --standing-start");
    if (!(state.start_s < track.Length())) {
      throw InputError(
          fmt::format("--start-s {} is not within the lap of track '{}' (0 to {:.1f} m)",
                      state.start_s, track.name(), track.Length()));
    }
    points = StartingAt(track, std::move(points), state.start_s);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const LineEvaluation line =
      EvaluateLine(track, points, ProfileParams(state.profile, vehicle),
                   {.spacing = state.profile.spacing,
                    .edge_tolerance = state.edge_tolerance,
                    .start = state.standing_start ? LapStart::kStanding : LapStart::kFlying});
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
      ->check(NonNegativeNumber());
  cmd->add_option("--out", state->out,
                  "also write the evaluated line as a trajectory CSV (the format `raceline` "
                  "writes)");
  cmd->add_flag("--standing-start", state->standing_start,
                "the lap from rest at the line's first point (or --start-s) to the same point, as "
                "a race's first lap is driven, instead of a flying lap");
  cmd->add_option(
         "--start-s", state->start_s,
         "with --standing-start: start from rest beside this track s, m (default: the line's "
         "first point)")
      ->check(NonNegativeNumber());
  cmd->add_flag("--json", state->json, "print the result as JSON");
  return {cmd, [state] { return RunLaptime(*state); }};
}

}  // namespace slipstream::cli
