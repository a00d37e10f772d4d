#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "perception/object_detector.h"
#include "perception/singer_model.h"
#include "track/track.h"

namespace slipstream {

/// The multi-object tracker's parameters. The state of a car is its Frenet (s, d, ṡ, s̈, ḋ) on
/// the track: the cars race along the track, so "constant speed along its lateral offset" — the
/// motion of a car keeping its line through IMS's 400 m-radius turns — is linear in these
/// coordinates, where in the map frame it needs a turn rate (CTRV) and an extended filter. With a
/// diagonal measurement noise the along-track and lateral halves are two independent filters
/// (exact, not an approximation): along the track Singer's model (perception/singer_model.h), whose
/// acceleration carries a launch or a braking that constant velocity lags by metres (the
/// standing start: the NPCs gain ~25 m/s in 5 s); across it constant velocity.
struct TrackerParams {
  /// Along the track: m/s², σ of the acceleration (Singer's σ_m), and s, how long an acceleration
  /// persists (τ). A race car's launch lasts seconds; between braking zones it holds its speed.
  /// Chosen over the training race and generated seeds 1–10 (docs/experiments/tracking.md, "Fifth
  /// pass"): a larger σ follows the launch better and predicts the racing worse.
  double singer_accel_sigma_s = 5.0, singer_time_constant = 4.0;
  /// m/s², σ of a white acceleration across the track (Bar-Shalom's continuous
  /// white-noise-acceleration model): race cars change lanes slowly.
  double accel_sigma_d = 0.7;
  /// m, of a detection's centre along and across the track (the detector's centre RMSE is
  /// 0.16–0.25 m, docs/experiments/map-ground.md; along the track a one-face box's centre comes
  /// from the prior length, hence more).
  double measurement_sigma_s = 0.4, measurement_sigma_d = 0.2;
  /// m/s: a new track's ṡ is the ego's (cars near it race at its speed) with this σ; ḋ is 0 with
  /// initial_sigma_vd.
  double initial_sigma_vs = 8.0, initial_sigma_vd = 1.0;
  /// The gate: the squared Mahalanobis distance of the innovation (χ² with 2 degrees of freedom:
  /// 13.8 = 99.9 %), and at most this distance in metres whatever the covariance.
  double gate_chi2 = 13.8, gate_distance = 6.0;
  /// Birth: a track is confirmed when it was matched in confirm_hits of its last confirm_window
  /// scans; a tentative one that cannot be is deleted.
  int confirm_hits = 3, confirm_window = 5;
  /// A detection of fewer points than this updates a track it gates with but births none (set the
  /// detector's min_points lower than this for it to matter). Two since the tenth pass: a car
  /// 40–60 m ahead gets 2 or 3 points from the 16-laser sensor, and what made two-point births
  /// cost precision was their lateral offset, which sparse_sigma_d now discounts.
  int birth_min_points = 2;
  /// A detection of fewer points than sparse_points measures the offset across the track with σ
  /// sparse_sigma_d (m) instead of measurement_sigma_d: a few points lie on one face or one
  /// corner of a car, so their box's centre says little about where across the car they are
  /// (anywhere on its width is car_width/√12 = 0.55 m; the box fit adds its own error), and the
  /// car's lateral offset, which changes slowly, is better kept from the denser scans. Chosen
  /// over the training race and seeds 1–10 (docs/experiments/tracking.md, "Tenth pass"); 0
  /// switches it off.
  int sparse_points = 6;
  double sparse_sigma_d = 1.5;
  /// Deletion: a confirmed track missed in this many consecutive scans where it should have been
  /// seen (in range and not in a shadow).
  int delete_misses = 3;
  /// s: a track the sensor cannot see (in the LiDAR shadow of a nearer detection, beyond range)
  /// coasts on its prediction this long at most; and m: while its along-track σ stays under this
  /// (with Singer's σ of 5 m/s², 10 m dropped the shadow test's car 2.3 s after it was hidden).
  double max_coast_time = 4.0, max_coast_sigma = 15.0;
  /// The shadow: a track's box is hidden when at least this share of its bearing interval from
  /// the sensor lies behind a nearer detection's (widened by shadow_margin_deg each side).
  double shadow_share = 0.5, shadow_margin_deg = 1.0;
  /// Support of an unmatched track by the scan's non-ground points in its box grown by
  /// support_margin (m) each side.
  int support_points = 1;
  double support_margin = 0.5;
  /// true: the support points also measure the track. Seen from behind or ahead (the sensor
  /// beyond the box's end), the nearest of them is the car's near face, so its centre is half a
  /// car_length beyond it along the track; across the track their mean, with the σ of a point
  /// anywhere on the car's width (car_width / √12). Without it a supported track coasts on its
  /// prediction, and a car launching away from the ego drifts out of its box in a second.
  bool support_update = true;
  /// Two confirmed tracks closer than this share of car_length along the track and of
  /// car_width across it are one car (no two cars overlap by half): they merge into the older id
  /// with the state of the one seen last. A support-updated track can otherwise follow the car a
  /// newer track was born on.
  double merge_share = 0.5;
  /// m: the sensor's reach (beyond it a track coasts instead of being missed).
  double max_range = 100.0;
  /// m: the box a track is drawn with (the competition's cars).
  double car_length = 4.9, car_width = 1.9;
  /// Measurement time of a detection: false, the scan's stamp (the built-in simulator freezes the
  /// cars during a scan, docs/simulator.md); true, the stamp plus its points' mean firing time (a
  /// real spinning sensor).
  bool use_firing_time = false;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("singer_accel_sigma_s", singer_accel_sigma_s);
    a.Visit("singer_time_constant", singer_time_constant);
    a.Visit("accel_sigma_d", accel_sigma_d);
    a.Visit("measurement_sigma_s", measurement_sigma_s);
    a.Visit("measurement_sigma_d", measurement_sigma_d);
    a.Visit("initial_sigma_vs", initial_sigma_vs);
    a.Visit("initial_sigma_vd", initial_sigma_vd);
    a.Visit("gate_chi2", gate_chi2);
    a.Visit("gate_distance", gate_distance);
    a.Visit("confirm_hits", confirm_hits);
    a.Visit("confirm_window", confirm_window);
    a.Visit("birth_min_points", birth_min_points);
    a.Visit("sparse_points", sparse_points);
    a.Visit("sparse_sigma_d", sparse_sigma_d);
    a.Visit("delete_misses", delete_misses);
    a.Visit("max_coast_time", max_coast_time);
    a.Visit("max_coast_sigma", max_coast_sigma);
    a.Visit("shadow_share", shadow_share);
    a.Visit("shadow_margin_deg", shadow_margin_deg);
    a.Visit("support_points", support_points);
    a.Visit("support_margin", support_margin);
    a.Visit("support_update", support_update);
    a.Visit("merge_share", merge_share);
    a.Visit("max_range", max_range);
    a.Visit("car_length", car_length);
    a.Visit("car_width", car_width);
    a.Visit("use_firing_time", use_firing_time);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const TrackerParams& params);

/// The along-track model of these parameters.
inline SingerParams AlongTrackModel(const TrackerParams& p) {
  return {p.singer_accel_sigma_s, p.singer_time_constant};
}

/// One axis of a track: position and rate with their covariance (p = [[pp, pv], [pv, vv]]).
struct AxisState {
  double x = 0.0, v = 0.0;
  double pp = 0.0, pv = 0.0, vv = 0.0;
};

/// Constant velocity for `dt` with white acceleration of σ `accel_sigma` (Q = q [[dt³/3, dt²/2],
/// [dt²/2, dt]], q = σ²).
AxisState PredictAxis(const AxisState& a, double dt, double accel_sigma);

/// A car as the tracker holds it.
struct TrackedObject {
  std::uint32_t id = 0;  ///< 0 while tentative; from 1 when confirmed, never reused
  SingerAxis s;          ///< along the track (m, m/s, m/s²; s in [0, length))
  AxisState d;           ///< across it (m, m/s; + left)
  double time = 0.0;     ///< s, the time the state is at
  BoxFit box;            ///< in the map frame at `time` (the track's box, car_length × car_width)
  int hits = 0;          ///< scans matched
  int misses = 0;        ///< consecutive scans missed where it should have been seen
  double last_seen = 0.0;  ///< s
  bool confirmed = false;
  bool coasting = false;      ///< unseen in the last scan, kept on its prediction (shadow or range)
  std::uint32_t history = 0;  ///< bit k: matched k scans ago

