#pragma once

#include <array>
#include <string>
#include <vector>

#include "io/scenario_yaml.h"
#include "perception/object_detector.h"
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

/// A ground classifier's labels against the truth, over the points inside the crop box of the
/// ego's lane (where the lane counts look): positive = ground (the truth: road or ground surface).
struct GroundConfusion {
  long long true_positive = 0;   ///< road/ground labelled ground
  long long false_positive = 0;  ///< a car or wall labelled ground
  long long false_negative = 0;  ///< road/ground left as an obstacle: what the lanes then count
  long long true_negative = 0;
  long long car_as_ground = 0;  ///< of the false positives: car points (lost from the counts)
  double Precision() const;
  double Recall() const;
};

/// The detector's boxes against the NPCs the sensor saw (at least the clustering's min_points
/// points on them), matched greedily by centre distance within `match_distance`.
struct DetectionScore {
  long long true_positive = 0, false_positive = 0, false_negative = 0;
  double squared_position_error = 0.0;  ///< m², summed over the matches
  double squared_heading_error = 0.0;   ///< rad², summed
  double Precision() const;
  double Recall() const;
  double PositionRmse() const;    ///< m
  double HeadingRmseDeg() const;  ///< deg
};

struct PerceptionEvalOptions {
  std::string lidar = "competition";
  double ego_offset = -4.0;  ///< m, the test driver's line (the ego starts in the outer lane)
  double ego_speed = 45.0;
  /// For both lane methods (their method field is overridden), ground_method included; the ground
  /// comparison runs both ground methods whatever it says.
  PerceptionParams params;
  double lane_half_width = 1.4;  ///< m around a lane's line that an NPC's footprint must reach
  DetectorParams detector;
  double match_distance = 2.5;  ///< m between a detection's centre and an NPC's
};

struct PerceptionEvalResult {
  std::string scenario;
  std::string lidar;
  int scans = 0;
  Confusion paper;
  Confusion frenet;
  GroundConfusion ground_ray, ground_map;
  DetectionScore detections;  ///< after the options' ground method
  double mean_points = 0.0;
};

/// Runs the scenario with the LiDAR and the centerline test driver and, at every scan, both lane
/// classification methods; compares each lane's occupancy decision with the truth: a lane is truly
/// occupied when an NPC that the sensor saw (at least one point on it) has its footprint within
/// `lane_half_width` of the lane's line, inside the crop box and the classifiers' window along the
/// track (from `samples_behind` behind to `samples_ahead` ahead, times the lane sample spacing).
/// Beside them, both ground methods' labels against each point's truth.
PerceptionEvalResult EvaluatePerception(const LoadedScenario& loaded,
                                        const PerceptionEvalOptions& options);

}  // namespace slipstream
