#include "geometry/polyline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace slipstream {
namespace {

double Orientation(const Vec2& a, const Vec2& b, const Vec2& c) { return Cross(b - a, c - a); }

bool OnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

Vec2 CrossingPoint(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 r = a1 - a0;
  const Vec2 q = b1 - b0;
  const double denom = Cross(r, q);
  if (std::abs(denom) < 1e-300) {
    // Collinear overlap: an endpoint of one segment that lies on the other is a shared point (one
    // of the four always does). a0 alone is not: it may lie beyond b's ends.
    if (OnSegment(b0, b1, a0)) return a0;
    if (OnSegment(b0, b1, a1)) return a1;
    if (OnSegment(a0, a1, b0)) return b0;
    return b1;
  }
  // Nearly parallel segments put the line intersection's rounding error along them; clamped to
  // segment a, the point stays on the segment it was found on.
  return a0 + r * std::clamp(Cross(b0 - a0, q) / denom, 0.0, 1.0);
}

// Segments of one or two closed polylines, bucketed in a uniform grid by their bounding boxes.
struct SegmentGrid {
  double cell = 1.0;
  Vec2 origin;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;

  std::int64_t Key(std::int64_t ix, std::int64_t iy) const { return ix * 73856093LL ^ iy; }

  template <class Visit>
  void ForCells(const Vec2& a, const Vec2& b, Visit visit) const {
    const auto x0 = static_cast<std::int64_t>(std::floor((std::min(a.x, b.x) - origin.x) / cell));
    const auto x1 = static_cast<std::int64_t>(std::floor((std::max(a.x, b.x) - origin.x) / cell));
    const auto y0 = static_cast<std::int64_t>(std::floor((std::min(a.y, b.y) - origin.y) / cell));
    const auto y1 = static_cast<std::int64_t>(std::floor((std::max(a.y, b.y) - origin.y) / cell));
    for (std::int64_t ix = x0; ix <= x1; ++ix)
      for (std::int64_t iy = y0; iy <= y1; ++iy) visit(Key(ix, iy));
  }
};

SegmentGrid MakeGrid(std::span<const Vec2> a, std::span<const Vec2> b) {
  SegmentGrid grid;
  double total = 0.0;
  std::size_t count = 0;
  Vec2 lo = a.empty() ? Vec2{} : a[0];
  for (auto poly : {a, b}) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      total += Distance(poly[i], poly[(i + 1) % poly.size()]);
      lo = {std::min(lo.x, poly[i].x), std::min(lo.y, poly[i].y)};
      ++count;
    }
  }
  grid.cell = std::max(2.0 * total / static_cast<double>(std::max<std::size_t>(count, 1)), 1e-6);
  grid.origin = lo;
  return grid;
}

}  // namespace

bool SegmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const double d1 = Orientation(b0, b1, a0);
  const double d2 = Orientation(b0, b1, a1);
  const double d3 = Orientation(a0, a1, b0);
  const double d4 = Orientation(a0, a1, b1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && OnSegment(b0, b1, a0)) || (d2 == 0 && OnSegment(b0, b1, a1)) ||
         (d3 == 0 && OnSegment(a0, a1, b0)) || (d4 == 0 && OnSegment(a0, a1, b1));
}

namespace {

// Sorted by (first, second) without duplicates: a pair of segments spanning several grid cells is
// found once per shared cell.
std::vector<SegmentCrossing> Unique(std::vector<SegmentCrossing> crossings) {
  const auto key = [](const SegmentCrossing& c) { return std::pair(c.first, c.second); };
  std::sort(crossings.begin(), crossings.end(),
            [&](const SegmentCrossing& a, const SegmentCrossing& b) { return key(a) < key(b); });
  crossings.erase(std::unique(crossings.begin(), crossings.end(),
                              [&](const SegmentCrossing& a, const SegmentCrossing& b) {
                                return key(a) == key(b);
                              }),
                  crossings.end());
  return crossings;
}

std::optional<SegmentCrossing> First(const std::vector<SegmentCrossing>& crossings) {
  if (crossings.empty()) return std::nullopt;
  return crossings.front();
}

}  // namespace