  int age = 0;  ///< scans since birth

  /// Matched in the scan of its `time` (a tentative track seen now, not only remembered).
  bool SeenInLastScan() const { return (history & 1u) != 0; }
  double SigmaS() const;  ///< m
  double SigmaD() const;  ///< m
  /// m/s over the ground: ṡ is the centreline's arc rate, so at offset d the car moves at
  /// ṡ (1 − κ d) along the track (κ from `track` at s).
  double Speed(const Track& track) const;
};

/// Counts of what one Update did, for logs and tests.
struct TrackerUpdate {
  enum class Status { kOk, kStale, kNoData };
  Status status = Status::kOk;  ///< kStale: older than the last scan, ignored; kNoData: no points
  std::string message;
  int matched = 0, born = 0, deleted = 0, coasting = 0, rejected = 0;  ///< rejected: non-finite
  int supported = 0;  ///< unmatched confirmed tracks kept by points in their box
  int merged = 0;     ///< confirmed tracks merged into another on the same car
};

/// Gated global-nearest-neighbour tracking of the detector's boxes, scan by scan (see
/// TrackerParams for the model). Each Update predicts every track to the scan's time, gates and
/// assigns the detections (our Hungarian, perception/assignment.h, on the squared Mahalanobis
/// distances), updates the matched tracks, coasts the unseen ones that the sensor could not have
/// seen (the LiDAR shadow of a nearer detection, beyond range), misses the others, births
/// tentative tracks from the unmatched detections and deletes by the rules above. Track ids are
/// never reused. Buffers are reused across scans.
class ObjectTracker {
 public:
  ObjectTracker(const Track& track, const TrackerParams& params);

