#pragma once

#include <string>
#include <string_view>

#include "sim/vehicle_params.h"

namespace slipstream {

/// A vehicle file: every VehicleParams field as a key (tires as `front_tire:` / `rear_tire:`
/// mappings with stiffness_b, shape_c, curvature_e). Strict: unknown and missing keys are errors,
/// and the values must pass Validate(); errors are "FILE:LINE: FIELD: RULE".
VehicleParams ParseVehicleYaml(std::string_view text, const std::string& file);
std::string FormatVehicleYaml(const VehicleParams& params);

}  // namespace slipstream

namespace slipstream {

/// The vehicle named on a command line: `builtin:dallara-av21` (the default, embedded) or a YAML
/// file. Throws InputError naming the file for a missing file or a bad field.
VehicleParams LoadVehicle(const std::string& file_or_builtin);

}  // namespace slipstream
