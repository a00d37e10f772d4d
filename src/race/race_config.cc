#include "race/race_config.h"

#include <algorithm>

#include "common/quoted.h"
#include "io/config_yaml.h"
#include "race/vehicle_limits.h"
#include "sim/lidar_config.h"

namespace slipstream {

std::string Validate(const RaceConfig& c) {
  const auto names = LidarPresetNames();
  if (std::find(names.begin(), names.end(), c.lidar) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    return "lidar: must be one of " + list + ", got " + QuotedInput(c.lidar);
  }
  if (!(c.latency.perception >= 0.0 && c.latency.perception <= 10.0)) {
    return "latency.perception: must be in [0, 10] s";
  }
  if (std::string e = Validate(RacePerception(c)); !e.empty()) return "perception." + e;
  if (std::string e = Validate(c.planning.lines); !e.empty()) return "planning.lines." + e;
  if (std::string e = Validate(c.planning.planner); !e.empty()) return "planning." + e;
  if (!(c.control.rate > 0.0 && c.control.rate <= 1000.0)) {
    return "control.rate: must be in (0, 1000] Hz";
  }
  // The car's part of the MPC and pure pursuit comes from the vehicle file, checked there.
  if (c.control.mpc.steering_feedforward == SteeringFeedforward::kEnvelope &&
      c.planning.lines.speed_model != SpeedModel::kEnvelope) {
    return "control.mpc.steering_feedforward: envelope needs planning.lines.speed_model envelope "
           "(the car's envelope holds the steering table)";
  }
  // The envelope itself comes with the vehicle (ApplyVehicle); stack validation checks it then.
  MpcParams mpc = c.control.mpc;
  mpc.steering_feedforward = SteeringFeedforward::kModel;
  if (std::string e = Validate(mpc); !e.empty()) return "control.mpc." + e;
  if (std::string e = Validate(c.control.pure_pursuit); !e.empty()) {
    return "control.pure_pursuit." + e;
  }
  if (std::string e = Validate(c.degraded); !e.empty()) return "degraded." + e;
  if (std::string e = Validate(c.faults); !e.empty()) return "faults." + e;
  return {};
}

PerceptionParams RacePerception(const RaceConfig& c) {
  PerceptionParams p = c.perception;
  const bool predictive = c.planning.strategy == Strategy::kPredictive;
  if (predictive) {
    // It plans on the tracked cars: perception tracks whatever lanes.method says, and the lane
    // counts it logs are the tracks' (the selector and the nudge are the paper planner's).
    p.lanes.method = LaneMethod::kTracks;
  }
  if (p.ground_method == GroundMethod::kAuto) {
    p.ground_method = predictive ? GroundMethod::kMap : GroundMethod::kRay;
  }
  return p;
}

StackParams StackParamsOf(const RaceConfig& c, const VehicleParams& vehicle) {
  StackParams p;
  p.perception = RacePerception(c);
  p.planner = c.planning.planner;
  p.planner.selector.use_optimized = c.planning.strategy == Strategy::kPaper;
  p.planner.predictive.enabled = c.planning.strategy == Strategy::kPredictive;
  p.planner.predictive.rollout.ego_length = vehicle.length;
  p.planner.predictive.rollout.ego_width = vehicle.width;
  p.controller = c.control.controller;
  p.control_rate = c.control.rate;
  p.mpc = c.control.mpc;
  ApplyVehicle(vehicle, c.planning.lines.speed_model, p.mpc);
  p.pure_pursuit = c.control.pure_pursuit;
  p.pure_pursuit.wheelbase = vehicle.Wheelbase();
  p.pure_pursuit.max_steering = vehicle.max_steering_angle;
  p.perception_latency = c.latency.measured ? -1.0 : c.latency.perception;
  p.degraded = c.degraded;
  if (c.faults.qp_iteration_cap > 0) {
    p.mpc.qp.max_iterations = std::min(p.mpc.qp.max_iterations, c.faults.qp_iteration_cap);
  }
  return p;
}

std::string DifferencesFromDefaults(const RaceConfig& config) {
  const std::vector<ConfigKey> defaults = ListConfigKeys(RaceConfig{});
  const std::vector<ConfigKey> keys = ListConfigKeys(config);
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i].path == "name" || keys[i].value == defaults[i].value) continue;
    out += (out.empty() ? "" : ", ") + keys[i].path + "=" + keys[i].value;
  }
  return out;
}

}  // namespace slipstream