std::vector<SegmentCrossing> FindSelfIntersections(std::span<const Vec2> closed) {
  const std::size_t n = closed.size();
  if (n < 4) return {};
  SegmentGrid grid = MakeGrid(closed, {});
  for (std::size_t i = 0; i < n; ++i) {
    grid.ForCells(closed[i], closed[(i + 1) % n],
                  [&](std::int64_t key) { grid.cells[key].push_back(i); });
  }
  std::vector<SegmentCrossing> found;
  for (const auto& [key, ids] : grid.cells) {
    for (std::size_t u = 0; u < ids.size(); ++u) {
      for (std::size_t v = u + 1; v < ids.size(); ++v) {
        const std::size_t i = std::min(ids[u], ids[v]);
        const std::size_t j = std::max(ids[u], ids[v]);
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a point
        const Vec2 &a0 = closed[i], &a1 = closed[(i + 1) % n];
        const Vec2 &b0 = closed[j], &b1 = closed[(j + 1) % n];
        if (SegmentsIntersect(a0, a1, b0, b1)) {
          found.push_back(SegmentCrossing{i, j, CrossingPoint(a0, a1, b0, b1)});
        }
      }
    }
  }
  return Unique(std::move(found));
}

std::optional<SegmentCrossing> FindSelfIntersection(std::span<const Vec2> closed) {
  return First(FindSelfIntersections(closed));
}

std::vector<SegmentCrossing> FindIntersections(std::span<const Vec2> closed_a,
                                               std::span<const Vec2> closed_b) {
  const std::size_t na = closed_a.size();
  const std::size_t nb = closed_b.size();
  if (na < 2 || nb < 2) return {};
  SegmentGrid grid = MakeGrid(closed_a, closed_b);
  for (std::size_t i = 0; i < na; ++i) {
    grid.ForCells(closed_a[i], closed_a[(i + 1) % na],
                  [&](std::int64_t key) { grid.cells[key].push_back(i); });
  }
  std::vector<SegmentCrossing> found;
  for (std::size_t j = 0; j < nb; ++j) {
    const Vec2 &b0 = closed_b[j], &b1 = closed_b[(j + 1) % nb];
    grid.ForCells(b0, b1, [&](std::int64_t key) {
      const auto it = grid.cells.find(key);
      if (it == grid.cells.end()) return;
      for (const std::size_t i : it->second) {
        const Vec2 &a0 = closed_a[i], &a1 = closed_a[(i + 1) % na];
        if (SegmentsIntersect(a0, a1, b0, b1)) {
          found.push_back(SegmentCrossing{i, j, CrossingPoint(a0, a1, b0, b1)});
        }
      }
    });
  }
  return Unique(std::move(found));
}

std::optional<SegmentCrossing> FindIntersection(std::span<const Vec2> closed_a,
                                                std::span<const Vec2> closed_b) {
  return First(FindIntersections(closed_a, closed_b));
}

bool PointInPolygon(const Vec2& p, std::span<const Vec2> polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

ChordParametrisation ParametriseByChordLength(std::span<const Vec2> closed) {
  const std::size_t n = closed.size();
  ChordParametrisation p;
  p.knots.resize(n);
  p.xs.resize(n);
  p.ys.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.knots[k] = p.period;
    p.xs[k] = closed[k].x;
    p.ys[k] = closed[k].y;
    p.period += Distance(closed[k], closed[(k + 1) % n]);
  }
  return p;
}

double ClosedLength(std::span<const Vec2> closed) {
  double length = 0.0;
  for (std::size_t i = 0; i < closed.size(); ++i) {
    length += Distance(closed[i], closed[(i + 1) % closed.size()]);
  }
  return length;
}

double SignedDoubleArea(std::span<const Vec2> closed) {
  double area = 0.0;
  for (std::size_t i = 0; i < closed.size(); ++i) {
    area += Cross(closed[i], closed[(i + 1) % closed.size()]);
  }
  return area;
}

}  // namespace slipstream
