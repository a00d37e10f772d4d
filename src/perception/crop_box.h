#pragma once

#include "geometry/vec3.h"
#include "track/lane.h"

namespace slipstream {

/// An axis-aligned box in the ego's base frame (x forward, y left, z up from the ground).
struct CropBox {
  double min_x = -10.0, max_x = 100.0;
  double min_y = -12.0, max_y = 12.0;
  double min_z = -0.5, max_z = 0.9;

  bool Contains(const Vec3& p_base) const {
    return p_base.x > min_x && p_base.x < max_x && p_base.y > min_y && p_base.y < max_y &&
           p_base.z > min_z && p_base.z < max_z;
  }
};

/// The paper's crop box for the lane the ego is in (winning-entry-notes.md: x (−10, 100) m,
/// z (−0.5, 0.9) m; y [−2, 14] in the outer lane, [−12, 12] in the center (and on the optimized
/// line: the planner passes kCenter then), [−14, 2] in the inner lane, y positive to the left).
/// `inside_sign` is +1 when the inside of the track is to the left (a counter-clockwise track), −1
/// otherwise: the y ranges flip with it.
CropBox PaperCropBox(LaneId lane, double inside_sign = 1.0);

}  // namespace slipstream
