#pragma once

#include <array>

#include "planning/line_table.h"

namespace slipstream::fixtures {

/// A LineTable for unit tests, straight and flat: the centreline along +x (heading 0, no
/// curvature; the lap of `length` closes on itself only as a coordinate), the four lines at
/// constant offsets and speeds (EgoLane order: outer, center, inner, optimized).
struct StraightTableSpec {
  double length = 3000.0;
  double width = 8.0;  ///< each side of the centreline
  std::array<double, 4> offsets{-5.0, 0.0, 4.5, 1.0};
  std::array<double, 4> speeds{44.0, 45.0, 44.5, 48.0};
};
LineTable StraightLineTable(const StraightTableSpec& spec = {});

}  // namespace slipstream::fixtures
