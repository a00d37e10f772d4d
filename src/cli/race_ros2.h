#pragma once

// The ROS 2 side of `slipstream race` (docs/ros2.md): its options and their checks, the DDS
// participant, the live sink of --ros2 and the external driver of --driver ros2, and what they do
// before and after the race. race_command.cc wires it in.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "dds/ros2_driver.h"
#include "dds/ros_participant.h"
#include "race/race_runner.h"

namespace slipstream::cli {

struct RaceRos2Options {
  bool ros2 = false;             // --ros2
  std::string driver = "stack";  // --driver
  dds::DriverOptions driver_options;
  double realtime = 0.0;
  double ros2_wait = 0.0;
};

void AddRaceRos2Options(CLI::App& cmd, RaceRos2Options& options);

class RaceRos2 {
 public:
  /// Checks the options (an option without --ros2 or --driver ros2, a topic that is not a ROS 2
  /// name: InputError naming it) and starts what they ask for, setting `race.live` and
  /// `race.driver`.
  RaceRos2(RaceRos2Options& options, const CLI::App& cmd, RaceOptions& race);
  dds::Ros2Driver* driver() const { return driver_.get(); }
  /// Before the race: waits for the external stack (false: it did not come, said on stderr) or,
  /// with --ros2-wait, for a first subscriber (racing anyway if none comes).
  bool WaitBeforeRace(const CLI::App& cmd);
  /// After the race: the score to the external stack, the last samples flushed. 1 (said on
  /// stderr) when the external driver failed, else 0.
  int AfterRace(const RaceSummary& summary);

 private:
  RaceRos2Options* options_;
  std::unique_ptr<dds::RosParticipant> participant_;
  std::unique_ptr<dds::DdsSink> live_;
  std::unique_ptr<dds::Ros2Driver> driver_;
};

}  // namespace slipstream::cli
