#include "race/vehicle_limits.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "io/vehicle_yaml.h"

namespace slipstream {
namespace {

TEST(VehicleLimitsTest, TheDefaultCarGivesTheDocumentedSpeedProfileDefaults) {
  // SpeedProfileParams' defaults claim to be the AV-21's: derive them from the vehicle to check.
  const SpeedProfileParams derived = SpeedProfileParamsOf(VehicleParams{});
  const SpeedProfileParams defaults;
  EXPECT_DOUBLE_EQ(derived.mass, defaults.mass);
  EXPECT_DOUBLE_EQ(derived.friction, defaults.friction);
  EXPECT_DOUBLE_EQ(derived.downforce_coefficient, defaults.downforce_coefficient);
  EXPECT_DOUBLE_EQ(derived.drag_coefficient, defaults.drag_coefficient);
  EXPECT_DOUBLE_EQ(derived.rolling_resistance, defaults.rolling_resistance);
  EXPECT_DOUBLE_EQ(derived.max_power, defaults.max_power);
  EXPECT_DOUBLE_EQ(derived.max_drive_force, defaults.max_drive_force);
  EXPECT_DOUBLE_EQ(derived.max_brake_force, defaults.max_brake_force);
  EXPECT_DOUBLE_EQ(derived.drive_weight_share, defaults.drive_weight_share);
  EXPECT_DOUBLE_EQ(derived.drive_downforce_share, defaults.drive_downforce_share);
  EXPECT_DOUBLE_EQ(derived.max_speed, defaults.max_speed);
}

TEST(VehicleLimitsTest, TheBuiltInVehicleFileIsTheDefaultCar) {
  const SpeedProfileParams from_file = SpeedProfileParamsOf(LoadVehicle("builtin:dallara-av21"));
  EXPECT_DOUBLE_EQ(from_file.mass, SpeedProfileParams{}.mass);
  EXPECT_DOUBLE_EQ(from_file.friction, SpeedProfileParams{}.friction);
  try {
    LoadVehicle("builtin:kart");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "vehicle 'builtin:kart': unknown built-in (known: builtin:dallara-av21)");
  }
}

}  // namespace
}  // namespace slipstream
