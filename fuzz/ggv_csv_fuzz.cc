// A g-g-v table (io/ggv_csv.h). As our envelope CSV: what parses is a valid envelope and
// round-trips through FormatEnvelopeCsv. As TUM's pair (the bytes before a line "--" as ggv.csv,
// the rest as ax_max_machines.csv): what parses is a valid envelope.
#include <string>

#include "fuzz_invariants.h"
#include "io/ggv_csv.h"
#include "round_trip.h"

using namespace slipstream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::AsText(data, size);
  const auto format_parsed = [](std::string_view input, const std::string& name) {
    const GgvEnvelope e = ParseEnvelopeCsv(input, name);
    fuzz::Require(Validate(e).empty(), "a parsed envelope is not valid: " + Validate(e));
    return FormatEnvelopeCsv(e);
  };
  fuzz::ParseOrReject([&] {
    const std::string formatted = format_parsed(text, std::string(fuzz::kInputName));
    fuzz::RequireRoundTrip(formatted, format_parsed, "an envelope");
  });
  const std::size_t split = text.find("\n--\n");
  const std::string_view ggv = text.substr(0, split);
  const std::string_view machines =
      split == std::string_view::npos ? std::string_view() : text.substr(split + 4);
  fuzz::ParseOrReject([&] {
    const GgvEnvelope e = ParseTumGgv(ggv, std::string(fuzz::kInputName), machines,
                                      std::string(fuzz::kInputName), VehicleParams{});
    fuzz::Require(Validate(e).empty(), "a TUM envelope is not valid: " + Validate(e));
  });
  return 0;
}
