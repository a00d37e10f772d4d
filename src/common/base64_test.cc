#include "common/base64.h"

#include <gtest/gtest.h>

#include <string>

namespace slipstream {
namespace {

// RFC 4648 §10's test vectors.
TEST(Base64, MatchesTheRfcTestVectors) {
  const auto encode = [](const std::string& s) { return Base64(s.data(), s.size()); };
  EXPECT_EQ(encode(""), "");
  EXPECT_EQ(encode("f"), "Zg==");
  EXPECT_EQ(encode("fo"), "Zm8=");
  EXPECT_EQ(encode("foo"), "Zm9v");
  EXPECT_EQ(encode("foob"), "Zm9vYg==");
  EXPECT_EQ(encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(encode("foobar"), "Zm9vYmFy");
}

}  // namespace
}  // namespace slipstream
