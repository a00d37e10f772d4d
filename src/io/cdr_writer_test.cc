#include "io/cdr_writer.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

TEST(CdrWriter, EncapsulationHeaderThenAlignedPrimitives) {
  CdrWriter w;
  w.Uint8(7);
  w.Float64(1.0);  // aligned to 8 counted from after the 4-byte header: 7 bytes of padding
  w.Uint16(0x0102);
  w.Uint32(5);  // aligned to 4: 2 bytes of padding after the uint16
  const std::vector<std::uint8_t>& b = w.buffer();
  ASSERT_EQ(b.size(), 4u + 1 + 7 + 8 + 2 + 2 + 4);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x01);  // CDR_LE
  EXPECT_EQ(b[4], 7);
  for (int i = 5; i < 12; ++i) EXPECT_EQ(b[i], 0) << i;
  double one = 0.0;
  std::memcpy(&one, b.data() + 12, 8);
  EXPECT_EQ(one, 1.0);
  EXPECT_EQ(b[20], 0x02);
  EXPECT_EQ(b[21], 0x01);
  EXPECT_EQ(b[24], 5);
}

TEST(CdrWriter, StringCountsTheTerminatingNul) {
  CdrWriter w;
  w.String("map");
  w.Uint8(1);
  w.String("");
  const std::vector<std::uint8_t> expected = {0, 1, 0, 0, 4, 0, 0, 0, 'm', 'a', 'p',
                                              0, 1, 0, 0, 0, 1, 0, 0, 0,   0};
  EXPECT_EQ(w.buffer(), expected);
}

TEST(CdrWriter, ResetStartsANewMessage) {
  CdrWriter w;
  w.Float64(3.0);
  w.Reset();
  w.Uint32(9);
  ASSERT_EQ(w.buffer().size(), 8u);
  EXPECT_EQ(w.buffer()[4], 9);
}

}  // namespace
}  // namespace slipstream
