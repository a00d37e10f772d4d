#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>

#include "common/input_error.h"
#include "io/vehicle_yaml.h"
#include "python/src/bindings.h"
#include "race/vehicle_limits.h"
#include "raceline/lap_time_search.h"
#include "raceline/line_evaluation.h"
#include "raceline/min_curvature.h"

namespace py = pybind11;

namespace slipstream::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The speed-profile limits `raceline` and `laptime` use (cli/line_output.cc's ProfileParams).
SpeedProfileParams Limits(const std::string& vehicle, bool ignore_banking,
                          double friction_exponent) {
  SpeedProfileParams p = SpeedProfileParamsOf(LoadVehicle(vehicle));
  p.use_banking = !ignore_banking;
  p.friction_exponent = friction_exponent;
  if (std::string error = Validate(p); !error.empty()) throw InputError(error);
  return p;
}

LineEvaluationOptions Evaluation(double spacing) {
  if (!(spacing >= 0.05 && spacing <= 50.0)) {
    throw InputError(fmt::format("spacing = {}: must be in [0.05, 50] m", spacing));
  }
  return {.spacing = spacing};
}

py::array_t<double> Values(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// A line's arrays and figures, the keys of slipstream.raceline.Line.
py::dict LineDict(const LineEvaluation& line) {
  py::dict d;
  std::vector<double> x, y;
  for (const Vec2& p : line.position) {
    x.push_back(p.x);
    y.push_back(p.y);
  }
  d["s"] = Values(line.s);
  d["x"] = Values(x);
  d["y"] = Values(y);
  d["heading"] = Values(line.heading);
  d["curvature"] = Values(line.curvature);
  d["speed"] = Values(line.speed);
  d["acceleration"] = Values(line.acceleration);
  d["track_s"] = Values(line.track_s);
  d["track_d"] = Values(line.track_d);
  d["lap_time"] = line.lap_time;
  d["length"] = line.length;
  d["max_abs_curvature"] = line.max_abs_curvature;
  d["min_edge_distance"] = line.min_edge_distance;
  return d;
}

py::dict Evaluate(const Track& track, const Array& xy, const std::string& vehicle, double spacing,
                  bool ignore_banking, double friction_exponent) {
  if (xy.ndim() != 2 || xy.shape(1) != 2) throw InputError("points: expected shape (n, 2)");
  std::vector<Vec2> points(static_cast<std::size_t>(xy.shape(0)));
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = {xy.data()[2 * i], xy.data()[2 * i + 1]};
  }
  const LineEvaluationOptions options = Evaluation(spacing);
  const SpeedProfileParams limits = Limits(vehicle, ignore_banking, friction_exponent);
  LineEvaluation line;
  {
    py::gil_scoped_release release;
    line = EvaluateLine(track, points, limits, options);
  }
  if (line.status != LineEvaluationStatus::kOk) throw InputError("line: " + line.message);
  return LineDict(line);
}

py::dict Optimize(const Track& track, const std::string& vehicle, const std::string& objective,
                  double step, double margin, double length_weight, double vehicle_width,
                  double spacing, bool ignore_banking, double friction_exponent) {
  const VehicleParams car = LoadVehicle(vehicle);
  MinCurvatureOptions options;
  options.step = step;
  options.safety_margin = margin;
  options.vehicle_width = vehicle_width > 0.0 ? vehicle_width : car.width;
  options.length_weight = length_weight;
  if (std::string error = Validate(options); !error.empty()) throw InputError(error);
  if (objective != "lap-time" && objective != "min-curvature") {
    throw InputError("objective = '" + objective + "': must be lap-time or min-curvature");
  }
  const SpeedProfileParams limits = Limits(vehicle, ignore_banking, friction_exponent);
  const LineEvaluationOptions evaluation = Evaluation(spacing);
  LineEvaluation line;
  double weight = length_weight, solve_time = 0.0;
  {
    py::gil_scoped_release release;
    if (objective == "lap-time") {
      LapTimeSearchResult found = SearchLapTimeBlend(track, options, limits, {}, evaluation);
      if (!found.ok) throw InputError(fmt::format("track '{}': {}", track.name(), found.message));
      line = std::move(found.evaluation);
      weight = found.length_weight;
      solve_time = found.solve_time;
    } else {
      const MinCurvatureResult result = OptimizeMinimumCurvature(track, options);
      if (result.status == MinCurvatureStatus::kTrackTooNarrow ||
          result.status == MinCurvatureStatus::kInvalidOptions) {
        throw InputError(result.message);
      }
      if (result.status == MinCurvatureStatus::kSolverFailed) {
        throw std::runtime_error("raceline optimization failed: " + result.message);
      }
      line = EvaluateLine(track, result.points, limits, evaluation);
      solve_time = result.solve_time;
      if (line.status != LineEvaluationStatus::kOk) {
        throw InputError(
            fmt::format("track '{}': the optimized line: {}", track.name(), line.message));
      }
    }
  }
  py::dict d = LineDict(line);
  d["length_weight"] = weight;
  d["solve_time"] = solve_time;
  return d;
}

}  // namespace

void BindRaceline(py::module_& m) {
  m.def("evaluate_line", &Evaluate, py::arg("track"), py::arg("points"),
        py::arg("vehicle") = "builtin:dallara-av21", py::arg("spacing") = 1.0,
        py::arg("ignore_banking") = false, py::arg("friction_exponent") = 2.0);
  m.def("optimize_raceline", &Optimize, py::arg("track"),
        py::arg("vehicle") = "builtin:dallara-av21", py::arg("objective") = "lap-time",
        py::arg("step") = 3.0, py::arg("margin") = 0.5, py::arg("length_weight") = 0.0,
        py::arg("vehicle_width") = 0.0, py::arg("spacing") = 1.0, py::arg("ignore_banking") = false,
        py::arg("friction_exponent") = 2.0);
}

}  // namespace slipstream::python
