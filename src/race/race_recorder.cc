#include "race/race_recorder.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <tuple>

#include "common/base64.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "control/tracking_error.h"
#include "io/race_report.h"
#include "planning/ego_lane.h"
#include "planning/lane_selector.h"

namespace slipstream {
namespace {

constexpr double kSampleRate = 10.0;  // Hz: report traces and car markers

nlohmann::json XY(const std::vector<Vec2>& points, std::size_t stride) {
  nlohmann::json xs = nlohmann::json::array(), ys = nlohmann::json::array();
  for (std::size_t i = 0; i < points.size(); i += stride) {
    xs.push_back(std::round(points[i].x * 100.0) / 100.0);
    ys.push_back(std::round(points[i].y * 100.0) / 100.0);
  }
  return {{"x", xs}, {"y", ys}};
}

double Round(double v, double unit) { return std::round(v / unit) * unit; }

}  // namespace

RaceLogPaths ResolveLogPaths(const std::string& out_dir, RaceLogPaths paths) {
  if (!out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec || !std::filesystem::is_directory(out_dir)) {
      throw InputError(fmt::format("--out {}: cannot create the directory: {}", out_dir,
                                   ec ? ec.message() : "not a directory"));
    }
    const std::filesystem::path dir(out_dir);
    if (paths.mcap.empty()) paths.mcap = (dir / "race.mcap").string();
    if (paths.report.empty()) paths.report = (dir / "report.html").string();
    if (paths.ego_csv.empty()) paths.ego_csv = (dir / "ego.csv").string();
    paths.scans_csv = (dir / "scans.csv").string();
  }
  for (const auto& [option, path, extension] :
       {std::tuple{"--log", paths.mcap, ".mcap"}, std::tuple{"--report", paths.report, ".html"}}) {
    if (!path.empty() && std::filesystem::path(path).extension() != extension) {
      throw InputError(fmt::format("{} {}: expected a {} file", option, path, extension));
    }
  }
  return paths;
}

RaceRecorder::RaceRecorder(const Track& track, const Scenario& scenario, const RaceLines& lanes,
                           const RaceLogPaths& paths, MessageSink* live)
    : track_(&track), scenario_(&scenario), lanes_(&lanes), paths_(paths), live_(live) {
  steps_per_sample_ =
      std::max<long long>(1, std::llround(scenario.physics_rate / scenario.odometry_rate));
  if (!paths_.mcap.empty()) {
    McapWriterOptions options;
    options.compression = paths_.compression;
    mcap_ = std::make_unique<McapWriter>(paths_.mcap, options);
  }
  if (Recording()) {
    ch_.points =
        AddChannel("/sensing/lidar/points", ros2::PointCloud2Type(), QosProfile::kSensorData);
    ch_.odometry = AddChannel("/localization/odometry", ros2::OdometryType(), QosProfile::kDefault);
    ch_.tf = AddChannel("/tf", ros2::TfMessageType(), QosProfile::kTf);
    ch_.occupancy =
        AddChannel("/perception/lane_occupancy", ros2::LaneOccupancyType(), QosProfile::kDefault);
    ch_.decision =
        AddChannel("/planning/lane_decision", ros2::LaneDecisionType(), QosProfile::kDefault);
    ch_.trajectory =
        AddChannel("/planning/trajectory", ros2::TrajectoryType(), QosProfile::kDefault);
    ch_.command =
        AddChannel("/control/command", ros2::AckermannCommandType(), QosProfile::kDefault);
    ch_.markers = AddChannel("/markers", ros2::MarkerArrayType(), QosProfile::kDefault);
    ch_.track_markers = {ch_.markers.mcap, -1};
    if (live_) {
      ch_.track_markers.live =
          live_->Advertise("/markers/track", ros2::MarkerArrayType(), QosProfile::kTfStatic);
    }
    ch_.score = AddChannel("/race/score", ros2::RaceScoreType(), QosProfile::kDefault);
    // Every NPC's odometry: one schema, a channel each.
    for (const Npc& npc : scenario.npcs) {
      ch_.npc_odometry.push_back(AddChannel(fmt::format("/npc/{}/odometry", npc.name),
                                            ros2::OdometryType(), QosProfile::kDefault));
    }
    WriteStaticMarkers();
  }
  ego_rows_ =
      "t,x,y,yaw,vx,vy,yaw_rate,steering,s,d,lane,cmd_steering,cmd_accel,planned_speed,"
      "lateral_error\n";
  scan_rows_ =
      "stamp,delivered,outer,center,inner,selected,effective,reason,lead_present,lead_gap,"
      "lead_speed,compute_time,nudge,nudge_offset,candidate,feasible,candidates\n";
  nlohmann::json names = {"ego"}, lengths = {scenario.vehicle.length},
                 widths = {scenario.vehicle.width};
  for (const Npc& npc : scenario.npcs) {
    names.push_back(npc.name);
    lengths.push_back(npc.length);
    widths.push_back(npc.width);
  }
  cars_ = {
      {"names", names}, {"length", lengths}, {"width", widths}, {"t", nlohmann::json::array()}};
  cars_["x"] = cars_["y"] = cars_["yaw"] = cars_["v"] =
      nlohmann::json(std::vector<nlohmann::json>(names.size(), nlohmann::json::array()));
  for (const char* key : {"t", "x", "y", "s", "v", "planned", "latErr"}) {
    ego_[key] = nlohmann::json::array();
  }
  for (const char* key : {"t", "outer", "center", "inner", "selected", "effective", "reason",
                          "perceptionMs", "latencyMs"}) {
    scans_[key] = nlohmann::json::array();
  }
  scans_["points"] = nlohmann::json::array();
  control_ = {{"t", nlohmann::json::array()}, {"computeUs", nlohmann::json::array()}};
}

