#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "geometry/vec3.h"
#include "track/track.h"

namespace slipstream {

struct TrackBuildOptions {
  /// Spacing of the centerline's uniform knots, m.
  double knot_spacing = 1.0;
  /// Maps only (BoundsSource; a TUM track's widths are the racing surface already): a stretch where
  /// the limits are wider than `apron_width_ratio` times the median lane corridor width of the
  /// whole track is an apron or pit area (IMS's map widens to 25–43 m on two stretches of the
  /// straights): there the lane corridor keeps the width of the stretch's ends on the side that
  /// widened, interpolated linearly in s. The track limits are never changed. <= 0 disables.
  double apron_width_ratio = 1.5;
  /// The centerline is a periodic smoothing spline (geometry/smoothing_spline.h) that stays within
  /// this many metres of the given centre points: it removes the curvature spikes an interpolating
  /// spline puts into corners sampled every few metres (TUM's optimizer smooths its reference the
  /// same way before checking normals). The boundaries do not move: widths are corrected by each
  /// point's lateral shift (centerline input) or measured on the new normals (bounds input). 0 =
  /// interpolate the points exactly.
  double centerline_tolerance = 0.2;
  /// TUM centerlines only: when the track fails its geometric checks with centerline_tolerance —
  /// normals that cross, a smoothed centerline off the track, boundaries that cross — the builder
  /// smooths more, 2.5× the tolerance each time, up to this many metres, and keeps the first that
  /// passes (Track::build_report() says which and why; TUM's prep_track smooths its reference line
  /// with a spline for the same reason). A raw OpenStreetMap line with 0.5 m of noise needs about
  /// 1 m. <= centerline_tolerance: no retries, the first failure is the error.
  double max_centerline_tolerance = 2.0;
  /// Maps only: the elevation and banking measured from the boundaries' node heights are smoothed
  /// along s by a periodic smoothing spline whose equivalent kernel has this half-width, m
  /// (Silverman 1984: alpha = length⁴ / knot_spacing). A map's `ele` tags are survey points, not a
  /// road model: IMS's jump by up to 1.4 m between nodes 8.7 m apart at the turn 3 entry, a hump
  /// the LiDAR sees as an obstacle, while the competition's NPC paths, recorded on the simulator's
  /// road, rise smoothly there (builtin_tracks_test compares the surface with them). 0 = as
  /// measured.
  double surface_smoothing_length = 20.0;
  /// A centerline may cross itself — a bridge, as at Suzuka — where its two passes are at least
  /// this far apart along it, m; a crossing closer than that is a loop that folds back (noise, or
  /// points out of order) and is rejected. Checked on the given points and on the smoothed line.
  double min_crossing_separation = 100.0;
};

/// A track given as a centerline with widths (TUM reftrack format). All vectors are per point.
struct CenterlineSource {
  std::string name;  ///< file name or map name, for error messages
  std::vector<Vec2> points;
  std::vector<double> width_right;
  std::vector<double> width_left;
  std::vector<double> banking;    ///< optional (empty = flat); same convention as TrackProfile
  std::vector<double> elevation;  ///< optional (empty = 0)
  /// Line number in the source of each point (for messages); empty = use the point index.
  std::vector<int> source_lines;
};

/// A track given by its two boundaries (a Lanelet2 loop), in driving order, both closed implicitly.
/// The centerline is the midline of the lane corridor: first of the boundaries, then, where an
/// apron widens one side, of the corridor without it, so that lanes sit on the racing surface.
struct BoundsSource {
  std::string name;
  std::vector<Vec3> left;
  std::vector<Vec3> right;
  /// Points roughly halfway between the bounds, in driving order (from pairing the bounds lanelet
  /// by lanelet); they shape the centerline, whose widths are then measured along its normals.
  std::vector<Vec2> center;
};

/// Builds and validates a track. Throws InputError with a one-line message that starts with the
/// source's name for: too few points, non-finite values, widths <= 0, a centerline that is not
/// closed, folds back on itself (crosses itself where the passes are closer than
/// min_crossing_separation along it) or is longer than 200 km (or needs over 10^6 knots), normals
/// that cross (a width beyond the local radius of curvature) and boundaries that cross themselves
/// or each other anywhere but where the two passes of a crossing overlap (Track::crossings()).
Track BuildTrack(const CenterlineSource& source, const TrackBuildOptions& options = {});
Track BuildTrack(const BoundsSource& source, const TrackBuildOptions& options = {});

}  // namespace slipstream
