#include "common/stable_hash.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

TEST(StableHash, IsFnv1a) {
  EXPECT_EQ(StableHash(""), "cbf29ce484222325");
  EXPECT_EQ(StableHash("a"), "af63dc4c8601ec8c");
  EXPECT_NE(StableHash("paper"), StableHash("lanes"));
}

}  // namespace
}  // namespace slipstream
