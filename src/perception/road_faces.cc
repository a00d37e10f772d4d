#include "perception/road_faces.h"

#include <algorithm>
#include <cmath>

namespace slipstream {

std::string Validate(const RoadFaceParams& p) {
  if (!(p.min_step >= 0.0 && p.min_step <= 1.0)) return "min_step: must be in [0, 1] (0: off)";
  if (!(p.min_gap >= 0.0 && p.min_gap <= 100.0)) return "min_gap: must be in [0, 100] m";
  if (!(p.max_width > 0.0 && p.max_width <= 50.0)) return "max_width: must be in (0, 50] m";
  return "";
}

double RoadFaceFinder::Step(double range) const {
  return std::max(params_.min_step * range, params_.min_gap);
}

void RoadFaceFinder::Close(const RingRun& run, std::uint32_t after,
                           std::span<const Vec3> points_sensor) {
  const double first = range_[run.first], last = range_[run.last];
  if (!(run.before >= 0.0f && run.before > first + Step(first))) return;
  if (after == kNone || !(range_[after] > last + Step(last))) return;
  const Vec3& p = points_sensor[run.first];
  const Vec3& q = points_sensor[run.last];
  const double dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
  if (dx * dx + dy * dy + dz * dz > params_.max_width * params_.max_width) return;
  for (std::uint32_t k = run.last;; k = previous_[k]) {
    face_[k] = 1;
    if (k == run.first) break;
  }
}

// One pass over the columns, each ring's run carried from column to column: the points' ranges
// and their predecessors in flat arrays, no per-ring lists (os128: 0.8 ms a scan with them).
const std::vector<std::uint8_t>& RoadFaceFinder::Find(std::span<const Vec3> points_sensor,
                                                      std::span<const std::uint16_t> rings,
                                                      std::span<const std::uint32_t> column_begin) {
  const std::size_t n = points_sensor.size();
  face_.assign(n, 0);
  if (params_.min_step <= 0.0 || rings.size() != n || column_begin.size() < 2) return face_;
  range_.resize(n);
  previous_.resize(n);
  for (RingRun& r : rings_) r = RingRun{};
  for (std::size_t c = 0; c + 1 < column_begin.size(); ++c) {
    const auto column = static_cast<std::uint32_t>(c);
    const std::uint32_t end =
        std::min<std::uint32_t>(column_begin[c + 1], static_cast<std::uint32_t>(n));
    for (std::uint32_t i = column_begin[c]; i < end; ++i) {
      const Vec3& p = points_sensor[i];
      const double range = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      // A non-finite return is no return: its ring's run stops at the column before.
      if (!std::isfinite(range)) continue;
      range_[i] = static_cast<float>(range);
      if (rings[i] >= rings_.size()) rings_.resize(rings[i] + 1u);
      RingRun& run = rings_[rings[i]];
      const bool adjacent = run.last != kNone && run.last_column + 1 == column;
      if (adjacent &&
          std::abs(range_[i] - range_[run.last]) <= Step(std::min(range_[i], range_[run.last]))) {
        previous_[i] = run.last;
      } else {
        if (run.last != kNone) Close(run, adjacent ? i : kNone, points_sensor);
        run.first = i;
        run.before = adjacent ? range_[run.last] : -1.0f;
        previous_[i] = kNone;
      }
      run.last = i;
      run.last_column = column;
    }
  }
  // A run still open at the scan's edge has no return after it: not a face.
  return face_;
}

}  // namespace slipstream
