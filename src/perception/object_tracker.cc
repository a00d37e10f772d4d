#include "perception/object_tracker.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "geometry/angles.h"
#include "perception/assignment.h"

namespace slipstream {

std::string Validate(const TrackerParams& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.singer_accel_sigma_s)) return "singer_accel_sigma_s: must be > 0";
  // Below 0.05 s it is constant velocity at the scan rate; past 60 s constant acceleration.
  if (!(std::isfinite(p.singer_time_constant) && p.singer_time_constant >= 0.05 &&
        p.singer_time_constant <= 60.0))
    return "singer_time_constant: must be in [0.05, 60] s";
  if (!positive(p.accel_sigma_d)) return "accel_sigma_d: must be > 0";
  if (!positive(p.measurement_sigma_s)) return "measurement_sigma_s: must be > 0";
  if (!positive(p.measurement_sigma_d)) return "measurement_sigma_d: must be > 0";
  if (!positive(p.initial_sigma_vs)) return "initial_sigma_vs: must be > 0";
  if (!positive(p.initial_sigma_vd)) return "initial_sigma_vd: must be > 0";
  if (!positive(p.gate_chi2)) return "gate_chi2: must be > 0";
  if (!positive(p.gate_distance)) return "gate_distance: must be > 0";
  if (p.confirm_window < 1 || p.confirm_window > 31) return "confirm_window: must be in [1, 31]";
  if (p.confirm_hits < 1 || p.confirm_hits > p.confirm_window)
    return "confirm_hits: must be in [1, confirm_window]";
  if (p.birth_min_points < 1 || p.birth_min_points > 10000)
    return "birth_min_points: must be in [1, 10000]";
  if (p.sparse_points < 0 || p.sparse_points > 10000) return "sparse_points: must be in [0, 10000]";
  if (!(std::isfinite(p.sparse_sigma_d) && p.sparse_sigma_d > 0.0 && p.sparse_sigma_d <= 100.0))
    return "sparse_sigma_d: must be in (0, 100] m";
  if (!(p.merge_share >= 0.0 && p.merge_share <= 1.0)) return "merge_share: must be in [0, 1]";
  if (p.delete_misses < 1) return "delete_misses: must be >= 1";
  if (!std::isfinite(p.max_coast_time) || p.max_coast_time < 0.0)
    return "max_coast_time: must be >= 0";
  if (!positive(p.max_coast_sigma)) return "max_coast_sigma: must be > 0";
  if (!(p.shadow_share > 0.0 && p.shadow_share <= 1.0)) return "shadow_share: must be in (0, 1]";
  if (!std::isfinite(p.shadow_margin_deg) || p.shadow_margin_deg < 0.0 ||
      p.shadow_margin_deg > 30.0)
    return "shadow_margin_deg: must be in [0, 30]";
  if (p.support_points < 1) return "support_points: must be >= 1";
  if (!(std::isfinite(p.support_margin) && p.support_margin >= 0.0 && p.support_margin <= 5.0))
    return "support_margin: must be in [0, 5] m";
  if (!positive(p.max_range)) return "max_range: must be > 0";
  if (!positive(p.car_length)) return "car_length: must be > 0";
  if (!positive(p.car_width)) return "car_width: must be > 0";
  return "";
}

std::string Validate(const PredictionParams& p) {
  if (!(std::isfinite(p.step) && p.step > 0.0)) return "step: must be > 0";
  if (!(std::isfinite(p.horizon) && p.horizon >= p.step && p.horizon <= 30.0))
    return "horizon: must be in [step, 30]";
  if (!(std::isfinite(p.lane_change_rate) && p.lane_change_rate > 0.0))
    return "lane_change_rate: must be > 0";
  return "";
}

AxisState PredictAxis(const AxisState& a, double dt, double accel_sigma) {
  const double q = accel_sigma * accel_sigma;
  AxisState out;
  out.x = a.x + a.v * dt;
  out.v = a.v;
  out.pp = a.pp + 2.0 * dt * a.pv + dt * dt * a.vv + q * dt * dt * dt / 3.0;
  out.pv = a.pv + dt * a.vv + q * dt * dt / 2.0;
  out.vv = a.vv + q * dt;
  return out;
}