RaceRecorder::~RaceRecorder() = default;

RaceRecorder::Channel RaceRecorder::AddChannel(std::string_view topic,
                                               const ros2::MessageType& type, QosProfile qos) {
  Channel channel;
  if (mcap_) {
    auto [it, added] = schemas_.try_emplace(std::string(type.name), 0);
    if (added) it->second = mcap_->AddSchema(type.name, "ros2msg", type.definition);
    const std::uint16_t schema = it->second;
    channel.mcap = mcap_->AddChannel(topic, schema, "cdr", {{"offered_qos_profiles", ""}});
  }
  if (live_) channel.live = live_->Advertise(topic, type, qos);
  return channel;
}

void RaceRecorder::Emit(const Channel& channel, double t) {
  if (mcap_) mcap_->Write(channel.mcap, ros2::Nanoseconds(t), cdr_.buffer());
  if (live_ && channel.live >= 0) live_->Publish(channel.live, t, cdr_.buffer());
}

void RaceRecorder::WriteStaticMarkers() {
  std::vector<ros2::Marker> markers;
  auto strip = [&](std::string ns, int id, const std::vector<Vec2>& points, ros2::Color color,
                   double width) {
    ros2::Marker m;
    m.ns = std::move(ns);
    m.id = id;
    m.type = ros2::Marker::kLineStrip;
    m.scale_x = width;
    m.color = color;
    for (std::size_t i = 0; i < points.size(); i += 2)
      m.points.push_back({points[i].x, points[i].y});
    if (!points.empty()) m.points.push_back({points[0].x, points[0].y});
    markers.push_back(std::move(m));
  };
  strip("track_bounds", 0, track_->LeftBoundary(), {0.4f, 0.4f, 0.4f, 1.0f}, 0.3);
  strip("track_bounds", 1, track_->RightBoundary(), {0.4f, 0.4f, 0.4f, 1.0f}, 0.3);
  const ros2::Color colors[4] = {{0.91f, 0.44f, 0.04f, 0.8f},
                                 {0.09f, 0.5f, 0.22f, 0.8f},
                                 {0.1f, 0.45f, 0.91f, 0.8f},
                                 {0.56f, 0.14f, 0.67f, 1.0f}};
  for (std::size_t i = 0; i < 4; ++i) {
    std::vector<Vec2> points;
    for (const msgs::TrajectoryPoint& p : lanes_->paths[i].points) points.push_back({p.x, p.y});
    strip(i == 3 ? "raceline" : "lanes", static_cast<int>(i), points, colors[i],
          i == 3 ? 0.4 : 0.15);
  }
  ros2::EncodeMarkerArray(cdr_, 0.0, "map", markers);
  Emit(ch_.track_markers, 0.0);
}

