// A line's CSV (raceline/trajectory_csv.h): TUM's racelines, TUM's race trajectory (';'), any
// table with x_m and y_m columns.
#include <cmath>
#include <string>

#include "fuzz_invariants.h"
#include "raceline/trajectory_csv.h"

using namespace slipstream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ParseOrReject([&] {
    const LineCsv line = ParseLineCsv(fuzz::AsText(data, size), std::string(fuzz::kInputName));
    fuzz::Require(line.points.size() >= 3, "ParseLineCsv gave fewer than 3 points");
    fuzz::Require(line.lines.size() == line.points.size(),
                  "ParseLineCsv: one source line per point");
    for (std::size_t i = 0; i < line.points.size(); ++i) {
      fuzz::Require(std::isfinite(line.points[i].x) && std::isfinite(line.points[i].y),
                    "ParseLineCsv gave a non-finite point");
      fuzz::Require(line.lines[i] >= 1 && (i == 0 || line.lines[i] > line.lines[i - 1]),
                    "ParseLineCsv's source lines are not increasing from 1");
    }
  });
  return 0;
}
