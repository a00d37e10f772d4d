// `slipstream ggv`: the car's g-g-v envelope from its vehicle file, by quasi-steady-state analysis
// of the simulator's single-track model (sim/steady_state.h), printed against the point mass the
// planner used before it, and written as our full table and as TUM's ggv.csv /
// ax_max_machines.csv (io/ggv_csv.h, docs/vehicle-envelope.md).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/input_error.h"
#include "common/text_file.h"
#include "io/ggv_csv.h"
#include "io/vehicle_yaml.h"
#include "race/vehicle_limits.h"
#include "sim/steady_state.h"

namespace slipstream::cli {
namespace {

struct GgvState {
  std::string vehicle = "builtin:dallara-av21";
  std::string out;
  std::string tum_dir;
  double speed_step = 2.0;
  bool json = false;
};

// The point mass's steady lateral limit at a speed on a bank toward the turn's inside: the
// largest v²/R it holds there (bisection on the curvature).
double PointMassLateral(const SpeedProfileParams& p, double speed, double bank) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double k = 0.5 * (lo + hi);
    (LateralSpeedLimit({1.0, k, -bank, 0.0}, p) >= speed ? lo : hi) = k;
  }
  return lo * speed * speed;
}

int Run(const GgvState& s) {
  const VehicleParams vehicle = LoadVehicle(s.vehicle);
  GgvGrid grid;
  grid.speed_step = s.speed_step;
  const auto t0 = std::chrono::steady_clock::now();
  const GgvEnvelope e = ComputeGgvEnvelope(vehicle, grid);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!s.out.empty()) WriteTextFile(s.out, FormatEnvelopeCsv(e));
  if (!s.tum_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(s.tum_dir, error);
    if (error) throw InputError(fmt::format("--tum-dir {}: {}", s.tum_dir, error.message()));
    const TumGgvFiles tum = FormatTumGgv(e, vehicle);
    WriteTextFile((std::filesystem::path(s.tum_dir) / "ggv.csv").string(), tum.ggv);
    WriteTextFile((std::filesystem::path(s.tum_dir) / "ax_max_machines.csv").string(),
                  tum.ax_max_machines);
  }
  const SpeedProfileParams point_mass = SpeedProfileParamsOf(vehicle);
  constexpr double kImsBank = 0.16;  // IMS's turns, 9.2°
  if (s.json) {
    nlohmann::ordered_json j;
    j["vehicle"] = s.vehicle;
    j["computeTime"] = seconds;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (double v : e.speeds) {
      const GgvEnvelope::Range straight = e.Longitudinal(v, 0.0, 0.0);
      rows.push_back({{"speed", v},
                      {"lateralMaxFlat", e.LateralMax(v, 0.0)},
                      {"lateralMaxBanked", e.LateralMax(v, kImsBank)},
                      {"pointMassLateralFlat", PointMassLateral(point_mass, std::max(v, 1.0), 0.0)},
                      {"accelMax", straight.max},
                      {"accelMin", straight.min}});
    }
    j["speeds"] = rows;
    fmt::print("{}\n", j.dump(2));
    return 0;
  }
  fmt::print("g-g-v envelope of {} (single-track model, quasi-steady state; {:.2f} s)\n", s.vehicle,
             seconds);
  fmt::print("{:>7} | {:>9} {:>9} {:>8} | {:>9} {:>9} | {:>9} {:>9}\n", "speed", "a_y flat",
             "a_y 9.2°", "/ point", "a_x max", "a_x min", "a_x max", "a_x min");
  fmt::print("{:>7} | {:>9} {:>9} {:>8} | {:>19} | {:>19}\n", "m/s", "m/s²", "m/s²", "mass",
             "straight, m/s²", "at 0.9 a_y, m/s²");
  for (double v : e.speeds) {
    if (v < 10.0) continue;
    const double flat = e.LateralMax(v, 0.0);
    const GgvEnvelope::Range straight = e.Longitudinal(v, 0.0, 0.0);
    const GgvEnvelope::Range cornering = e.Longitudinal(v, 0.0, 0.9);
    fmt::print("{:7.1f} | {:9.3f} {:9.3f} {:8.3f} | {:9.3f} {:9.3f} | {:9.3f} {:9.3f}\n", v, flat,
               e.LateralMax(v, kImsBank), flat / PointMassLateral(point_mass, v, 0.0), straight.max,
               straight.min, cornering.max, cornering.min);
  }
  if (!s.out.empty()) fmt::print("wrote {}\n", s.out);
  if (!s.tum_dir.empty())
    fmt::print("wrote {}/ggv.csv, {}/ax_max_machines.csv\n", s.tum_dir, s.tum_dir);
  return 0;
}

}  // namespace

Command AddGgvCommand(CLI::App& app) {
  auto state = std::make_shared<GgvState>();
  CLI::App* cmd = app.add_subcommand(
      "ggv",
      "The car's g-g-v envelope from its vehicle file: at each speed and bank, the largest "
      "centripetal acceleration the simulator's single-track model holds in a steady state "
      "(Pacejka tires, each axle's load and downforce, the side slip's drag, traction control), "
      "and the path accelerations it holds at each fraction of that. Printed against the point "
      "mass; written as the full table (--out) and as TUM's ggv.csv and ax_max_machines.csv "
      "(--tum-dir). The planner's profiles use it with planning.lines.speed_model: envelope; "
      "`laptime --envelope FILE` reads either format");
  cmd->add_option("--vehicle", state->vehicle, "vehicle YAML or builtin:dallara-av21 (default)");
  cmd->add_option("--out", state->out,
                  "write the full envelope table (docs/formats.md \"g-g-v envelope\") to this CSV");
  cmd->add_option("--tum-dir", state->tum_dir,
                  "write TUM's ggv.csv and ax_max_machines.csv into this directory (created)");
  cmd->add_option("--speed-step", state->speed_step, "m/s between the table's speeds (default 2)")
      ->check(CLI::Range(0.1, 48.0));
  cmd->add_flag("--json", state->json, "print the envelope per speed as JSON");
  return {cmd, [state] { return Run(*state); }};
}

}  // namespace slipstream::cli
