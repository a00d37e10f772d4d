#include "track/builtin_tracks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/csv.h"
#include "common/text_file.h"
#include "geometry/angles.h"
#include "track/lane.h"

namespace slipstream {
namespace {

const Track& Ims() {
  static const Track track = LoadBuiltinImsTrack();
  return track;
}

CsvTable NpcCsv(int index) {
  const std::string path = std::string(SLIPSTREAM_SOURCE_DIR) +
                           "/data/scenarios/aichallenge2021-train/npc" + std::to_string(index) +
                           ".csv";
  return ParseNumericCsv(ReadTextFile(path), path);
}

std::vector<Vec2> NpcPath(int index) {
  std::vector<Vec2> points;
  for (const auto& row : NpcCsv(index).rows)
    points.push_back({row[0], row[2]});  // Unity (x, z) = map (x, y)
  return points;
}

TEST(BuiltinIms, LapLengthAndDirection) {
  // Official 2.5 mi = 4023 m is measured 15 ft from the inside wall; the map's midline is longer.
  EXPECT_NEAR(Ims().Length(), 4074.0, 10.0);
  EXPECT_EQ(Ims().Direction(), TrackDirection::kCounterClockwise);
}

TEST(BuiltinIms, FourTurnsBankedAboutNineDegrees) {
  const Track& track = Ims();
  // Each quarter of the lap holds one turn: the stretch where the curvature is over 1/350 m.
  int turns = 0;
  double most_banked = 0.0;
  for (int quarter = 0; quarter < 4; ++quarter) {
    std::vector<double> bank_deg, radius;
    for (double s = quarter * track.Length() / 4; s < (quarter + 1) * track.Length() / 4;
         s += 2.0) {
      if (track.Curvature(s) > 1.0 / 350.0) {
        bank_deg.push_back(RadToDeg(track.Banking(s)));
        radius.push_back(1.0 / track.Curvature(s));
      }
    }
    ASSERT_GT(bank_deg.size(), 100u) << "quarter " << quarter;  // > 200 m of turn
    const auto median = [](std::vector<double> v) {
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    // Counter-clockwise: the outside (right) edge is up, negative by the right-hand rule.
    // Official: 9°12' = 9.2°.
    EXPECT_NEAR(median(bank_deg), -9.0, 0.6) << "quarter " << quarter;  // measured 8.55..9.25
    EXPECT_NEAR(median(radius), 260.0, 40.0) << "quarter " << quarter;
    most_banked = std::min(most_banked, *std::min_element(bank_deg.begin(), bank_deg.end()));
    ++turns;
  }
  EXPECT_EQ(turns, 4);
  EXPECT_GT(most_banked, -9.6);
}

TEST(BuiltinIms, StraightsAreFlatAndWidthsAreTheMaps) {
  const Track& track = Ims();
  const FrenetPoint grid = track.ToFrenet({1.0, -1.0});  // the start grid on the front straight
  EXPECT_NEAR(RadToDeg(track.Banking(grid.s)), 0.0, 1.5);
  EXPECT_NEAR(track.WidthLeft(grid.s) + track.WidthRight(grid.s), 14.9, 0.5);
  // The apron stretches: the lanelet is 25-43 m wide, the lane corridor keeps ~15-16 m.
  double widest = 0.0, widest_lane = 0.0;
  for (std::size_t k = 0; k < track.NumKnots(); ++k) {
    widest = std::max(widest, track.profile().width_left[k] + track.profile().width_right[k]);
    widest_lane = std::max(
        widest_lane, track.profile().lane_width_left[k] + track.profile().lane_width_right[k]);
  }
  EXPECT_GT(widest, 38.0);
  EXPECT_LT(widest_lane, 21.0);
}

TEST(BuiltinIms, UtmAndLocalProjectionsAgree) {
  const auto xml = ReadTextFile(std::string(SLIPSTREAM_SOURCE_DIR) + "/data/" + kImsMapDataPath);
  Lanelet2Options local = AiChallenge2021MapOptions();
  local.projector = Lanelet2Projector::kLocal;
  const BoundsSource utm = ParseLanelet2Loop(xml, "ims", AiChallenge2021MapOptions());
  const BoundsSource mgrs = ParseLanelet2Loop(xml, "ims", local);
  ASSERT_EQ(utm.left.size(), mgrs.left.size());
  for (std::size_t i = 0; i < utm.left.size(); ++i) {
    EXPECT_NEAR(utm.left[i].x, mgrs.left[i].x, 0.01) << i;
    EXPECT_NEAR(utm.left[i].y, mgrs.left[i].y, 0.01) << i;
  }
  // SOURCE.md of shared/data/ims: map = (local_x - 65162.247, local_y - 5076.502); node 1 has
  // local (64960.9717, 5082.8946).
  EXPECT_NEAR(utm.left[0].x, 64960.9717 - 65162.247, 0.01);
  EXPECT_NEAR(utm.left[0].y, 5082.8946 - 5076.502, 0.01);
}

TEST(BuiltinIms, EveryNpcPathLiesInsideTheTrackLimits) {
  const Track& track = Ims();
  for (int npc = 1; npc <= 5; ++npc) {
    const auto path = NpcPath(npc);
    ASSERT_GT(path.size(), 3000u);
    double s_hint = track.ToFrenet(path[0]).s;
    double min_margin = INFINITY;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const FrenetPoint f = track.ToFrenet(path[i], s_hint);
      s_hint = f.s;
      ASSERT_TRUE(track.Contains(f))
          << "npc" << npc << " point " << i << " at s = " << f.s << ", d = " << f.d;
      min_margin = std::min({min_margin, track.WidthLeft(f.s) - f.d, track.WidthRight(f.s) + f.d});
    }
    // Measured: npc1 and npc4 come within 0.34 m of the inner edge at their closest; the others
    // keep more. (The rule is about the base point; this guards against a shifted map frame.)
    EXPECT_GT(min_margin, 0.3) << "npc" << npc;
  }
}

TEST(BuiltinIms, SurfaceFollowsTheRoadTheNpcsWereRecordedOn) {
  // The NPC paths were recorded in the competition's simulator: Unity y is the height of each
  // car's origin on that simulator's road. The map's own node heights jump by up to 1.4 m between
  // nodes (turn 3 entry); as measured they put the surface up to 1.10 m off these heights (rms
  // 0.10 m, grades to 9.9 %), smoothed (TrackBuildOptions::surface_smoothing_length) 0.61 m
  // (rms 0.083 m, grades under 1.5 %).
  const Track& track = Ims();
  std::vector<double> residual;
  for (int npc = 1; npc <= 5; ++npc) {
    const CsvTable table = NpcCsv(npc);
    double s_hint = track.ToFrenet({table.rows[0][0], table.rows[0][2]}).s;
    for (const auto& row : table.rows) {
      const FrenetPoint f = track.ToFrenet({row[0], row[2]}, s_hint);
      s_hint = f.s;
      residual.push_back(row[1] - track.SurfaceHeight(f.s, f.d));
    }
  }
  double mean = 0.0;
  for (const double r : residual) mean += r / static_cast<double>(residual.size());
  double sum_sq = 0.0, worst = 0.0;
  for (const double r : residual) {
    sum_sq += (r - mean) * (r - mean);
    worst = std::max(worst, std::abs(r - mean));
  }
  EXPECT_NEAR(mean, 0.0, 0.1);  // the cars' origin is on the road (measured -0.03 m)
  EXPECT_LT(std::sqrt(sum_sq / static_cast<double>(residual.size())), 0.09);
  EXPECT_LT(worst, 0.7);
  double steepest = 0.0;
  for (double s = 0.0; s < track.Length(); s += 0.5) {
    steepest = std::max(steepest, std::abs(track.Grade(s)));
  }
  EXPECT_LT(steepest, 0.02);
}

TEST(BuiltinIms, NpcsDriveTheirLanes) {
  // winning-entry-notes.md: npc1, npc4 ~4.5 m inside the centerline, npc2, npc5 on it, npc3 ~5 m
  // outside. Median offsets over the lap, on the racing surface's centerline.
  const Track& track = Ims();
  const double expected[] = {4.5, 0.0, -5.0, 4.5, 0.0};
  for (int npc = 1; npc <= 5; ++npc) {
    const auto path = NpcPath(npc);
    std::vector<double> d;
    double s_hint = track.ToFrenet(path[0]).s;
    for (const Vec2& p : path) {
      const FrenetPoint f = track.ToFrenet(p, s_hint);
      s_hint = f.s;
      d.push_back(f.d * track.InsideSign());
    }
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    EXPECT_NEAR(d[d.size() / 2], expected[npc - 1], 1.5) << "npc" << npc;
  }
}

TEST(BuiltinIms, WinningEntryLanesFitTheCorridor) {
  const auto lanes = MakeThreeLanes(Ims(), WinningEntryLaneOffsets());
  EXPECT_LT(lanes[static_cast<int>(LaneId::kInner)].Length(),
            lanes[static_cast<int>(LaneId::kOuter)].Length());
}

}  // namespace
}  // namespace slipstream
