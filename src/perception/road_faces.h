#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "geometry/vec3.h"

namespace slipstream {

/// Returns that stand in front of the road although they lie within the map ground's tolerance of
/// it (map_ground.faces). A car's lowest laser 40–60 m ahead hits its bottom 0.1 m, which the
/// height test must call road; but along that laser the road beside the car is metres farther. At
/// grazing incidence a face h high, seen from a sensor H over the road, shortens the return by
/// h / (H − h) of the range the road would give (5 cm under the 0.71 m mount: 7.6 %; plane
/// geometry). Neighbouring columns of one scan share the sensor's pose, so the attitude error that
/// the height tolerance allows for at range cancels in the comparison.
struct RoadFaceParams {
  /// Share of the range: a run of returns on one laser is a face when the returns of the columns
  /// just before and after it are farther by more than this. 0 turns the rule off. 0.03 (a face
  /// about 2 cm high): perception-eval on the training race and seeds 1–10 found as many cars
  /// with 0.02 and fewer with 0.05 and 0.1 (docs/experiments/tracking.md, "Eleventh pass").
  double min_step = 0.03;
  /// m: and by at least this much, whatever the range: the range noise (vlp32's 3 cm σ is 2 % of
  /// its lowest laser's 1.7 m to the road).
  double min_gap = 0.3;
  /// m: the longest chord a face's run may span (first to last return); longer runs are walls
  /// or the road's edge, not a car (detector.max_length's 6.5 m by default).
  double max_width = 6.5;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("min_step", min_step);
    a.Visit("min_gap", min_gap);
    a.Visit("max_width", max_width);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const RoadFaceParams& params);

/// Finds the faces in a structured scan (its points column by column, `column_begin` the first
/// index of each column and the point count last, as PerceptionPipeline's rays). The step at range
/// r is max(min_step r, min_gap). Along each ring, consecutive columns whose ranges differ by at
/// most the step at the nearer make one run; a run whose neighbours in the columns just outside it
/// are both farther by more than the step is a face. A ring's missing return in the column beside a
/// run is no evidence: the run is not a face. Buffers are reused across scans.
class RoadFaceFinder {
 public:
  explicit RoadFaceFinder(const RoadFaceParams& params) : params_(params) {}

  /// `points_sensor` in the sensor frame, `rings` one per point. Returns one flag per point (1:
  /// on a face). Non-finite points are never faces and break their ring's runs.
  const std::vector<std::uint8_t>& Find(std::span<const Vec3> points_sensor,
                                        std::span<const std::uint16_t> rings,
                                        std::span<const std::uint32_t> column_begin);

 private:
  // The run of adjacent columns that a ring is in, as the scan is read column by column.
  struct RingRun {
    std::uint32_t first = 0, last = kNone;  // point indices
    std::uint32_t last_column = 0;
    float before = -1.0f;  // m, the range just before the run (-1: no return in that column)
  };
  static constexpr std::uint32_t kNone = 0xffffffffu;

  double Step(double range) const;  // m: max(min_step range, min_gap)
  void Close(const RingRun& run, std::uint32_t after, std::span<const Vec3> points_sensor);

  RoadFaceParams params_;
  std::vector<float> range_;
  std::vector<std::uint32_t> previous_;  // the run's point in the column before, or kNone
  std::vector<RingRun> rings_;
  std::vector<std::uint8_t> face_;
};

}  // namespace slipstream