void RaceRecorder::OnStep(const World& world) {
  if (step_++ % steps_per_sample_ != 0) return;
  const double t = world.Time();
  const VehicleState& e = world.Ego();
  const Vec2 base = world.EgoBaseLink();
  const FrenetPoint f = track_->ToFrenet(base, world.EgoTrackS());
  const LaneId lane = NearestLane(lanes_->layout, f.d);
  // Distance along the centerline since the start, unwrapped at the start/finish line.
  if (samples_ > 0) {
    double ds = f.s - last_s_;
    const double length = track_->Length();
    if (ds < -0.5 * length) ds += length;
    if (ds > 0.5 * length) ds -= length;
    progress_ += ds;
  }
  last_s_ = f.s;
  ego_rows_ += fmt::format(
      "{:.3f},{:.3f},{:.3f},{:.5f},{:.3f},{:.3f},{:.5f},{:.5f},{:.2f},{:.3f},{},{:.5f},{:.3f},{:."
      "3f},"
      "{:.3f}\n",
      t, base.x, base.y, e.yaw, e.vx, e.vy, e.yaw_rate, e.steering, f.s, f.d, ToString(lane),
      command_steering_, command_accel_, planned_speed_, lateral_error_);

  const auto every_report =
      std::max<long long>(1, std::llround(scenario_->odometry_rate / kSampleRate));
  const bool report_sample = samples_++ % every_report == 0;
  if (report_sample && !paths_.report.empty()) {
    cars_["t"].push_back(Round(t, 0.001));
    cars_["x"][0].push_back(Round(e.x, 0.01));
    cars_["y"][0].push_back(Round(e.y, 0.01));
    cars_["yaw"][0].push_back(Round(e.yaw, 0.001));
    cars_["v"][0].push_back(Round(world.EgoSpeed(), 0.01));
    for (std::size_t i = 0; i < world.NumNpcs(); ++i) {
      const NpcPose& p = world.NpcPoseOf(i);
      cars_["x"][i + 1].push_back(Round(p.position.x, 0.01));
      cars_["y"][i + 1].push_back(Round(p.position.y, 0.01));
      cars_["yaw"][i + 1].push_back(Round(p.yaw, 0.001));
      cars_["v"][i + 1].push_back(Round(world.NpcStateAt(i).speed, 0.01));
    }
    ego_["t"].push_back(Round(t, 0.001));
    ego_["x"].push_back(Round(base.x, 0.01));
    ego_["y"].push_back(Round(base.y, 0.01));
    ego_["s"].push_back(Round(progress_, 0.01));
    ego_["v"].push_back(Round(world.EgoSpeed(), 0.001));
    ego_["planned"].push_back(Round(planned_speed_, 0.001));
    ego_["latErr"].push_back(Round(lateral_error_, 0.001));
  }
  if (!Recording()) return;
  msgs::Odometry odometry;
  odometry.stamp = t;
  odometry.x = base.x;
  odometry.y = base.y;
  odometry.yaw = e.yaw;
  odometry.linear_x = e.vx;
  odometry.linear_y = e.vy;
  odometry.angular_z = e.yaw_rate;
  ros2::EncodeOdometry(cdr_, odometry, "map", "base_link");
  Emit(ch_.odometry, t);
  std::vector<ros2::Transform> transforms;
  transforms.push_back({t, "map", "base_link", {base.x, base.y, 0.0, e.yaw}});
  for (std::size_t i = 0; i < world.NumNpcs(); ++i) {
    const NpcState& npc = world.NpcStateAt(i);
    const std::string& name = scenario_->npcs[i].name;
    transforms.push_back(
        {t, "map", name, {npc.pose.position.x, npc.pose.position.y, 0.0, npc.pose.yaw}});
    msgs::Odometry o;
    o.stamp = t;
    o.x = npc.pose.position.x;
    o.y = npc.pose.position.y;
    o.yaw = npc.pose.yaw;
    o.linear_x = npc.speed;
    ros2::EncodeOdometry(cdr_, o, "map", name);
    Emit(ch_.npc_odometry[i], t);
  }
  ros2::EncodeTfMessage(cdr_, transforms);
  Emit(ch_.tf, t);
  if (report_sample) {
    std::vector<ros2::Marker> cars;
    auto box = [&](int id, double x, double y, double yaw, double length, double width,
                   ros2::Color color) {
      ros2::Marker m;
      m.ns = "cars";
      m.id = id;
      m.pose = {x, y, 0.6, yaw};
      m.scale_x = length;
      m.scale_y = width;
      m.scale_z = 1.2;
      m.color = color;
      cars.push_back(std::move(m));
    };
    box(0, e.x, e.y, e.yaw, scenario_->vehicle.length, scenario_->vehicle.width,
        {0.85f, 0.19f, 0.15f, 0.9f});
    for (std::size_t i = 0; i < world.NumNpcs(); ++i) {
      const NpcPose& p = world.NpcPoseOf(i);
      box(static_cast<int>(i + 1), p.position.x, p.position.y, p.yaw, scenario_->npcs[i].length,
          scenario_->npcs[i].width, {0.24f, 0.25f, 0.26f, 0.9f});
    }
    ros2::EncodeMarkerArray(cdr_, t, "map", cars);
    Emit(ch_.markers, t);
  }
}

