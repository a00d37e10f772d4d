#include "race/vehicle_limits.h"

#include <map>
#include <mutex>

#include "io/vehicle_yaml.h"
#include "sim/steady_state.h"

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

DynamicBicycleParams DynamicBicycleParamsOf(const VehicleParams& v) {
  DynamicBicycleParams p;
  p.mass = v.mass;
  p.yaw_inertia = v.yaw_inertia;
  p.cg_to_front_axle = v.cg_to_front_axle;
  p.cg_to_rear_axle = v.cg_to_rear_axle;
  // d/dα [μ F_z sin(C atan(Bα − E(Bα − atan Bα)))] at α = 0 is μ F_z B C.
  p.front_stiffness_per_load = v.friction * v.front_tire.stiffness_b * v.front_tire.shape_c;
  p.rear_stiffness_per_load = v.friction * v.rear_tire.stiffness_b * v.rear_tire.shape_c;
  p.downforce_front = 0.5 * v.air_density * v.downforce_front;
  p.downforce_rear = 0.5 * v.air_density * v.downforce_rear;
  return p;
}

SpeedProfileParams SpeedProfileParamsOf(const VehicleParams& vehicle, SpeedModel model) {
  SpeedProfileParams p = SpeedProfileParamsOf(vehicle);
  if (model == SpeedModel::kEnvelope) {
    // Keyed by the vehicle file's text (every field, full precision): a sweep's worker races many
    // scenarios with one car.
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const GgvEnvelope>> envelopes;
    const std::string key = FormatVehicleYaml(vehicle);
    const std::lock_guard<std::mutex> lock(mutex);
    std::shared_ptr<const GgvEnvelope>& envelope = envelopes[key];
    if (!envelope) envelope = std::make_shared<const GgvEnvelope>(ComputeGgvEnvelope(vehicle));
    p.envelope = envelope;
  }
  return p;
}

void ApplyVehicle(const VehicleParams& v, SpeedModel model, MpcParams& mpc) {
  mpc.model.wheelbase = v.Wheelbase();
  mpc.max_steering = v.max_steering_angle;
  mpc.max_steering_rate = v.max_steering_rate;
  mpc.max_speed = v.max_speed;
  mpc.limits = SpeedProfileParamsOf(v, model);
  mpc.dynamic = DynamicBicycleParamsOf(v);
}

}  // namespace slipstream
