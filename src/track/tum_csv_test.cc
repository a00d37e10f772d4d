#include "track/tum_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "common/input_error.h"
#include "common/text_file.h"
#include "geometry/polyline.h"

namespace slipstream {
namespace {

const std::string kShared = std::string(SLIPSTREAM_SOURCE_DIR) + "/../shared/data";

std::string ErrorOf(const std::string& text) {
  try {
    BuildTrack(ParseTumTrack(text, "t.csv"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct SharedTrack {
  const char* file;
  double length;  // m, our lap length (TUM's own centerline lengths agree within 0.1 %)
};

class SharedTracks : public testing::TestWithParam<SharedTrack> {};

TEST_P(SharedTracks, LoadsAndRoundTripsTheBoundaries) {
  const std::string path = kShared + "/" + GetParam().file;
  const Track track = LoadTumTrack(path);
  EXPECT_NEAR(track.Length(), GetParam().length, 0.002 * GetParam().length);
  // Every data point's boundary points are where the data says (widths survive the smoothing).
  const CenterlineSource source = ParseTumTrack(ReadTextFile(path), path);
  double s_hint = track.ToFrenet(source.points[0]).s;
  for (std::size_t i = 0; i < source.points.size(); ++i) {
    const FrenetPoint f = track.ToFrenet(source.points[i], s_hint);
    s_hint = f.s;
    EXPECT_LT(std::abs(f.d), 0.21) << i;  // the smoothing tolerance
    // Within what the 1 m knots' linear interpolation cuts off where TUM's widths jump.
    EXPECT_NEAR(track.WidthLeft(f.s) - f.d, source.width_left[i], 0.15) << path << " point " << i;
    EXPECT_NEAR(track.WidthRight(f.s) + f.d, source.width_right[i], 0.15) << path << " point " << i;
  }
  EXPECT_FALSE(FindIntersection(track.LeftBoundary(), track.RightBoundary()));
}

INSTANTIATE_TEST_SUITE_P(Tum, SharedTracks,
                         testing::Values(SharedTrack{"tracks/tracks/Budapest.csv", 4377.1},
                                         SharedTrack{"tracks/tracks/Catalunya.csv", 4650.1},
                                         SharedTrack{"tracks/tracks/IMS.csv", 4022.2},
                                         SharedTrack{"tracks/tracks/Monza.csv", 5790.3},
                                         SharedTrack{"tracks/tracks/Silverstone.csv", 5887.0},
                                         SharedTrack{"tracks/tracks/Spa.csv", 7000.5},
                                         SharedTrack{"ims/IMS_2d_centerline_banking.csv", 4068.2}));

TEST(TumCsv, BankingColumnIsRead) {
  const Track track = LoadTumTrack(kShared + "/ims/IMS_2d_centerline_banking.csv");
  double min_bank = 0.0;
  for (double b : track.profile().banking) min_bank = std::min(min_bank, b);
  EXPECT_NEAR(min_bank, -0.1634, 2e-3);  // TUM's file: -0.16336 rad in the turns
}

TEST(TumCsv, MidpointIMSCenterlineFoldsAtTheApronUnlessSmoothedMore) {
  // shared/data/ims/ims_centerline_tum_format.csv is the plain midline of the race map, which
  // jogs sideways where the lanelet spreads over the apron: rejected at 0.2 m of smoothing, and
  // loaded with the defaults, which smooth it to 0.5 m and say why.
  const std::string path = kShared + "/ims/ims_centerline_tum_format.csv";
  try {
    LoadTumTrack(path, {.max_centerline_tolerance = 0.0});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("normals cross at s = "), std::string::npos) << e.what();
  }
  const Track track = LoadTumTrack(path);
  EXPECT_NEAR(track.Length(), 4077.0, 5.0);
  EXPECT_DOUBLE_EQ(track.build_report().centerline_tolerance, 0.5);
  EXPECT_EQ(
      track.build_report().smoothing_raised_because.rfind("with 0.20 m: normals cross at s = ", 0),
      0u)
      << track.build_report().smoothing_raised_because;
}

TEST(TumCsv, ExportReadsBack) {
  const Track track = LoadTumTrack(kShared + "/tracks/tracks/Monza.csv");
  const Track again =
      BuildTrack(ParseTumTrack(FormatTumTrack(track), "export.csv"), {.centerline_tolerance = 0.0});
  EXPECT_NEAR(again.Length(), track.Length(), 0.01);
  for (double s = 0.0; s < track.Length(); s += 97.0) {
    const FrenetPoint f = again.ToFrenet(track.ToMap(s, 0.0));
    EXPECT_NEAR(f.d, 0.0, 1e-3);
    EXPECT_NEAR(again.WidthLeft(f.s), track.WidthLeft(s), 1e-3);
  }
}

TEST(TumCsv, MalformedRowNamesTheLine) {
  EXPECT_EQ(ErrorOf("# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,1,1\n1,0,1\n"),
            "t.csv:3: 3 columns, but the first row (line 2) has 4");
  EXPECT_EQ(ErrorOf("0,0,1,1\n1,zero,1,1\n"), "t.csv:2: column 2 is not a number: 'zero'");
}

TEST(TumCsv, WrongColumnCount) {
  EXPECT_EQ(ErrorOf("0,0,1\n1,0,1\n"),
            "t.csv:1: 3 columns; a TUM track has x_m,y_m,w_tr_right_m,w_tr_left_m and optionally "
            "banking_rad");
}

TEST(TumCsv, NanAndNegativeWidth) {
  EXPECT_EQ(ErrorOf("0,0,1,1\n10,0,nan,1\n10,10,1,1\n0,10,1,1\n"),
            "t.csv: line 2: values must be finite (no NaN or inf)");
  EXPECT_EQ(ErrorOf("0,0,1,1\n10,0,-1,1\n10,10,1,1\n0,10,1,1\n"),
            "t.csv: line 2: widths must be > 0, got right -1 and left 1");
}

TEST(TumCsv, EmptyFile) {
  EXPECT_EQ(ErrorOf("# x_m,y_m,w_tr_right_m,w_tr_left_m\n"),
            "t.csv: no data rows (expected x_m,y_m,w_tr_right_m,w_tr_left_m)");
}

TEST(TumCsv, MissingFile) { EXPECT_THROW(LoadTumTrack("/nonexistent.csv"), InputError); }

}  // namespace
}  // namespace slipstream
