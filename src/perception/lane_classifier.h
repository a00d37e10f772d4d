#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "geometry/pose2.h"
#include "geometry/vec2.h"
#include "geometry/vec3.h"
#include "perception/crop_box.h"
#include "track/lane.h"
#include "track/track.h"

namespace slipstream {

/// The three lanes as perception sees them: their offsets from the track's centerline (signed,
/// > 0 left) and dense samples of their centerlines in the map frame, indexed by LaneId.
struct LaneLayout {
  std::array<double, 3> offsets{};
  std::array<std::vector<Vec2>, 3> samples;
  double spacing = 1.0;  ///< m between samples
};
/// `offsets` toward the inside as ThreeLaneOffsets; `spacing` of the samples along each lane.
LaneLayout MakeLaneLayout(const Track& track, const ThreeLaneOffsets& offsets,
                          double spacing = 1.0);

/// The lane whose line is nearest a lateral offset d from the centerline.
LaneId NearestLane(const LaneLayout& layout, double d);

enum class LaneMethod {
  /// The winning code: per lane, the samples from `samples_behind` behind to `samples_ahead`
  /// ahead of the one nearest the ego; a point counts for every lane with a sample within `radius`
  /// (so one point may count for several lanes).
  kPaper,
  /// Each point's Frenet offset d on the track decides exactly one lane (bin edges halfway between
  /// lane offsets, the outermost bins `radius` beyond their lanes), within the same distances
  /// behind and ahead along s.
  kFrenet,
  /// Occupancy from the tracked cars (perception/object_tracker.h): a lane is occupied while a
  /// track's footprint is in it, now or predicted within track_occupancy.lookahead_time. The
  /// points are still classified, as kFrenet, for the logs and the nudge.
  kTracks,
};
inline constexpr EnumNames<LaneMethod, 3> kLaneMethodNames{{{LaneMethod::kPaper, "paper"},
                                                            {LaneMethod::kFrenet, "frenet"},
                                                            {LaneMethod::kTracks, "tracks"}}};

struct LaneClassifierParams {
  LaneMethod method = LaneMethod::kPaper;
  double radius = 1.4;  ///< m (paper)
  int samples_behind = 5;
  int samples_ahead = 60;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("method", method, kLaneMethodNames);
    a.Visit("radius", radius);
    a.Visit("samples_behind", samples_behind);
    a.Visit("samples_ahead", samples_ahead);
  }
};

std::string Validate(const LaneClassifierParams& params);

/// Counts per lane of the points (in the base frame) and a per-point bitmask of the lanes each
/// counted for (bit = 1 << LaneId). Buffers are reused: no allocation per scan after warm-up.
class LaneClassifier {
 public:
  LaneClassifier(const Track& track, LaneLayout layout, const LaneClassifierParams& params = {});

  std::array<int, 3> Classify(std::span<const Vec3> points_base, const Pose2& ego,
                              std::vector<std::uint8_t>& lane_mask);

  /// The lane whose offset is nearest the ego's: the "effective lane" while on the optimized line.
  LaneId NearestLane(const Pose2& ego);

  const LaneLayout& layout() const { return layout_; }
  const LaneClassifierParams& params() const { return params_; }

 private:
  std::array<int, 3> ClassifyPaper(std::span<const Vec3> points, const Pose2& ego,
                                   std::vector<std::uint8_t>& mask);
  std::array<int, 3> ClassifyFrenet(std::span<const Vec3> points, const Pose2& ego,
                                    std::vector<std::uint8_t>& mask);
  std::size_t NearestSample(int lane, const Vec2& p);
  FrenetPoint EgoFrenet(const Pose2& ego);

  const Track* track_;
  LaneLayout layout_;
  LaneClassifierParams params_;
  std::array<std::size_t, 3> sample_hint_{};
  bool samples_warm_ = false;  // sample_hint_ holds last scan's nearest samples
  double s_hint_ = -1.0;       // the ego's last track s (< 0: none yet)
  // Paper method: a dense grid of radius-sized cells over the window in the ego frame.
  struct Sample {
    float x, y;
    std::uint8_t lane;
  };
  std::vector<Sample> window_;
  std::vector<std::uint32_t> cell_start_;
  std::vector<Sample> sorted_;
};

}  // namespace slipstream
