#pragma once

#include <string>

namespace slipstream {

/// Pacejka "magic formula" for the pure-slip lateral force of one axle:
/// F_y = D sin(C atan(B α - E (B α - atan(B α)))), D = μ F_z (Pacejka, Tyre and Vehicle Dynamics,
/// 3rd ed., §4.3.2). The defaults peak at α ≈ 0.14 rad (8°), a racing slick's range; cornering
/// stiffness B C D = 18 μ F_z per rad.
struct TireParams {
  double stiffness_b = 12.0;
  double shape_c = 1.5;
  double curvature_e = 0.3;
};

/// A car's parameters. Defaults: the Dallara AV-21 (Indy Autonomous Challenge; AWSIM racing docs,
/// see DESIGN.md §6), with the tire, friction and speed-governor choices below documented in the
/// docs/simulator.md ("Vehicle"). Lengths in m, masses in kg, angles in rad, SI throughout.
struct VehicleParams {
  // Mass and geometry.
  double mass = 815.0;
  double yaw_inertia = 800.0;        ///< kg m²
  double cg_to_front_axle = 1.6785;  ///< lf
  double cg_to_rear_axle = 1.2933;   ///< lr; wheelbase = lf + lr = 2.9718
  double length = 4.9;               ///< footprint box, centred on the CG
  double width = 1.9;
  double height = 1.0;

  // Aerodynamics: F = 0.5 ρ (coefficient × area) v².
  double air_density = 1.2;
  double drag_area = 0.858;           ///< Cd A, m²
  double downforce_front = 0.65;      ///< -Cl A at the front axle, m²
  double downforce_rear = 1.18;       ///< -Cl A at the rear axle, m²
  double rolling_resistance = 0.015;  ///< × normal load

  // Powertrain and brakes (rear-wheel drive).
  double max_power = 352700.0;       ///< W (473 hp)
  double max_drive_force = 9000.0;   ///< N at the rear wheels
  double max_brake_force = 16000.0;  ///< N, all four wheels
  double brake_front_share = 0.6;
  /// Speed governor, m/s: drive force fades to zero over the last 1 m/s below it. The competition
  /// car was limited to "about 160 km/h" (44.4 m/s); the winner peaked above 47 m/s and the NPCs
  /// run up to 48 m/s, so 48 m/s.
  double max_speed = 48.0;

  // Steering actuator: command delay, first-order lag, rate limit, travel.
  double max_steering_angle = 0.279;
  double max_steering_rate = 0.58;       ///< rad/s
  double steering_delay = 0.04;          ///< s
  double steering_time_constant = 0.05;  ///< s

  // Tires and road. μ = 0.5 makes IMS's 9° turns grip-limited at ~46 m/s on the centerline (with
  // the downforce and the banking), below the governor, so that the line matters
  // (docs/simulator.md).
  double friction = 0.5;
  /// Traction control / ABS: an axle's longitudinal force is kept within this fraction of the grip
  /// its lateral force leaves (friction ellipse).
  double traction_margin = 0.95;
  TireParams front_tire;
  TireParams rear_tire;

  /// Below the low speed the model is kinematic, above the high one dynamic, blended in between
  /// (the slip angles of a dynamic model are singular at standstill).
  double kinematic_blend_low = 3.0;
  double kinematic_blend_high = 6.0;

  double Wheelbase() const { return cg_to_front_axle + cg_to_rear_axle; }
};

/// Empty when valid, else "FIELD: RULE" for the first field that breaks its rule.
std::string Validate(const VehicleParams& params);

}  // namespace slipstream
