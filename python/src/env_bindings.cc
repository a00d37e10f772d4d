#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "common/input_error.h"
#include "python/src/bindings.h"
#include "race/race_env.h"
#include "race/score_json.h"
#include "race/vector_env.h"
#include "sim/centerline_driver.h"

namespace py = pybind11;

namespace slipstream::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The order of the odometry observation (docs/python.md).
constexpr int kOdometrySize = 6;  // x, y, yaw, linear_x, linear_y, angular_z

void FillOdometry(const msgs::Odometry& o, double* p) {
  p[0] = o.x;
  p[1] = o.y;
  p[2] = o.yaw;
  p[3] = o.linear_x;
  p[4] = o.linear_y;
  p[5] = o.angular_z;
}

// The newest scan's points as a structured array viewing the scan itself (no copy): the array
// keeps the scan alive, so it stays valid after later steps.
py::array LidarView(const RaceEnv& env) {
  auto scan = new std::shared_ptr<const msgs::PointCloud>(env.lidar_shared());
  py::capsule owner(
      scan, [](void* p) { delete static_cast<std::shared_ptr<const msgs::PointCloud>*>(p); });
  const std::vector<msgs::LidarPoint>& points = (*scan)->points;
  py::array_t<msgs::LidarPoint> view(static_cast<py::ssize_t>(points.size()), points.data(), owner);
  // Read-only: it is the simulator's scan.
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

py::dict Observation(const RaceEnv& env) {
  py::dict obs;
  py::array_t<double> odometry(kOdometrySize);
  FillOdometry(env.odometry(), odometry.mutable_data());
  obs["odometry"] = odometry;
  if (env.has_lidar()) obs["lidar"] = LidarView(env);
  if (env.perception()) {
    const std::array<int, 3> counts = env.lane_counts();
    const std::array<bool, 3> occupied = env.lane_occupied();
    obs["lane_counts"] = py::array_t<std::int32_t>(
        3, std::array<std::int32_t, 3>{counts[0], counts[1], counts[2]}.data());
    obs["lane_occupied"] = py::array_t<bool>(3, occupied.data());
  }
  return obs;
}

py::object ScoreDict(const RaceEnv& env) {
  // Kept for the process (never destroyed: a static's destructor would run after the
  // interpreter's finalization).
  static const py::object* loads = new py::object(py::module_::import("json").attr("loads"));
  return (*loads)(ScoreJson(env.Score()).dump());
}

py::dict Info(const RaceEnv& env, bool done) {
  py::dict info;
  info["time"] = env.time();
  info["progress"] = env.progress();
  info["lidar_new"] = env.lidar_new();
  info["seed"] = env.seed();
  if (done) info["score"] = ScoreDict(env);
  return info;
}

RaceEnvAction ParseAction(const py::handle& action) {
  const Array a = Array::ensure(action);
  if (!a || a.size() != 2) {
    throw InputError("action: expected 2 numbers (acceleration m/s^2, steering_angle rad)");
  }
  return {a.data()[0], a.data()[1]};
}

std::optional<std::uint64_t> Seed(const py::object& seed) {
  if (seed.is_none()) return std::nullopt;
  const long long value = seed.cast<long long>();
  if (value < 0) throw InputError("seed: must be >= 0");
  return static_cast<std::uint64_t>(value);
}

RaceEnvOptions Options(const std::string& scenario, const std::string& yaml,
                       const std::string& config, const std::string& lidar, bool perception,
                       bool no_npcs, double progress_weight, double penalty_weight) {
  RaceEnvOptions o;
  o.scenario = scenario;
  o.scenario_yaml = yaml;
  o.config = ConfigFile(config);
  o.lidar = lidar;
  o.perception = perception;
  o.no_npcs = no_npcs;
  o.reward = {progress_weight, penalty_weight};
  return o;
}

py::array_t<double> Bound(const RaceEnvAction& a) {
  py::array_t<double> out(2);
  out.mutable_data()[0] = a.acceleration;
  out.mutable_data()[1] = a.steering_angle;
  return out;
}

// A lap of the simulator's test driver through the environment: the actions a benchmark replays.
py::array_t<double> CenterlineActions(RaceEnv& env, std::uint64_t seed) {
  std::vector<RaceEnvAction> actions;
  {
    py::gil_scoped_release release;
    env.Reset(seed);
    CenterlineDriver driver(env.track(), {}, env.scenario().vehicle.Wheelbase());
    while (!env.Done()) {
      const msgs::ControlCommand c = driver.Drive(env.odometry());
      const RaceEnvAction a = env.Clamp({c.acceleration, c.steering_angle});
      env.Step(a);
      actions.push_back(a);
    }
  }
  py::array_t<double> out({static_cast<py::ssize_t>(actions.size()), py::ssize_t{2}});
  for (std::size_t i = 0; i < actions.size(); ++i) {
    out.mutable_data()[2 * i] = actions[i].acceleration;
    out.mutable_data()[2 * i + 1] = actions[i].steering_angle;
  }
  return out;
}

// The benchmark's C++ loop: reset, then step through `actions` (until the race ends); the wall
// time of the steps, s.
double Replay(RaceEnv& env, const Array& actions, std::uint64_t seed) {
  if (actions.ndim() != 2 || actions.shape(1) != 2) throw InputError("actions: expected (n, 2)");
  py::gil_scoped_release release;
  env.Reset(seed);
  const auto t0 = std::chrono::steady_clock::now();
  for (py::ssize_t i = 0; i < actions.shape(0) && !env.Done(); ++i) {
    env.Step({actions.data()[2 * i], actions.data()[2 * i + 1]});
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The batched observation of a vector env.
py::dict VectorObservation(const VectorRaceEnv& vec) {
  const auto n = static_cast<py::ssize_t>(vec.size());
  py::dict obs;
  py::array_t<double> odometry({n, py::ssize_t{kOdometrySize}});
  for (int i = 0; i < vec.size(); ++i) {
    FillOdometry(vec.env(i).odometry(), odometry.mutable_data() + kOdometrySize * i);
  }
  obs["odometry"] = odometry;
  const RaceEnv& first = vec.env(0);
  if (first.has_lidar()) {
    py::tuple scans(n);
    for (int i = 0; i < vec.size(); ++i) scans[static_cast<std::size_t>(i)] = LidarView(vec.env(i));
    obs["lidar"] = scans;
  }
  if (first.perception()) {
    py::array_t<std::int32_t> counts({n, py::ssize_t{3}});
    py::array_t<bool> occupied({n, py::ssize_t{3}});
    for (int i = 0; i < vec.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        counts.mutable_data()[3 * i + k] = vec.env(i).lane_counts()[static_cast<std::size_t>(k)];
        occupied.mutable_data()[3 * i + k] =
            vec.env(i).lane_occupied()[static_cast<std::size_t>(k)];
      }
    }
    obs["lane_counts"] = counts;
    obs["lane_occupied"] = occupied;
  }
  return obs;
}

py::dict VectorInfo(const VectorRaceEnv& vec, const std::vector<std::uint8_t>* reset,
                    const std::vector<RaceEnvStep>* steps) {
  const auto n = static_cast<py::ssize_t>(vec.size());
  py::array_t<double> time(n), progress(n);
  py::array_t<bool> lidar_new(n), was_reset(n);
  py::array_t<std::uint64_t> seed(n);
  py::list scores;
  for (int i = 0; i < vec.size(); ++i) {
    const RaceEnv& env = vec.env(i);
    time.mutable_data()[i] = env.time();
    progress.mutable_data()[i] = env.progress();
    lidar_new.mutable_data()[i] = env.lidar_new();
    seed.mutable_data()[i] = env.seed();
    was_reset.mutable_data()[i] = reset != nullptr && (*reset)[static_cast<std::size_t>(i)] != 0;
    const bool ended = steps != nullptr && ((*steps)[static_cast<std::size_t>(i)].terminated ||
                                            (*steps)[static_cast<std::size_t>(i)].truncated);
    scores.append(ended ? ScoreDict(env) : py::none());
  }
  py::dict info;
  info["time"] = time;
  info["progress"] = progress;
  info["lidar_new"] = lidar_new;
  info["seed"] = seed;
  info["reset"] = was_reset;
  info["score"] = scores;
  return info;
}

}  // namespace

void BindEnv(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(msgs::LidarPoint, x, y, z, intensity, ring, time);
  m.attr("odometry_fields") = py::make_tuple("x", "y", "yaw", "linear_x", "linear_y", "angular_z");

  py::class_<RaceEnv>(m, "RaceEnv")
      .def(py::init([](const std::string& scenario, const std::string& yaml,
                       const std::string& config, const std::string& lidar, bool perception,
                       bool no_npcs, double progress_weight, double penalty_weight) {
             return std::make_unique<RaceEnv>(Options(scenario, yaml, config, lidar, perception,
                                                      no_npcs, progress_weight, penalty_weight));
           }),
           py::arg("scenario") = "aichallenge2021-train", py::arg("yaml") = "",
           py::arg("config") = "", py::arg("lidar") = "", py::arg("perception") = false,
           py::arg("no_npcs") = false, py::arg("progress_weight") = 1.0,
           py::arg("penalty_weight") = 40.0)
      .def(
          "reset",
          [](RaceEnv& env, const py::object& seed) {
            env.Reset(Seed(seed));
            return py::make_tuple(Observation(env), Info(env, env.Done()));
          },
          py::arg("seed") = py::none())
      .def(
          "step",
          [](RaceEnv& env, const py::handle& action) {
            const RaceEnvStep s = env.Step(ParseAction(action));
            const bool done = s.terminated || s.truncated;
            return py::make_tuple(Observation(env), s.reward, s.terminated, s.truncated,
                                  Info(env, done));
          },
          py::arg("action"))
      .def_property_readonly("action_low", [](const RaceEnv& e) { return Bound(e.ActionLow()); })
      .def_property_readonly("action_high", [](const RaceEnv& e) { return Bound(e.ActionHigh()); })
      .def_property_readonly("has_lidar", &RaceEnv::has_lidar)
      .def_property_readonly("perception", &RaceEnv::perception)
      .def_property_readonly("control_period", &RaceEnv::control_period)
      .def_property_readonly("time_limit", &RaceEnv::time_limit)
      .def_property_readonly("done", &RaceEnv::Done)
      .def_property_readonly("seed", &RaceEnv::seed)
      .def_property_readonly("scenario_name", [](const RaceEnv& e) { return e.scenario().name; })
      .def_property_readonly("track", [](const RaceEnv& e) { return e.track(); })
      .def("score", [](const RaceEnv& e) { return ScoreDict(e); });

  py::class_<VectorRaceEnv>(m, "VectorRaceEnv")
      .def(py::init([](int n, int threads, const std::string& scenario, const std::string& yaml,
                       const std::string& config, const std::string& lidar, bool perception,
                       bool no_npcs, double progress_weight, double penalty_weight) {
             return std::make_unique<VectorRaceEnv>(
                 n,
                 Options(scenario, yaml, config, lidar, perception, no_npcs, progress_weight,
                         penalty_weight),
                 threads);
           }),
           py::arg("n"), py::arg("threads") = 0, py::arg("scenario") = "aichallenge2021-train",
           py::arg("yaml") = "", py::arg("config") = "", py::arg("lidar") = "",
           py::arg("perception") = false, py::arg("no_npcs") = false,
           py::arg("progress_weight") = 1.0, py::arg("penalty_weight") = 40.0)
      .def(
          "reset",
          [](VectorRaceEnv& vec, const py::object& seed) {
            const std::optional<std::uint64_t> s = Seed(seed);
            {
              py::gil_scoped_release release;
              vec.Reset(s);
            }
            return py::make_tuple(VectorObservation(vec), VectorInfo(vec, nullptr, nullptr));
          },
          py::arg("seed") = py::none())
      .def(
          "step",
          [](VectorRaceEnv& vec, const Array& actions) {
            const auto n = static_cast<std::size_t>(vec.size());
            if (actions.ndim() != 2 || actions.shape(0) != static_cast<py::ssize_t>(n) ||
                actions.shape(1) != 2) {
              throw InputError("actions: expected shape (" + std::to_string(n) + ", 2)");
            }
            std::vector<RaceEnvAction> a(n);
            for (std::size_t i = 0; i < n; ++i) {
              a[i] = {actions.data()[2 * i], actions.data()[2 * i + 1]};
            }
            std::vector<RaceEnvStep> out(n);
            std::vector<std::uint8_t> reset(n);
            {
              py::gil_scoped_release release;
              vec.Step(a, out, reset);
            }
            py::array_t<double> rewards(static_cast<py::ssize_t>(n));
            py::array_t<bool> terminated(static_cast<py::ssize_t>(n));
            py::array_t<bool> truncated(static_cast<py::ssize_t>(n));
            for (std::size_t i = 0; i < n; ++i) {
              rewards.mutable_data()[i] = out[i].reward;
              terminated.mutable_data()[i] = out[i].terminated;
              truncated.mutable_data()[i] = out[i].truncated;
            }
            return py::make_tuple(VectorObservation(vec), rewards, terminated, truncated,
                                  VectorInfo(vec, &reset, &out));
          },
          py::arg("actions"))
      .def_property_readonly("n", &VectorRaceEnv::size)
      .def_property_readonly("threads", &VectorRaceEnv::threads)
      .def(
          "env", [](VectorRaceEnv& vec, int i) -> RaceEnv& { return vec.env(i); },
          py::return_value_policy::reference_internal);

  m.def("centerline_actions", &CenterlineActions, py::arg("env"), py::arg("seed"));
  m.def("replay", &Replay, py::arg("env"), py::arg("actions"), py::arg("seed"));
}

}  // namespace slipstream::python
