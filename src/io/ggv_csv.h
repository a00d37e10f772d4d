#pragma once

#include <string>
#include <string_view>

#include "raceline/ggv_envelope.h"
#include "sim/vehicle_params.h"

namespace slipstream {

/// The full envelope as one long table (docs/formats.md "g-g-v envelope"): a `#` header
/// `speed_mps,bank_rad,lateral_ratio,lateral_max_mps2,accel_max_mps2,accel_min_mps2`, one row per
/// (speed, bank, ratio) in that nesting order; lateral_max repeats along the ratios. Full
/// precision: reading it back gives the same envelope bit for bit.
std::string FormatEnvelopeCsv(const GgvEnvelope& envelope);

/// Reads FormatEnvelopeCsv's table back. Throws InputError "NAME:LINE: RULE" for a missing column,
/// a grid that is not the full nesting of ascending speeds, banks and ratios, a lateral_max that
/// changes along the ratios, or an envelope that fails Validate (naming its field).
GgvEnvelope ParseEnvelopeCsv(std::string_view text, const std::string& name);

/// TUM's g-g-v files (global_racetrajectory_optimization inputs/veh_dyn_info): `ggv.csv`,
/// `# v_mps,ax_max_mps2,ay_max_mps2`, and `ax_max_machines.csv`, `# v_mps,ax_max_machines_mps2`.
/// TUM's ax_max is the tires' potential (its speed profile adds drag on its own and uses the same
/// column for driving and braking); ours is net of drag and rolling resistance: written as the
/// braking the tires give at zero lateral acceleration on a flat road, less the drag and rolling
/// resistance of `vehicle` that helped it. ay_max: the flat road's steady limit. The machines
/// file: the drive force or power limit over the mass (no drag), as TUM defines it.
struct TumGgvFiles {
  std::string ggv;
  std::string ax_max_machines;
};
TumGgvFiles FormatTumGgv(const GgvEnvelope& envelope, const VehicleParams& vehicle);

/// An envelope from TUM's two files with TUM's own model (TPH calc_vel_profile): flat road, the
/// lateral limit ay_max(v), at ratio r of it ax_max(v) (1 − r^e)^(1/e) for both driving (capped by
/// the machines' limit) and braking, drag ½ρC_dA v² / m and the vehicle's rolling resistance
/// subtracted (driving) or added (braking); e = `exponent` (TUM's dyn_model_exp). TUM's checks:
/// three and two columns, v ≥ 0 ascending, accelerations in [0, 50] (ggv) and [0, 20] (machines).
/// Throws InputError "NAME:LINE: RULE".
GgvEnvelope ParseTumGgv(std::string_view ggv, const std::string& ggv_name,
                        std::string_view ax_max_machines, const std::string& machines_name,
                        const VehicleParams& vehicle, double exponent = 2.0);

}  // namespace slipstream
