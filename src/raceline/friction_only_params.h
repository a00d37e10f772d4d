#pragma once

#include "raceline/speed_profile.h"

namespace slipstream {

/// For tests: a point mass with friction only (no aero, no rolling resistance, plenty of power
/// and brakes, a top speed beyond reach), whose profiles have closed forms.
inline SpeedProfileParams FrictionOnly(double mu) {
  SpeedProfileParams p;
  p.friction = mu;
  p.downforce_coefficient = 0.0;
  p.drag_coefficient = 0.0;
  p.rolling_resistance = 0.0;
  p.max_power = 1e9;
  p.max_drive_force = 1e7;
  p.max_brake_force = 1e7;
  p.drive_weight_share = 1.0;
  p.drive_downforce_share = 1.0;
  p.max_speed = 500.0;
  return p;
}

}  // namespace slipstream