void RaceRecorder::OnPerception(const msgs::PointCloud& cloud, const Pose2& ego,
                                const PerceptionPipeline& pipeline) {
  const std::vector<Vec3>& base = pipeline.points_base();
  const std::vector<std::uint8_t>& ground = pipeline.is_ground();
  const std::vector<std::uint32_t>& cropped = pipeline.cropped_indices();
  const std::vector<std::uint8_t>& mask = pipeline.lane_mask();
  points_.resize(base.size());
  for (std::size_t i = 0; i < base.size(); ++i) {
    ros2::LabeledPoint& p = points_[i];
    p.x = static_cast<float>(base[i].x);
    p.y = static_cast<float>(base[i].y);
    p.z = static_cast<float>(base[i].z);
    p.intensity = i < cloud.points.size() ? cloud.points[i].intensity : 0.0f;
    p.ring = i < cloud.points.size() ? cloud.points[i].ring : 0;
    p.ground = i < ground.size() ? ground[i] : 0;
    p.lane = 0;
  }
  // The report keeps the points in the crop box: map-frame offsets from the ego in decimetres
  // (the box reaches 100 m, far inside int16) and the lane mask.
  const bool report = !paths_.report.empty();
  std::vector<std::int16_t> in_box;
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  for (std::size_t k = 0; k < cropped.size(); ++k) {
    const std::uint32_t i = cropped[k];
    const std::uint8_t lane = k < mask.size() ? mask[k] : 0;
    points_[i].lane = lane;
    if (!report) continue;
    const double dx = c * base[i].x - s * base[i].y, dy = s * base[i].x + c * base[i].y;
    in_box.insert(in_box.end(), {static_cast<std::int16_t>(std::lround(10.0 * dx)),
                                 static_cast<std::int16_t>(std::lround(10.0 * dy)),
                                 static_cast<std::int16_t>(lane)});
  }
  if (report) {
    scan_point_stamps_.push_back(cloud.stamp);
    scan_points_.push_back({{"x", Round(ego.x, 0.01)},
                            {"y", Round(ego.y, 0.01)},
                            {"p", Base64(in_box.data(), 2 * in_box.size())}});
  }
  if (Recording()) {
    ros2::EncodePointCloud2(cdr_, cloud.stamp, "base_link", points_);
    Emit(ch_.points, cloud.stamp);
  }
  if (pipeline.params().lanes.method == LaneMethod::kTracks && (Recording() || report)) {
    BuildTrackedCars(pipeline);
    if (Recording()) WriteObjects(cloud.stamp);
    if (report) AddReportTracks(cloud.stamp);
  }
}

