#pragma once

#include <string>

#include "msgs/control_command.h"
#include "msgs/odometry.h"
#include "msgs/trajectory.h"

namespace slipstream {

/// The baseline controller: pure pursuit for steering (Coulter 1992) and a PI speed loop with the
/// trajectory's acceleration as feedforward.
struct PurePursuitParams {
  double wheelbase = 2.9718;
  double lookahead_time = 0.7;  ///< s: lookahead = max(min_lookahead, v × this)
  double min_lookahead = 10.0;  ///< m
  double speed_gain = 1.5;      ///< (m/s²) per (m/s)
  double integral_gain = 0.2;   ///< (m/s²) per (m/s · s)
  double max_acceleration = 6.0;
  double min_acceleration = -9.0;
  double max_steering = 0.279;

  template <typename Archive>
  void Serialize(Archive& a) {
    a.Visit("lookahead_time", lookahead_time);
    a.Visit("min_lookahead", min_lookahead);
    a.Visit("speed_gain", speed_gain);
    a.Visit("integral_gain", integral_gain);
    a.Visit("max_acceleration", max_acceleration);
    a.Visit("min_acceleration", min_acceleration);
    // wheelbase and max_steering are the car's (set from the vehicle file).
  }
};

struct PurePursuitState {
  double speed_error_integral = 0.0;  ///< m
  double last_stamp = -1.0;
};

/// Empty when valid, else "FIELD: RULE".
std::string Validate(const PurePursuitParams& params);

msgs::ControlCommand PurePursuit(const msgs::Odometry& odometry, const msgs::Trajectory& trajectory,
                                 const PurePursuitParams& params, PurePursuitState& state);

}  // namespace slipstream
