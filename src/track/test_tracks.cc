#include "track/test_tracks.h"

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"

namespace slipstream::fixtures {

Track CircleTrack(const CircleSpec& spec) {
  CenterlineSource source;
  source.name = "circle";
  for (int k = 0; k < spec.points; ++k) {
    const double a = kTwoPi * k / spec.points;
    source.points.push_back({spec.radius * std::cos(a), spec.radius * std::sin(a)});
  }
  const auto n = static_cast<std::size_t>(spec.points);
  source.width_left.assign(n, spec.width);
  source.width_right.assign(n, spec.width);
  source.banking.assign(n, spec.banking);
  return BuildTrack(source, {.centerline_tolerance = 0.0});
}

Track OvalTrack(const OvalSpec& spec) {
  CenterlineSource source;
  source.name = "oval";
  const double l = spec.half_straight, r = spec.radius;
  // 90 points a half circle, at most 4 m apart on a large one (the builder's closure check
  // compares spacings with the straights' 2 m).
  const int arc = std::max(90, static_cast<int>(std::ceil(kPi * r / 4.0)));
  for (double x = -l; x < l; x += 2) source.points.push_back({x, -r});
  for (int k = 0; k < arc; ++k)
    source.points.push_back({l + r * std::sin(kPi * k / arc), -r * std::cos(kPi * k / arc)});
  for (double x = l; x > -l; x -= 2) source.points.push_back({x, r});
  for (int k = 0; k < arc; ++k)
    source.points.push_back({-l - r * std::sin(kPi * k / arc), r * std::cos(kPi * k / arc)});
  source.width_left.assign(source.points.size(), spec.width);
  source.width_right.assign(source.points.size(), spec.width);
  return BuildTrack(source, {.centerline_tolerance = 0.0});
}

CenterlineSource FigureEightSource(const FigureEightSpec& spec) {
  CenterlineSource source;
  source.name = "eight.csv";
  for (int k = 0; k < spec.points; ++k) {
    const double a = kTwoPi * k / spec.points;
    source.points.push_back({spec.half_length * std::sin(a), spec.half_height * std::sin(2.0 * a)});
  }
  const auto n = static_cast<std::size_t>(spec.points);
  source.width_left.assign(n, spec.width);
  source.width_right.assign(n, spec.width);
  return source;
}

Track FigureEightTrack(const FigureEightSpec& spec) {
  return BuildTrack(FigureEightSource(spec), {.centerline_tolerance = 0.0});
}

}  // namespace slipstream::fixtures
