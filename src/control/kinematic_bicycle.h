#pragma once

#include <Eigen/Core>

namespace slipstream {

/// Kinematic bicycle at the rear axle (base_link): the MPC's model (Kong et al. 2015, "Kinematic
/// and dynamic vehicle models for autonomous driving control design", eq. 1 with β = 0 at the
/// rear axle).
struct BicycleState {
  double x = 0.0, y = 0.0;  ///< m, map frame
  double yaw = 0.0;         ///< rad
  double speed = 0.0;       ///< m/s
};
struct BicycleInput {
  double acceleration = 0.0;  ///< m/s²
  double steering = 0.0;      ///< rad, front wheel
};
struct BicycleParams {
  double wheelbase = 2.9718;
};

/// ẋ = v cos ψ, ẏ = v sin ψ, ψ̇ = v tan δ / L, v̇ = a.
BicycleState Derivative(const BicycleState& state, const BicycleInput& input,
                        const BicycleParams& params);

using BicycleVector = Eigen::Matrix<double, 4, 1>;  ///< (x, y, ψ, v)

/// One step of dt with the inputs held, by the midpoint rule: the position moves along the heading
/// and at the speed of the step's middle, x⁺ = x + (v + ½ a dt) dt cos(ψ + ½ ω dt) with
/// ω = v tan δ / L. Second-order accurate: explicit Euler would put a car on a 250 m arc at 40 m/s
/// 3 cm outside it every 0.1 s step, which the MPC would then steer against.
BicycleState Step(const BicycleState& state, const BicycleInput& input, const BicycleParams& params,
                  double dt);

/// Step() linearized at (x̄, ū): x⁺ ≈ Step(x̄, ū) + A (x − x̄) + B (u − ū).
struct BicycleLinearization {
  Eigen::Matrix4d a;
  Eigen::Matrix<double, 4, 2> b;
  BicycleVector next;  ///< Step(x̄, ū)
};
BicycleLinearization Linearize(const BicycleState& state, const BicycleInput& input,
                               const BicycleParams& params, double dt);

}  // namespace slipstream
