// A vehicle file (io/vehicle_yaml.h); what parses must round-trip through FormatVehicleYaml.
#include <string>

#include "fuzz_invariants.h"
#include "io/vehicle_yaml.h"
#include "round_trip.h"

using namespace slipstream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto format_parsed = [](std::string_view text, const std::string& name) {
    return FormatVehicleYaml(ParseVehicleYaml(text, name));
  };
  fuzz::ParseOrReject([&] {
    const std::string formatted =
        format_parsed(fuzz::AsText(data, size), std::string(fuzz::kInputName));
    fuzz::RequireRoundTrip(formatted, format_parsed, "a vehicle");
  });
  return 0;
}