  /// One scan's detections (in the map frame, their s, d filled), taken at `stamp` from the
  /// sensor at `sensor_map`; `ego_speed` (m/s) seeds new tracks' ṡ. `scan_has_points` false (an
  /// empty scan: no information) predicts only. `obstacles_map`: the scan's non-ground points
  /// over the road (the detector's candidates); an unmatched track with at least
  /// support_points of them inside its predicted box (grown by support_margin) was seen, too
  /// sparsely for a detection (a 16-laser sensor puts 1–3 points on a car beyond 40 m): it
  /// coasts instead of being missed.
  TrackerUpdate Update(std::span<const Detection> detections, double stamp, const Vec2& sensor_map,
                       double ego_speed, bool scan_has_points = true,
                       std::span<const Vec2> obstacles_map = {});

  /// The confirmed tracks predicted to `time` (at or after the last update: the time the planner
  /// uses them, after perception's latency).
  std::vector<TrackedObject> ConfirmedAt(double time) const;

  const std::vector<TrackedObject>& tracks() const { return tracks_; }  ///< all, at the last scan
  double last_stamp() const { return last_stamp_; }

 private:
  void Predict(TrackedObject& t, double time) const;
  void PlaceBox(TrackedObject& t) const;
  bool Hidden(const TrackedObject& t, const Vec2& sensor, std::span<const Detection> found) const;
  /// The non-ground points in a track's box (grown by support_margin): how many, and, when the
  /// sensor is beyond the box's end, the innovations (m) of the centre they measure.
  struct Support {
    int points = 0;
    bool measured = false;
    double nu_along = 0.0, nu_across = 0.0;
  };
  Support SupportOf(const TrackedObject& t, const Vec2& sensor, std::span<const Vec2> points) const;

  const Track* track_;
  TrackerParams params_;
  std::vector<TrackedObject> tracks_;
  std::uint32_t next_id_ = 1;
  double last_stamp_ = -1e300;
  std::vector<double> cost_;
  std::vector<char> detection_used_;
};

/// One step of a predicted path.
struct PredictedState {
  double time = 0.0;  ///< s
  double s = 0.0, d = 0.0;
  double v_s = 0.0;  ///< m/s, ṡ
  Vec2 position;     ///< map frame
  double heading = 0.0;
  double sigma = 0.0;  ///< m, the position's σ (the larger of along and across the track)
  double sigma_s = 0.0, sigma_d = 0.0;  ///< m, along and across the track
};

struct PredictionParams {
  double horizon = 5.0, step = 0.1;  ///< s
  /// m/s: a |ḋ| above this is a lane change in progress: the path keeps moving sideways at ḋ
  /// (to the track's limits less half a car); below, it keeps its lateral offset.
  double lane_change_rate = 0.5;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("horizon", horizon);
    a.Visit("step", step);
    a.Visit("lane_change_rate", lane_change_rate);
  }
};

std::string Validate(const PredictionParams& params);

/// A track over the planning horizon.
struct PredictedObject {
  std::uint32_t id = 0;  ///< the track's; 0 for a tentative track
  BoxFit box;            ///< now
  double time = 0.0;     ///< s, the time "now" is (the track's state's)
  double s = 0.0, d = 0.0, v_s = 0.0, v_d = 0.0;
  double sigma_s = 0.0, sigma_d = 0.0;  ///< m, now
  bool lane_change = false;
  std::vector<PredictedState> path;  ///< from `time` + step to the horizon
};

/// Along the track the filter's own prediction (Singer's: the acceleration decaying over τ), at
/// the current lateral offset (or, in a lane change, moving across at ḋ until the limits), with σ
/// from the filter's prediction of the covariance.
PredictedObject PredictObject(const TrackedObject& object, const Track& track,
                              const TrackerParams& tracker, const PredictionParams& params);

}  // namespace slipstream