namespace {

// The Kalman update of one axis with a position measurement of variance r and innovation nu.
void UpdateAxis(AxisState& a, double nu, double r) {
  const double innovation_variance = a.pp + r;
  const double kx = a.pp / innovation_variance, kv = a.pv / innovation_variance;
  a.x += kx * nu;
  a.v += kv * nu;
  const double pp = a.pp, pv = a.pv;
  a.pp = (1.0 - kx) * pp;
  a.pv = (1.0 - kx) * pv;
  a.vv -= kv * pv;
}

struct Interval {
  double lo, hi;
};

// The bearings (rad, relative to the direction from `sensor` to the box's centre) the box's
// corners span.
Interval BearingsOf(const BoxFit& box, const Vec2& sensor) {
  const Vec2 to_center = box.center - sensor;
  const double ref = std::atan2(to_center.y, to_center.x);
  const Vec2 e1{std::cos(box.heading), std::sin(box.heading)};
  const Vec2 e2{-e1.y, e1.x};
  Interval span{INFINITY, -INFINITY};
  for (const double a : {-0.5, 0.5}) {
    for (const double b : {-0.5, 0.5}) {
      const Vec2 corner = box.center + (a * box.length) * e1 + (b * box.width) * e2 - sensor;
      const double bearing = WrapAngle(std::atan2(corner.y, corner.x) - ref);
      span.lo = std::min(span.lo, bearing);
      span.hi = std::max(span.hi, bearing);
    }
  }
  return span;
}

}  // namespace

double TrackedObject::SigmaS() const { return std::sqrt(std::max(s.pp, 0.0)); }
double TrackedObject::SigmaD() const { return std::sqrt(std::max(d.pp, 0.0)); }
double TrackedObject::Speed(const Track& track) const {
  return std::hypot(s.v * (1.0 - track.Curvature(s.x) * d.x), d.v);
}

ObjectTracker::ObjectTracker(const Track& track, const TrackerParams& params)
    : track_(&track), params_(params) {}

void ObjectTracker::Predict(TrackedObject& t, double time) const {
  const double dt = time - t.time;
  if (!(dt > 0.0)) return;
  t.s = PredictSinger(t.s, dt, AlongTrackModel(params_));
  t.d = PredictAxis(t.d, dt, params_.accel_sigma_d);
  t.s.x = WrapPeriodic(t.s.x, track_->Length());
  t.time = time;
}

void ObjectTracker::PlaceBox(TrackedObject& t) const {
  t.box.center = track_->ToMap(t.s.x, t.d.x);
  const double along = t.s.v * (1.0 - track_->Curvature(t.s.x) * t.d.x);
  // Backwards or stopped cars still point along the track.
  t.box.heading = track_->Heading(t.s.x) + std::atan2(t.d.v, std::max(along, 1.0));
  t.box.length = t.box.seen_length = params_.car_length;
  t.box.width = t.box.seen_width = params_.car_width;
}

