#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "geometry/vec2.h"

namespace slipstream {

/// Two segments of one or two polylines that cross; segment i joins point i and point i+1.
struct SegmentCrossing {
  std::size_t first = 0;
  std::size_t second = 0;
  Vec2 point;
};

/// Whether the closed segments [a0, a1] and [b0, b1] share a point (touching counts).
bool SegmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

/// Every crossing of two non-adjacent segments of a closed polyline (the last point joins the
/// first), ordered by (first, second), found with a uniform grid: O(n) for tracks whose segments
/// are of similar length and that cross themselves a few times at most.
std::vector<SegmentCrossing> FindSelfIntersections(std::span<const Vec2> closed);
/// The first of them (lowest `first`), if any.
std::optional<SegmentCrossing> FindSelfIntersection(std::span<const Vec2> closed);

/// Every crossing between two closed polylines, ordered by (first, second); first indexes a.
std::vector<SegmentCrossing> FindIntersections(std::span<const Vec2> closed_a,
                                               std::span<const Vec2> closed_b);
/// The first of them (lowest `first`), if any.
std::optional<SegmentCrossing> FindIntersection(std::span<const Vec2> closed_a,
                                                std::span<const Vec2> closed_b);

/// Even–odd point-in-polygon test (the polygon is closed implicitly).
bool PointInPolygon(const Vec2& p, std::span<const Vec2> polygon);

/// A closed polyline split into coordinates with its chord-length parameter: knots[k] is the length
/// from point 0 to point k, period the whole closed length (the parametrisation splines start
/// from).
struct ChordParametrisation {
  std::vector<double> knots;
  std::vector<double> xs;
  std::vector<double> ys;
  double period = 0.0;
};
ChordParametrisation ParametriseByChordLength(std::span<const Vec2> closed);

/// Length of a closed polyline.
double ClosedLength(std::span<const Vec2> closed);

/// Twice the signed area (shoelace): > 0 for a counter-clockwise polygon.
double SignedDoubleArea(std::span<const Vec2> closed);

}  // namespace slipstream
