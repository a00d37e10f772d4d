// A Lanelet2 OSM map (track/lanelet2_map.h), read both with local_x/local_y and projected from
// lat/lon in the competition's frame, and built into a Track.
#include <cmath>
#include <string>

#include "fuzz_invariants.h"
#include "track/lanelet2_map.h"
#include "track/track_builder.h"
#include "track_invariants.h"

using namespace slipstream;

namespace {

void ParseAndBuild(std::string_view xml, const Lanelet2Options& options) {
  fuzz::ParseOrReject([&] {
    const BoundsSource source = ParseLanelet2Loop(xml, std::string(fuzz::kInputName), options);
    fuzz::Require(!source.left.empty() && !source.right.empty(),
                  "a parsed loop has an empty bound");
    fuzz::RequireGoodTrack(BuildTrack(source, fuzz::CoarseBuild(source.center)));
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml = fuzz::AsText(data, size);
  ParseAndBuild(xml, Lanelet2Options{});
  ParseAndBuild(xml, AiChallenge2021MapOptions());
  return 0;
}
