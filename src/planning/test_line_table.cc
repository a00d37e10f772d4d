#include "planning/test_line_table.h"

#include <cmath>

namespace slipstream::fixtures {

LineTable StraightLineTable(const StraightTableSpec& spec) {
  LineTable t;
  t.length = spec.length;
  t.spacing = 1.0;
  const auto n = static_cast<std::size_t>(std::round(spec.length));
  t.center.resize(n);
  for (std::size_t k = 0; k < n; ++k) t.center[k] = {static_cast<double>(k), 0.0};
  t.heading.assign(n, 0.0);
  t.curvature.assign(n, 0.0);
  t.width_left.assign(n, spec.width);
  t.width_right.assign(n, spec.width);
  t.banking.assign(n, 0.0);
  t.grade.assign(n, 0.0);
  for (std::size_t line = 0; line < 4; ++line) {
    t.d[line].assign(n, spec.offsets[line]);
    t.speed[line].assign(n, spec.speeds[line]);
    t.line_curvature[line].assign(n, 0.0);
    t.lap_time[line] = spec.length / spec.speeds[line];
  }
  return t;
}

}  // namespace slipstream::fixtures
