#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/track_source.h"
#include "common/text_file.h"
#include "geometry/angles.h"
#include "track/tum_csv.h"

namespace slipstream::cli {
namespace {

struct TrackState {
  TrackSourceOptions source;
  bool json = false;
  std::string format = "tum";
  std::string out;
};

struct Range {
  double min = INFINITY;
  double max = -INFINITY;
  void Add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
  }
};

int RunInfo(const TrackState& state) {
  const Track track = LoadSelectedTrack(state.source);
  const TrackProfile& p = track.profile();
  Range width, lane_width, kappa, banking, elevation;
  double kappa_abs = 0.0, banking_abs = 0.0;
  for (std::size_t k = 0; k < track.NumKnots(); ++k) {
    width.Add(p.width_left[k] + p.width_right[k]);
    lane_width.Add(p.lane_width_left[k] + p.lane_width_right[k]);
    const double c = track.Curvature(track.KnotS(k));
    kappa.Add(c);
    kappa_abs = std::max(kappa_abs, std::abs(c));
    banking.Add(p.banking[k]);
    banking_abs = std::max(banking_abs, std::abs(p.banking[k]));
    elevation.Add(p.elevation[k]);
  }
  const char* direction =
      track.Direction() == TrackDirection::kCounterClockwise ? "counter-clockwise" : "clockwise";
  if (state.json) {
    nlohmann::ordered_json j;
    j["name"] = track.name();
    j["lapLength"] = track.Length();
    j["widthMin"] = width.min;
    j["widthMax"] = width.max;
    j["laneWidthMin"] = lane_width.min;
    j["laneWidthMax"] = lane_width.max;
    j["kappaMin"] = kappa.min;
    j["kappaMax"] = kappa_abs;
    j["bankingMin"] = banking.min;
    j["bankingMax"] = banking_abs;
    j["elevationMin"] = elevation.min;
    j["elevationMax"] = elevation.max;
    j["points"] = track.NumKnots();
    j["knotSpacing"] = track.centerline().KnotSpacing();
    j["direction"] = direction;
    nlohmann::ordered_json crossings = nlohmann::ordered_json::array();
    for (const TrackCrossing& c : track.crossings()) {
      crossings.push_back({{"sFirst", c.s_first},
                           {"sSecond", c.s_second},
                           {"x", c.point.x},
                           {"y", c.point.y},
                           {"angle", c.angle},
                           {"radius", c.radius}});
    }
    j["crossings"] = crossings;
    j["centerlineTolerance"] = track.build_report().centerline_tolerance;
    j["smoothingRaisedBecause"] = track.build_report().smoothing_raised_because;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("track        {}\n", track.name());
  fmt::print("lap length   {:.1f} m ({})\n", track.Length(), direction);
  fmt::print("width        {:.2f} .. {:.2f} m (track limits)\n", width.min, width.max);
  fmt::print("lane width   {:.2f} .. {:.2f} m (lane corridor)\n", lane_width.min, lane_width.max);
  fmt::print("curvature    {:.5f} .. {:.5f} 1/m (min radius {:.1f} m)\n", kappa.min, kappa.max,
             1.0 / kappa_abs);
  fmt::print("banking      {:.2f} .. {:.2f} deg\n", RadToDeg(banking.min), RadToDeg(banking.max));
  fmt::print("elevation    {:.2f} .. {:.2f} m\n", elevation.min, elevation.max);
  fmt::print("points       {} knots, {:.3f} m apart\n", track.NumKnots(),
             track.centerline().KnotSpacing());
  const TrackBuildReport& report = track.build_report();
  fmt::print("smoothing    {:.2f} m{}\n", report.centerline_tolerance,
             report.smoothing_raised_because.empty()
                 ? ""
                 : fmt::format(" (raised: {})", report.smoothing_raised_because));
  for (const TrackCrossing& c : track.crossings()) {
    fmt::print(
        "crossing     at ({:.1f}, {:.1f}), s = {:.1f} m and {:.1f} m, {:.0f} deg (a bridge)\n",
        c.point.x, c.point.y, c.s_first, c.s_second, RadToDeg(c.angle));
  }
  return 0;
}

int RunExport(const TrackState& state) {
  const Track track = LoadSelectedTrack(state.source);
  const bool tum = state.format == "tum";
  WriteTextFile(state.out, tum ? FormatTumTrack(track) : FormatTrackProfile(track));
  fmt::print(stderr, "wrote {} ({} points, {})\n", state.out, track.NumKnots(),
             tum ? "TUM reftrack format with banking_rad" : "profile CSV");
  return 0;
}

}  // namespace

Command AddTrackCommand(CLI::App& app) {
  auto state = std::make_shared<TrackState>();
  CLI::App* track = app.add_subcommand("track", "Inspect and convert tracks");
  track->require_subcommand(1);

  CLI::App* info = track->add_subcommand(
      "info", "Print lap length, width, curvature, banking and elevation ranges of a track");
  AddTrackSourceOptions(*info, state->source);
  info->add_flag(
      "--json", state->json,
      "print JSON: lapLength, widthMin, widthMax, kappaMax (max |curvature|, 1/m), "
      "bankingMax (max |banking|, rad), points, crossings (where the circuit crosses itself: "
      "sFirst, sSecond, x, y, angle, radius), centerlineTolerance (the smoothing used), "
      "smoothingRaisedBecause, ... in SI units");

  CLI::App* exp = track->add_subcommand(
      "export", "Write a track's centerline, widths and banking at its knots to a file");
  AddTrackSourceOptions(*exp, state->source);
  exp->add_option(
         "--format", state->format,
         "tum: x_m,y_m,w_tr_right_m,w_tr_left_m,banking_rad (default); profile: s_m,x_m,y_m,"
         "psi_rad,kappa_radpm,w_left_m,w_right_m,lane_w_left_m,lane_w_right_m,banking_rad,"
         "elevation_m")
      ->check(CLI::IsMember({"tum", "profile"}));
  exp->add_option("--out", state->out, "output file")->required();

  return {track, [state, info, exp]() {
            if (info->parsed()) return RunInfo(*state);
            if (exp->parsed()) return RunExport(*state);
            return 2;
          }};
}

}  // namespace slipstream::cli
