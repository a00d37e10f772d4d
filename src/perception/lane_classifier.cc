#include "perception/lane_classifier.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/angles.h"

namespace slipstream {
namespace {

// The grid covers the ego frame from kMinX..kMaxX, -kHalfY..kHalfY: the paper's crop boxes
// (x −10..100 m, |y| <= 14 m) plus one cell; points outside it cannot be within radius of a sample
// inside it that matters.
constexpr double kMinX = -13.0, kMaxX = 103.0, kHalfY = 17.0;

}  // namespace

LaneLayout MakeLaneLayout(const Track& track, const ThreeLaneOffsets& offsets, double spacing) {
  LaneLayout layout;
  layout.spacing = spacing;
  const double sign = track.InsideSign();
  layout.offsets = {sign * offsets.outer, sign * offsets.center, sign * offsets.inner};
  const auto lanes = MakeThreeLanes(track, offsets);
  for (std::size_t i = 0; i < 3; ++i) {
    for (const LanePoint& p : lanes[i].Sample(track, spacing))
      layout.samples[i].push_back(p.position);
  }
  return layout;
}

std::string Validate(const LaneClassifierParams& p) {
  if (!(p.radius > 0.0 && p.radius <= 20.0)) return "radius: must be in (0, 20] m";
  if (p.samples_behind < 0 || p.samples_behind > 10000) return "samples_behind: must be 0..10000";
  if (p.samples_ahead < 1 || p.samples_ahead > 10000) return "samples_ahead: must be 1..10000";
  return "";
}

LaneClassifier::LaneClassifier(const Track& track, LaneLayout layout,
                               const LaneClassifierParams& params)
    : track_(&track), layout_(std::move(layout)), params_(params) {
  for (int lane = 0; lane < 3; ++lane) sample_hint_[static_cast<std::size_t>(lane)] = 0;
}

std::size_t LaneClassifier::NearestSample(int lane, const Vec2& p) {
  const auto& samples = layout_.samples[static_cast<std::size_t>(lane)];
  const std::size_t n = samples.size();
  std::size_t& hint = sample_hint_[static_cast<std::size_t>(lane)];
  const auto d2 = [&](std::size_t i) { return SquaredNorm(samples[i % n] - p); };
  if (!samples_warm_ || d2(hint) > 400.0) {
    // Cold (first call, or the ego jumped): every 16th sample, then the walk below finishes it.
    std::size_t best = 0;
    for (std::size_t i = 16; i < n; i += 16)
      if (d2(i) < d2(best)) best = i;
    hint = best;
  }
  // Warm: walk downhill from the last answer.
  while (d2(hint + 1) < d2(hint)) hint = (hint + 1) % n;
  while (d2(hint + n - 1) < d2(hint)) hint = (hint + n - 1) % n;
  return hint;
}

FrenetPoint LaneClassifier::EgoFrenet(const Pose2& ego) {
  const FrenetPoint f =
      s_hint_ < 0.0 ? track_->ToFrenet({ego.x, ego.y}) : track_->ToFrenet({ego.x, ego.y}, s_hint_);
  s_hint_ = f.s;
  return f;
}

LaneId NearestLane(const LaneLayout& layout, double d) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < 3; ++i) {
    if (std::abs(d - layout.offsets[i]) < std::abs(d - layout.offsets[best])) best = i;
  }
  return static_cast<LaneId>(best);
}

LaneId LaneClassifier::NearestLane(const Pose2& ego) {
  return slipstream::NearestLane(layout_, EgoFrenet(ego).d);
}

std::array<int, 3> LaneClassifier::Classify(std::span<const Vec3> points_base, const Pose2& ego,
                                            std::vector<std::uint8_t>& lane_mask) {
  lane_mask.assign(points_base.size(), 0);
  // The tracks method's points are classified as frenet's (for the logs and the nudge).
  return params_.method == LaneMethod::kPaper ? ClassifyPaper(points_base, ego, lane_mask)
                                              : ClassifyFrenet(points_base, ego, lane_mask);
}

