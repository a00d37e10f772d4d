#include "cli/track_source.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "cli/number_validators.h"
#include "common/input_error.h"
#include "track/builtin_tracks.h"
#include "track/lanelet2_map.h"
#include "track/tum_csv.h"

namespace slipstream::cli {
namespace {

std::pair<double, double> ParsePair(const std::string& text, const char* option) {
  const auto comma = text.find(',');
  double a = 0.0, b = 0.0;
  const auto parse = [](std::string_view s, double& v) {
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v);
  };
  if (comma == std::string::npos || !parse(std::string_view(text).substr(0, comma), a) ||
      !parse(std::string_view(text).substr(comma + 1), b)) {
    throw InputError(
        fmt::format("{} '{}': expected two numbers as LAT,LON (degrees)", option, text));
  }
  return {a, b};
}

}  // namespace

void AddTrackSourceOptions(CLI::App& app, TrackSourceOptions& options) {
  auto* map = app.add_option("--map", options.map_path,
                             "Lanelet2 OSM map (Autoware style: lanelets chained into one closed "
                             "loop). Default: the built-in IMS race map")
                  ->check(CLI::ExistingFile);
  auto* track = app.add_option("--track", options.track_path,
                               "TUM reftrack CSV: x_m,y_m,w_tr_right_m,w_tr_left_m[,banking_rad]")
                    ->check(CLI::ExistingFile);
  map->excludes(track);
  app.add_option("--origin", options.origin,
                 "map origin LAT,LON in degrees (the map's map_config); with it, node lat/lon are "
                 "projected to UTM")
      ->needs(map);
  app.add_option("--origin-offset", options.origin_offset,
                 "origin offset DLAT,DLON in degrees (lanelet2_map_provider origin_offset_lat/lon)")
      ->needs(map);
  app.add_option("--projector", options.projector,
                 "auto (UTM with --origin, else local_x/local_y), utm, or local")
      ->check(CLI::IsMember({"auto", "utm", "local"}))
      ->needs(map);
  app.add_option("--knot-spacing", options.knot_spacing,
                 "centerline knot spacing in metres (default 1)")
      ->check(PositiveNumber());
  app.add_option("--centerline-tolerance", options.centerline_tolerance,
                 "how far (m) the smoothed centerline may move from the given centre points; 0 "
                 "interpolates them exactly (default 0.2)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--max-centerline-tolerance", options.max_centerline_tolerance,
                 "TUM tracks: when normals or boundaries cross at --centerline-tolerance, smooth "
                 "more (2.5x each time) up to this many metres and say so; 0 = never (default 2)")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--surface-smoothing", options.surface_smoothing,
                 "maps: half-width (m) over which the elevation and banking measured from the "
                 "node heights are smoothed along the track; 0 keeps them as measured (default "
                 "20)")
      ->check(CLI::Range(0.0, 1000.0));
}

Track LoadSelectedTrack(const TrackSourceOptions& options) {
  TrackBuildOptions build;
  build.knot_spacing = options.knot_spacing;
  build.centerline_tolerance = options.centerline_tolerance;
  build.max_centerline_tolerance = options.max_centerline_tolerance;
  build.surface_smoothing_length = options.surface_smoothing;
  if (!options.track_path.empty()) {
    Track track = LoadTumTrack(options.track_path, build);
    const TrackBuildReport& report = track.build_report();
    if (!report.smoothing_raised_because.empty()) {
      fmt::print(stderr, "slipstream: note: {}: centerline smoothed to {:.2f} m ({})\n",
                 track.name(), report.centerline_tolerance, report.smoothing_raised_because);
    }
    return track;
  }
  if (options.map_path.empty()) return LoadBuiltinImsTrack(build);
  Lanelet2Options map_options;
  if (!options.origin.empty()) {
    const auto [lat, lon] = ParsePair(options.origin, "--origin");
    map_options.origin = GeoOrigin{lat, lon};
  }
  if (!options.origin_offset.empty()) {
    if (options.origin.empty()) throw InputError("--origin-offset needs --origin");
    const auto [dlat, dlon] = ParsePair(options.origin_offset, "--origin-offset");
    map_options.origin_offset_lat_deg = dlat;
    map_options.origin_offset_lon_deg = dlon;
  }
  map_options.projector = options.projector == "utm"     ? Lanelet2Projector::kUtm
                          : options.projector == "local" ? Lanelet2Projector::kLocal
                                                         : Lanelet2Projector::kAuto;
  return LoadLanelet2Track(options.map_path, map_options, build);
}

}  // namespace slipstream::cli
