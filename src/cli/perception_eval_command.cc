#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "eval/perception_eval.h"
#include "race/config_loader.h"
#include "sim/lidar_config.h"

namespace slipstream::cli {
namespace {

struct EvalState {
  std::string scenario = "aichallenge2021-train";
  PerceptionEvalOptions options;
  std::string ground;  // empty: the config's perception.ground_method
  std::string config;  // --config FILE or builtin:NAME
  std::vector<std::string> sets;
  bool json = false;
};

nlohmann::ordered_json ConfusionJson(const Confusion& c) {
  return {{"truePositive", c.true_positive},
          {"falsePositive", c.false_positive},
          {"falseNegative", c.false_negative},
          {"trueNegative", c.true_negative},
          {"precision", c.Precision()},
          {"recall", c.Recall()},
          {"accuracy", c.Accuracy()},
          {"falsePositivePoints",
           {{"road", c.false_positive_points[0]},
            {"ground", c.false_positive_points[1]},
            {"wall", c.false_positive_points[2]},
            {"car", c.false_positive_points[3]}}}};
}

nlohmann::ordered_json GroundJson(const GroundConfusion& c) {
  return {{"truePositive", c.true_positive},
          {"falsePositive", c.false_positive},
          {"falseNegative", c.false_negative},
          {"trueNegative", c.true_negative},
          {"carAsGround", c.car_as_ground},
          {"precision", c.Precision()},
          {"recall", c.Recall()}};
}

nlohmann::ordered_json TrackingJson(const TrackingScore& t) {
  return {{"mota", t.mot.Mota()},
          {"motp", t.mot.Motp()},
          {"idSwitches", t.mot.switches},
          {"fragmentations", t.mot.fragmentations},
          {"positionRmse", t.mot.PositionRmse()},
          {"speedRmse", t.SpeedRmse()},
          {"ade3s", t.prediction.Ade3()},
          {"fde1s", t.prediction.Fde1()},
          {"fde3s", t.prediction.Fde3()},
          {"truths", t.mot.truths},
          {"misses", t.mot.misses},
          {"falsePositives", t.mot.false_positives},
          {"predictions", t.prediction.predictions},
          {"racing",
           {{"ade3s", t.racing_prediction.Ade3()},
            {"fde1s", t.racing_prediction.Fde1()},
            {"fde3s", t.racing_prediction.Fde3()},
            {"predictions", t.racing_prediction.predictions},
            {"speedRmse", t.RacingSpeedRmse()}}}};
}

int Run(EvalState& state) {
  // The perception a race with this config runs (the rest of the config is unused here): its
  // keys, the ground method auto resolved by the strategy (ray for the default paper strategy).
  RaceConfigBuilder builder;
  if (!state.config.empty()) builder.ApplyFile(state.config);
  for (const std::string& set : state.sets) builder.ApplyAssignment(set, "--set");
  RaceConfig config = builder.Finish();
  if (!state.ground.empty())
    config.perception.ground_method = *ValueOf(kGroundMethodNames, state.ground);
  state.options.params = RacePerception(config);
  // The ego's sensor height for the ground filter.
  state.options.params.ground.sensor_height_m = state.options.params.sensor.z;
  const LoadedScenario loaded = LoadScenario(state.scenario);
  const PerceptionEvalResult r = EvaluatePerception(loaded, state.options);
  if (state.json) {
    nlohmann::ordered_json j;
    j["scenario"] = r.scenario;
    j["lidar"] = r.lidar;
    j["scans"] = r.scans;
    j["meanPoints"] = r.mean_points;
    j["groundMethod"] = NameOf(kGroundMethodNames, state.options.params.ground_method);
    j["methods"] = {{"paper", ConfusionJson(r.paper)},
                    {"frenet", ConfusionJson(r.frenet)},
                    {"tracks", ConfusionJson(r.tracks)}};
    j["ground"] = {{"ray", GroundJson(r.ground_ray)}, {"map", GroundJson(r.ground_map)}};
    const DetectionScore& d = r.detections;
    j["detections"] = {{"truePositive", d.true_positive},
                       {"falsePositive", d.false_positive},
                       {"falseNegative", d.false_negative},
                       {"precision", d.Precision()},
                       {"recall", d.Recall()},
                       {"positionRmse", d.PositionRmse()},
                       {"headingRmseDeg", d.HeadingRmseDeg()}};
    nlohmann::ordered_json tracking = TrackingJson(r.tracking_present);
    tracking["range90"] = r.range90;
    nlohmann::ordered_json bins = nlohmann::ordered_json::array();
    for (std::size_t b = 0; b < r.range_npcs.size(); ++b) {
      bins.push_back({{"to", static_cast<double>(b + 1) * state.options.range_bin},
                      {"npcs", r.range_npcs[b]},
                      {"tracked", r.range_tracked[b]},
                      {"seen", r.range_seen[b]},
                      {"seenTracked", r.range_seen_tracked[b]}});
    }
    tracking["rangeBins"] = bins;
    tracking["seen"] = TrackingJson(r.tracking_seen);
    tracking["seen"]["range90"] = r.range90_seen;
    j["tracking"] = tracking;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print(
      "{} with {}: {} scans, {:.0f} points per scan; lane occupancy ({} ground) vs truth over "
      "scans x 3 lanes\n",
      r.scenario, r.lidar, r.scans, r.mean_points,
      NameOf(kGroundMethodNames, state.options.params.ground_method));
  fmt::print("{:8} {:>6} {:>6} {:>6} {:>6} {:>10} {:>8} {:>9}\n", "method", "TP", "FP", "FN", "TN",
             "precision", "recall", "accuracy");
  for (const auto& [name, c] : {std::pair{"paper", r.paper}, std::pair{"frenet", r.frenet},
                                std::pair{"tracks", r.tracks}}) {
    fmt::print("{:8} {:>6} {:>6} {:>6} {:>6} {:>10.3f} {:>8.3f} {:>9.3f}\n", name, c.true_positive,
               c.false_positive, c.false_negative, c.true_negative, c.Precision(), c.Recall(),
               c.Accuracy());
  }
  fmt::print("ground labels vs truth, points in the crop box (positive: road or ground surface)\n");
  fmt::print("{:8} {:>8} {:>8} {:>8} {:>8} {:>10} {:>8} {:>13}\n", "ground", "TP", "FP", "FN", "TN",
             "precision", "recall", "car as ground");
  for (const auto& [name, c] : {std::pair{"ray", r.ground_ray}, std::pair{"map", r.ground_map}}) {
    fmt::print("{:8} {:>8} {:>8} {:>8} {:>8} {:>10.4f} {:>8.4f} {:>13}\n", name, c.true_positive,
               c.false_positive, c.false_negative, c.true_negative, c.Precision(), c.Recall(),
               c.car_as_ground);
  }
  const DetectionScore& d = r.detections;
  fmt::print(
      "detections ({} ground) vs the NPCs seen: TP {} FP {} FN {}, precision {:.3f}, recall "
      "{:.3f}, centre RMSE {:.3f} m, heading RMSE {:.2f} deg\n",
      NameOf(kGroundMethodNames, state.options.params.ground_method), d.true_positive,
      d.false_positive, d.false_negative, d.Precision(), d.Recall(), d.PositionRmse(),
      d.HeadingRmseDeg());
  fmt::print(
      "tracking vs the NPCs in the crop region: {:8} {:>6} {:>6} {:>9} {:>9} {:>9} {:>9} {:>6} "
      "{:>6}\n",
      "truth", "MOTA", "MOTP", "ID sw.", "frag.", "pos RMSE", "spd RMSE", "FDE1", "FDE3");
  for (const auto& [name, t] :
       {std::pair{"present", r.tracking_present}, std::pair{"seen", r.tracking_seen}}) {
    fmt::print("{:41} {:8} {:>6.3f} {:>6.3f} {:>9} {:>9} {:>9.3f} {:>9.3f} {:>6.2f} {:>6.2f}\n", "",
               name, t.mot.Mota(), t.mot.Motp(), t.mot.switches, t.mot.fragmentations,
               t.mot.PositionRmse(), t.SpeedRmse(), t.prediction.Fde1(), t.prediction.Fde3());
  }
  const PredictionScore& all = r.tracking_present.prediction;
  const PredictionScore& racing = r.tracking_present.racing_prediction;
  fmt::print(
      "prediction of lane-keeping NPCs: ADE 3 s {:.2f} m, FDE 1 s {:.2f} m, FDE 3 s {:.2f} m ({} "
      "predictions); after the start: {:.2f} / {:.2f} / {:.2f} m ({}); 90 % of the NPCs tracked "
      "up to {:.0f} m ({:.0f} m of those seen)\n",
      all.Ade3(), all.Fde1(), all.Fde3(), all.predictions, racing.Ade3(), racing.Fde1(),
      racing.Fde3(), racing.predictions, r.range90, r.range90_seen);
  return 0;
}

}  // namespace

Command AddPerceptionEvalCommand(CLI::App& app) {
  auto state = std::make_shared<EvalState>();
  CLI::App* cmd = app.add_subcommand(
      "perception-eval",
      "Measure the perception against the simulator's ground truth over a whole race: the "
      "confusion table of each lane's occupied/empty decision, for the paper's and the Frenet lane "
      "classification and from tracks; both ground methods' labels; the detector's car boxes "
      "against the NPCs seen; the tracker (CLEAR MOT, speed, prediction, range) against the NPCs "
      "present and seen");
  cmd->add_option("--scenario", state->scenario,
                  "built-in scenario name or scenario YAML (default aichallenge2021-train)");
  cmd->add_option("--lidar", state->options.lidar,
                  "sensor preset: competition, vlp32, os128 (default competition)")
      ->check(CLI::IsMember(LidarPresetNames()));
  cmd->add_option(
      "--ego-offset", state->options.ego_offset,
      "line the test driver keeps, m from the centerline (> 0 left; default -4, the outer lane)");
  cmd->add_option("--ground", state->ground,
                  "ground removal before the lane counts and the detections: ray (the paper's "
                  "ray-ground filter) or map (the map's road surface; = --set "
                  "perception.ground_method=...); default: the config's, whose auto is ray "
                  "unless its planning.strategy is predictive")
      ->check(CLI::IsMember({"ray", "map"}));
  cmd->add_option("--config", state->config,
                  "a race config (FILE or builtin:NAME, docs/config.md) whose perception keys the "
                  "pipeline runs with; its lanes.method is overridden (every method is scored)");
  cmd->add_option("--set", state->sets,
                  "PATH=VALUE: one config key after --config, e.g. --set "
                  "perception.tracker.singer_time_constant=4 (repeatable)");
  cmd->add_flag(
      "--json", state->json,
      "print JSON: scenario, lidar, scans, meanPoints, groundMethod, "
      "methods.{paper,frenet,tracks}.{truePositive, falsePositive, "
      "falseNegative, trueNegative, precision, recall, accuracy}, "
      "ground.{ray,map}.{truePositive, falsePositive, falseNegative, trueNegative, "
      "carAsGround, precision, recall}, detections.{truePositive, falsePositive, "
      "falseNegative, precision, recall, positionRmse, headingRmseDeg}, "
      "methods.tracks (as paper), tracking.{mota, motp, idSwitches, fragmentations, "
      "positionRmse, speedRmse, ade3s, fde1s, fde3s, truths, misses, falsePositives, "
      "predictions, racing.{ade3s, fde1s, fde3s, predictions, speedRmse} (from 10 s, after the "
      "launch), range90, rangeBins[{to, npcs, tracked, seen, seenTracked}]} against the "
      "NPCs present in the crop region and tracking.seen (the same) against those seen");
  return {cmd, [state]() { return Run(*state); }};
}

}  // namespace slipstream::cli
