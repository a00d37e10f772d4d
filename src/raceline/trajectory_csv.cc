#include "raceline/trajectory_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/csv.h"
#include "common/input_error.h"
#include "common/text_file.h"

namespace slipstream {
namespace {

// The delimiter of the first data row: ';' if it has one, else ','. Comment lines do not decide:
// TUM's traj_race_cl.csv opens with a run id and a hash before its '; '-separated header.
char DetectDelimiter(std::string_view text) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string_view::npos && line[first] != '#') {
      return line.find(';') != std::string_view::npos ? ';' : ',';
    }
    pos = end + 1;
  }
  return ',';
}

}  // namespace

double TumPsiFromYaw(double yaw) {
  constexpr double kPi = std::numbers::pi;
  double psi = std::fmod(yaw - 0.5 * kPi + kPi, 2.0 * kPi);
  if (psi < 0.0) psi += 2.0 * kPi;
  return psi - kPi;
}

std::string FormatTumTrajectory(const LineEvaluation& line) {
  std::string out = "# s_m; x_m; y_m; psi_rad; kappa_radpm; vx_mps; ax_mps2\n";
  for (std::size_t i = 0; i < line.s.size(); ++i) {
    out += fmt::format("{:.7f}; {:.7f}; {:.7f}; {:.7f}; {:.7f}; {:.7f}; {:.7f}\n", line.s[i],
                       line.position[i].x, line.position[i].y, TumPsiFromYaw(line.heading[i]),
                       line.curvature[i], line.speed[i], line.acceleration[i]);
  }
  return out;
}

LineCsv ParseLineCsv(std::string_view text, const std::string& name) {
  const CsvTable table = ParseNumericCsv(text, name, {.delimiter = DetectDelimiter(text)});
  std::size_t x_column = 0, y_column = 1;
  if (!table.header.empty()) {
    const auto find = [&](const char* column) {
      const auto it = std::find(table.header.begin(), table.header.end(), column);
      if (it == table.header.end()) {
        throw InputError(fmt::format("{}: the header has no '{}' column", name, column));
      }
      return static_cast<std::size_t>(it - table.header.begin());
    };
    x_column = find("x_m");
    y_column = find("y_m");
  }
  LineCsv line;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    if (row.size() <= std::max(x_column, y_column)) {
      throw InputError(fmt::format("{}:{}: needs at least {} columns (x_m, y_m)", name,
                                   table.lines[r], std::max(x_column, y_column) + 1));
    }
    const Vec2 p{row[x_column], row[y_column]};
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw InputError(fmt::format("{}:{}: x_m and y_m must be finite", name, table.lines[r]));
    }
    line.points.push_back(p);
    line.lines.push_back(table.lines[r]);
  }
  // TUM's traj_race_cl.csv repeats its first point as the last row (with s = the lap length): it
  // closes the loop, which a closed line does implicitly.
  if (line.points.size() > 1 && Distance(line.points.front(), line.points.back()) < 1e-9) {
    line.points.pop_back();
    line.lines.pop_back();
  }
  if (line.points.size() < 3) {
    throw InputError(fmt::format("{}: a closed line needs at least 3 points, found {}", name,
                                 line.points.size()));
  }
  return line;
}

LineCsv LoadLineCsv(const std::string& path) { return ParseLineCsv(ReadTextFile(path), path); }

}  // namespace slipstream
