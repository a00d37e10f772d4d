#include "planning/line_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/test_planning.h"

namespace slipstream {
namespace {

class LineTableTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    oval_ = fixtures::MakeOvalWithLines({.half_straight = 300.0, .radius = 100.0, .width = 10.0})
                .release();
    track_ = &oval_->track;
    lines_ = &oval_->lines;
  }
  static void TearDownTestSuite() { delete oval_; }
  static fixtures::OvalWithLines* oval_;
  static const Track* track_;
  static const RaceLines* lines_;
};

fixtures::OvalWithLines* LineTableTest::oval_ = nullptr;
const Track* LineTableTest::track_ = nullptr;
const RaceLines* LineTableTest::lines_ = nullptr;

TEST_F(LineTableTest, TheLanesSitAtTheirOffsetsAndTheTrackIsTheTracks) {
  const LineTable t = BuildLineTable(*track_, *lines_);
  EXPECT_NEAR(t.length, track_->Length(), 1e-9);
  EXPECT_NEAR(t.spacing, 1.0, 0.01);
  for (double s = 0.5; s < t.length; s += 37.3) {
    for (std::size_t lane = 0; lane < 3; ++lane) {
      EXPECT_NEAR(t.At(t.d[lane], s), lines_->layout.offsets[lane], 0.02) << s;
    }
    EXPECT_LT(Distance(t.CenterAt(s), track_->ToMap(s, 0.0)), 0.01) << s;
    EXPECT_NEAR(std::remainder(t.HeadingAt(s) - track_->Heading(s), 2.0 * M_PI), 0.0, 0.01) << s;
    EXPECT_NEAR(t.At(t.width_left, s), track_->WidthLeft(s), 1e-9);
  }
  // Periodic: a lap on is the same place.
  EXPECT_DOUBLE_EQ(t.At(t.d[3], 12.25), t.At(t.d[3], 12.25 + t.length));
  EXPECT_DOUBLE_EQ(t.At(t.d[3], -3.0), t.At(t.d[3], t.length - 3.0));
}

TEST_F(LineTableTest, EachLineKeepsItsPathsSpeedsAndLapTime) {
  const LineTable t = BuildLineTable(*track_, *lines_);
  for (std::size_t line = 0; line < 4; ++line) {
    const LanePath& path = lines_->paths[line];
    EXPECT_DOUBLE_EQ(t.lap_time[line], path.lap_time);
    for (std::size_t i = 0; i < path.points.size(); i += 97) {
      const double s = path.track_s[i];
      EXPECT_NEAR(t.At(t.d[line], s), path.track_d[i], 0.02) << line << " " << s;
      EXPECT_NEAR(t.At(t.speed[line], s), path.points[i].speed, 0.1) << line << " " << s;
    }
  }
}

}  // namespace
}  // namespace slipstream
