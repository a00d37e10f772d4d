#include "track/builtin_tracks.h"

#include "common/check.h"
#include "data/embedded_data.h"

namespace slipstream {

Track LoadBuiltinImsTrack(const TrackBuildOptions& build) {
  const auto xml = EmbeddedDataFile(kImsMapDataPath);
  SLIPSTREAM_DEMAND(xml.has_value(), "embedded data lacks {}", kImsMapDataPath);
  return BuildTrack(ParseLanelet2Loop(*xml, "built-in IndianapolisMotorSpeedway.osm",
                                      AiChallenge2021MapOptions()),
                    build);
}

const Track& BuiltinImsTrack() {
  // ~0.1 s of a race's start (the boundary search and the smoothing of the map's loop), paid once.
  static const Track track = LoadBuiltinImsTrack();
  return track;
}

}  // namespace slipstream
