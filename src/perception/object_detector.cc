#include "perception/object_detector.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "geometry/angles.h"

namespace slipstream {
namespace {

// The closeness score of a heading (Zhang et al. 2017, eq. 5) over the points (relative to the
// fit's origin): each point's distance to the nearer of the rectangle's two nearest edges, floored
// at d0, inverted and summed.
double Closeness(std::span<const Vec2> points, const Vec2& e1, const Vec2& e2) {
  double min1 = INFINITY, max1 = -INFINITY, min2 = INFINITY, max2 = -INFINITY;
  for (const Vec2& p : points) {
    const double c1 = Dot(p, e1), c2 = Dot(p, e2);
    min1 = std::min(min1, c1);
    max1 = std::max(max1, c1);
    min2 = std::min(min2, c2);
    max2 = std::max(max2, c2);
  }
  constexpr double kD0 = 0.01;  // m
  double score = 0.0;
  for (const Vec2& p : points) {
    const double c1 = Dot(p, e1), c2 = Dot(p, e2);
    const double d1 = std::min(max1 - c1, c1 - min1), d2 = std::min(max2 - c2, c2 - min2);
    score += 1.0 / std::max(std::min(d1, d2), kD0);
  }
  return score;
}

// Grows [lo, hi] to `size` away from `viewer` when it is shorter: the face seen is the near one.
void GrowAwayFrom(double viewer, double size, double& lo, double& hi) {
  if (hi - lo >= size) return;
  if (viewer <= lo) {
    hi = lo + size;
  } else if (viewer >= hi) {
    lo = hi - size;
  } else {  // the viewer between the faces' extremes: no side to prefer
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * size;
    hi = mid + 0.5 * size;
  }
}

}  // namespace

std::string Validate(const DetectorParams& p) {
  if (!(p.cluster.tolerance > 0.0 && p.cluster.tolerance <= 5.0))
    return "cluster_tolerance: must be in (0, 5] m";
  if (p.cluster.min_points < 1 || p.cluster.min_points > 10000)
    return "min_points: must be 1..10000";
  if (!(std::isfinite(p.min_height) && p.min_height >= 0.0 && p.min_height <= 1.0))
    return "min_height: must be in [0, 1] m";
  if (!(p.min_top >= p.min_height && p.max_top > p.min_top))
    return "min_top, max_top: need min_height <= min_top < max_top";
  if (!(p.max_length > 0.0) || !(p.max_width > 0.0)) return "max_length, max_width: must be > 0";
  if (!(p.min_extent >= 0.0 && p.min_extent < p.max_length))
    return "min_extent: must be in [0, max_length)";
  if (!(p.prior_length > 0.0 && p.prior_length <= p.max_length))
    return "prior_length: must be in (0, max_length]";
  if (!(p.prior_width > 0.0 && p.prior_width <= p.max_width))
    return "prior_width: must be in (0, max_width]";
  if (!(std::isfinite(p.wall_band) && p.wall_band >= 0.0 && p.wall_band <= 5.0))
    return "wall_band: must be in [0, 5] m";
  if (!(p.wall_share > 0.0 && p.wall_share <= 1.0)) return "wall_share: must be in (0, 1]";
  if (!(p.heading_window_deg >= 0.0 && p.heading_window_deg <= 90.0))
    return "heading_window_deg: must be in [0, 90]";
  if (!(p.heading_step_deg > 0.0 && p.heading_step_deg <= 10.0))
    return "heading_step_deg: must be in (0, 10]";
  return "";
}

BoxFit FitLShape(std::span<const Vec2> points, double heading_prior, const Vec2& sensor,
                 const DetectorParams& params) {
  // Relative to the first point: the projections stay small numbers far from the map's origin.
  const Vec2 origin = points.front();
  const int steps =
      static_cast<int>(std::floor(params.heading_window_deg / params.heading_step_deg));
  // The heading search scores at most kScored points, evenly strided: a car 5 m away shows
  // hundreds, and its faces are as well defined by a hundred of them; the box's extents below
  // use every point.
  constexpr std::size_t kScored = 96;
  const std::size_t n = points.size(), scored = std::min(n, kScored);
  std::array<Vec2, kScored> strided;
  for (std::size_t k = 0; k < scored; ++k) strided[k] = points[k * n / scored] - origin;
  const std::span<const Vec2> scored_points(strided.data(), scored);
  double best_score = -1.0, best = heading_prior;
  for (int k = -steps; k <= steps; ++k) {
    const double theta = heading_prior + DegToRad(k * params.heading_step_deg);
    const Vec2 e1{std::cos(theta), std::sin(theta)}, e2{-e1.y, e1.x};
    const double score = Closeness(scored_points, e1, e2);
    if (score > best_score) {
      best_score = score;
      best = theta;
    }
  }
  const Vec2 e1{std::cos(best), std::sin(best)}, e2{-e1.y, e1.x};
  double lo1 = INFINITY, hi1 = -INFINITY, lo2 = INFINITY, hi2 = -INFINITY;
  for (const Vec2& q : points) {
    const Vec2 p = q - origin;
    lo1 = std::min(lo1, Dot(p, e1));
    hi1 = std::max(hi1, Dot(p, e1));
    lo2 = std::min(lo2, Dot(p, e2));
    hi2 = std::max(hi2, Dot(p, e2));
  }
  BoxFit fit;
  fit.heading = best;
  fit.seen_length = hi1 - lo1;
  fit.seen_width = hi2 - lo2;
  const Vec2 viewer = sensor - origin;
  GrowAwayFrom(Dot(viewer, e1), params.prior_length, lo1, hi1);
  GrowAwayFrom(Dot(viewer, e2), params.prior_width, lo2, hi2);
  fit.length = hi1 - lo1;
  fit.width = hi2 - lo2;
  fit.center = origin + 0.5 * (lo1 + hi1) * e1 + 0.5 * (lo2 + hi2) * e2;
  return fit;
}

ObjectDetector::ObjectDetector(const Track& track, const RoadSurfaceGrid& road,
                               const DetectorParams& params)
    : track_(&track), road_(&road), params_(params), clusterer_(params.cluster) {}

const std::vector<Detection>& ObjectDetector::Detect(std::span<const Vec3> points_base,
                                                     std::span<const std::uint8_t> is_ground,
                                                     const RoadFrame& T_map_base, double ego_s,
                                                     std::span<const float> times,
                                                     std::span<const std::uint8_t> faces) {
  detections_.clear();
  candidates_base_.clear();
  candidates_map_.clear();
  over_road_.clear();
  beyond_limits_.clear();
  candidate_times_.clear();
  candidate_faces_.clear();
  const bool timed = times.size() == points_base.size();
  const bool with_faces = faces.size() == points_base.size();
  for (std::size_t i = 0; i < points_base.size(); ++i) {
    if (is_ground[i]) continue;
    const Vec3& q = points_base[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const Vec3 p = T_map_base.ToMap(points_base[i]);
    const RoadSurfaceGrid::Sample road = road_->At(p.x, p.y);
    // Off the map, or beyond the limits: a wall, the infield, a stray return. The cars race
    // within the limits; a wall's face in the road grid's margin would cost the clustering two
    // thirds of its points and make no car.
    if (!(road.beyond_limits <= 0.0)) continue;
    const bool face = with_faces && faces[i] != 0;
    if (p.z - road.height < params_.min_height && !face) continue;
    candidates_base_.push_back(points_base[i]);
    candidates_map_.push_back(p.xy());
    over_road_.push_back(static_cast<float>(p.z - road.height));
    beyond_limits_.push_back(static_cast<float>(road.beyond_limits));
    candidate_times_.push_back(timed ? times[i] : 0.0f);
    candidate_faces_.push_back(face ? 1 : 0);
  }
  const std::vector<Cluster> clusters = clusterer_.Segment(candidates_base_, labels_);
  if (members_.size() < clusters.size()) members_.resize(clusters.size());
  for (std::size_t k = 0; k < clusters.size(); ++k) members_[k].clear();
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    if (labels_[i] >= 0) {
      members_[static_cast<std::size_t>(labels_[i])].push_back(static_cast<std::uint32_t>(i));
    }
  }
  const Vec2 viewer = T_map_base.origin.xy();
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    float top = -INFINITY;
    double time_sum = 0.0;
    bool has_face = false;
    cluster_points_.clear();
    for (const std::uint32_t i : members_[k]) {
      top = std::max(top, over_road_[i]);
      has_face = has_face || candidate_faces_[i] != 0;
      time_sum += candidate_times_[i];
      cluster_points_.push_back(candidates_map_[i]);
    }
    if (cluster_points_.empty() || (top < params_.min_top && !has_face) || top > params_.max_top)
      continue;
    // The track's heading at the cluster: the prior of its box.
    Vec2 centroid{0.0, 0.0};
    for (const Vec2& p : cluster_points_) centroid += p;
    centroid = centroid / static_cast<double>(cluster_points_.size());
    const FrenetPoint at = track_->ToFrenet(centroid, ego_s + clusters[k].centroid.x);
    int at_limit = 0;
    for (const std::uint32_t i : members_[k])
      at_limit += beyond_limits_[i] > -params_.wall_band ? 1 : 0;
    if (at_limit >= params_.wall_share * static_cast<double>(cluster_points_.size())) continue;
    const BoxFit fit = FitLShape(cluster_points_, track_->Heading(at.s), viewer, params_);
    if (fit.seen_length > params_.max_length || fit.seen_width > params_.max_width ||
        std::max(fit.seen_length, fit.seen_width) < params_.min_extent) {
      continue;
    }
    const FrenetPoint f = track_->ToFrenet(fit.center, at.s);
    // A box whose centre is off the track is a wall's face (grown away from the sensor, through
    // the wall), not a car: the cars race within the limits.
    if (!track_->Contains(f)) continue;
    Detection d;
    d.box = fit;
    d.top = top;
    d.points = static_cast<int>(cluster_points_.size());
    d.s = f.s;
    d.d = f.d;
    d.time = time_sum / static_cast<double>(cluster_points_.size());
    detections_.push_back(d);
  }
  return detections_;
}

}  // namespace slipstream
