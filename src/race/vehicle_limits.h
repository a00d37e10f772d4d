#pragma once

#include "control/dynamic_bicycle.h"
#include "control/mpc.h"
#include "planning/race_lines.h"
#include "raceline/speed_profile.h"
#include "sim/vehicle_params.h"

namespace slipstream {

/// The speed-profile model of a simulated car: the same mass, μ, aerodynamics, power, forces and
/// governor, reduced to a point mass (the tire curves, yaw dynamics and load transfer are not in
/// a speed profile). The one place where the planner's idea of a car meets the simulator's.
SpeedProfileParams SpeedProfileParamsOf(const VehicleParams& vehicle);

/// The speed-profile limits of a car under a speed model: the point mass above, or the same with
/// the car's own g-g-v envelope (sim/steady_state.h ComputeGgvEnvelope on its default grid),
/// computed once per distinct vehicle in a process (about 0.2 s) and shared.
SpeedProfileParams SpeedProfileParamsOf(const VehicleParams& vehicle, SpeedModel model);

/// The MPC's dynamic bicycle of a simulated car: mass, yaw inertia, axles, downforce, and each
/// axle's cornering stiffness per unit load, the slope of its Pacejka curve at zero slip (μ B C).
DynamicBicycleParams DynamicBicycleParamsOf(const VehicleParams& vehicle);

/// What the MPC takes from the car: its wheelbase, steering travel and rate, speed governor, the
/// speed-profile limits under the lines' speed model (grip bounds per step) and the dynamic model.
/// Weights, solver and model choice stay as they are.
void ApplyVehicle(const VehicleParams& vehicle, SpeedModel model, MpcParams& mpc);

}  // namespace slipstream
