#include "raceline/trajectory_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/input_error.h"

namespace slipstream {
namespace {

constexpr double kPi = std::numbers::pi;

std::string ErrorOf(const std::string& text) {
  try {
    ParseLineCsv(text, "line.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryCsvTest, PsiIsZeroNorthAndWrapped) {
  EXPECT_NEAR(TumPsiFromYaw(kPi / 2), 0.0, 1e-15);    // heading north
  EXPECT_NEAR(TumPsiFromYaw(0.0), -kPi / 2, 1e-15);   // east
  EXPECT_NEAR(TumPsiFromYaw(kPi), kPi / 2, 1e-15);    // west
  EXPECT_NEAR(TumPsiFromYaw(-kPi / 2), -kPi, 1e-15);  // south, the wrap point
  EXPECT_NEAR(TumPsiFromYaw(5.0 * kPi / 2), 0.0, 1e-12);
}

TEST(TrajectoryCsvTest, WritesTumsColumnsAndReadsItsOwnOutputBack) {
  LineEvaluation line;
  for (int i = 0; i < 4; ++i) {
    line.s.push_back(i * 2.0);
    line.position.push_back({10.0 + i, -5.0 + 0.5 * i});
    line.heading.push_back(0.1 * i);
    line.curvature.push_back(0.01 * i);
    line.speed.push_back(30.0 + i);
    line.acceleration.push_back(-1.0 + i);
  }
  const std::string text = FormatTumTrajectory(line);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "# s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2");
  EXPECT_NE(text.find("2.0000000; 11.0000000; -4.5000000; -1.4707963; 0.0100000; 31.0000000; "
                      "0.0000000"),
            std::string::npos)
      << text;
  const LineCsv read = ParseLineCsv(text, "traj.csv");
  ASSERT_EQ(read.points.size(), 4u);
  EXPECT_DOUBLE_EQ(read.points[3].x, 13.0);
  EXPECT_DOUBLE_EQ(read.points[3].y, -3.5);
  EXPECT_EQ(read.lines[0], 2);
}

TEST(TrajectoryCsvTest, ReadsTumRacelinesAndTrackFilesByColumnName) {
  const LineCsv raceline = ParseLineCsv("# x_m,y_m\n0,0\n1,0\n1,1\n", "r.csv");
  EXPECT_EQ(raceline.points.size(), 3u);
  const LineCsv track =
      ParseLineCsv("# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,5,5\n1,0,5,5\n1,1,5,5\n", "t.csv");
  EXPECT_DOUBLE_EQ(track.points[2].y, 1.0);
  const LineCsv headerless = ParseLineCsv("0,0\n2,0\n2,2\n", "h.csv");
  EXPECT_DOUBLE_EQ(headerless.points[1].x, 2.0);
}

TEST(TrajectoryCsvTest, BadInputNamesTheFileAndLine) {
  EXPECT_EQ(ErrorOf("# x_m,y_m\n0,0\n1,zero\n1,1\n"),
            "line.csv:3: column 2 is not a number: 'zero'");
  EXPECT_EQ(ErrorOf("# x_m,z_m\n0,0\n1,0\n1,1\n"), "line.csv: the header has no 'y_m' column");
  EXPECT_EQ(ErrorOf("0,0\n1,nan\n1,1\n"), "line.csv:2: x_m and y_m must be finite");
  EXPECT_EQ(ErrorOf("0,0\n1,1\n"), "line.csv: a closed line needs at least 3 points, found 2");
  EXPECT_EQ(ErrorOf("0\n1\n2\n"), "line.csv:1: needs at least 2 columns (x_m, y_m)");
}

}  // namespace
}  // namespace slipstream
