#include "race/race_env.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/input_error.h"
#include "race/config_loader.h"
#include "sim/lidar_config.h"
#include "sim/scenario_generator.h"
#include "track/builtin_tracks.h"
#include "track/lane.h"

namespace slipstream {
namespace {

constexpr const char* kGenerated = "generated";

RaceConfig LoadConfig(const std::string& file_or_builtin) {
  RaceConfigBuilder builder;
  if (!file_or_builtin.empty()) builder.ApplyFile(file_or_builtin);
  return builder.Finish();
}

}  // namespace

RaceEnv::RaceEnv(const RaceEnvOptions& options)
    : options_(options), config_(LoadConfig(options.config)) {
  if (options_.seed_stride == 0) throw InputError("seed_stride: must be >= 1");
  generated_ = options_.scenario_yaml.empty() && options_.scenario == kGenerated;
  if (generated_) {
    track_ = BuiltinImsTrack();
    scenario_ = Generated(0);
  } else {
    LoadedScenario loaded = options_.scenario_yaml.empty()
                                ? LoadScenario(options_.scenario)
                                : LoadScenarioText(options_.scenario_yaml, options_.scenario);
    track_ = std::move(loaded.track);
    scenario_ = std::move(loaded.scenario);
  }
  seed_ = scenario_.seed;
  if (options_.perception && options_.lidar.empty()) {
    throw InputError("perception: needs a LiDAR (lidar = 'config' or a preset)");
  }
  if (!options_.lidar.empty()) {
    const std::string preset = options_.lidar == "config" ? config_.lidar : options_.lidar;
    lidar_ = std::make_unique<LidarSimulator>(track_, LidarPreset(preset));
  }
  layout_ = MakeLaneLayout(track_, WinningEntryLaneOffsets());
}

RaceEnv::~RaceEnv() = default;

Scenario RaceEnv::Generated(std::uint64_t seed) const {
  return ResolveScenarioOn(track_, GenerateScenario(track_, seed), {false, "."},
                           fmt::format("generated:{}", seed));
}

void RaceEnv::Reset(std::optional<std::uint64_t> seed) {
  if (seed) {
    seed_ = *seed;
  } else if (seeded_) {
    seed_ += options_.seed_stride;
  }
  seeded_ = true;
  if (generated_) scenario_ = Generated(seed_);
  Scenario scenario = scenario_;
  scenario.seed = seed_;
  if (options_.no_npcs) scenario.npcs.clear();
  RaceSimulationHooks hooks;
  hooks.lidar = lidar_.get();
  sim_ = std::make_unique<RaceSimulation>(track_, scenario, hooks);
  if (options_.perception) pipeline_.emplace(track_, layout_, RacePerception(config_));
  latest_scan_ = std::make_shared<msgs::PointCloud>();
  perception_result_ = {};
  lidar_new_ = false;
  last_progress_ = 0.0;
  last_penalty_ = 0.0;
  TakeScans();
}

void RaceEnv::TakeScans() {
  lidar_new_ = !sim_->scans().empty();
  for (const LidarScan& scan : sim_->scans()) {
    if (pipeline_) {
      // The crop box of the lane the ego is in (the odometry of the scan's tick, as the stack).
      const msgs::Odometry& odom = sim_->odometry();
      const double d = track_.ToFrenet({odom.x, odom.y}, sim_->world().EgoTrackS()).d;
      perception_result_ = pipeline_->Process(scan.cloud, {odom.x, odom.y, odom.yaw},
                                              NearestLane(layout_, d), odom.linear_x);
    }
  }
  if (lidar_new_) latest_scan_ = std::make_shared<msgs::PointCloud>(sim_->scans().back().cloud);
}

RaceEnvAction RaceEnv::ActionLow() const {
  const VehicleParams& v = scenario_.vehicle;
  return {-v.max_brake_force / v.mass, -v.max_steering_angle};
}

RaceEnvAction RaceEnv::ActionHigh() const {
  const VehicleParams& v = scenario_.vehicle;
  return {v.max_drive_force / v.mass, v.max_steering_angle};
}

RaceEnvAction RaceEnv::Clamp(const RaceEnvAction& action) const {
  const RaceEnvAction low = ActionLow(), high = ActionHigh();
  return {std::clamp(action.acceleration, low.acceleration, high.acceleration),
          std::clamp(action.steering_angle, low.steering_angle, high.steering_angle)};
}

std::string RaceEnv::CheckAction(const RaceEnvAction& action) const {
  const RaceEnvAction low = ActionLow(), high = ActionHigh();
  const auto check = [](const char* field, double value, double lo, double hi, const char* unit) {
    if (std::isfinite(value) && value >= lo && value <= hi) return std::string();
    return fmt::format("action.{} = {}: must be {}within [{:.4g}, {:.4g}] {}", field, value,
                       std::isfinite(value) ? "" : "finite and ", lo, hi, unit);
  };
  std::string error =
      check("acceleration", action.acceleration, low.acceleration, high.acceleration, "m/s^2");
  if (error.empty()) {
    error = check("steering_angle", action.steering_angle, low.steering_angle, high.steering_angle,
                  "rad");
  }
  return error;
}

RaceEnvStep RaceEnv::Step(const RaceEnvAction& action) {
  if (!sim_) throw std::logic_error("RaceEnv: step before reset");
  if (sim_->Done()) throw std::logic_error("RaceEnv: step after the race ended (reset it)");
  if (std::string error = CheckAction(action); !error.empty()) throw InputError(error);
  msgs::ControlCommand command;
  command.acceleration = action.acceleration;
  command.steering_angle = action.steering_angle;
  sim_->Advance(command);
  TakeScans();
  const RaceScore score = sim_->Score();
  const double progress = sim_->judge().EgoProgress();
  const double penalty = score.contact_penalty + score.track_limit_penalty;
  RaceEnvStep out;
  out.reward = options_.reward.progress_weight * (progress - last_progress_) -
               options_.reward.penalty_weight * (penalty - last_penalty_);
  last_progress_ = progress;
  last_penalty_ = penalty;
  out.terminated = sim_->Done() && score.has_finished;
  out.truncated = sim_->Done() && !score.has_finished;
  return out;
}

}  // namespace slipstream
