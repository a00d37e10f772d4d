// A scenario file (io/scenario_yaml.h), before the files it names are read; what parses must
// round-trip through FormatScenarioYaml.
#include <string>

#include "fuzz_invariants.h"
#include "io/scenario_yaml.h"
#include "round_trip.h"

using namespace slipstream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto format_parsed = [](std::string_view text, const std::string& name) {
    return FormatScenarioYaml(ParseScenarioYaml(text, name));
  };
  fuzz::ParseOrReject([&] {
    const std::string formatted =
        format_parsed(fuzz::AsText(data, size), std::string(fuzz::kInputName));
    fuzz::RequireRoundTrip(formatted, format_parsed, "a scenario");
  });
  return 0;
}
