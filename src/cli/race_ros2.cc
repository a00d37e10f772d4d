#include "cli/race_ros2.h"

#include <fmt/format.h>

#include <iostream>

#include "common/input_error.h"
#include "io/ros2_names.h"

namespace slipstream::cli {

void AddRaceRos2Options(CLI::App& cmd, RaceRos2Options& o) {
  cmd.add_flag("--ros2", o.ros2,
               "publish the race live on ROS 2 topics over DDS as the MCAP log records them "
               "(domain ROS_DOMAIN_ID; topics, types and QoS in docs/ros2.md), and /clock");
  cmd.add_option("--driver", o.driver,
                 "what drives the race: stack (default: this stack, in process) or ros2 (a "
                 "ROS 2 stack on DDS: it gets odometry and LiDAR, sends "
                 "AckermannControlCommand; lockstep unless --realtime; docs/ros2.md); the free "
                 "lap beside the race stays this stack's")
      ->check(CLI::IsMember({"stack", "ros2"}));
  cmd.add_option("--command-topic", o.driver_options.topics.command,
                 "with --driver ros2: the AckermannControlCommand topic the car obeys (default "
                 "/control/command/control_cmd)");
  cmd.add_option("--odometry-topic", o.driver_options.topics.odometry,
                 "with --driver ros2: the nav_msgs/Odometry topic published (default "
                 "/localization/kinematic_state)");
  cmd.add_option("--points-topic", o.driver_options.topics.points,
                 "with --driver ros2: the LiDAR's PointCloud2 topic (default "
                 "/sensing/lidar/top/pointcloud_raw)");
  cmd.add_option("--ros2-timeout", o.driver_options.timeout,
                 "with --driver ros2 in lockstep: the longest wait for a command, after which "
                 "the race ends with an error (s, default 10)")
      ->check(CLI::Range(0.001, 3600.0))
      ->type_name("SECONDS");
  cmd.add_option("--realtime", o.realtime,
                 "with --ros2 or --driver ros2: pace the race at F x wall time (1: real time; "
                 "default 0: as fast as it runs, and lockstep with --driver ros2)")
      ->check(CLI::Range(0.0, 1000.0))
      ->type_name("F");
  cmd.add_option("--ros2-wait", o.ros2_wait,
                 "with --ros2: before racing, wait up to this long for a first subscriber; with "
                 "--driver ros2: for the stack (s, default 30)")
      ->check(CLI::Range(0.0, 600.0))
      ->type_name("SECONDS");
}

RaceRos2::RaceRos2(RaceRos2Options& o, const CLI::App& cmd, RaceOptions& race) : options_(&o) {
  const bool ros2_driver = o.driver == "ros2";
  if (!o.ros2 && !ros2_driver && (cmd.count("--realtime") > 0 || cmd.count("--ros2-wait") > 0)) {
    throw InputError("--realtime and --ros2-wait: only with --ros2 or --driver ros2");
  }
  for (const char* option :
       {"--command-topic", "--odometry-topic", "--points-topic", "--ros2-timeout"}) {
    if (!ros2_driver && cmd.count(option) > 0) {
      throw InputError(fmt::format("{}: only with --driver ros2", option));
    }
  }
  if (ros2_driver) {
    const dds::DriverTopics& t = o.driver_options.topics;
    ros2::DdsTopicName(t.command, "--command-topic");
    ros2::DdsTopicName(t.odometry, "--odometry-topic");
    ros2::DdsTopicName(t.points, "--points-topic");
  }
  if (o.ros2 || ros2_driver) {
    participant_ = std::make_unique<dds::RosParticipant>(
        dds::ParticipantOptions{dds::DomainIdFromEnvironment(), "slipstream_race"});
  }
  if (o.ros2) {
    live_ = std::make_unique<dds::DdsSink>(*participant_, o.realtime, !ros2_driver);
    race.live = live_.get();
  }
  if (ros2_driver) {
    o.driver_options.realtime = o.realtime;
    driver_ = std::make_unique<dds::Ros2Driver>(*participant_, o.driver_options);
    race.driver = driver_.get();
  }
}

bool RaceRos2::WaitBeforeRace(const CLI::App& cmd) {
  const RaceRos2Options& o = *options_;
  if (driver_) {
    const double wait = cmd.count("--ros2-wait") > 0 ? o.ros2_wait : 30.0;
    std::cerr << fmt::format(
        "slipstream race: waiting up to {:g} s for a stack on domain {} ({} -> {}, {})\n", wait,
        participant_->domain_id(), o.driver_options.topics.odometry,
        o.driver_options.topics.command, o.driver_options.topics.points);
    if (!driver_->WaitForStack(wait)) {
      std::cerr << "slipstream race: " << driver_->error() << "\n";
      return false;
    }
  } else if (live_ && o.ros2_wait > 0.0) {
    std::cerr << fmt::format(
        "slipstream race: waiting up to {:g} s for a ROS 2 subscriber (domain {})\n", o.ros2_wait,
        participant_->domain_id());
    if (!live_->WaitForSubscriber(o.ros2_wait)) {
      std::cerr << "slipstream race: no subscriber came; racing anyway\n";
    }
  }
  return true;
}

int RaceRos2::AfterRace(const RaceSummary& summary) {
  if (driver_) {
    const RaceScore& r = summary.score;
    driver_->PublishScore(
        {r.time, r.raw_time, r.contact_penalty, r.track_limit_penalty, r.has_finished, r.contacts,
         r.overtakes, r.npcs, r.avg_speed, r.peak_speed, r.distance},
        summary.sim_time);
  }
  if (participant_) participant_->Flush(2.0);  // the score and last samples reach the readers
  if (driver_ && driver_->failed()) {
    std::cerr << fmt::format("slipstream race: {} (the race stopped at t = {:.2f} s{})\n",
                             driver_->error(), summary.sim_time,
                             summary.files.empty() ? "" : "; the logs are complete up to there");
    return 1;
  }
  return 0;
}

}  // namespace slipstream::cli
