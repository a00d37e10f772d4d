#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "track/track.h"

namespace slipstream::cli {

/// The options every command that needs a track shares: the built-in race map, a Lanelet2 map or a
/// TUM track CSV.
struct TrackSourceOptions {
  std::string map_path;
  std::string track_path;
  std::string origin;         ///< "LAT,LON"
  std::string origin_offset;  ///< "DLAT,DLON"
  std::string projector = "auto";
  double knot_spacing = 1.0;
  double centerline_tolerance = 0.2;
  double max_centerline_tolerance = 2.0;
  double surface_smoothing = 20.0;
};

void AddTrackSourceOptions(CLI::App& app, TrackSourceOptions& options);

/// Loads the selected track; throws InputError for bad files or options. When the builder had to
/// smooth a TUM centerline more than asked (TrackBuildOptions::max_centerline_tolerance) it says so
/// on stderr.
Track LoadSelectedTrack(const TrackSourceOptions& options);

}  // namespace slipstream::cli
