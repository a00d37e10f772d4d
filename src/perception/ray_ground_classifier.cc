#include "perception/ray_ground_classifier.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"

namespace slipstream {
namespace {

// A monotone stand-in for atan2(y, x) on [0, 4): the "diamond angle". Bins over it are not of equal
// angle (at most a factor 2 apart), which does not matter for grouping points into rays.
inline double PseudoAngle(double x, double y) {
  if (y >= 0.0) return x >= 0.0 ? y / (x + y) : 1.0 - x / (-x + y);
  return x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y);
}

}  // namespace

std::string Validate(const RayGroundParams& p) {
  if (!(p.sensor_height_m >= 0.0)) return "sensor_height_m: must be >= 0";
  if (!(p.max_local_slope_deg > 0.0 && p.max_local_slope_deg < 90.0))
    return "max_local_slope_deg: must be in (0, 90)";
  if (!(p.max_global_slope_deg > 0.0 && p.max_global_slope_deg < 90.0))
    return "max_global_slope_deg: must be in (0, 90)";
  if (!(p.nonground_retro_thresh_deg > p.max_local_slope_deg &&
        p.nonground_retro_thresh_deg < 90.0)) {
    return "nonground_retro_thresh_deg: must be in (max_local_slope_deg, 90)";
  }
  if (!(p.min_height_thresh_m >= 0.0)) return "min_height_thresh_m: must be >= 0";
  if (!(p.max_global_height_thresh_m > 0.0)) return "max_global_height_thresh_m: must be > 0";
  if (!(p.max_last_local_ground_thresh_m > 0.0))
    return "max_last_local_ground_thresh_m: must be > 0";
  if (!(p.max_provisional_ground_distance_m >= 0.0))
    return "max_provisional_ground_distance_m: must be >= 0";
  if (!(p.min_radius_m >= 0.0)) return "min_radius_m: must be >= 0";
  if (p.azimuth_bins < 1 || p.azimuth_bins > 36000) return "azimuth_bins: must be 1..36000";
  return "";
}

RayGroundClassifier::RayGroundClassifier(const RayGroundParams& params)
    : params_(params),
      tan_local_(std::tan(DegToRad(params.max_local_slope_deg))),
      tan_global_(std::tan(DegToRad(params.max_global_slope_deg))),
      tan_retro_(std::tan(DegToRad(params.nonground_retro_thresh_deg))) {}

void RayGroundClassifier::Classify(std::span<const Vec3> points,
                                   std::vector<std::uint8_t>& is_ground) {
  const std::size_t n = points.size();
  const auto bins = static_cast<std::uint32_t>(params_.azimuth_bins);
  is_ground.assign(n, 0);
  bin_of_.resize(n);
  radius_.resize(n);
  bin_start_.assign(bins + 1, 0);
  ray_points_.resize(n);
  const double bin_scale = bins / 4.0;
  const float min_r = static_cast<float>(params_.min_radius_m);
  constexpr std::uint32_t kDropped = 0xFFFFFFFFu;
  // Counting sort into azimuth rays.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = points[i];
    const float r = static_cast<float>(std::sqrt(p.x * p.x + p.y * p.y));
    radius_[i] = r;
    if (r < min_r) {
      bin_of_[i] = kDropped;
      continue;
    }
    const auto b =
        std::min(bins - 1, static_cast<std::uint32_t>(PseudoAngle(p.x, p.y) * bin_scale));
    bin_of_[i] = b;
    ++bin_start_[b + 1];
  }
  for (std::uint32_t b = 0; b < bins; ++b) bin_start_[b + 1] += bin_start_[b];
  // Fill: a running cursor per bin (reuse bin_start_ shifted back afterwards).
  for (std::size_t i = 0; i < n; ++i) {
    if (bin_of_[i] == kDropped) continue;
    ray_points_[bin_start_[bin_of_[i]]++] = MakeRayPoint(radius_[i], static_cast<std::uint32_t>(i));
  }
  for (std::uint32_t b = bins; b > 0; --b) bin_start_[b] = bin_start_[b - 1];
  bin_start_[0] = 0;

  for (std::uint32_t b = 0; b < bins; ++b) {
    if (bin_start_[b] != bin_start_[b + 1]) {
      ScanRay(points, {ray_points_.data() + bin_start_[b], bin_start_[b + 1] - bin_start_[b]},
              is_ground);
    }
  }
}

