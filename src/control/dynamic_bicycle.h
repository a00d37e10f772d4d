#pragma once

#include <Eigen/Core>

#include "control/kinematic_bicycle.h"

namespace slipstream {

/// Dynamic bicycle with linear tires, the MPC's second model (Rajamani, "Vehicle Dynamics and
/// Control", 2nd ed., §2.3: lateral and yaw motion at a given forward speed; Kong et al. 2015,
/// eq. 2). The pose is the rear axle's (base_link, as the kinematic model's and the odometry's), so
/// the lateral velocity state is base_link's too: u_y = v_y,cg − l_r r. Tire forces
/// F_y = C α with C = k F_z, k the tire curve's slope at zero slip per unit load (B·C·μ of a
/// Pacejka curve) and F_z the axle's static load plus its downforce at the state's speed.
struct DynamicBicycleParams {
  double mass = 815.0;               ///< kg
  double yaw_inertia = 800.0;        ///< kg m²
  double cg_to_front_axle = 1.6785;  ///< m
  double cg_to_rear_axle = 1.2933;   ///< m
  /// 1/rad: N of lateral force per N of load per rad of slip (μ B C of the AV-21's Pacejka curves).
  double front_stiffness_per_load = 9.0;
  double rear_stiffness_per_load = 9.0;
  double downforce_front = 0.39;  ///< N per (m/s)²: ½ ρ C_L,front A
  double downforce_rear = 0.708;  ///< N per (m/s)²
  double gravity = 9.81;
  /// Below this the slip angles are computed at this speed (α = v_y / v is singular at rest and
  /// stiff at walking pace); the MPC uses the kinematic model below it anyway.
  double min_speed = 10.0;  ///< m/s

  double Wheelbase() const { return cg_to_front_axle + cg_to_rear_axle; }
};

/// (x, y, ψ, v, u_y, r): base_link position in the map frame, heading, forward speed, base_link's
/// lateral velocity (body frame, left), yaw rate.
using DynamicVector = Eigen::Matrix<double, 6, 1>;

/// ẋ = v cos ψ − u_y sin ψ, ẏ = v sin ψ + u_y cos ψ, ψ̇ = r, v̇ = a,
/// v̇_y,cg = (F_yf + F_yr)/m − v r, ṙ = (l_f F_yf − l_r F_yr)/I_z, u̇_y = v̇_y,cg − l_r ṙ, with
/// α_f = δ − (u_y + L r)/v and α_r = −u_y / v (small angles).
DynamicVector DynamicDerivative(const DynamicVector& state, const BicycleInput& input,
                                const DynamicBicycleParams& params);

/// The steady state of a turn of curvature κ at speed v: r = v κ, and the lateral velocity and
/// steering that hold it.
struct DynamicSteadyState {
  double lateral_velocity = 0.0;  ///< u_y, m/s
  double yaw_rate = 0.0;          ///< rad/s
  double steering = 0.0;          ///< rad
};
DynamicSteadyState SteadyCornering(double speed, double curvature,
                                   const DynamicBicycleParams& params);

/// One step of dt with the inputs held, linearized at (x̄, ū): x⁺ ≈ next + A (x − x̄) + B (u − ū).
/// Two half steps h = dt/2, each the second-order Taylor expansion of the flow from the continuous
/// Jacobians J_x, J_u at its start: A_h = I + J_x h + J_x² h²/2, B_h = (I h + J_x h²/2) J_u,
/// next = x + f h + J_x f h²/2 (the lateral modes at 10 m/s have λ h ≈ 0.5). The tire stiffness's
/// change with the speed, through downforce, is left out of J_x.
struct DynamicLinearization {
  Eigen::Matrix<double, 6, 6> a;
  Eigen::Matrix<double, 6, 2> b;
  DynamicVector next;
};
DynamicLinearization LinearizeDynamic(const DynamicVector& state, const BicycleInput& input,
                                      const DynamicBicycleParams& params, double dt);

}  // namespace slipstream