void RaceRecorder::AddReportTracks(double stamp) {
  // Per scan: each confirmed track's box, speed and its predicted path at 0.5 s steps.
  nlohmann::json cars = nlohmann::json::array();
  for (const ros2::TrackedCar& car : cars_tracked_) {
    nlohmann::json px = nlohmann::json::array(), py = nlohmann::json::array();
    for (std::size_t k = 4; k < car.path.size(); k += 5) {
      px.push_back(Round(car.path[k].x, 0.01));
      py.push_back(Round(car.path[k].y, 0.01));
    }
    cars.push_back({{"id", car.id},
                    {"x", Round(car.pose.x, 0.01)},
                    {"y", Round(car.pose.y, 0.01)},
                    {"yaw", Round(car.pose.yaw, 0.001)},
                    {"v", Round(std::hypot(car.v_forward, car.v_left), 0.01)},
                    {"px", px},
                    {"py", py}});
  }
  tracks_["t"].push_back(Round(stamp, 0.001));
  tracks_["cars"].push_back(std::move(cars));
}

void RaceRecorder::WriteObjects(double stamp) {
  if (!ch_.objects) {
    // Autoware's topic names (perception/object_recognition); only a race that tracks has them.
    ch_.tracked_objects = AddChannel("/perception/object_recognition/tracking/objects",
                                     ros2::TrackedObjectsType(), QosProfile::kDefault);
    ch_.predicted_objects = AddChannel("/perception/object_recognition/objects",
                                       ros2::PredictedObjectsType(), QosProfile::kDefault);
    ch_.objects = true;
  }
  ros2::EncodeTrackedObjects(cdr_, stamp, "map", cars_tracked_);
  Emit(ch_.tracked_objects, stamp);
  ros2::EncodePredictedObjects(cdr_, stamp, "map", cars_tracked_);
  Emit(ch_.predicted_objects, stamp);
}

void RaceRecorder::BuildTrackedCars(const PerceptionPipeline& pipeline) {
  const PerceptionParams& params = pipeline.params();
  cars_tracked_.clear();
  for (const TrackedObject& t : pipeline.tracked()) {
    // Frenet (s, d) state → the map frame: along the tangent and the normal at s.
    const Vec2 tangent = track_->Tangent(t.s.x);
    const Vec2 normal{-tangent.y, tangent.x};
    const Vec2 v_map = t.Speed(*track_) * tangent + t.d.v * normal;
    const double c = std::cos(t.box.heading), sn = std::sin(t.box.heading);
    ros2::TrackedCar car;
    car.id = t.id;
    car.pose = {t.box.center.x, t.box.center.y, 0.6, t.box.heading};
    // Σ_map = R diag(σs², σd²) Rᵀ, R = [tangent normal].
    const double ss = t.s.pp, dd = t.d.pp;
    car.var_x = ss * tangent.x * tangent.x + dd * normal.x * normal.x;
    car.cov_xy = ss * tangent.x * tangent.y + dd * normal.x * normal.y;
    car.var_y = ss * tangent.y * tangent.y + dd * normal.y * normal.y;
    car.v_forward = c * v_map.x + sn * v_map.y;
    car.v_left = -sn * v_map.x + c * v_map.y;
    car.var_v_forward = t.s.vv;
    car.var_v_left = t.d.vv;
    car.length = t.box.length;
    car.width = t.box.width;
    car.height = 1.2;
    const PredictedObject predicted = PredictObject(t, *track_, params.tracker, params.prediction);
    for (const PredictedState& p : predicted.path)
      car.path.push_back({p.position.x, p.position.y, 0.6, p.heading});
    car.time_step = params.prediction.step;
    cars_tracked_.push_back(std::move(car));
  }
}