void RayGroundClassifier::ScanRay(std::span<const Vec3> points, std::span<RayPoint> ray,
                                  std::vector<std::uint8_t>& is_ground) {
  const double h = params_.sensor_height_m;
  // Rays are short (one or a few LiDAR columns) and mostly in order already (the ground's
  // returns come out in order of elevation): insertion sort of the keys (radius, then index).
  for (std::size_t i = 1; i < ray.size(); ++i) {
    const RayPoint v = ray[i];
    if (!(ray[i - 1] > v)) continue;
    std::size_t j = i;
    do {
      ray[j] = ray[j - 1];
      --j;
    } while (j > 0 && ray[j - 1] > v);
    ray[j] = v;
  }
  // Scan outward from the footprint (the global cone's root: r = 0, on the ground).
  double last_r = 0.0, last_z = -h;
  bool last_ground = false;
  std::int64_t last_ground_index = -1;
  double last_ground_r = 0.0, last_ground_z = -h;
  for (const RayPoint p : ray) {
    const std::uint32_t i = IndexOf(p);
    const double r = RadiusOf(p);
    const double z = points[i].z;
    const double height = z + h;  // over the ground plane under the sensor
    const double dr = r - last_r;
    const double dz = z - last_z;
    const bool in_global =
        std::abs(height) <= r * tan_global_ && height <= params_.max_global_height_thresh_m;
    bool ground;
    if (std::abs(dz) <= std::max(params_.min_height_thresh_m, dr * tan_local_)) {
      // Inside the local cone (or level within min_height_thresh, which absorbs range noise
      // between near points): continue the last label, or start ground inside the global cone.
      ground = last_ground || in_global;
    } else if (dz > 0.0 && dz > dr * tan_retro_) {
      // A vertical structure: this point, and a ground point just before it, are not ground.
      ground = false;
      if (last_ground && last_ground_index >= 0 &&
          r - last_ground_r <= params_.max_provisional_ground_distance_m) {
        is_ground[static_cast<std::size_t>(last_ground_index)] = 0;
      }
    } else {
      ground = in_global && dr > params_.max_provisional_ground_distance_m;
    }
    if (ground && z - last_ground_z > params_.max_last_local_ground_thresh_m) ground = false;
    if (ground && height > params_.max_global_height_thresh_m) ground = false;
    is_ground[i] = ground ? 1 : 0;
    if (ground) {
      last_ground_index = i;
      last_ground_r = r;
      last_ground_z = z;
    }
    last_r = r;
    last_z = z;
    last_ground = ground;
  }
}

void RayGroundClassifier::ClassifyRays(std::span<const Vec3> points,
                                       std::span<const std::uint32_t> ray_begin,
                                       std::vector<std::uint8_t>& is_ground) {
  const std::size_t n = points.size();
  is_ground.assign(n, 0);
  ray_points_.clear();
  const float min_r = static_cast<float>(params_.min_radius_m);
  for (std::size_t k = 0; k + 1 < ray_begin.size(); ++k) {
    const std::size_t begin = ray_points_.size();
    for (std::uint32_t i = ray_begin[k]; i < ray_begin[k + 1]; ++i) {
      const float r =
          static_cast<float>(std::sqrt(points[i].x * points[i].x + points[i].y * points[i].y));
      if (r >= min_r) ray_points_.push_back(MakeRayPoint(r, i));
    }
    if (begin != ray_points_.size())
      ScanRay(points, {ray_points_.data() + begin, ray_points_.size() - begin}, is_ground);
  }
}

}  // namespace slipstream
