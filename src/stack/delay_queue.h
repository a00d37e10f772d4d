#pragma once

#include <deque>
#include <utility>

namespace slipstream {

/// The executor's delivery rule: an output computed at time t is released at t + latency, in the
/// order it was produced. Each node (perception, planner, controller) runs at its own rate; what
/// it hands on waits here until its compute latency has passed.
template <typename T>
class DelayQueue {
 public:
  void Push(double release_time, T value) { items_.emplace_back(release_time, std::move(value)); }
  /// Pops the oldest item due at `now` into `out`; false when none is due.
  bool PopDue(double now, T& out) {
    if (items_.empty() || items_.front().first > now) return false;
    out = std::move(items_.front().second);
    items_.pop_front();
    return true;
  }
  bool empty() const { return items_.empty(); }

 private:
  std::deque<std::pair<double, T>> items_;
};

}  // namespace slipstream
