#pragma once

#include "track/track.h"
#include "track/track_builder.h"

namespace slipstream::fixtures {

/// Closed-form tracks for unit tests, counter-clockwise, built without smoothing (so their
/// centerlines are exactly the shapes named here).
struct CircleSpec {
  double radius = 100.0;
  double width = 10.0;  ///< each side of the centerline
  int points = 180;
  double banking = 0.0;  ///< rad, TrackProfile convention
};
Track CircleTrack(const CircleSpec& spec);

/// A stadium: two straights from x = -half_straight to +half_straight at y = ∓radius joined by
/// semicircles, the lap starting at (-half_straight, -radius) heading +x.
struct OvalSpec {
  double half_straight = 300.0;
  double radius = 100.0;
  double width = 8.0;
};
Track OvalTrack(const OvalSpec& spec);

/// A figure eight x = half_length sin a, y = half_height sin 2a, a from 0: it crosses itself at the
/// origin (a = 0 and a = π), the passes half a lap apart (a bridge), at 90° for the defaults.
struct FigureEightSpec {
  double half_length = 200.0;
  double half_height = 100.0;
  double width = 4.0;  ///< each side of the centerline
  int points = 400;
};
CenterlineSource FigureEightSource(const FigureEightSpec& spec);
Track FigureEightTrack(const FigureEightSpec& spec);

}  // namespace slipstream::fixtures
