#include "io/ggv_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/csv.h"
#include "common/input_error.h"

namespace slipstream {
namespace {

constexpr double kGravity = 9.81;

std::size_t Column(const CsvTable& table, const std::string& name, const std::string& file) {
  const auto it = std::find(table.header.begin(), table.header.end(), name);
  if (it == table.header.end()) throw InputError(fmt::format("{}: no column '{}'", file, name));
  return static_cast<std::size_t>(it - table.header.begin());
}

[[noreturn]] void Fail(const std::string& file, int line, const std::string& rule) {
  throw InputError(fmt::format("{}:{}: {}", file, line, rule));
}

// The drag and rolling resistance of the car going straight at v, per unit mass.
double Resistance(const VehicleParams& p, double v) {
  const double aero = 0.5 * p.air_density * v * v;
  const double load = p.mass * kGravity + aero * (p.downforce_front + p.downforce_rear);
  return (aero * p.drag_area + p.rolling_resistance * load) / p.mass;
}

}  // namespace

std::string FormatEnvelopeCsv(const GgvEnvelope& e) {
  std::string out =
      "# speed_mps,bank_rad,lateral_ratio,lateral_max_mps2,accel_max_mps2,accel_min_mps2\n";
  const std::size_t nb = e.banks.size(), nr = e.lateral_ratios.size();
  for (std::size_t i = 0; i < e.speeds.size(); ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      for (std::size_t k = 0; k < nr; ++k) {
        const std::size_t at = (i * nb + j) * nr + k;
        out += fmt::format("{},{},{},{},{},{}\n", e.speeds[i], e.banks[j], e.lateral_ratios[k],
                           e.lateral_max[i * nb + j], e.accel_max[at], e.accel_min[at]);
      }
    }
  }
  return out;
}

GgvEnvelope ParseEnvelopeCsv(std::string_view text, const std::string& name) {
  const CsvTable t = ParseNumericCsv(text, name);
  const std::size_t cs = Column(t, "speed_mps", name), cb = Column(t, "bank_rad", name),
                    cr = Column(t, "lateral_ratio", name), cl = Column(t, "lateral_max_mps2", name),
                    cx = Column(t, "accel_max_mps2", name), cn = Column(t, "accel_min_mps2", name);
  if (t.rows.empty()) throw InputError(name + ": no rows");
  if (t.rows.front().size() != t.header.size()) {
    Fail(name, t.lines.front(),
         fmt::format("{} values for the header's {} columns", t.rows.front().size(),
                     t.header.size()));
  }
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    for (double v : t.rows[i]) {
      if (!std::isfinite(v)) Fail(name, t.lines[i], "a value is not finite");
    }
  }
  // The grid from the order of first appearance: speeds change slowest, ratios fastest.
  GgvEnvelope e;
  const auto& first = t.rows.front();
  for (const auto& row : t.rows) {
    if (row[cs] != first[cs] || row[cb] != first[cb]) break;
    e.lateral_ratios.push_back(row[cr]);
  }
  const std::size_t nr = e.lateral_ratios.size();
  for (std::size_t k = 1; k < nr; ++k) {
    if (!(e.lateral_ratios[k] > e.lateral_ratios[k - 1])) {
      Fail(name, t.lines[k], "lateral_ratio must ascend within each speed and bank");
    }
  }
  for (std::size_t i = 0; i < t.rows.size(); i += nr) {
    if (t.rows[i][cs] != first[cs]) break;
    if (!e.banks.empty() && !(t.rows[i][cb] > e.banks.back())) {
      Fail(name, t.lines[i], "bank_rad must ascend within each speed");
    }
    e.banks.push_back(t.rows[i][cb]);
  }
  const std::size_t nb = e.banks.size();
  if (t.rows.size() % (nb * nr) != 0) {
    throw InputError(fmt::format("{}: {} rows are not speeds x {} banks x {} ratios", name,
                                 t.rows.size(), nb, nr));
  }
  const std::size_t ns = t.rows.size() / (nb * nr);
  for (std::size_t i = 0; i < ns; ++i) e.speeds.push_back(t.rows[i * nb * nr][cs]);
  for (std::size_t i = 0; i < ns; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      for (std::size_t k = 0; k < nr; ++k) {
        const std::size_t at = (i * nb + j) * nr + k;
        const auto& row = t.rows[at];
        if (row[cs] != e.speeds[i] || row[cb] != e.banks[j] || row[cr] != e.lateral_ratios[k]) {
          Fail(name, t.lines[at],
               fmt::format("expected speed {}, bank {}, ratio {} (the full grid, speeds slowest, "
                           "ratios fastest)",
                           e.speeds[i], e.banks[j], e.lateral_ratios[k]));
        }
        if (k == 0) {
          e.lateral_max.push_back(row[cl]);
        } else if (row[cl] != e.lateral_max.back()) {
          Fail(name, t.lines[at],
               "lateral_max_mps2 changes along the ratios of one speed and bank");
        }
        e.accel_max.push_back(row[cx]);
        e.accel_min.push_back(row[cn]);
      }
    }
  }
  const std::string invalid = Validate(e);
  if (!invalid.empty()) throw InputError(fmt::format("{}: {}", name, invalid));
  return e;
}