bool ObjectTracker::Hidden(const TrackedObject& t, const Vec2& sensor,
                           std::span<const Detection> found) const {
  const double range = Norm(t.box.center - sensor);
  if (range > params_.max_range) return true;
  const Interval own = BearingsOf(t.box, sensor);
  const double own_width = own.hi - own.lo;
  if (!(own_width > 0.0)) return false;
  const double margin = DegToRad(params_.shadow_margin_deg);
  const double ref = std::atan2(t.box.center.y - sensor.y, t.box.center.x - sensor.x);
  // The union of the nearer detections' bearings (in this track's reference), clipped to its own.
  std::array<Interval, 16> shadows{};
  std::size_t count = 0;
  for (const Detection& d : found) {
    if (count == shadows.size()) break;
    const Vec2 to = d.box.center - sensor;
    if (!(Norm(to) < range - 0.5 * params_.car_length)) continue;  // not nearer
    Interval b = BearingsOf(d.box, sensor);
    const double shift = WrapAngle(std::atan2(to.y, to.x) - ref);
    b = {std::max(b.lo + shift - margin, own.lo), std::min(b.hi + shift + margin, own.hi)};
    if (b.hi > b.lo) shadows[count++] = b;
  }
  std::sort(shadows.begin(), shadows.begin() + static_cast<std::ptrdiff_t>(count),
            [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  double covered = 0.0, reach = -INFINITY;
  for (std::size_t k = 0; k < count; ++k) {
    const double lo = std::max(shadows[k].lo, reach);
    if (shadows[k].hi > lo) covered += shadows[k].hi - lo;
    reach = std::max(reach, shadows[k].hi);
  }
  return covered >= params_.shadow_share * own_width;
}

ObjectTracker::Support ObjectTracker::SupportOf(const TrackedObject& t, const Vec2& sensor,
                                                std::span<const Vec2> points) const {
  const Vec2 e1{std::cos(t.box.heading), std::sin(t.box.heading)};
  const double half_l = 0.5 * t.box.length + params_.support_margin;
  const double half_w = 0.5 * t.box.width + params_.support_margin;
  // Where the sensor is along the box: behind it (−1), ahead of it (+1), beside it (0).
  const double viewer_along = Dot(sensor - t.box.center, e1);
  const double side = viewer_along < -half_l ? -1.0 : viewer_along > half_l ? 1.0 : 0.0;
  Support out;
  double nearest = INFINITY, across_sum = 0.0;
  for (const Vec2& p : points) {
    const Vec2 r = p - t.box.center;
    const double along = Dot(r, e1), across = e1.x * r.y - e1.y * r.x;
    if (std::abs(along) > half_l || std::abs(across) > half_w) continue;
    ++out.points;
    across_sum += across;
    nearest = std::min(nearest, -side * along);  // the smallest distance past the near face
  }
  if (out.points > 0 && side != 0.0) {
    out.measured = true;
    // The near face is at along = −side · nearest; the centre half a length beyond it.
    out.nu_along = -side * nearest - side * 0.5 * params_.car_length;
    out.nu_across = across_sum / static_cast<double>(out.points);
  }
  return out;
}

TrackerUpdate ObjectTracker::Update(std::span<const Detection> detections, double stamp,
                                    const Vec2& sensor_map, double ego_speed, bool scan_has_points,
                                    std::span<const Vec2> obstacles_map) {
  TrackerUpdate u;
  if (!std::isfinite(stamp) || !(stamp > last_stamp_)) {
    u.status = TrackerUpdate::Status::kStale;
    u.message =
        fmt::format("scan at {} s is not after the last ({} s): ignored", stamp, last_stamp_);
    return u;
  }
  last_stamp_ = stamp;
  const double length = track_->Length();
  const double r_s = params_.measurement_sigma_s * params_.measurement_sigma_s;
  const double r_d = params_.measurement_sigma_d * params_.measurement_sigma_d;
  const double r_sparse_d = params_.sparse_sigma_d * params_.sparse_sigma_d;
  const auto r_d_of = [&](const Detection& d) {
    return d.points < params_.sparse_points ? r_sparse_d : r_d;
  };
  const auto time_of = [&](const Detection& d) {
    return params_.use_firing_time ? stamp + d.time : stamp;
  };

  const std::size_t rows = tracks_.size(), cols = detections.size();
  detection_used_.assign(cols, 0);
  for (std::size_t k = 0; k < cols; ++k) {
    const Detection& d = detections[k];
    if (!std::isfinite(d.s) || !std::isfinite(d.d) || !std::isfinite(d.box.center.x) ||
        !std::isfinite(d.box.center.y) || !std::isfinite(d.time)) {
      detection_used_[k] = 2;  // rejected: neither matched nor born
      ++u.rejected;
    }
  }
  cost_.assign(rows * cols, INFINITY);
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t k = 0; k < cols; ++k) {
      if (detection_used_[k] == 2) continue;
      TrackedObject p = tracks_[i];
      Predict(p, time_of(detections[k]));
      const double nu_s = PeriodicDifference(detections[k].s, p.s.x, length);
      const double nu_d = detections[k].d - p.d.x;
      const double m2 =
          nu_s * nu_s / (p.s.pp + r_s) + nu_d * nu_d / (p.d.pp + r_d_of(detections[k]));
      if (m2 <= params_.gate_chi2 && std::hypot(nu_s, nu_d) <= params_.gate_distance)
        cost_[i * cols + k] = m2;
    }
  }
  const Assignment assignment =
      SolveAssignment(cost_, static_cast<int>(rows), static_cast<int>(cols));

  for (std::size_t i = 0; i < rows; ++i) {
    TrackedObject& t = tracks_[i];
    t.history <<= 1;
    ++t.age;
    const int k = assignment.row_to_column[i];
    if (k >= 0) {
      const Detection& d = detections[static_cast<std::size_t>(k)];
      Predict(t, time_of(d));
      UpdateSingerPosition(t.s, PeriodicDifference(d.s, t.s.x, length), r_s);
      UpdateAxis(t.d, d.d - t.d.x, r_d_of(d));
      t.s.x = WrapPeriodic(t.s.x, length);
      t.history |= 1u;
      ++t.hits;
      t.misses = 0;
      t.coasting = false;
      t.last_seen = t.time;
      detection_used_[static_cast<std::size_t>(k)] = 1;
      ++u.matched;
      PlaceBox(t);
    } else {
      Predict(t, stamp);
      PlaceBox(t);  // where it should have been seen, for the shadow and support checks
      t.coasting = true;
      // An empty scan tells nothing; a hidden or out-of-range car could not have been seen; one
      // with points in its box was seen, too sparsely to be detected.
      if (scan_has_points && !Hidden(t, sensor_map, detections)) {
        const Support support = t.confirmed ? SupportOf(t, sensor_map, obstacles_map) : Support{};
        if (support.points >= params_.support_points) {
          ++u.supported;
          if (params_.support_update && support.measured) {
            const double r_across = params_.car_width * params_.car_width / 12.0;
            UpdateSingerPosition(t.s, support.nu_along, r_s);
            UpdateAxis(t.d, support.nu_across, r_across);
            t.s.x = WrapPeriodic(t.s.x, length);
            PlaceBox(t);
          }
        } else {
          ++t.misses;
        }
      }
    }
    const int window_hits =
        std::popcount(t.history & ((1u << static_cast<unsigned>(params_.confirm_window)) - 1u));
    if (!t.confirmed && window_hits >= params_.confirm_hits) {
      t.confirmed = true;
      t.id = next_id_++;
    }
    u.coasting += t.confirmed && t.coasting ? 1 : 0;
  }
  // One car, two confirmed tracks: the older id, the state of the one seen last (the
  // other's is a prediction or a support update), the sum of their hits.
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks_.size(); ++j) {
      TrackedObject& a = tracks_[i];
      TrackedObject& b = tracks_[j];
      if (!a.confirmed || !b.confirmed) continue;
      if (std::abs(PeriodicDifference(a.s.x, b.s.x, length)) >=
              params_.merge_share * params_.car_length ||
          std::abs(a.d.x - b.d.x) >= params_.merge_share * params_.car_width)
        continue;
      TrackedObject& keep = a.id < b.id ? a : b;
      TrackedObject& drop = a.id < b.id ? b : a;
      const bool drop_newer = drop.last_seen > keep.last_seen ||
                              (drop.last_seen == keep.last_seen && drop.SigmaS() < keep.SigmaS());
      if (drop_newer) {
        const std::uint32_t id = keep.id;
        const int hits = keep.hits + drop.hits;
        const int age = std::max(keep.age, drop.age);
        keep = drop;
        keep.id = id;
        keep.hits = hits;
        keep.age = age;
      }
      // A tentative track with no hit left in a full window: the deletion below takes it.
      drop.confirmed = false;
      drop.id = 0;
      drop.age = params_.confirm_window;
      drop.history = 0;
      ++u.merged;
    }
  }
  // Deletion: the tentative that can no longer be confirmed, the confirmed missed where they were
  // visible, the coasting for too long or too uncertain.
  const auto dead = [&](const TrackedObject& t) {
    if (!t.confirmed) {
      const int window = params_.confirm_window;
      const int hits = std::popcount(t.history & ((1u << static_cast<unsigned>(window)) - 1u));
      // The hits it can still get before its window is full.
      return hits + std::max(0, window - t.age) < params_.confirm_hits;
    }
    return t.misses >= params_.delete_misses || stamp - t.last_seen > params_.max_coast_time ||
           t.SigmaS() > params_.max_coast_sigma;
  };
  const std::size_t before = tracks_.size();
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(), dead), tracks_.end());
  u.deleted = static_cast<int>(before - tracks_.size());

  // Birth from the detections left, but not on an existing car (a car split in two clusters).
  if (scan_has_points) {
    for (std::size_t k = 0; k < cols; ++k) {
      if (detection_used_[k] != 0) continue;
      const Detection& d = detections[k];
      if (d.points < params_.birth_min_points) continue;
      bool on_a_car = false;
      for (const TrackedObject& t : tracks_) {
        // Only a car matched in this scan: a track that lags its car (unmatched, coasting)
        // would otherwise keep the car's detections from making the track that follows it.
        if (!t.SeenInLastScan()) continue;
        on_a_car =
            on_a_car || (std::abs(PeriodicDifference(d.s, t.s.x, length)) < params_.car_length &&
                         std::abs(d.d - t.d.x) < params_.car_width);
      }
      if (on_a_car) continue;
      TrackedObject t;
      t.time = time_of(d);
      // ṡ the ego's, s̈ zero with Singer's stationary σ.
      t.s.x = WrapPeriodic(d.s, length);
      t.s.v = ego_speed;
      t.s.pp = r_s;
      t.s.vv = params_.initial_sigma_vs * params_.initial_sigma_vs;
      t.s.aa = params_.singer_accel_sigma_s * params_.singer_accel_sigma_s;
      t.d = {d.d, 0.0, r_d_of(d), 0.0, params_.initial_sigma_vd * params_.initial_sigma_vd};
      t.history = 1u;
      t.hits = 1;
      t.age = 1;
      t.last_seen = t.time;
      if (params_.confirm_hits <= 1) {
        t.confirmed = true;
        t.id = next_id_++;
      }
      PlaceBox(t);
      tracks_.push_back(t);
      ++u.born;
    }
  }
  if (!scan_has_points) {
    u.status = TrackerUpdate::Status::kNoData;
    u.message = "an empty scan: the tracks coast";
  }
  return u;
}

