#include "perception/crop_box.h"

namespace slipstream {

CropBox PaperCropBox(LaneId lane, double inside_sign) {
  CropBox box;
  double lo = -12.0, hi = 12.0;
  if (lane == LaneId::kOuter) lo = -2.0, hi = 14.0;
  if (lane == LaneId::kInner) lo = -14.0, hi = 2.0;
  if (inside_sign < 0.0) {
    const double t = lo;
    lo = -hi;
    hi = -t;
  }
  box.min_y = lo;
  box.max_y = hi;
  return box;
}

}  // namespace slipstream
