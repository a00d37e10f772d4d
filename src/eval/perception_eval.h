#pragma once

#include <array>
#include <string>
#include <vector>

#include "io/scenario_yaml.h"
#include "perception/pipeline.h"

namespace slipstream {

/// Counts of the occupancy decision against the truth over (scan, lane) pairs.
struct Confusion {
  long long true_positive = 0, false_positive = 0, false_negative = 0, true_negative = 0;
  /// What the points behind the false positives really were (PointTruth::Kind: road, ground, wall,
  /// car): where the pipeline lets the wrong points through.
  std::array<long long, 4> false_positive_points{};
  double Precision() const;
  double Recall() const;
  double Accuracy() const;
};

struct PerceptionEvalOptions {
  std::string lidar = "competition";
  double ego_offset = -4.0;  ///< m, the test driver's line (the ego starts in the outer lane)
  double ego_speed = 45.0;
  PerceptionParams params;       ///< for both methods (the method field is overridden)
  double lane_half_width = 1.4;  ///< m around a lane's line that an NPC's footprint must reach
};

struct PerceptionEvalResult {
  std::string scenario;
  std::string lidar;
  int scans = 0;
  Confusion paper;
  Confusion frenet;
  double mean_points = 0.0;
};

/// Runs the scenario with the LiDAR and the centerline test driver and, at every scan, both lane
/// classification methods; compares each lane's occupancy decision with the truth: a lane is truly
/// occupied when an NPC that the sensor saw (at least one point on it) has its footprint within
/// `lane_half_width` of the lane's line, inside the crop box and the classifiers' window along the
/// track (from `samples_behind` behind to `samples_ahead` ahead, times the lane sample spacing).
PerceptionEvalResult EvaluatePerception(const LoadedScenario& loaded,
                                        const PerceptionEvalOptions& options);

}  // namespace slipstream