std::vector<TrackedObject> ObjectTracker::ConfirmedAt(double time) const {
  std::vector<TrackedObject> out;
  for (const TrackedObject& t : tracks_) {
    if (!t.confirmed) continue;
    TrackedObject p = t;
    Predict(p, time);
    PlaceBox(p);
    out.push_back(p);
  }
  return out;
}

PredictedObject PredictObject(const TrackedObject& object, const Track& track,
                              const TrackerParams& tracker, const PredictionParams& params) {
  PredictedObject p;
  p.id = object.id;
  p.box = object.box;
  p.time = object.time;
  p.sigma_s = object.SigmaS();
  p.sigma_d = object.SigmaD();
  p.s = object.s.x;
  p.d = object.d.x;
  p.v_s = object.s.v;
  p.v_d = object.d.v;
  p.lane_change = std::abs(object.d.v) > params.lane_change_rate;
  const int steps = static_cast<int>(std::floor(params.horizon / params.step + 1e-9));
  p.path.reserve(static_cast<std::size_t>(steps));
  for (int k = 1; k <= steps; ++k) {
    const double dt = k * params.step;
    const SingerAxis s = PredictSinger(object.s, dt, AlongTrackModel(tracker));
    const AxisState d = PredictAxis(object.d, dt, tracker.accel_sigma_d);
    PredictedState x;
    x.time = object.time + dt;
    x.s = WrapPeriodic(s.x, track.Length());
    x.v_s = s.v;
    const double half = 0.5 * tracker.car_width;
    double lateral = 0.0;
    if (p.lane_change) {
      const double lo = half - track.WidthRight(x.s), hi = track.WidthLeft(x.s) - half;
      x.d = std::clamp(d.x, std::min(lo, hi), std::max(lo, hi));
      lateral = x.d == d.x ? object.d.v : 0.0;
    } else {
      x.d = object.d.x;
    }
    x.position = track.ToMap(x.s, x.d);
    const double along = s.v * (1.0 - track.Curvature(x.s) * x.d);
    x.heading = track.Heading(x.s) + std::atan2(lateral, std::max(along, 1.0));
    x.sigma_s = std::sqrt(std::max(s.pp, 0.0));
    x.sigma_d = std::sqrt(std::max(d.pp, 0.0));
    x.sigma = std::max(x.sigma_s, x.sigma_d);
    p.path.push_back(x);
  }
  return p;
}

}  // namespace slipstream