void RaceRecorder::OnPlan(const ScanRecord& r) {
  const std::string selected = ToString(r.selected), effective = ToString(r.effective),
                    reason = ToString(r.reason);
  // In the MCAP and the report the predictive strategy's reason names the candidate it chose:
  // "switch: inner 171 m", "paused: keep".
  const std::string decision =
      r.candidate.empty() || r.candidate == reason ? reason : reason + ": " + r.candidate;
  scan_rows_ +=
      fmt::format("{:.3f},{:.3f},{},{},{},{},{},{},{},{:.3f},{:.3f},{:.6f},{},{:.3f},{},{},{}\n",
                  r.stamp, r.delivered, r.counts[0], r.counts[1], r.counts[2], selected, effective,
                  reason, r.lead_present ? 1 : 0, r.lead_present ? r.lead_gap : 0.0,
                  r.lead_present ? r.lead_speed : 0.0, r.compute_time, ToString(r.nudge),
                  r.nudge_offset, r.candidate, r.feasible, r.candidates);
  if (!paths_.report.empty()) AddReportScan(r, decision);
  if (!Recording()) return;
  ros2::EncodeLaneOccupancy(cdr_, r.stamp, r.counts, r.compute_time);
  Emit(ch_.occupancy, r.delivered);
  ros2::EncodeLaneDecision(cdr_, r.stamp, selected, effective, decision, r.lead_present, r.lead_gap,
                           r.lead_speed);
  Emit(ch_.decision, r.delivered);
}

void RaceRecorder::AddReportScan(const ScanRecord& r, const std::string& reason) {
  scans_["t"].push_back(Round(r.stamp, 0.001));
  scans_["outer"].push_back(r.counts[0]);
  scans_["center"].push_back(r.counts[1]);
  scans_["inner"].push_back(r.counts[2]);
  scans_["selected"].push_back(static_cast<int>(r.selected));
  scans_["effective"].push_back(static_cast<int>(r.effective));
  scans_["reason"].push_back(reason);
  scans_["perceptionMs"].push_back(Round(1e3 * r.compute_time, 0.001));
  scans_["latencyMs"].push_back(Round(1e3 * (r.delivered - r.stamp), 0.001));
  // The points of this scan (perceived earlier, at r.stamp).
  nlohmann::json points = {{"x", 0.0}, {"y", 0.0}, {"p", ""}};
  for (std::size_t i = 0; i < scan_point_stamps_.size(); ++i) {
    if (scan_point_stamps_[i] == r.stamp) {
      points = scan_points_[i];
      scan_points_.erase(scan_points_.begin(), scan_points_.begin() + static_cast<long>(i) + 1);
      scan_point_stamps_.erase(scan_point_stamps_.begin(),
                               scan_point_stamps_.begin() + static_cast<long>(i) + 1);
      break;
    }
  }
  scans_["points"].push_back(std::move(points));
}

void RaceRecorder::OnControl(const msgs::Odometry& odometry, const msgs::Trajectory& trajectory,
                             const msgs::ControlCommand& command, const ControlRecord& record) {
  const auto [error, speed, yaw] = TrackingErrorOf(trajectory, {odometry.x, odometry.y});
  lateral_error_ = error;
  planned_speed_ = speed;
  command_steering_ = command.steering_angle;
  command_accel_ = command.acceleration;
  if (!paths_.report.empty()) {
    control_["t"].push_back(Round(record.stamp, 0.001));
    control_["computeUs"].push_back(Round(1e6 * record.compute_time, 0.1));
  }
  if (!Recording()) return;
  ros2::EncodeAckermannCommand(cdr_, command, 0.0, speed);
  Emit(ch_.command, record.stamp);
  if (record.stamp + 1e-9 >= next_trajectory_) {
    next_trajectory_ = record.stamp + 1.0 / kSampleRate;
    msgs::Trajectory stamped = trajectory;
    stamped.stamp = record.stamp;
    ros2::EncodeTrajectory(cdr_, stamped, "map");
    Emit(ch_.trajectory, record.stamp);
  }
}

