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

// traj_race_cl.csv as global_racetrajectory_optimization's export_traj_race.py writes it: a run id
// (uuid4) and the SHA-1 of the ggv file as comment lines before the np.savetxt header, '; '
// between %.7f values, and the first point again as the last row with s = the lap length.
TEST(TrajectoryCsvTest, ReadsTrajRaceClAsTumsToolWritesIt) {
  const std::string text =
      "# 6b1c3f0e-2d5a-4c8b-9e7f-0a1b2c3d4e5f\n"
      "# da39a3ee5e6b4b0d3255bfef95601890afd80709\n"
      "# s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2\n"
      "0.0000000; 10.0000000; 0.0000000; 0.0000000; 0.1000000; 20.0000000; 0.0000000\n"
      "15.7079633; 0.0000000; 10.0000000; 1.5707963; 0.1000000; 20.0000000; 0.0000000\n"
      "31.4159265; -10.0000000; 0.0000000; -3.1415927; 0.1000000; 20.0000000; 0.0000000\n"
      "47.1238898; 0.0000000; -10.0000000; -1.5707963; 0.1000000; 20.0000000; 0.0000000\n"
      "62.8318531; 10.0000000; 0.0000000; 0.0000000; 0.1000000; 20.0000000; 0.0000000\n";
  const LineCsv read = ParseLineCsv(text, "traj_race_cl.csv");
  ASSERT_EQ(read.points.size(), 4u);  // the repeated closing row is dropped
  EXPECT_DOUBLE_EQ(read.points[1].y, 10.0);
  EXPECT_DOUBLE_EQ(read.points[3].y, -10.0);
  EXPECT_EQ(read.lines.front(), 4);
  EXPECT_EQ(read.lines.back(), 7);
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
