#pragma once

#include <string>

#include "msgs/odometry.h"

namespace slipstream {

/// How the stack degrades when an input fails, rather than crash or send a NaN (docs/faults.md):
/// without odometry it dead-reckons and brakes gently in its lane; an odometry far from where the
/// car can be is an outlier and is dead-reckoned over; a scan that arrives too late or out of
/// order is dropped; without a fresh plan the car coasts; a non-finite controller output is
/// replaced by the last command, a second one in a row by braking on the last steering.
struct DegradedModeParams {
  /// s without odometry before the controller runs on a dead-reckoned pose (two 50 Hz ticks and a
  /// half: one late message is not a loss).
  double odometry_timeout = 0.05;
  /// m: an odometry this far from the pose dead-reckoned from the last believed one is an outlier
  /// (the competition's GNSS noise is centimetres; a lap's contacts move the car by less in 20 ms).
  double odometry_gate = 3.0;
  /// m/s: the gate widens by this per second since the last believed odometry, so that the true
  /// pose is believed again after a dead-reckoned stretch has drifted.
  double odometry_gate_growth = 3.0;
  /// s of consecutive outliers after which the odometry is believed anyway (the car really is
  /// there: a relocalization) and the controller starts cold.
  double max_outlier_time = 1.0;
  /// s of dead reckoning the car coasts through (acceleration ≤ 0: over an outlier burst the
  /// dead-reckoned pose is as good as the odometry); after it, it brakes.
  double dead_reckoning_brake_after = 0.5;
  /// m/s²: the most acceleration the controller may ask for after dead_reckoning_brake_after
  /// (braking in its lane: the pose's error grows with the square of the time).
  double dead_reckoning_accel = -2.0;
  /// s: a scan that reaches the stack later than this after its stamp is dropped (at 80 m/s its
  /// points would be placed 24 m off by 0.3 s of a pose history it no longer has).
  double max_scan_age = 0.3;
  /// s since the planner last planned after which the controller may not accelerate (coasting
  /// until perception is back; 3.5 scans at 10 Hz).
  double perception_timeout = 0.35;
  /// Weight of each believed odometry's position against the pose dead-reckoned from the last
  /// estimate (a constant-gain filter: the noise's variance × gain / (2 − gain) at steady state,
  /// for a lag of about 1 / gain ticks). 1: the odometry as it is (the competition's was ground
  /// truth).
  double odometry_filter_gain = 1.0;
  /// m/s² commanded, with the last steering, in place of a second non-finite controller output in
  /// a row (the first is replaced by the last command).
  double nonfinite_brake = -4.0;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("odometry_timeout", odometry_timeout);
    a.Visit("odometry_gate", odometry_gate);
    a.Visit("odometry_gate_growth", odometry_gate_growth);
    a.Visit("max_outlier_time", max_outlier_time);
    a.Visit("dead_reckoning_brake_after", dead_reckoning_brake_after);
    a.Visit("dead_reckoning_accel", dead_reckoning_accel);
    a.Visit("max_scan_age", max_scan_age);
    a.Visit("perception_timeout", perception_timeout);
    a.Visit("odometry_filter_gain", odometry_filter_gain);
    a.Visit("nonfinite_brake", nonfinite_brake);
  }
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const DegradedModeParams& params);

/// What the stack did about failed inputs over a race (race --json's faults.handled).
struct DegradedModeCounts {
  int late_scans_dropped = 0;   ///< older than max_scan_age, or than a scan already processed
  int odometry_rejected = 0;    ///< outliers and non-finite messages
  int dead_reckoned_steps = 0;  ///< control steps on a dead-reckoned pose
  int coasting_steps = 0;       ///< control steps with no plan for perception_timeout
  int nonfinite_commands = 0;   ///< controller outputs replaced (the last command, or braking)
};

/// Where `odometry` puts the car at `stamp` (≥ its own): its base-frame velocity and yaw rate held,
/// its speed changing at `acceleration` (what was commanded; not below 0), integrated in steps of
/// 10 ms (at most 10⁴ of them). Pose and twist of the result are at `stamp`; a `stamp` not after
/// the odometry's, or not finite, returns it unchanged.
msgs::Odometry DeadReckon(const msgs::Odometry& odometry, double acceleration, double stamp);

/// True when every field of `odometry` is finite.
bool IsFinite(const msgs::Odometry& odometry);

}  // namespace slipstream