void RaceRecorder::Finish(const SimulationResult& result, const nlohmann::ordered_json& meta,
                          const nlohmann::ordered_json& summary) {
  const RaceScore& s = result.score;
  if (Recording()) {
    ros2::Score score{s.time,         s.raw_time,   s.contact_penalty, s.track_limit_penalty,
                      s.has_finished, s.contacts,   s.overtakes,       s.npcs,
                      s.avg_speed,    s.peak_speed, s.distance};
    ros2::EncodeRaceScore(cdr_, result.sim_time, score);
    Emit(ch_.score, result.sim_time);
  }
  if (mcap_) {
    const McapStatistics stats = mcap_->Close();
    written_.emplace_back("log", paths_.mcap, stats.bytes);
  }
  if (!paths_.ego_csv.empty()) {
    WriteTextFile(paths_.ego_csv, ego_rows_);
    written_.emplace_back("ego CSV", paths_.ego_csv, ego_rows_.size());
  }
  if (!paths_.scans_csv.empty()) {
    WriteTextFile(paths_.scans_csv, scan_rows_);
    written_.emplace_back("scans CSV", paths_.scans_csv, scan_rows_.size());
  }
  if (paths_.report.empty()) return;
  nlohmann::json data;
  data["meta"] = meta;
  data["meta"]["interrupted"] = result.interrupted;
  nlohmann::json rows = nlohmann::json::array();
  auto row = [&](const std::string& label, const std::string& value) {
    rows.push_back({label, value});
  };
  row("finished", s.has_finished ? "yes" : "no");
  row("time", fmt::format("{:.3f} s", s.time));
  row("raw time", fmt::format("{:.3f} s", s.raw_time));
  row("penalties", fmt::format("{:.3f} s contacts + {:.3f} s track limits", s.contact_penalty,
                               s.track_limit_penalty));
  row("contacts", std::to_string(s.contacts));
  row("overtakes", fmt::format("{}/{}", s.overtakes, s.npcs));
  row("speed", fmt::format("average {:.2f} m/s, peak {:.2f} m/s", s.avg_speed, s.peak_speed));
  if (summary.contains("freeLapTime") && summary["freeLapTime"].get<double>() > 0.0) {
    row("free lap",
        fmt::format("{:.3f} s (race / free lap = {:.4f})", summary["freeLapTime"].get<double>(),
                    summary["timeOverFreeLap"].get<double>()));
  }
  if (summary.contains("perception")) {
    const auto& p = summary["perception"];
    row("perception",
        fmt::format("{} scans, latency mean {:.1f} ms, p99 {:.1f} ms ({}), {} lane "
                    "switches",
                    p["scans"].get<int>(), 1e3 * p["latency"]["mean"].get<double>(),
                    1e3 * p["latency"]["p99"].get<double>(), p["latencyMode"].get<std::string>(),
                    p["laneSwitches"].get<int>()));
  }
  if (summary.contains("control")) {
    const auto& c = summary["control"];
    row("control",
        fmt::format("trajectory + {} compute mean {:.1f} µs, p99 {:.1f} µs",
                    c["controller"].get<std::string>(), 1e6 * c["latency"]["mean"].get<double>(),
                    1e6 * c["latency"]["p99"].get<double>()));
  }
  data["scoreRows"] = rows;
  data["summary"] = summary;
  data["lanes"] = {"outer", "center", "inner", "optimized"};
  nlohmann::json lines = nlohmann::json::array();
  for (const LanePath& path : lanes_->paths) {
    std::vector<Vec2> points;
    for (const msgs::TrajectoryPoint& p : path.points) points.push_back({p.x, p.y});
    nlohmann::json line = XY(points, 4);
    line["name"] = path.name;
    lines.push_back(std::move(line));
  }
  data["track"] = {{"left", XY(track_->LeftBoundary(), 2)},
                   {"right", XY(track_->RightBoundary(), 2)},
                   {"lines", lines}};
  data["cars"] = cars_;
  if (!tracks_.empty()) data["tracks"] = tracks_;
  data["ego"] = ego_;
  data["scans"] = scans_;
  data["control"] = control_;
  const std::string page = RenderRaceReport(data);
  WriteTextFile(paths_.report, page);
  written_.emplace_back("report", paths_.report, page.size());
}

}  // namespace slipstream
