// TUM's reference track CSV (track/tum_csv.h), parsed and built into a Track.
#include <string>

#include "fuzz_invariants.h"
#include "track/track_builder.h"
#include "track/tum_csv.h"
#include "track_invariants.h"

using namespace slipstream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ParseOrReject([&] {
    const CenterlineSource source =
        ParseTumTrack(fuzz::AsText(data, size), std::string(fuzz::kInputName));
    // ParseTumTrack reads numbers (NaN and inf too); BuildTrack is what refuses them.
    // Coarse knots (about 100 a track, a documented option) keep an input to milliseconds under
    // the sanitizers; every check BuildTrack makes still runs.
    fuzz::RequireGoodTrack(BuildTrack(source, fuzz::CoarseBuild(source.points)));
  });
  return 0;
}
