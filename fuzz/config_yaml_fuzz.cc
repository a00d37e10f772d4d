// A race config file (race/config_loader.h), applied as a layer on the defaults and validated;
// what is accepted must round-trip through FormatRaceConfig (`race --print-config`).
#include <string>

#include "fuzz_invariants.h"
#include "race/config_loader.h"
#include "round_trip.h"

using namespace slipstream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto format_parsed = [](std::string_view text, const std::string& name) {
    RaceConfigBuilder builder;
    builder.ApplyText(text, name);
    return FormatRaceConfig(builder.Finish());
  };
  fuzz::ParseOrReject([&] {
    const std::string formatted =
        format_parsed(fuzz::AsText(data, size), std::string(fuzz::kInputName));
    fuzz::RequireRoundTrip(formatted, format_parsed, "a race config");
  });
  return 0;
}
