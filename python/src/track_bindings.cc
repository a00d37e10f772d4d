#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <string>

#include "common/input_error.h"
#include "python/src/bindings.h"
#include "track/builtin_tracks.h"
#include "track/lanelet2_map.h"
#include "track/tum_csv.h"

namespace py = pybind11;

namespace slipstream::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The built-in race map, a Lanelet2 map (.osm) or a TUM track CSV.
Track LoadTrack(const std::string& source, double knot_spacing, double centerline_tolerance) {
  const TrackBuildOptions build{.knot_spacing = knot_spacing,
                                .centerline_tolerance = centerline_tolerance};
  // The ranges of the CLI's --knot-spacing and --centerline-tolerance.
  if (!(knot_spacing > 0.0 && knot_spacing <= 100.0)) {
    throw InputError(fmt::format("knot_spacing = {}: must be in (0, 100] m", knot_spacing));
  }
  if (!(centerline_tolerance >= 0.0 && centerline_tolerance <= 100.0)) {
    throw InputError(
        fmt::format("centerline_tolerance = {}: must be in [0, 100] m", centerline_tolerance));
  }
  if (source.empty() || source == "builtin:ims") return LoadBuiltinImsTrack(build);
  if (!std::filesystem::is_regular_file(source)) {
    throw InputError(source +
                     ": no such file (a Lanelet2 .osm map, a TUM .csv track or "
                     "builtin:ims)");
  }
  if (std::filesystem::path(source).extension() == ".osm") {
    return LoadLanelet2Track(source, {}, build);
  }
  return LoadTumTrack(source, build);
}

// n × 2 points from an array of shape (2,) or (n, 2).
std::vector<Vec2> Points(const Array& xy, const char* name) {
  const bool one = xy.ndim() == 1 && xy.shape(0) == 2;
  if (!one && !(xy.ndim() == 2 && xy.shape(1) == 2)) {
    throw InputError(std::string(name) + ": expected shape (2,) or (n, 2)");
  }
  const py::ssize_t n = one ? 1 : xy.shape(0);
  std::vector<Vec2> out(static_cast<std::size_t>(n));
  const double* p = xy.data();
  for (py::ssize_t i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = {p[2 * i], p[2 * i + 1]};
  return out;
}

py::array_t<double> XY(const std::vector<Vec2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < points.size(); ++i) {
    p[2 * i] = points[i].x;
    p[2 * i + 1] = points[i].y;
  }
  return out;
}

// A per-knot quantity as an array.
template <typename F>
py::array_t<double> PerKnot(const Track& track, F value) {
  py::array_t<double> out(static_cast<py::ssize_t>(track.NumKnots()));
  double* p = out.mutable_data();
  for (std::size_t k = 0; k < track.NumKnots(); ++k) p[k] = value(k, track.KnotS(k));
  return out;
}

}  // namespace

void BindTrack(py::module_& m) {
  py::class_<Track>(m, "Track")
      .def_static("load", &LoadTrack, py::arg("source") = "builtin:ims",
                  py::arg("knot_spacing") = 1.0, py::arg("centerline_tolerance") = 0.2)
      .def_property_readonly("name", &Track::name)
      .def_property_readonly("length", &Track::Length)
      .def_property_readonly(
          "clockwise", [](const Track& t) { return t.Direction() == TrackDirection::kClockwise; })
      .def_property_readonly(
          "s", [](const Track& t) { return PerKnot(t, [](auto, double s) { return s; }); })
      .def_property_readonly("centerline",
                             [](const Track& t) {
                               std::vector<Vec2> p(t.NumKnots());
                               for (std::size_t k = 0; k < p.size(); ++k)
                                 p[k] = t.ToMap(t.KnotS(k), 0.0);
                               return XY(p);
                             })
      .def_property_readonly(
          "heading",
          [](const Track& t) { return PerKnot(t, [&](auto, double s) { return t.Heading(s); }); })
      .def_property_readonly(
          "curvature",
          [](const Track& t) { return PerKnot(t, [&](auto, double s) { return t.Curvature(s); }); })
      .def_property_readonly(
          "width_left",
          [](const Track& t) {
            return PerKnot(t, [&](std::size_t k, double) { return t.profile().width_left[k]; });
          })
      .def_property_readonly(
          "width_right",
          [](const Track& t) {
            return PerKnot(t, [&](std::size_t k, double) { return t.profile().width_right[k]; });
          })
      .def_property_readonly(
          "banking",
          [](const Track& t) {
            return PerKnot(t, [&](std::size_t k, double) { return t.profile().banking[k]; });
          })
      .def_property_readonly(
          "elevation",
          [](const Track& t) {
            return PerKnot(t, [&](std::size_t k, double) { return t.profile().elevation[k]; });
          })
      .def_property_readonly("left_boundary", [](const Track& t) { return XY(t.LeftBoundary()); })
      .def_property_readonly("right_boundary", [](const Track& t) { return XY(t.RightBoundary()); })
      .def(
          "to_frenet",
          [](const Track& t, const Array& xy) {
            const std::vector<Vec2> points = Points(xy, "xy");
            py::array_t<double> s(static_cast<py::ssize_t>(points.size()));
            py::array_t<double> d(static_cast<py::ssize_t>(points.size()));
            double *ps = s.mutable_data(), *pd = d.mutable_data();
            for (std::size_t i = 0; i < points.size(); ++i) {
              const FrenetPoint f = t.ToFrenet(points[i]);
              ps[i] = f.s;
              pd[i] = f.d;
            }
            return py::make_tuple(s, d);
          },
          py::arg("xy"))
      .def(
          "to_map",
          [](const Track& t, const Array& s, const Array& d) {
            if (s.ndim() != 1 || d.ndim() != 1 || s.shape(0) != d.shape(0)) {
              throw InputError("s, d: expected two 1-D arrays of the same length");
            }
            std::vector<Vec2> out(static_cast<std::size_t>(s.shape(0)));
            for (std::size_t i = 0; i < out.size(); ++i) out[i] = t.ToMap(s.data()[i], d.data()[i]);
            return XY(out);
          },
          py::arg("s"), py::arg("d"))
      .def(
          "contains",
          [](const Track& t, const Array& xy) {
            const std::vector<Vec2> points = Points(xy, "xy");
            py::array_t<bool> out(static_cast<py::ssize_t>(points.size()));
            for (std::size_t i = 0; i < points.size(); ++i)
              out.mutable_data()[i] = t.Contains(points[i]);
            return out;
          },
          py::arg("xy"))
      .def("__repr__", [](const Track& t) {
        return "<slipstream.Track '" + t.name() + "', " + std::to_string(t.Length()) + " m>";
      });
}

}  // namespace slipstream::python
