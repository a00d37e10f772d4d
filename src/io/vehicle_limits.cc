#include "io/vehicle_limits.h"

namespace slipstream {

SpeedProfileParams SpeedProfileParamsOf(const VehicleParams& v) {
  SpeedProfileParams p;
  p.mass = v.mass;
  p.friction = v.friction;
  p.downforce_coefficient = 0.5 * v.air_density * (v.downforce_front + v.downforce_rear);
  p.drag_coefficient = 0.5 * v.air_density * v.drag_area;
  p.rolling_resistance = v.rolling_resistance;
  p.max_power = v.max_power;
  p.max_drive_force = v.max_drive_force;
  p.max_brake_force = v.max_brake_force;
  // Rear-wheel drive: the rear axle carries l_f / L of the weight and its own share of downforce.
  p.drive_weight_share = v.cg_to_front_axle / v.Wheelbase();
  const double downforce = v.downforce_front + v.downforce_rear;
  p.drive_downforce_share = downforce > 0.0 ? v.downforce_rear / downforce : 0.0;
  p.max_speed = v.max_speed;
  return p;
}

}  // namespace slipstream
