#include "io/ggv_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/input_error.h"

namespace slipstream {
namespace {

GgvEnvelope Small() {
  GgvEnvelope e;
  e.speeds = {0.0, 20.0, 48.0};
  e.banks = {0.0, 0.16};
  e.lateral_ratios = {0.0, 0.5, 1.0};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      e.lateral_max.push_back(4.8 + 0.1 * static_cast<double>(i) +
                              0.1 / 3.0 * static_cast<double>(j));
      for (std::size_t k = 0; k < 3; ++k) {
        e.accel_max.push_back(2.0 - static_cast<double>(k) / 7.0);
        e.accel_min.push_back(-5.0 + static_cast<double>(k) * std::sqrt(2.0));
      }
    }
  }
  return e;
}

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GgvCsvTest, EnvelopeRoundTripsBitForBit) {
  const GgvEnvelope e = Small();
  const std::string text = FormatEnvelopeCsv(e);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "# speed_mps,bank_rad,lateral_ratio,lateral_max_mps2,accel_max_mps2,accel_min_mps2");
  const GgvEnvelope back = ParseEnvelopeCsv(text, "env.csv");
  EXPECT_EQ(back.speeds, e.speeds);
  EXPECT_EQ(back.banks, e.banks);
  EXPECT_EQ(back.lateral_ratios, e.lateral_ratios);
  EXPECT_EQ(back.lateral_max, e.lateral_max);
  EXPECT_EQ(back.accel_max, e.accel_max);
  EXPECT_EQ(back.accel_min, e.accel_min);
}

TEST(GgvCsvTest, EnvelopeErrorsNameTheFileLineAndRule) {
  const std::string good = FormatEnvelopeCsv(Small());
  std::string swapped = good;  // rows 2 and 3 (ratios 0 and 0.5 of the first cell) exchanged
  const std::size_t a = swapped.find('\n') + 1, b = swapped.find('\n', a) + 1,
                    c = swapped.find('\n', b) + 1;
  swapped = swapped.substr(0, a) + swapped.substr(b, c - b) + swapped.substr(a, b - a) +
            swapped.substr(c);
  EXPECT_EQ(Message([&] { ParseEnvelopeCsv(swapped, "env.csv"); }),
            "env.csv:3: lateral_ratio must ascend within each speed and bank");
  EXPECT_EQ(Message([&] { ParseEnvelopeCsv("# speed_mps,bank_rad\n0,0\n", "env.csv"); }),
            "env.csv: no column 'lateral_ratio'");
  std::string nan = good;
  nan.replace(nan.find("\n0,0,0,4.8") + 1, 9, "0,0,0,nan");
  EXPECT_EQ(Message([&] { ParseEnvelopeCsv(nan, "env.csv"); }), "env.csv:2: a value is not finite");
  std::string dropped = good.substr(0, good.rfind('\n', good.size() - 2) + 1);
  EXPECT_EQ(Message([&] { ParseEnvelopeCsv(dropped, "env.csv"); }),
            "env.csv: 17 rows are not speeds x 2 banks x 3 ratios");
}

TEST(GgvCsvTest, TumFilesWithTumsModel) {
  // TUM's shipped example: 12 m/s² both ways at every speed; machines 5.3 m/s².
  std::string ggv = "# v_mps,ax_max_mps2,ay_max_mps2\n",
              machines = "# v_mps,ax_max_machines_mps2\n";
  for (int v = 0; v <= 60; v += 4) {
    ggv += std::to_string(v) + ".0,12.0,12.0\n";
    machines += std::to_string(v) + ".0,5.3\n";
  }
  VehicleParams car;
  car.drag_area = 0.0;
  car.rolling_resistance = 0.0;
  const GgvEnvelope e = ParseTumGgv(ggv, "ggv.csv", machines, "ax_max_machines.csv", car, 1.0);
  EXPECT_DOUBLE_EQ(e.LateralMax(30.0, 0.0), 12.0);
  EXPECT_DOUBLE_EQ(e.Longitudinal(30.0, 0.0, 0.0).max, 5.3);  // the machines' limit
  EXPECT_DOUBLE_EQ(e.Longitudinal(30.0, 0.0, 0.0).min, -12.0);
  EXPECT_DOUBLE_EQ(e.Longitudinal(30.0, 0.0, 0.5).min, -6.0);  // the diamond, e = 1
  // And our own written as TUM's: ay_max the flat steady limit; braking less the drag.
  const TumGgvFiles files = FormatTumGgv(e, car);
  EXPECT_EQ(files.ggv.substr(0, files.ggv.find('\n')), "# v_mps,ax_max_mps2,ay_max_mps2");
  const GgvEnvelope again =
      ParseTumGgv(files.ggv, "ggv.csv", files.ax_max_machines, "ax_max_machines.csv", car, 1.0);
  EXPECT_NEAR(again.LateralMax(30.0, 0.0), 12.0, 1e-6);
  EXPECT_NEAR(again.Longitudinal(30.0, 0.0, 0.0).min, -12.0, 1e-6);
}

TEST(GgvCsvTest, TumChecks) {
  VehicleParams car;
  const std::string machines = "# v_mps,ax_max_machines_mps2\n0,5\n10,5\n";
  EXPECT_EQ(Message([&] {
              ParseTumGgv("# v_mps,ax_max_mps2\n0,1\n10,1\n", "ggv.csv", machines, "m.csv", car);
            }),
            "ggv.csv:2: expected 3 columns");
  EXPECT_EQ(Message([&] {
              ParseTumGgv("# v_mps,ax_max_mps2,ay_max_mps2\n0,1,1\n10,60,1\n", "ggv.csv", machines,
                          "m.csv", car);
            }),
            "ggv.csv:3: accelerations must be in [0, 50]");
  EXPECT_EQ(Message([&] {
              ParseTumGgv("# v_mps,ax_max_mps2,ay_max_mps2\n10,1,1\n5,1,1\n", "ggv.csv", machines,
                          "m.csv", car);
            }),
            "ggv.csv:3: v_mps must ascend");
}

}  // namespace
}  // namespace slipstream
