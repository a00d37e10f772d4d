// One control tick through DDS on loopback, as `race --driver ros2` runs it in lockstep: the
// simulator's participant writes the odometry (nav_msgs/Odometry, CDR), a second participant —
// the stack's, its own thread, the same QoS as `stack --ros2` — takes it, decodes it, encodes an
// AckermannControlCommand stamped as the odometry and writes it back, and the simulator takes
// that command. Fast-DDS's intraprocess shortcut is switched off so that every sample goes
// through UDP on the loopback as between two processes. Baseline: the same encoding and decoding
// without DDS (what the round trip costs beyond the bytes).
#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "bench/bench_registry.h"
#include "dds/ros_participant.h"
#include "io/ros2_decode.h"
#include "io/ros2_messages.h"

namespace slipstream::bench {
namespace {

constexpr const char* kOdometry = "/bench/localization/kinematic_state";
constexpr const char* kCommand = "/bench/control/command/control_cmd";

msgs::Odometry OdometryAt(long k) {
  msgs::Odometry o;
  o.stamp = 0.02 * static_cast<double>(k);
  o.x = 100.0 + 0.9 * static_cast<double>(k);
  o.y = -3.0;
  o.yaw = 0.01;
  o.linear_x = 45.0;
  return o;
}

msgs::ControlCommand Answer(const std::vector<std::uint8_t>& odometry) {
  const msgs::Odometry o = ros2::DecodeOdometry(odometry, kOdometry);
  return {o.stamp, 0.01 * o.yaw, 0.5};
}

// The stack's side: answers every odometry until told to stop.
class Responder {
 public:
  explicit Responder(int domain)
      : participant_({domain, "slipstream_bench_stack"}),
        odometry_(participant_.AddReader(kOdometry, ros2::OdometryType(), QosProfile::kDefault)),
        command_(
            participant_.AddWriter(kCommand, ros2::AckermannCommandType(), QosProfile::kDefault)),
        thread_([this] { Loop(); }) {}
  ~Responder() {
    stop_.store(true);
    thread_.join();
  }

 private:
  void Loop() {
    CdrWriter cdr;
    while (!stop_.load()) {
      const auto message = participant_.Take(odometry_, 0.05);
      if (!message) continue;
      ros2::EncodeAckermannCommand(cdr, Answer(*message), 0.0, 0.0);
      participant_.Write(command_, cdr.buffer());
    }
  }
  dds::RosParticipant participant_;
  int odometry_, command_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

void RoundTrip(benchmark::State& state) {
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  // A domain of its own, away from the tests' and a user's races.
  const int domain = 230;
  dds::RosParticipant sim({domain, "slipstream_bench_sim"});
  const int odometry = sim.AddWriter(kOdometry, ros2::OdometryType(), QosProfile::kDefault);
  const int command = sim.AddReader(kCommand, ros2::AckermannCommandType(), QosProfile::kDefault);
  Responder stack(domain);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (sim.MatchedReaders(odometry) == 0 || sim.MatchedWriters(command) == 0) {
    if (std::chrono::steady_clock::now() > until) {
      state.SkipWithError("the two DDS participants did not discover each other in 10 s");
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // both sides' matches settle
  CdrWriter cdr;
  std::vector<double> times;
  long k = 0, lost = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    ros2::EncodeOdometry(cdr, OdometryAt(k++), "map", "base_link");
    sim.Write(odometry, cdr.buffer());
    const auto answer = sim.Take(command, 1.0);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!answer) {
      ++lost;
      continue;
    }
    benchmark::DoNotOptimize(ros2::DecodeAckermannCommand(*answer, kCommand));
  }
  std::sort(times.begin(), times.end());
  const auto n = static_cast<double>(times.size());
  state.counters["p99_us"] = 1e6 * times[static_cast<std::size_t>(0.99 * (n - 1))];
  state.counters["lost"] = static_cast<double>(lost);
}

void Bytes(benchmark::State& state) {
  CdrWriter odometry, command;
  long k = 0;
  for (auto _ : state) {
    ros2::EncodeOdometry(odometry, OdometryAt(k++), "map", "base_link");
    ros2::EncodeAckermannCommand(command, Answer(odometry.buffer()), 0.0, 0.0);
    benchmark::DoNotOptimize(ros2::DecodeAckermannCommand(command.buffer(), kCommand));
  }
}

}  // namespace

void RegisterDdsBenchmarks(std::vector<BenchmarkCase>& cases) {
  cases.push_back({"dds/control-tick/bytes", "",
                   "one tick's messages encoded and decoded, no DDS (odometry out, command back)",
                   Bytes});
  cases.push_back({"dds/control-tick/loopback", "dds/control-tick/bytes",
                   "one lockstep tick through Fast-DDS over UDP loopback: odometry to a second "
                   "participant, its command back (p99_us: the 99th percentile; lost: no answer "
                   "within 1 s)",
                   RoundTrip});
}

}  // namespace slipstream::bench
