#include "dds/ros2_driver.h"

#include <fmt/format.h>

#include <chrono>
#include <thread>

#include "common/input_error.h"
#include "io/ros2_decode.h"
#include "io/ros2_messages.h"

namespace slipstream::dds {
namespace {

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool SameStamp(double a, double b) {
  const ros2::RosTime x = ros2::ToRosTime(a), y = ros2::ToRosTime(b);
  return x.sec == y.sec && x.nanosec == y.nanosec;
}

}  // namespace

Ros2Driver::Ros2Driver(RosParticipant& participant, const DriverOptions& options)
    : participant_(&participant), options_(options) {
  clock_ = participant_->AddWriter("/clock", ros2::ClockType(), QosProfile::kClock);
  odometry_ =
      participant_->AddWriter(options_.topics.odometry, ros2::OdometryType(), QosProfile::kDefault);
  // Reliable (a best-effort sensor subscriber still matches), so that lockstep loses no scan.
  points_ = participant_->AddWriter(options_.topics.points, ros2::PointCloud2Type(),
                                    QosProfile::kDefault);
  score_ =
      participant_->AddWriter(options_.topics.score, ros2::RaceScoreType(), QosProfile::kDefault);
  command_ = participant_->AddReader(options_.topics.command, ros2::AckermannCommandType(),
                                     QosProfile::kDefault);
}

bool Ros2Driver::WaitForStack(double timeout) {
  const double until = WallSeconds() + timeout;
  for (;;) {
    const bool commands = participant_->MatchedWriters(command_) > 0;
    const bool odometry = participant_->MatchedReaders(odometry_) > 0;
    const bool points = participant_->MatchedReaders(points_) > 0;
    if (commands && odometry && points) return true;
    if (WallSeconds() >= until) {
      std::string missing;
      if (!commands) missing += fmt::format(", a publisher of {}", options_.topics.command);
      if (!odometry) missing += fmt::format(", a subscriber of {}", options_.topics.odometry);
      if (!points) missing += fmt::format(", a subscriber of {}", options_.topics.points);
      error_ = fmt::format("--driver ros2: no stack on domain {} after {:g} s (missing{})",
                           participant_->domain_id(), timeout, missing.substr(1));
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void Ros2Driver::Pace(double stamp) {
  if (options_.realtime <= 0.0) return;
  if (!started_) {
    started_ = true;
    start_wall_ = WallSeconds() - stamp / options_.realtime;
  }
  const double wait = start_wall_ + stamp / options_.realtime - WallSeconds();
  if (wait > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
}

void Ros2Driver::OnPointCloud(const msgs::PointCloud& cloud) {
  if (failed()) return;
  Pace(cloud.stamp);
  ros2::EncodeSensorPointCloud2(cdr_, cloud);
  participant_->Write(points_, cdr_.buffer());
  if (options_.realtime <= 0.0 && !participant_->WaitAcknowledged(points_, options_.timeout)) {
    error_ = fmt::format(
        "--driver ros2: the scan at t = {:.3f} s was not taken from {} within "
        "{:g} s",
        cloud.stamp, options_.topics.points, options_.timeout);
  }
}

msgs::ControlCommand Ros2Driver::Drive(const msgs::Odometry& odometry) {
  if (failed()) return last_;
  Pace(odometry.stamp);
  ros2::EncodeClock(cdr_, odometry.stamp);
  participant_->Write(clock_, cdr_.buffer());
  ros2::EncodeOdometry(cdr_, odometry, "map", "base_link");
  participant_->Write(odometry_, cdr_.buffer());
  if (options_.realtime > 0.0) {
    // The latest command that has arrived; the stack runs on its own clock.
    while (const auto message = participant_->Take(command_, 0.0)) {
      if (!Accept(*message)) break;
    }
    return last_;
  }
  const double until = WallSeconds() + options_.timeout;
  for (;;) {
    const auto message = participant_->Take(command_, std::max(0.0, until - WallSeconds()));
    if (!message) {
      error_ = fmt::format(
          "--driver ros2: no command on {} for the odometry at t = {:.3f} s "
          "within {:g} s",
          options_.topics.command, odometry.stamp, options_.timeout);
      return last_;
    }
    if (!Accept(*message)) return last_;
    if (SameStamp(last_.stamp, odometry.stamp)) return last_;
  }
}

bool Ros2Driver::Accept(const std::vector<std::uint8_t>& message) {
  try {
    last_ = ros2::DecodeAckermannCommand(message, options_.topics.command);
    ++commands_;
    return true;
  } catch (const InputError& e) {
    error_ = fmt::format("--driver ros2: {}", e.what());
    return false;
  }
}

void Ros2Driver::PublishScore(const ros2::Score& score, double stamp) {
  ros2::EncodeRaceScore(cdr_, stamp, score);
  participant_->Write(score_, cdr_.buffer());
  participant_->WaitAcknowledged(score_, 2.0);
}

}  // namespace slipstream::dds
