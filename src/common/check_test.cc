#include "common/check.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

TEST(Demand, PassesSilently) {
  int evaluated = 0;
  SLIPSTREAM_DEMAND(++evaluated == 1, "never printed {}", evaluated);
  EXPECT_EQ(evaluated, 1);
}

TEST(DemandDeathTest, NamesTheConditionAndTheMessage) {
  const int knots = 2;
  EXPECT_DEATH(SLIPSTREAM_DEMAND(knots >= 3, "{} knots", knots),
               "check_test.cc:[0-9]+: invariant violated: knots >= 3: 2 knots");
}

}  // namespace
}  // namespace slipstream
