#include "stack/delay_queue.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

TEST(DelayQueueTest, ReleasesEachItemAfterItsLatencyInOrder) {
  DelayQueue<int> q;
  q.Push(0.12, 1);  // a scan at 0.1 s with 20 ms latency
  q.Push(0.22, 2);
  int out = 0;
  EXPECT_FALSE(q.PopDue(0.119, out));
  EXPECT_TRUE(q.PopDue(0.12, out));
  EXPECT_EQ(out, 1);
  EXPECT_FALSE(q.PopDue(0.2, out));
  EXPECT_TRUE(q.PopDue(1.0, out));
  EXPECT_EQ(out, 2);
  EXPECT_TRUE(q.empty());
}

TEST(DelayQueueTest, ALongLatencyHoldsSeveralScans) {
  // 0.7 s (the paper's clustering) at 10 Hz: seven scans in flight.
  DelayQueue<int> q;
  for (int k = 0; k < 10; ++k) q.Push(0.1 * k + 0.7, k);
  int out = -1, released = 0;
  while (q.PopDue(0.95, out)) ++released;
  EXPECT_EQ(released, 3);  // the scans of 0.0, 0.1 and 0.2 s
  EXPECT_EQ(out, 2);
}

}  // namespace
}  // namespace slipstream
