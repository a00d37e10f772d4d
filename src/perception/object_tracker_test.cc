#include "perception/object_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "geometry/angles.h"
#include "track/test_tracks.h"

namespace slipstream {
namespace {

// A stadium with 600 m straights: s in [0, 600) is the first straight along +x at y = -100.
Track Oval() {
  return fixtures::OvalTrack({.half_straight = 300.0, .radius = 100.0, .width = 8.0});
}

Detection At(const Track& track, double s, double d) {
  Detection det;
  det.s = s;
  det.d = d;
  det.box.center = track.ToMap(s, d);
  det.box.heading = track.Heading(s);
  det.box.length = 4.9;
  det.box.width = 1.9;
  det.points = 30;
  return det;
}

constexpr double kScan = 0.1;

class TrackerTest : public ::testing::Test {
 protected:
  Track track = Oval();
  TrackerParams params;
  // The sensor at s = ego_s on the centreline.
  Vec2 Sensor(double ego_s) const { return track.ToMap(ego_s, 0.0); }
};

TEST_F(TrackerTest, ACarIsConfirmedAfterThreeHitsInFiveScansAndKeepsItsId) {
  ObjectTracker tracker(track, params);
  for (int k = 0; k < 2; ++k) {
    const std::vector<Detection> found = {At(track, 50.0 + 4.0 * k, 2.0)};
    tracker.Update(found, k * kScan, Sensor(10.0), 40.0);
    EXPECT_TRUE(tracker.ConfirmedAt(k * kScan).empty()) << "tentative after " << k + 1 << " hits";
  }
  for (int k = 2; k < 10; ++k) {
    const std::vector<Detection> found = {At(track, 50.0 + 4.0 * k, 2.0)};
    const TrackerUpdate u = tracker.Update(found, k * kScan, Sensor(10.0 + 4.0 * k), 40.0);
    EXPECT_EQ(u.matched, 1);
    EXPECT_EQ(u.born, 0);
    const std::vector<TrackedObject> confirmed = tracker.ConfirmedAt(k * kScan);
    ASSERT_EQ(confirmed.size(), 1u) << "scan " << k;
    EXPECT_EQ(confirmed[0].id, 1u);
  }
}

TEST_F(TrackerTest, ASpuriousDetectionIsNeverConfirmedAndIsDeleted) {
  ObjectTracker tracker(track, params);
  const std::vector<Detection> once = {At(track, 80.0, -3.0)};
  tracker.Update(once, 0.0, Sensor(10.0), 40.0);
  EXPECT_EQ(tracker.tracks().size(), 1u);
  // Two more scans without it: 1 hit + 2 scans left of the 5 cannot make 3 → deleted on the 3rd.
  tracker.Update({}, 0.1, Sensor(14.0), 40.0);
  tracker.Update({}, 0.2, Sensor(18.0), 40.0);
  EXPECT_EQ(tracker.tracks().size(), 1u) << "can still reach 3 of 5";
  tracker.Update({}, 0.3, Sensor(22.0), 40.0);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST_F(TrackerTest, AConfirmedCarMissedWhereItIsVisibleIsDeletedAfterThreeScans) {
  ObjectTracker tracker(track, params);
  for (int k = 0; k < 5; ++k)
    tracker.Update(std::vector<Detection>{At(track, 60.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                   40.0);
  ASSERT_EQ(tracker.ConfirmedAt(0.4).size(), 1u);
  for (int k = 5; k < 7; ++k) {
    tracker.Update({}, k * kScan, Sensor(0.0), 40.0);
    ASSERT_EQ(tracker.ConfirmedAt(k * kScan).size(), 1u) << "kept after " << k - 4 << " misses";
  }
  const TrackerUpdate u = tracker.Update({}, 7 * kScan, Sensor(0.0), 40.0);
  EXPECT_EQ(u.deleted, 1);
  EXPECT_TRUE(tracker.tracks().empty());
}

// The blind zone: a car right behind a nearer car, on the same bearing from the sensor, is in its
// LiDAR shadow. It coasts on its prediction for seconds and is matched again, same id, when it
// reappears.
TEST_F(TrackerTest, ACarInTheShadowOfANearerOneCoastsAndKeepsItsId) {
  ObjectTracker tracker(track, params);
  const double v = 40.0;
  const auto scan = [&](int k, bool far_seen) {
    const double t = k * kScan;
    const double ego = 0.0 + v * t;
    std::vector<Detection> found = {At(track, ego + 15.0, 0.0)};  // the near car, dead ahead
    if (far_seen) found.push_back(At(track, ego + 40.0, 0.3));    // behind it, same lane
    return tracker.Update(found, t, Sensor(ego), v);
  };
  // 1.5 s seen (the filter has learnt that it holds its speed), then 2.5 s hidden.
  for (int k = 0; k < 15; ++k) scan(k, true);
  std::vector<TrackedObject> both = tracker.ConfirmedAt(1.4);
  ASSERT_EQ(both.size(), 2u);
  const std::uint32_t far_id = both[0].s.x > both[1].s.x ? both[0].id : both[1].id;
  for (int k = 15; k < 40; ++k) {
    const TrackerUpdate u = scan(k, false);
    ASSERT_EQ(u.coasting, 1) << "scan " << k;
    ASSERT_EQ(tracker.ConfirmedAt(k * kScan).size(), 2u) << "deleted in the shadow at scan " << k;
  }
  for (int k = 40; k < 43; ++k) scan(k, true);
  both = tracker.ConfirmedAt(4.2);
  ASSERT_EQ(both.size(), 2u);
  const TrackedObject& far = both[0].s.x > both[1].s.x ? both[0] : both[1];
  EXPECT_EQ(far.id, far_id) << "the same car, not a new track";
  EXPECT_NEAR(far.s.x, v * 4.2 + 40.0, 0.5);
}

// The same hidden car with nothing in front of it is missed, not coasted: the shadow rule, not
// a general patience, keeps it.
TEST_F(TrackerTest, WithoutANearerDetectionTheUnseenCarIsDeleted) {
  ObjectTracker tracker(track, params);
  for (int k = 0; k < 5; ++k)
    tracker.Update(std::vector<Detection>{At(track, 40.0 + 4.0 * k, 0.3)}, k * kScan, Sensor(0.0),
                   40.0);
  for (int k = 5; k < 8; ++k) tracker.Update({}, k * kScan, Sensor(0.0), 40.0);
  EXPECT_TRUE(tracker.ConfirmedAt(0.8).empty());
}

TEST_F(TrackerTest, BeyondTheSensorsRangeACarCoasts) {
  params.max_range = 60.0;
  ObjectTracker tracker(track, params);
  for (int k = 0; k < 5; ++k)
    tracker.Update(std::vector<Detection>{At(track, 50.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                   40.0);
  // It drives away from a sensor at s = 0 at 40 m/s: beyond 60 m after ~0.2 s more.
  for (int k = 5; k < 15; ++k) tracker.Update({}, k * kScan, Sensor(0.0), 40.0);
  ASSERT_EQ(tracker.ConfirmedAt(1.4).size(), 1u);
  EXPECT_TRUE(tracker.ConfirmedAt(1.4)[0].coasting);
}

TEST_F(TrackerTest, TheGateKeepsAFarDetectionFromTheTrackAndItIsBornAsAnother) {
  ObjectTracker tracker(track, params);
  for (int k = 0; k < 8; ++k)
    tracker.Update(std::vector<Detection>{At(track, 50.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                   40.0);
  // 8 m ahead of where the car must be: outside the 6 m gate, and off its footprint: a new car.
  const TrackerUpdate u = tracker.Update(
      std::vector<Detection>{At(track, 50.0 + 4.0 * 8 + 8.0, 0.0)}, 0.8, Sensor(0.0), 40.0);
  EXPECT_EQ(u.matched, 0);
  EXPECT_EQ(u.born, 1);
}

// A car split in two clusters: one is matched, the other lies on the car's footprint and births
// no second track.
TEST_F(TrackerTest, ASecondClusterOnATrackedCarBirthsNothing) {
  ObjectTracker tracker(track, params);
  for (int k = 0; k < 8; ++k)
    tracker.Update(std::vector<Detection>{At(track, 50.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                   40.0);
  const double s = 50.0 + 4.0 * 8;
  const TrackerUpdate u = tracker.Update(
      std::vector<Detection>{At(track, s, 0.0), At(track, s + 2.5, 0.4)}, 0.8, Sensor(0.0), 40.0);
  EXPECT_EQ(u.matched, 1);
  EXPECT_EQ(u.born, 0);
  EXPECT_EQ(tracker.tracks().size(), 1u);
}

// The 16-laser sensor puts two or three points on a car 40–60 m ahead: two-point clusters keep
// a track born closer, and birth none of their own.
TEST_F(TrackerTest, ADetectionOfTooFewPointsBirthsNothingButKeepsATrack) {
  ObjectTracker tracker(track, params);
  Detection sparse = At(track, 120.0, 2.0);
  sparse.points = params.birth_min_points - 1;
  EXPECT_EQ(tracker.Update(std::vector<Detection>{sparse}, 0.0, Sensor(0.0), 40.0).born, 0);
  EXPECT_TRUE(tracker.tracks().empty());

  ObjectTracker kept(track, params);
  for (int k = 0; k < 5; ++k)
    kept.Update(std::vector<Detection>{At(track, 50.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                40.0);
  for (int k = 5; k < 12; ++k) {
    Detection d = At(track, 50.0 + 4.0 * k, 0.0);
    d.points = params.birth_min_points - 1;
    const TrackerUpdate u = kept.Update(std::vector<Detection>{d}, k * kScan, Sensor(0.0), 40.0);
    EXPECT_EQ(u.matched, 1) << "scan " << k;
  }
  ASSERT_EQ(kept.ConfirmedAt(1.1).size(), 1u);
  EXPECT_EQ(kept.ConfirmedAt(1.1)[0].hits, 12);
}

// A track held at d = 0 by dense scans, then one detection 0.8 m to the left: one of a few
// points (a face or a corner of the car) moves the lateral offset less than a dense one, and
// along the track both measure the same. sparse_points = 0 treats them alike.
TEST_F(TrackerTest, ASparseDetectionMovesTheLateralOffsetLessThanADenseOne) {
  const auto after = [&](const TrackerParams& p, int points) {
    ObjectTracker tracker(track, p);
    for (int k = 0; k < 5; ++k)
      tracker.Update(std::vector<Detection>{At(track, 50.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                     40.0);
    Detection d = At(track, 70.5, 0.8);
    d.points = points;
    EXPECT_EQ(tracker.Update(std::vector<Detection>{d}, 0.5, Sensor(0.0), 40.0).matched, 1);
    return tracker.tracks().at(0);
  };
  ASSERT_LT(3, params.sparse_points);
  const TrackedObject dense = after(params, 30), sparse = after(params, 3);
  EXPECT_GT(dense.d.x, 0.3);
  EXPECT_LT(sparse.d.x, 0.5 * dense.d.x);
  EXPECT_GT(sparse.d.x, 0.0);
  EXPECT_DOUBLE_EQ(sparse.s.x, dense.s.x);
  TrackerParams alike = params;
  alike.sparse_points = 0;
  EXPECT_DOUBLE_EQ(after(alike, 3).d.x, dense.d.x);
}

// A car that pulls away faster than its track predicts, seen only as a few points on its rear
// (no detection): with support_update its track follows those points; without, it coasts on
// its prediction and falls behind the car.
TEST_F(TrackerTest, SupportPointsOnACarsRearFaceMeasureItsTrack) {
  const auto run = [&](bool update) {
    params.support_update = update;
    ObjectTracker tracker(track, params);
    for (int k = 0; k < 8; ++k)
      tracker.Update(std::vector<Detection>{At(track, 50.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                     40.0);
    double s = 50.0 + 4.0 * 7;
    for (int k = 8; k < 16; ++k) {
      s += 5.0;  // 50 m/s from here
      const std::vector<Vec2> rear = {track.ToMap(s - 2.45, -0.5), track.ToMap(s - 2.45, 0.4)};
      tracker.Update({}, k * kScan, Sensor(0.0), 40.0, true, rear);
    }
    const std::vector<TrackedObject> confirmed = tracker.ConfirmedAt(1.5);
    return confirmed.empty() ? INFINITY : std::abs(confirmed[0].s.x - s);
  };
  EXPECT_LT(run(true), 1.0);
  EXPECT_GT(run(false), 3.0);  // or deleted once the points left its box
}

// A track that lags its car (its detections out of its gate) does not keep the car's detections
// from a track of their own; once that one is confirmed, the two are one car and merge into the
// older id with the newer's state.
TEST_F(TrackerTest, ATrackBornBesideALaggingOneMergesIntoItsId) {
  const auto run = [&](double merge_share) {
    params.gate_distance = 1.0;
    params.delete_misses = 5;  // the lagging track outlives the new one's confirmation
    params.merge_share = merge_share;
    ObjectTracker tracker(track, params);
    for (int k = 0; k < 5; ++k)
      tracker.Update(std::vector<Detection>{At(track, 50.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                     40.0);
    TrackerUpdate u;
    int born = 0, merged = 0;
    for (int k = 5; k < 8; ++k) {
      // 1.5 m ahead of where the track predicts the car.
      u = tracker.Update(std::vector<Detection>{At(track, 51.5 + 4.0 * k, 0.0)}, k * kScan,
                         Sensor(0.0), 40.0);
      born += u.born;
      merged += u.merged;
    }
    EXPECT_EQ(born, 1) << "the lagging track, unmatched, does not stop the birth";
    return std::make_pair(merged, tracker.ConfirmedAt(0.7));
  };
  const auto [merged, confirmed] = run(0.5);
  EXPECT_EQ(merged, 1);
  ASSERT_EQ(confirmed.size(), 1u);
  EXPECT_EQ(confirmed[0].id, 1u);
  EXPECT_NEAR(confirmed[0].s.x, 51.5 + 4.0 * 7, 0.5);
  EXPECT_EQ(run(0.0).second.size(), 2u) << "merge_share 0: two tracks";
}

// Two cars side by side, one lane apart: the global assignment keeps each on its own.
TEST_F(TrackerTest, SideBySideCarsKeepTheirIds) {
  ObjectTracker tracker(track, params);
  const auto found = [&](int k) {
    return std::vector<Detection>{At(track, 50.0 + 4.0 * k, 1.9), At(track, 50.0 + 4.0 * k, -1.9)};
  };
  for (int k = 0; k < 5; ++k) tracker.Update(found(k), k * kScan, Sensor(0.0), 40.0);
  std::vector<TrackedObject> cars = tracker.ConfirmedAt(0.4);
  ASSERT_EQ(cars.size(), 2u);
  const std::uint32_t left_id = cars[0].d.x > 0.0 ? cars[0].id : cars[1].id;
  for (int k = 5; k < 30; ++k) tracker.Update(found(k), k * kScan, Sensor(0.0 + 4.0 * k), 40.0);
  cars = tracker.ConfirmedAt(2.9);
  ASSERT_EQ(cars.size(), 2u);
  EXPECT_EQ(cars[0].d.x > 0.0 ? cars[0].id : cars[1].id, left_id);
}

TEST_F(TrackerTest, TheSpeedConvergesFromTheEgosAndThePredictionLeadsByTheLatency) {
  ObjectTracker tracker(track, params);
  const double v = 38.0;
  for (int k = 0; k < 30; ++k) {
    tracker.Update(std::vector<Detection>{At(track, 40.0 + v * k * kScan, -1.0)}, k * kScan,
                   Sensor(v * k * kScan), 45.0);
  }
  const std::vector<TrackedObject> now = tracker.ConfirmedAt(2.9);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_NEAR(now[0].s.v, v, 0.3);
  EXPECT_NEAR(now[0].Speed(track), v, 0.3) << "on the straight, speed = ṡ";
  // Used 0.7 s later (the perception latency): 0.7 s further along.
  const std::vector<TrackedObject> later = tracker.ConfirmedAt(2.9 + 0.7);
  ASSERT_EQ(later.size(), 1u);
  EXPECT_NEAR(later[0].s.x - now[0].s.x, v * 0.7, 0.3);
  EXPECT_NEAR(later[0].box.center.x - now[0].box.center.x, v * 0.7, 0.3);
  EXPECT_GT(later[0].SigmaS(), now[0].SigmaS());
}

// The standing start: a car launching at 5 m/s² beside the ego. The filter finds the
// acceleration, so the track keeps up with the car and its prediction carries the launch (a
// constant-speed prediction would fall 2.5 m short at 1 s).
TEST_F(TrackerTest, ALaunchingCarIsFollowedAndItsPredictionCarriesTheAcceleration) {
  ObjectTracker tracker(track, params);
  const double a = 5.0;
  const auto s_at = [&](double t) { return 50.0 + 0.5 * a * t * t; };
  for (int k = 0; k <= 40; ++k) {
    const double t = k * kScan;
    tracker.Update(std::vector<Detection>{At(track, s_at(t), 2.0)}, t, Sensor(0.5 * a * t * t),
                   a * t);
  }
  const std::vector<TrackedObject> now = tracker.ConfirmedAt(4.0);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_NEAR(now[0].s.x, s_at(4.0), 0.3);
  EXPECT_NEAR(now[0].s.v, a * 4.0, 1.0);
  EXPECT_NEAR(now[0].s.a, a, 1.5);
  const PredictedObject p = PredictObject(now[0], track, params, {});
  ASSERT_GE(p.path.size(), 10u);
  EXPECT_NEAR(p.path[9].time, 5.0, 1e-9);
  EXPECT_NEAR(p.path[9].s, s_at(5.0), 1.0);
  EXPECT_GT(p.path[9].v_s, now[0].s.v + 2.0);
}

TEST_F(TrackerTest, AStaleScanIsIgnoredAnEmptyOneCoastsANanDetectionIsRejected) {
  ObjectTracker tracker(track, params);
  for (int k = 0; k < 5; ++k)
    tracker.Update(std::vector<Detection>{At(track, 50.0 + 4.0 * k, 0.0)}, k * kScan, Sensor(0.0),
                   40.0);
  const TrackerUpdate stale =
      tracker.Update(std::vector<Detection>{At(track, 90.0, 0.0)}, 0.3, Sensor(0.0), 40.0);
  EXPECT_EQ(stale.status, TrackerUpdate::Status::kStale);
  EXPECT_NE(stale.message.find("not after the last"), std::string::npos) << stale.message;
  EXPECT_EQ(tracker.last_stamp(), 0.4);
  for (int k = 5; k < 12; ++k) {
    const TrackerUpdate empty = tracker.Update({}, k * kScan, Sensor(0.0), 40.0, false);
    EXPECT_EQ(empty.status, TrackerUpdate::Status::kNoData);
  }
  ASSERT_EQ(tracker.ConfirmedAt(1.1).size(), 1u) << "empty scans are no misses";
  Detection nan = At(track, 100.0, 0.0);
  nan.d = NAN;
  const TrackerUpdate bad = tracker.Update(std::vector<Detection>{nan}, 1.2, Sensor(0.0), 40.0);
  EXPECT_EQ(bad.rejected, 1);
  EXPECT_EQ(bad.born, 0);
  for (const TrackedObject& t : tracker.tracks()) EXPECT_TRUE(std::isfinite(t.d.x));
}

TEST_F(TrackerTest, TheStateWrapsAroundTheLap) {
  ObjectTracker tracker(track, params);
  const double length = track.Length();
  for (int k = 0; k < 20; ++k) {
    const double s = WrapPeriodic(length - 30.0 + 4.0 * k, length);
    tracker.Update(std::vector<Detection>{At(track, s, 0.0)}, k * kScan,
                   Sensor(WrapPeriodic(s - 20.0, length)), 40.0);
  }
  const std::vector<TrackedObject> cars = tracker.ConfirmedAt(1.9);
  ASSERT_EQ(cars.size(), 1u);
  EXPECT_EQ(cars[0].id, 1u);
  EXPECT_NEAR(cars[0].s.x, 46.0, 0.3);
  EXPECT_NEAR(cars[0].s.v, 40.0, 0.5);
}

TEST(PredictObjectTest, KeepsTheLateralOffsetAndGrowsItsSigma) {
  const Track track = Oval();
  TrackedObject t;
  t.id = 3;
  t.s = {.x = 100.0, .v = 40.0, .pp = 0.1, .vv = 0.2};
  t.d = {-2.0, 0.1, 0.04, 0.0, 0.05};
  const PredictedObject p = PredictObject(t, track, {}, {});
  ASSERT_EQ(p.path.size(), 50u);
  EXPECT_FALSE(p.lane_change);
  EXPECT_NEAR(p.path.back().time, 5.0, 1e-9);
  EXPECT_NEAR(p.path.back().s, 300.0, 1e-9);
  EXPECT_EQ(p.path.back().d, -2.0);
  for (std::size_t k = 1; k < p.path.size(); ++k) EXPECT_GT(p.path[k].sigma, p.path[k - 1].sigma);
  // σ_s(5 s) is the filter's own prediction (Singer's model, perception/singer_model_test.cc);
  // without an acceleration it keeps ṡ.
  const SingerAxis at5 = PredictSinger(t.s, 5.0, AlongTrackModel(TrackerParams{}));
  EXPECT_NEAR(p.path.back().sigma, std::sqrt(at5.pp), 1e-9);
  EXPECT_GT(at5.pp, 0.1 + 25.0 * 0.2);
  EXPECT_NEAR(p.path.back().v_s, 40.0, 1e-12);
}

TEST(PredictObjectTest, ALateralRateAboveTheThresholdIsALaneChangeToTheLimits) {
  const Track track = Oval();
  TrackedObject t;
  t.s = {.x = 100.0, .v = 40.0, .pp = 0.1, .vv = 0.2};
  t.d = {0.0, 2.0, 0.04, 0.0, 0.05};
  const PredictedObject p = PredictObject(t, track, {}, {});
  EXPECT_TRUE(p.lane_change);
  EXPECT_NEAR(p.path[9].d, 2.0, 1e-9);                  // 1 s at 2 m/s
  EXPECT_NEAR(p.path.back().d, 8.0 - 0.5 * 1.9, 1e-9);  // stopped at the limit less half a car
}

TEST(TrackerParamsTest, ValidateNamesTheField) {
  TrackerParams p;
  EXPECT_EQ(Validate(p), "");
  p.confirm_hits = 6;
  EXPECT_EQ(Validate(p), "confirm_hits: must be in [1, confirm_window]");
  p = {};
  p.gate_chi2 = NAN;
  EXPECT_EQ(Validate(p), "gate_chi2: must be > 0");
  p = {};
  p.birth_min_points = 0;
  EXPECT_EQ(Validate(p), "birth_min_points: must be in [1, 10000]");
  p = {};
  p.sparse_sigma_d = NAN;
  EXPECT_EQ(Validate(p), "sparse_sigma_d: must be in (0, 100] m");
  p = {};
  p.sparse_points = -1;
  EXPECT_EQ(Validate(p), "sparse_points: must be in [0, 10000]");
  p = {};
  p.merge_share = 1.5;
  EXPECT_EQ(Validate(p), "merge_share: must be in [0, 1]");
  PredictionParams q;
  EXPECT_EQ(Validate(q), "");
  q.horizon = 0.05;
  EXPECT_EQ(Validate(q), "horizon: must be in [step, 30]");
}

}  // namespace
}  // namespace slipstream