TumGgvFiles FormatTumGgv(const GgvEnvelope& e, const VehicleParams& vehicle) {
  TumGgvFiles out;
  out.ggv = "# v_mps,ax_max_mps2,ay_max_mps2\n";
  out.ax_max_machines = "# v_mps,ax_max_machines_mps2\n";
  // The flat road's slice (the bank nearest 0).
  std::size_t flat = 0;
  for (std::size_t j = 0; j < e.banks.size(); ++j) {
    if (std::abs(e.banks[j]) < std::abs(e.banks[flat])) flat = j;
  }
  for (double v : e.speeds) {
    const double braking = -e.Longitudinal(v, e.banks[flat], 0.0).min - Resistance(vehicle, v);
    const double machines =
        std::min(vehicle.max_drive_force, vehicle.max_power / std::max(v, 1.0)) / vehicle.mass;
    out.ggv += fmt::format("{:.6f},{:.6f},{:.6f}\n", v, std::clamp(braking, 0.0, 50.0),
                           std::clamp(e.LateralMax(v, e.banks[flat]), 0.0, 50.0));
    out.ax_max_machines += fmt::format("{:.6f},{:.6f}\n", v, std::clamp(machines, 0.0, 20.0));
  }
  return out;
}

GgvEnvelope ParseTumGgv(std::string_view ggv, const std::string& ggv_name,
                        std::string_view ax_max_machines, const std::string& machines_name,
                        const VehicleParams& vehicle, double exponent) {
  const auto read = [](std::string_view text, const std::string& name, std::size_t columns,
                       double max_accel) {
    const CsvTable t = ParseNumericCsv(text, name);
    if (t.rows.size() < 2) throw InputError(name + ": needs at least 2 rows");
    if (t.rows.front().size() != columns) {
      Fail(name, t.lines.front(), fmt::format("expected {} columns", columns));
    }
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const auto& row = t.rows[i];
      if (!std::isfinite(row[0]) || row[0] < 0.0) Fail(name, t.lines[i], "v_mps must be >= 0");
      if (i > 0 && !(row[0] > t.rows[i - 1][0])) {
        Fail(name, t.lines[i], "v_mps must ascend");
      }
      for (std::size_t c = 1; c < columns; ++c) {
        if (!(row[c] >= 0.0 && row[c] <= max_accel)) {
          Fail(name, t.lines[i], fmt::format("accelerations must be in [0, {}]", max_accel));
        }
      }
    }
    return t;
  };
  if (!(exponent >= 1.0 && exponent <= 10.0)) throw InputError("exponent: must be in [1, 10]");
  const CsvTable g = read(ggv, ggv_name, 3, 50.0);
  const CsvTable m = read(ax_max_machines, machines_name, 2, 20.0);
  const auto machines_at = [&](double v) {
    const auto& rows = m.rows;
    if (v <= rows.front()[0]) return rows.front()[1];
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (v <= rows[i][0]) {
        const double w = (v - rows[i - 1][0]) / (rows[i][0] - rows[i - 1][0]);
        return rows[i - 1][1] + w * (rows[i][1] - rows[i - 1][1]);
      }
    }
    return rows.back()[1];
  };
  GgvEnvelope e;
  e.banks = {0.0};
  for (int k = 0; k <= 20; ++k) e.lateral_ratios.push_back(k / 20.0);
  for (const auto& row : g.rows) {
    const double v = row[0], ax = row[1], ay = row[2];
    e.speeds.push_back(v);
    e.lateral_max.push_back(ay);
    for (double r : e.lateral_ratios) {
      const double tires =
          ax * std::pow(std::max(0.0, 1.0 - std::pow(r, exponent)), 1.0 / exponent);
      const double resistance = Resistance(vehicle, v);
      e.accel_max.push_back(std::min(tires, machines_at(v)) - resistance);
      e.accel_min.push_back(std::min(-tires - resistance, e.accel_max.back()));
    }
  }
  const std::string invalid = Validate(e);
  if (!invalid.empty()) throw InputError(fmt::format("{}: {}", ggv_name, invalid));
  return e;
}

}  // namespace slipstream
