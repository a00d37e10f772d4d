#pragma once

#include <array>
#include <string>
#include <vector>

#include "eval/mot_metrics.h"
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

/// Prediction (PredictObject) of matched NPCs that kept their lane for the next 3 s, against
/// where they were: the mean error over 0.1–3 s, and the error at 1 s and at 3 s.
struct PredictionScore {
  double ade3_sum = 0.0, fde1_sum = 0.0, fde3_sum = 0.0;  ///< m
  long long predictions = 0;
  double Ade3() const;
  double Fde1() const;
  double Fde3() const;
};

/// The tracker against one truth: CLEAR MOT, speed and prediction errors.
struct TrackingScore {
  MotSummary mot;
  double squared_speed_error = 0.0;  ///< (m/s)², over the matches
  PredictionScore prediction;        ///< all of the race
  /// From racing_after on: the standing start's launch (the NPCs gain ~25 m/s in 5 s) is not
  /// the constant speed the prediction assumes.
  PredictionScore racing_prediction;
  /// The speed error over the matches from racing_after on, and their count.
  double racing_squared_speed_error = 0.0;
  long long racing_speed_matches = 0;
  double SpeedRmse() const;
  double RacingSpeedRmse() const;
};

struct PerceptionEvalOptions {
  std::string lidar = "competition";
  double ego_offset = -4.0;  ///< m, the test driver's line (the ego starts in the outer lane)
  double ego_speed = 45.0;
  /// For both lane methods (their method field is overridden), ground_method included; the ground
  /// comparison runs both ground methods whatever it says.
  PerceptionParams params;
  double lane_half_width = 1.4;  ///< m around a lane's line that an NPC's footprint must reach
  double match_distance = 2.5;   ///< m between a detection's centre and an NPC's
  /// m between a track's centre and an NPC's box centre for a CLEAR MOT match (nuScenes' 2 m
  /// centre distance, tracking_nips_2019.json).
  double mot_gate = 2.0;
  double range_bin = 10.0;     ///< m, the bins of range90
  double racing_after = 10.0;  ///< s, racing_prediction counts predictions made after this
};

struct PerceptionEvalResult {
  std::string scenario;
  std::string lidar;
  int scans = 0;
  Confusion paper;
  Confusion frenet;
  GroundConfusion ground_ray, ground_map;
  DetectionScore detections;  ///< after the options' ground method
  /// The lanes' occupancy from tracks (lanes.method tracks), against the same truth as paper's.
  Confusion tracks;
  /// The tracks in the crop region against the NPCs there: present (seen or hidden: a coasting
  /// track counts) and seen (at least min_points points on it; tracks on a hidden NPC ignored).
  TrackingScore tracking_present, tracking_seen;
  /// m: the range up to which, bin by bin (range_bin), at least 90 % of the NPCs within the
  /// sensor's range are matched by a track (all tracks, wherever they are).
  double range90 = 0.0;
  /// The same over the NPCs the sensor saw (at least min_points points on them): a car hidden
  /// behind another from the start has never been seen and cannot be tracked; one hidden later
  /// is tracked only by coasting, which the present range90 counts.
  double range90_seen = 0.0;
  /// Per range bin (from 0, range_bin wide): NPC-scans within the sensor's range, and those of
  /// them matched by a track; the same for the NPCs seen.
  std::vector<long long> range_npcs, range_tracked, range_seen, range_seen_tracked;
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
