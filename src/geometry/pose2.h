#pragma once

namespace slipstream {

/// A planar pose: a position in some frame and the heading of the body's x axis in it (ENU yaw,
/// rad, 0 = +x, counter-clockwise). The ego's localization as perception uses it is base_link in
/// the map frame.
struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

}  // namespace slipstream
