#include "track/track_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "common/input_error.h"
#include "geometry/angles.h"
#include "geometry/polyline.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

CenterlineSource Circle(int n = 60, double radius = 50.0, double width = 5.0) {
  CenterlineSource source;
  source.name = "circle.csv";
  for (int k = 0; k < n; ++k) {
    const double a = kTwoPi * k / n;
    source.points.push_back({radius * std::cos(a), radius * std::sin(a)});
    source.width_left.push_back(width);
    source.width_right.push_back(width);
    source.source_lines.push_back(k + 2);
  }
  return source;
}

std::string ErrorOf(const CenterlineSource& source, const TrackBuildOptions& options = {}) {
  try {
    BuildTrack(source, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrackBuilder, WidthsFollowTheDataThroughSmoothing) {
  CenterlineSource source = Circle();
  for (int k = 0; k < 60; ++k) source.width_left[static_cast<std::size_t>(k)] = 3.0 + 0.02 * k;
  const Track track = BuildTrack(source);
  // A left boundary point of the data stays where the data put it.
  for (int k = 0; k < 60; k += 7) {
    const auto uk = static_cast<std::size_t>(k);
    const double a = kTwoPi * k / 60.0;
    const Vec2 boundary = source.points[uk] * ((50.0 - source.width_left[uk]) / 50.0);
    const FrenetPoint f = track.ToFrenet(boundary);
    EXPECT_NEAR(f.d, track.WidthLeft(f.s), 2e-3) << k << " " << a;
  }
}

TEST(TrackBuilder, TooFewPoints) {
  CenterlineSource source = Circle(3);
  EXPECT_EQ(ErrorOf(source), "circle.csv: 3 centerline points; a closed track needs at least 4");
}

TEST(TrackBuilder, NanNamesTheLine) {
  CenterlineSource source = Circle();
  source.points[4].x = NAN;
  EXPECT_EQ(ErrorOf(source), "circle.csv: line 6: values must be finite (no NaN or inf)");
  source = Circle();
  source.width_right[2] = INFINITY;
  EXPECT_EQ(ErrorOf(source), "circle.csv: line 4: values must be finite (no NaN or inf)");
}

TEST(TrackBuilder, NonPositiveWidth) {
  CenterlineSource source = Circle();
  source.width_left[9] = 0.0;
  EXPECT_EQ(ErrorOf(source), "circle.csv: line 11: widths must be > 0, got right 5 and left 0");
}

TEST(TrackBuilder, OpenCenterline) {
  CenterlineSource source = Circle();
  // Drop a third of the circle: the last point is far from the first.
  source.points.resize(40);
  source.width_left.resize(40);
  source.width_right.resize(40);
  source.source_lines.resize(40);
  EXPECT_NE(ErrorOf(source).find("circle.csv: centerline is not closed: its last point (line 41)"),
            std::string::npos)
      << ErrorOf(source);
}

// A figure eight 200 m across: its passes cross at the origin, half a lap apart — a bridge.
CenterlineSource FigureEight() {
  return fixtures::FigureEightSource({.half_length = 100.0, .half_height = 50.0, .points = 160});
}

TEST(TrackBuilder, AFigureEightBuildsWithItsCrossing) {
  const Track track = BuildTrack(FigureEight());
  ASSERT_EQ(track.crossings().size(), 1u);
  const TrackCrossing& c = track.crossings()[0];
  EXPECT_NEAR(c.point.x, 0.0, 0.05);
  EXPECT_NEAR(c.point.y, 0.0, 0.05);
  EXPECT_NEAR(c.s_second - c.s_first, 0.5 * track.Length(), 1.0);
  // dy/dx = 2 · 50 / 100 = 1 on both passes, mirrored: they cross at 90°.
  EXPECT_NEAR(RadToDeg(c.angle), 90.0, 1.0);
  EXPECT_GT(c.radius, 8.0);
  EXPECT_FALSE(track.SamePass(c.s_first, c.s_second));
  EXPECT_FALSE(track.SamePass(c.s_second + 3.0, c.s_first - 2.0));
  EXPECT_TRUE(track.SamePass(c.s_first, c.s_first + 5.0));
  EXPECT_TRUE(track.SamePass(c.s_first, c.s_second - 0.25 * track.Length()));
  // The turning number is 0; the lobes are equal, so the direction is the sign of a near-zero area:
  // only that it is one of the two is checked.
  EXPECT_TRUE(track.Direction() == TrackDirection::kClockwise ||
              track.Direction() == TrackDirection::kCounterClockwise);
}

TEST(TrackBuilder, AtACrossingTheHintPicksThePass) {
  const Track track = BuildTrack(FigureEight());
  const TrackCrossing& c = track.crossings().at(0);
  for (const double pass : {c.s_first, c.s_second}) {
    // On the road at the crossing, and 1 m beside it: the hinted pass, not the other.
    for (const Vec2 p : {Vec2{0.3, 0.2}, Vec2{-0.5, 0.8}}) {
      const FrenetPoint f = track.ToFrenet(p, pass - 5.0);
      EXPECT_LT(std::abs(PeriodicDifference(f.s, pass, track.Length())), 2.0) << f.s;
    }
    // Off the road (6 m beside the pass, its widths are 4 m) and on the other pass's road: a
    // hinted query still keeps its pass.
    const Vec2 beside = track.ToMap(pass, 6.0);
    const FrenetPoint f = track.ToFrenet(beside, pass);
    EXPECT_LT(std::abs(PeriodicDifference(f.s, pass, track.Length())), 1e-6) << f.s;
    EXPECT_NEAR(f.d, 6.0, 1e-6);
  }
}

TEST(TrackBuilder, ALoopThatFoldsBackIsRejected) {
  // A circle with a 9 m curl: the centerline crosses itself about 30 m apart along it.
  CenterlineSource source;
  source.name = "curl.csv";
  for (int k = 0; k < 720; ++k) {
    const double a = kTwoPi * k / 720.0;
    const double bump = std::exp(-std::pow((a - 1.0) / 0.05, 2));
    source.points.push_back({100.0 * std::cos(a) + 9.0 * bump * std::cos(a + 60.0 * (a - 1.0)),
                             100.0 * std::sin(a) + 9.0 * bump * std::sin(a + 60.0 * (a - 1.0))});
    source.width_left.push_back(2.0);
    source.width_right.push_back(2.0);
  }
  const std::string error = ErrorOf(source);
  EXPECT_NE(error.find("curl.csv: centerline crosses itself near"), std::string::npos) << error;
  EXPECT_NE(error.find("m apart along it: a loop that folds back (a circuit may cross itself only "
                       "where its passes are at least 100 m apart, a bridge)"),
            std::string::npos)
      << error;
  // The same figure eight with a separation rule longer than half its lap is a fold.
  EXPECT_NE(ErrorOf(FigureEight(), {.min_crossing_separation = 400.0})
                .find("eight.csv: centerline crosses itself near"),
            std::string::npos);
  EXPECT_NE(ErrorOf(FigureEight(), {.min_crossing_separation = -1.0})
                .find("min_crossing_separation must be >= 0, got -1"),
            std::string::npos);
}

// A line that runs out and back over itself has no direction where it reverses: the fuzzer built
// a 598 m "track" from (150, 0), (0, 0), (150, 0), (0, 0), (0, 0), with NaN Frenet coordinates
// under the sanitizers. A turn of more than 150 deg is refused by its line; a repeated point is
// not a turn (tests/cli_test.sh loads one).
TEST(TrackBuilder, ACenterlineThatTurnsBackIsRejected) {
  CenterlineSource source = Circle();
  source.points[20] = source.points[18] + (source.points[18] - source.points[17]) * 0.5;
  EXPECT_NE(ErrorOf(source).find("circle.csv: the centerline turns back by"), std::string::npos)
      << ErrorOf(source);
  EXPECT_NE(ErrorOf(source).find("deg at line 21: a circuit turns by at most 150 deg"),
            std::string::npos)
      << ErrorOf(source);
  CenterlineSource back_and_forth;
  back_and_forth.name = "line.csv";
  back_and_forth.points = {{150, 0}, {0, 0}, {150, 0}, {0, 0}, {0, 0}};
  back_and_forth.width_left.assign(5, 2.0);
  back_and_forth.width_right.assign(5, 2.0);
  EXPECT_NE(ErrorOf(back_and_forth).find("line.csv: the centerline turns back by 180 deg at point"),
            std::string::npos)
      << ErrorOf(back_and_forth);
  source = Circle();
  source.points[7] = source.points[6];
  EXPECT_EQ(ErrorOf(source), "");
  // Sparse corners are not folds: a 12 m square's 90 deg corners still build.
  EXPECT_EQ(ErrorOf(Circle(4, 12.0, 2.0)), "");
}

// An oval's centerline as a GPS trace gives it: every point off by up to `noise` metres (a fixed
// pseudo-random pattern).
CenterlineSource NoisyOval(double noise) {
  CenterlineSource source;
  source.name = "noisy.csv";
  const double half_straight = 200.0, radius = 40.0;
  std::vector<Vec2> clean;
  for (double x = -half_straight; x < half_straight; x += 5.0) clean.push_back({x, -radius});
  for (int k = 0; k < 25; ++k)
    clean.push_back(
        {half_straight + radius * std::sin(kPi * k / 25), -radius * std::cos(kPi * k / 25)});
  for (double x = half_straight; x > -half_straight; x -= 5.0) clean.push_back({x, radius});
  for (int k = 0; k < 25; ++k)
    clean.push_back(
        {-half_straight - radius * std::sin(kPi * k / 25), radius * std::cos(kPi * k / 25)});
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const double k = static_cast<double>(i + 1);
    source.points.push_back({clean[i].x + noise * std::sin(k * 2.39996),
                             clean[i].y + noise * std::sin(k * 1.31 + 0.7)});
    source.width_left.push_back(6.0);
    source.width_right.push_back(6.0);
  }
  return source;
}

TEST(TrackBuilder, ANoisyCenterlineIsSmoothedUntilItsNormalsNoLongerCross) {
  const CenterlineSource noisy = NoisyOval(0.8);
  // Without retries the noise folds the inside edge.
  EXPECT_NE(
      ErrorOf(noisy, {.max_centerline_tolerance = 0.0}).find("noisy.csv: normals cross at s ="),
      std::string::npos)
      << ErrorOf(noisy, {.max_centerline_tolerance = 0.0});
  const Track track = BuildTrack(noisy);
  const TrackBuildReport& report = track.build_report();
  EXPECT_GT(report.centerline_tolerance, TrackBuildOptions{}.centerline_tolerance);
  EXPECT_LE(report.centerline_tolerance, TrackBuildOptions{}.max_centerline_tolerance);
  EXPECT_EQ(report.smoothing_raised_because.rfind("with ", 0), 0u)
      << report.smoothing_raised_because;
  EXPECT_NE(report.smoothing_raised_because.find("normals cross at s ="), std::string::npos);
  // Still the oval (the smoothed line keeps a little of the noise's wiggle: within 1.5 %).
  EXPECT_NEAR(track.Length(), 2 * 400.0 + kTwoPi * 40.0, 0.015 * track.Length());
  // A clean track keeps the tolerance it asked for.
  EXPECT_TRUE(BuildTrack(NoisyOval(0.0)).build_report().smoothing_raised_because.empty());
  EXPECT_DOUBLE_EQ(BuildTrack(NoisyOval(0.0)).build_report().centerline_tolerance, 0.2);
}

TEST(TrackBuilder, NormalsCrossWhenWidthExceedsTheRadius) {
  const CenterlineSource source = Circle(60, 50.0, 55.0);
  const TrackBuildOptions exact{.centerline_tolerance = 0.0, .max_centerline_tolerance = 0.0};
  EXPECT_NE(
      ErrorOf(source, exact)
          .find("circle.csv: normals cross at s = 0.0 m (50.00, 0.00): the left width 55.00 m "
                "exceeds the radius of curvature 49.9"),
      std::string::npos)
      << ErrorOf(source, exact);
  // No smoothing can fix a width beyond the radius: the error stays, and says how far it smoothed.
  EXPECT_NE(ErrorOf(source, {.centerline_tolerance = 0.0})
                .find("exceeds the radius of curvature 47.96 m (with the centerline smoothed up "
                      "to 2.00 m)"),
            std::string::npos)
      << ErrorOf(source, {.centerline_tolerance = 0.0});
}

TEST(TrackBuilder, BoundariesOfNearbyStretchesMayNotCross) {
  // Two parallel straights 20 m apart, each 12 m wide to the inside: their inside edges overlap.
  CenterlineSource source;
  source.name = "narrow.csv";
  for (double x = 0; x < 200; x += 2) source.points.push_back({x, 0});
  for (int k = 0; k <= 20; ++k)
    source.points.push_back({200 + 10 * std::sin(kPi * k / 20), 10 - 10 * std::cos(kPi * k / 20)});
  for (double x = 198; x > 0; x -= 2) source.points.push_back({x, 20});
  for (int k = 0; k < 20; ++k)
    source.points.push_back({-10 * std::sin(kPi * k / 20), 10 + 10 * std::cos(kPi * k / 20)});
  source.width_left.assign(source.points.size(), 9.9);
  source.width_right.assign(source.points.size(), 3.0);
  const std::string error = ErrorOf(source, {.centerline_tolerance = 0.0});
  EXPECT_EQ(error.rfind("narrow.csv: ", 0), 0u) << error;
  EXPECT_FALSE(error.empty());
}

TEST(TrackBuilder, BadOptions) {
  EXPECT_EQ(ErrorOf(Circle(), {.knot_spacing = 0.0}),
            "circle.csv: knot_spacing must be > 0, got 0");
  EXPECT_EQ(ErrorOf(Circle(), {.centerline_tolerance = -1.0}),
            "circle.csv: centerline_tolerance must be >= 0, got -1");
  EXPECT_EQ(ErrorOf(Circle(), {.surface_smoothing_length = -1.0}),
            "circle.csv: surface_smoothing_length must be >= 0, got -1");
  EXPECT_EQ(ErrorOf(Circle(), {.surface_smoothing_length = NAN}),
            "circle.csv: surface_smoothing_length must be >= 0, got nan");
}

// A file in millimetres (or a fuzzed one with a point 75 km away): a 314 km "circuit" would need
// 314,000 knots and seconds to build; it is refused before any is made.
TEST(TrackBuilder, RefusesATrackLongerThanAnyCircuit) {
  EXPECT_EQ(ErrorOf(Circle(60, 50e3)),
            "circle.csv: the centerline is 314 km long; a circuit is at most 200 km (are the "
            "coordinates in metres?)");
  EXPECT_EQ(ErrorOf(Circle(), {.knot_spacing = 1e-4}),
            "circle.csv: knot_spacing 0.0001 m gives over 1000000 knots on 0.3 km");
}

// A circular annulus from 45 m to 55 m, counter-clockwise, 90 nodes a side; the inner edge at
// height 0, outer node k at right_height(k).
BoundsSource Annulus(std::string name, const std::function<double(int)>& right_height) {
  BoundsSource source;
  source.name = std::move(name);
  for (int k = 0; k < 90; ++k) {
    const double a = kTwoPi * k / 90.0;
    source.left.push_back({45.0 * std::cos(a), 45.0 * std::sin(a), 0.0});
    source.right.push_back({55.0 * std::cos(a), 55.0 * std::sin(a), right_height(k)});
    source.center.push_back({50.0 * std::cos(a), 50.0 * std::sin(a)});
  }
  return source;
}

TEST(TrackBuilder, BoundsSourceMeasuresWidthsAndBanking) {
  // The outer edge 1 m higher: banking atan(1/10) with the right (outer) edge up, so negative by
  // the right-hand convention.
  const BoundsSource source = Annulus("annulus", [](int) { return 1.0; });
  const Track track = BuildTrack(source, {.centerline_tolerance = 0.0});
  for (double s = 0.0; s < track.Length(); s += 31.0) {
    // The polygon chords sit inside the arcs by up to r (1 - cos(π/90)) ≈ 0.03 m.
    EXPECT_NEAR(track.WidthLeft(s), 5.0, 0.04) << s;
    EXPECT_NEAR(track.WidthRight(s), 5.0, 0.04) << s;
    EXPECT_NEAR(track.Banking(s), -std::atan(0.1), 2e-3) << s;
    EXPECT_NEAR(track.Elevation(s), 0.5, 1e-2) << s;
  }
}

TEST(TrackBuilder, SurfaceSmoothingRemovesASpikeInTheNodeHeights) {
  // The annulus above, flat, with one outer node 1.4 m high (as IMS's map has at its turn 3
  // entry): as measured the centerline rises 0.70 m there, with grades of 27 %; smoothed over 20 m,
  // 0.04 m and 0.1 %, and the rest of the surface keeps its height.
  const BoundsSource source = Annulus("spike", [](int k) { return k == 45 ? 1.4 : 0.0; });
  const auto extremes = [](const Track& track) {
    double highest = 0.0, steepest = 0.0;
    for (double s = 0.0; s < track.Length(); s += 0.25) {
      highest = std::max(highest, track.SurfaceHeight(s, 0.0));
      steepest = std::max(steepest, std::abs(track.Grade(s)));
    }
    return std::pair{highest, steepest};
  };
  const Track raw =
      BuildTrack(source, {.centerline_tolerance = 0.0, .surface_smoothing_length = 0.0});
  const Track smooth = BuildTrack(source, {.centerline_tolerance = 0.0});
  const auto [raw_high, raw_steep] = extremes(raw);
  const auto [smooth_high, smooth_steep] = extremes(smooth);
  EXPECT_GT(raw_high, 0.6);
  EXPECT_GT(raw_steep, 0.1);
  EXPECT_LT(smooth_high, 0.1);
  EXPECT_LT(smooth_steep, 0.005);
  const double opposite = smooth.ToFrenet({50.0, 0.0}).s;  // node 0, half a lap from the spike
  EXPECT_NEAR(smooth.SurfaceHeight(opposite, 0.0), 0.0, 0.01);
  EXPECT_NEAR(smooth.Banking(opposite), 0.0, 1e-3);
}

TEST(TrackBuilder, ApronOnlyChangesTheLaneCorridor) {
  // A 400 m × 200 m rounded rectangle, 7.5 m each side, with a 20 m wide apron on the inside of
  // part of one straight.
  BoundsSource source;
  source.name = "apron";
  std::vector<Vec2> center;
  for (double x = -200; x < 200; x += 2) center.push_back({x, -100});
  for (int k = 0; k < 60; ++k)
    center.push_back({200 + 100 * std::sin(kPi * k / 60), -100 * std::cos(kPi * k / 60)});
  for (double x = 200; x > -200; x -= 2) center.push_back({x, 100});
  for (int k = 0; k < 60; ++k)
    center.push_back({-200 - 100 * std::sin(kPi * k / 60), 100 * std::cos(kPi * k / 60)});
  const Track plain = [&] {
    CenterlineSource c;
    c.name = "plain";
    c.points = center;
    c.width_left.assign(center.size(), 7.5);
    c.width_right.assign(center.size(), 7.5);
    return BuildTrack(c, {.centerline_tolerance = 0.0});
  }();
  for (std::size_t k = 0; k < plain.NumKnots(); k += 2) {
    const double s = plain.KnotS(k);
    const Vec2 p = plain.ToMap(s, 0.0);
    const bool apron = p.y < 0 && std::abs(p.x) < 80.0 && plain.Curvature(s) == plain.Curvature(s);
    const double extra = apron && std::abs(p.x) < 60.0 ? 20.0
                         : apron                       ? 20.0 * (80.0 - std::abs(p.x)) / 20.0
                                                       : 0.0;
    const Vec2 l = plain.ToMap(s, 7.5 + extra);
    const Vec2 r = plain.ToMap(s, -7.5);
    source.left.push_back({l.x, l.y, 0.0});
    source.right.push_back({r.x, r.y, 0.0});
    source.center.push_back((l + r) * 0.5);
  }
  const Track track = BuildTrack(source);
  const FrenetPoint mid = track.ToFrenet({0.0, -100.0});
  EXPECT_NEAR(mid.d, 0.0, 0.05);  // the centerline stays on the racing surface
  EXPECT_NEAR(track.WidthLeft(mid.s), 27.5, 0.05);
  EXPECT_NEAR(track.LaneWidthLeft(mid.s), 7.5, 0.05);
  EXPECT_NEAR(track.LaneWidthRight(mid.s), 7.5, 0.05);
  EXPECT_TRUE(track.Contains(Vec2{0.0, -80.0}));  // on the apron: inside the limits
  const FrenetPoint far = track.ToFrenet({0.0, 100.0});
  EXPECT_NEAR(track.LaneWidthLeft(far.s), track.WidthLeft(far.s), 1e-9);
}

}  // namespace
}  // namespace slipstream