std::array<int, 3> LaneClassifier::ClassifyPaper(std::span<const Vec3> points, const Pose2& ego,
                                                 std::vector<std::uint8_t>& mask) {
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  const Vec2 origin{ego.x, ego.y};
  const double cell = params_.radius;
  const auto cells_x = static_cast<std::size_t>(std::ceil((kMaxX - kMinX) / cell));
  const auto cells_y = static_cast<std::size_t>(std::ceil(2.0 * kHalfY / cell));
  // The window samples of each lane, in the ego frame, bucketed into the grid by a counting sort.
  window_.clear();
  for (int lane = 0; lane < 3; ++lane) {
    const auto& samples = layout_.samples[static_cast<std::size_t>(lane)];
    const std::size_t n = samples.size();
    const std::size_t nearest = NearestSample(lane, origin);
    for (int k = -params_.samples_behind; k <= params_.samples_ahead; ++k) {
      const Vec2 q =
          samples[(nearest + n + static_cast<std::size_t>(k + static_cast<int>(n))) % n] - origin;
      const float x = static_cast<float>(c * q.x + s * q.y);
      const float y = static_cast<float>(-s * q.x + c * q.y);
      if (x <= kMinX || x >= kMaxX || std::abs(y) >= kHalfY) continue;
      window_.push_back({x, y, static_cast<std::uint8_t>(lane)});
    }
  }
  samples_warm_ = true;
  cell_start_.assign(cells_x * cells_y + 1, 0);
  const auto cell_of = [&](double x, double y) {
    const auto ix = static_cast<std::size_t>((x - kMinX) / cell);
    const auto iy = static_cast<std::size_t>((y + kHalfY) / cell);
    return ix * cells_y + iy;
  };
  for (const Sample& w : window_) ++cell_start_[cell_of(w.x, w.y) + 1];
  for (std::size_t i = 1; i < cell_start_.size(); ++i) cell_start_[i] += cell_start_[i - 1];
  sorted_.resize(window_.size());
  {
    std::vector<std::uint32_t>& cursor = cell_start_;
    for (const Sample& w : window_) sorted_[cursor[cell_of(w.x, w.y)]++] = w;
    for (std::size_t i = cell_start_.size() - 1; i > 0; --i) cell_start_[i] = cell_start_[i - 1];
    cell_start_[0] = 0;
  }
  std::array<int, 3> counts{};
  const float r2 = static_cast<float>(params_.radius * params_.radius);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float px = static_cast<float>(points[i].x), py = static_cast<float>(points[i].y);
    if (px <= kMinX + cell || px >= kMaxX - cell || std::abs(py) >= kHalfY - cell) continue;
    const std::size_t center = cell_of(px, py);
    std::uint8_t hit = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const std::size_t cid = static_cast<std::size_t>(
            static_cast<std::int64_t>(center) + dx * static_cast<std::int64_t>(cells_y) + dy);
        for (std::uint32_t k = cell_start_[cid]; k < cell_start_[cid + 1]; ++k) {
          const Sample& w = sorted_[k];
          const float ddx = w.x - px, ddy = w.y - py;
          if (ddx * ddx + ddy * ddy <= r2) hit |= static_cast<std::uint8_t>(1u << w.lane);
        }
      }
    }
    mask[i] = hit;
    for (int lane = 0; lane < 3; ++lane)
      counts[static_cast<std::size_t>(lane)] += (hit >> lane) & 1;
  }
  return counts;
}

std::array<int, 3> LaneClassifier::ClassifyFrenet(std::span<const Vec3> points, const Pose2& ego,
                                                  std::vector<std::uint8_t>& mask) {
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  const double ego_s = EgoFrenet(ego).s;
  const double length = track_->Length();
  const double behind = params_.samples_behind * layout_.spacing;
  const double ahead = params_.samples_ahead * layout_.spacing;
  // Bin edges halfway between the lanes; the outermost bins reach `radius` beyond their lanes (as
  // far as the paper's method reaches), which keeps the walls and aprons out.
  std::array<std::size_t, 3> by_d = {0, 1, 2};
  std::sort(by_d.begin(), by_d.end(),
            [&](std::size_t a, std::size_t b) { return layout_.offsets[a] < layout_.offsets[b]; });
  const double lo = layout_.offsets[by_d[0]], mid = layout_.offsets[by_d[1]],
               hi = layout_.offsets[by_d[2]];
  const double edge_low = 0.5 * (lo + mid), edge_high = 0.5 * (mid + hi);
  const double min_d = lo - params_.radius, max_d = hi + params_.radius;
  std::array<int, 3> counts{};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p_map{ego.x + c * points[i].x - s * points[i].y,
                     ego.y + s * points[i].x + c * points[i].y};
    // The point is about x metres along the track from the ego: a good hint for the local search.
    // Its local foot point is kept even beyond the limits (where Track::ToFrenet searches the
    // whole track for a nearer pass): such a point is outside every lane's bin on this pass, and
    // the walls are a good share of the crop box's points.
    const FrenetFrame::LocalProjection local =
        track_->frame().ProjectLocal(p_map, ego_s + points[i].x);
    const FrenetPoint f = local.converged ? local.point : track_->ToFrenet(p_map);
    const double ds = PeriodicDifference(f.s, ego_s, length);
    if (ds < -behind || ds > ahead || f.d < min_d || f.d > max_d) continue;
    const std::size_t lane = f.d < edge_low ? by_d[0] : f.d < edge_high ? by_d[1] : by_d[2];
    mask[i] = static_cast<std::uint8_t>(1u << lane);
    ++counts[lane];
  }
  return counts;
}

}  // namespace slipstream
