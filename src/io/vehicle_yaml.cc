#include "io/vehicle_yaml.h"

#include <fmt/format.h>

#include <utility>

#include "common/input_error.h"
#include "common/text_file.h"
#include "data/embedded_data.h"
#include "io/yaml_reader.h"

namespace slipstream {
namespace {

using Field = std::pair<const char*, double VehicleParams::*>;
constexpr Field kFields[] = {
    {"mass", &VehicleParams::mass},
    {"yaw_inertia", &VehicleParams::yaw_inertia},
    {"cg_to_front_axle", &VehicleParams::cg_to_front_axle},
    {"cg_to_rear_axle", &VehicleParams::cg_to_rear_axle},
    {"length", &VehicleParams::length},
    {"width", &VehicleParams::width},
    {"height", &VehicleParams::height},
    {"air_density", &VehicleParams::air_density},
    {"drag_area", &VehicleParams::drag_area},
    {"downforce_front", &VehicleParams::downforce_front},
    {"downforce_rear", &VehicleParams::downforce_rear},
    {"rolling_resistance", &VehicleParams::rolling_resistance},
    {"max_power", &VehicleParams::max_power},
    {"max_drive_force", &VehicleParams::max_drive_force},
    {"max_brake_force", &VehicleParams::max_brake_force},
    {"brake_front_share", &VehicleParams::brake_front_share},
    {"max_speed", &VehicleParams::max_speed},
    {"max_steering_angle", &VehicleParams::max_steering_angle},
    {"max_steering_rate", &VehicleParams::max_steering_rate},
    {"steering_delay", &VehicleParams::steering_delay},
    {"steering_time_constant", &VehicleParams::steering_time_constant},
    {"friction", &VehicleParams::friction},
    {"traction_margin", &VehicleParams::traction_margin},
    {"kinematic_blend_low", &VehicleParams::kinematic_blend_low},
    {"kinematic_blend_high", &VehicleParams::kinematic_blend_high},
};
using TireField = std::pair<const char*, double TireParams::*>;
constexpr TireField kTireFields[] = {{"stiffness_b", &TireParams::stiffness_b},
                                     {"shape_c", &TireParams::shape_c},
                                     {"curvature_e", &TireParams::curvature_e}};

}  // namespace

VehicleParams ParseVehicleYaml(std::string_view text, const std::string& file) {
  const YAML::Node root = ParseYaml(text, file);
  const YamlReader reader(file, root, "",
                          {"mass",
                           "yaw_inertia",
                           "cg_to_front_axle",
                           "cg_to_rear_axle",
                           "length",
                           "width",
                           "height",
                           "air_density",
                           "drag_area",
                           "downforce_front",
                           "downforce_rear",
                           "rolling_resistance",
                           "max_power",
                           "max_drive_force",
                           "max_brake_force",
                           "brake_front_share",
                           "max_speed",
                           "max_steering_angle",
                           "max_steering_rate",
                           "steering_delay",
                           "steering_time_constant",
                           "friction",
                           "traction_margin",
                           "kinematic_blend_low",
                           "kinematic_blend_high",
                           "front_tire",
                           "rear_tire"});
  VehicleParams p;
  for (const auto& [key, member] : kFields) p.*member = reader.Number(key);
  for (const auto& [tire_key, tire] : {std::pair{"front_tire", &VehicleParams::front_tire},
                                       std::pair{"rear_tire", &VehicleParams::rear_tire}}) {
    if (!reader.Has(tire_key)) reader.Fail(tire_key, "is required");
    const YamlReader t = reader.Child(tire_key, {"stiffness_b", "shape_c", "curvature_e"});
    for (const auto& [key, member] : kTireFields) (p.*tire).*member = t.Number(key);
  }
  if (const std::string problem = Validate(p); !problem.empty()) {
    const std::string field = problem.substr(0, problem.find(':'));
    const std::string top = field.substr(0, field.find('.'));
    throw InputError(
        fmt::format("{}:{}: {}", file, root[top] ? root[top].Mark().line + 1 : 1, problem));
  }
  return p;
}

std::string FormatVehicleYaml(const VehicleParams& p) {
  std::string out;
  for (const auto& [key, member] : kFields) out += fmt::format("{}: {}\n", key, p.*member);
  for (const auto& [tire_key, tire] : {std::pair{"front_tire", &VehicleParams::front_tire},
                                       std::pair{"rear_tire", &VehicleParams::rear_tire}}) {
    out += fmt::format("{}:\n", tire_key);
    for (const auto& [key, member] : kTireFields)
      out += fmt::format("  {}: {}\n", key, (p.*tire).*member);
  }
  return out;
}

VehicleParams LoadVehicle(const std::string& file_or_builtin) {
  if (file_or_builtin.rfind("builtin:", 0) == 0) {
    if (file_or_builtin != "builtin:dallara-av21") {
      throw InputError(fmt::format("vehicle '{}': unknown built-in (known: builtin:dallara-av21)",
                                   file_or_builtin));
    }
    return ParseVehicleYaml(*EmbeddedDataFile("vehicles/dallara_av21.yaml"), file_or_builtin);
  }
  return ParseVehicleYaml(ReadTextFile(file_or_builtin), file_or_builtin);
}

}  // namespace slipstream
