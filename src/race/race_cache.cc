#include "race/race_cache.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/stable_hash.h"
#include "common/text_file.h"
#include "io/config_yaml.h"
#include "race/config_loader.h"
#include "sim/lidar_config.h"
#include "slipstream_version.h"

namespace slipstream {
namespace {

// The version names the commit, and with uncommitted changes only "-dirty", not which: the
// executable's size and modification time stand for the build itself.
std::string BuildId() {
  std::string text = std::string(SLIPSTREAM_VERSION) + "\n";
  try {
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
    text += fmt::format("{} {} {}\n", exe.string(), std::filesystem::file_size(exe),
                        std::filesystem::last_write_time(exe).time_since_epoch().count());
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError(fmt::format("cache: cannot identify this build: {}", e.what()));
  }
  return text;
}

// The content of each file the spec names for its track and car (not built-in data).
std::string FileHashes(const ScenarioSpec& spec, const std::string& scenario) {
  const auto builtin = BuiltinScenarioNames();
  if (std::find(builtin.begin(), builtin.end(), scenario) != builtin.end()) return "";
  const std::filesystem::path dir = std::filesystem::path(scenario).parent_path();
  std::string text;
  for (const std::string& ref : {spec.map, spec.track, spec.vehicle}) {
    if (ref.empty() || ref.starts_with("builtin:")) continue;
    const std::filesystem::path path =
        std::filesystem::path(ref).is_absolute() ? std::filesystem::path(ref) : dir / ref;
    text += ref + " " + StableHash(ReadTextFile(path.string())) + "\n";
  }
  return text;
}

// Every field of msgs::TrajectoryPoint, in its order.
constexpr std::size_t kPointFields = 7;
static_assert(sizeof(msgs::TrajectoryPoint) == kPointFields * sizeof(double));
// Version 3: each point's banking too (version 2 lost it, and a race on cached lines drove the
// envelope's limits of a flat road in the banked turns).
constexpr char kLinesMagic[8] = {'S', 'L', 'L', 'I', 'N', 'E', 'S', '3'};

// Plain little-endian doubles and counts: the cache is this machine's, for this build.
class BinaryOut {
 public:
  void Bytes(const void* p, std::size_t n) { data_.append(static_cast<const char*>(p), n); }
  void Count(std::size_t n) {
    const auto v = static_cast<std::uint64_t>(n);
    Bytes(&v, sizeof(v));
  }
  void Number(double v) { Bytes(&v, sizeof(v)); }
  void Text(const std::string& s) {
    Count(s.size());
    Bytes(s.data(), s.size());
  }
  void Numbers(const std::vector<double>& v) {
    Count(v.size());
    Bytes(v.data(), v.size() * sizeof(double));
  }
  const std::string& data() const { return data_; }

 private:
  std::string data_;
};

class BinaryIn {
 public:
  BinaryIn(const std::string& data, std::string file) : data_(data), file_(std::move(file)) {}
  void Bytes(void* p, std::size_t n) {
    if (n > data_.size() - at_) Fail("truncated");
    if (n == 0) return;  // an empty vector's data() may be null, which memcpy may not get
    std::memcpy(p, data_.data() + at_, n);
    at_ += n;
  }
  std::size_t Count(std::size_t max) {
    std::uint64_t v = 0;
    Bytes(&v, sizeof(v));
    if (v > max) Fail("a count out of range");
    return static_cast<std::size_t>(v);
  }
  double Number() {
    double v = 0.0;
    Bytes(&v, sizeof(v));
    if (!std::isfinite(v)) Fail("a number that is not finite");
    return v;
  }
  std::string Text() {
    std::string s(Count(1 << 16), '\0');
    Bytes(s.data(), s.size());
    return s;
  }
  std::vector<double> Numbers() {
    std::vector<double> v(Count(1 << 26));
    Bytes(v.data(), v.size() * sizeof(double));
    for (const double x : v) {
      if (!std::isfinite(x)) Fail("a number that is not finite");
    }
    return v;
  }
  bool AtEnd() const { return at_ == data_.size(); }
  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError(fmt::format("{}: not a lines cache entry ({}); delete it", file_, why));
  }

 private:
  const std::string& data_;
  std::string file_;
  std::size_t at_ = 0;
};

void WriteAtomically(const std::filesystem::path& path, const std::string& data) {
  const std::filesystem::path tmp =
      path.string() + fmt::format(".tmp{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary);
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    if (!out) throw InputError(fmt::format("{}: cannot write the cache entry", tmp.string()));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    throw InputError(
        fmt::format("{}: cannot write the cache entry: {}", path.string(), ec.message()));
  }
}

// Opens (creating) the lock file of `key` and flocks it, blocking or not; -1 when another
// holds it and `wait` is false.
int LockFile(const std::filesystem::path& dir, const std::string& key, bool wait) {
  const std::filesystem::path path = dir / ("free-lap-" + key + ".lock");
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(fmt::format("{}: cannot open the lock: {}", path.string(), strerror(errno)));
  }
  int rc = 0;
  do {
    rc = ::flock(fd, LOCK_EX | (wait ? 0 : LOCK_NB));
  } while (rc != 0 && errno == EINTR);
  if (rc == 0) return fd;
  const int error = errno;
  ::close(fd);
  if (!wait && error == EWOULDBLOCK) return -1;
  throw InputError(fmt::format("{}: cannot lock: {}", path.string(), strerror(error)));
}

}  // namespace

RaceCache::Claim::~Claim() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

std::optional<RaceCache::Claim> RaceCache::TryClaimFreeLap(const std::string& key) const {
  const int fd = LockFile(dir_, key, false);
  if (fd < 0) return std::nullopt;
  return Claim(fd);
}

RaceCache::Claim RaceCache::WaitForFreeLap(const std::string& key) const {
  return Claim(LockFile(dir_, key, true));
}

RaceCacheKeys CacheKeysOf(const LoadedScenario& loaded, const std::string& scenario,
                          const RaceConfig& config) {
  const std::string build = BuildId();
  const std::string files = FileHashes(loaded.spec, scenario);
  RaceCacheKeys keys;

  ScenarioSpec spec = loaded.spec;
  spec.name.clear();
  spec.npcs.clear();
  const LidarConfig lidar = LidarPreset(config.lidar);
  const OdometryNoise& noise = spec.odometry_noise;
  const bool noisy = noise.position > 0.0 || noise.yaw > 0.0 || noise.speed > 0.0 ||
                     lidar.range_noise > 0.0 || lidar.dropout > 0.0;
  if (!noisy) spec.seed = 0;
  RaceConfig stack = config;
  stack.name.clear();
  stack.logging = {};
  keys.free_lap =
      StableHash(build + FormatScenarioYaml(spec) + "\n" + files + FormatRaceConfig(stack));

  const ScenarioSpec& s = loaded.spec;
  const auto pair = [](const std::optional<std::pair<double, double>>& p) {
    return p ? fmt::format("{},{}", p->first, p->second) : std::string("-");
  };
  keys.lines =
      StableHash(build +
                 fmt::format("map={} origin={} offset={} track={} vehicle={}\n", s.map,
                             pair(s.map_origin), pair(s.map_origin_offset), s.track, s.vehicle) +
                 files + YamlConfigWriter::Write(config.planning.lines));
  return keys;
}

RaceCache::RaceCache(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    throw InputError(fmt::format("cache {}: cannot create the directory: {}", dir_.string(),
                                 ec ? ec.message() : "not a directory"));
  }
}

std::optional<FreeLapEntry> RaceCache::ReadFreeLap(const std::string& key) const {
  const std::filesystem::path path = dir_ / ("free-lap-" + key + ".json");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const auto fail = [&](const std::string& why) {
    return InputError(
        fmt::format("{}: not a free-lap cache entry ({}); delete it", path.string(), why));
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadTextFile(path.string()));
  } catch (const nlohmann::json::exception&) {
    throw fail("not JSON");
  }
  if (!j.is_object() || !j.contains("key") || !j["key"].is_string() || j["key"] != key) {
    throw fail("its key does not match its name");
  }
  for (const char* field : {"freeLapTime", "simTime"}) {
    if (!j.contains(field) || !j[field].is_number() || !std::isfinite(j[field].get<double>()) ||
        j[field].get<double>() < 0.0) {
      throw fail(fmt::format("{} must be a number >= 0", field));
    }
  }
  if (!j.contains("hasFinished") || !j["hasFinished"].is_boolean()) {
    throw fail("hasFinished must be true or false");
  }
  return FreeLapEntry{j["freeLapTime"].get<double>(), j["hasFinished"].get<bool>(),
                      j["simTime"].get<double>()};
}

void RaceCache::WriteFreeLap(const std::string& key, const FreeLapEntry& entry) const {
  const nlohmann::ordered_json j = {{"key", key},
                                    {"version", SLIPSTREAM_VERSION},
                                    {"freeLapTime", entry.time},
                                    {"hasFinished", entry.finished},
                                    {"simTime", entry.sim_time}};
  WriteAtomically(dir_ / ("free-lap-" + key + ".json"), j.dump(2) + "\n");
}

std::optional<RaceLines> RaceCache::ReadLines(const std::string& key) const {
  const std::filesystem::path path = dir_ / ("lines-" + key + ".bin");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream file(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  BinaryIn in(data, path.string());
  char magic[sizeof(kLinesMagic)];
  in.Bytes(magic, sizeof(magic));
  if (std::memcmp(magic, kLinesMagic, sizeof(magic)) != 0) in.Fail("no SLLINES3 header");
  if (in.Text() != key) in.Fail("its key does not match its name");
  RaceLines lines;
  lines.raceline_solve_time = in.Number();
  for (LanePath& path_i : lines.paths) {
    path_i.name = in.Text();
    path_i.spacing = in.Number();
    path_i.lap_time = in.Number();
    const std::vector<double> points = in.Numbers();
    if (points.size() % kPointFields != 0 || points.empty()) in.Fail("points not in sevens");
    path_i.points.resize(points.size() / kPointFields);
    for (std::size_t k = 0; k < path_i.points.size(); ++k) {
      const double* p = &points[kPointFields * k];
      path_i.points[k] = {p[0], p[1], p[2], p[3], p[4], p[5], p[6]};
    }
    path_i.track_s = in.Numbers();
    path_i.track_d = in.Numbers();
    if (path_i.track_s.size() != path_i.points.size() ||
        path_i.track_d.size() != path_i.points.size()) {
      in.Fail("a path's columns differ in length");
    }
  }
  for (double& offset : lines.layout.offsets) offset = in.Number();
  lines.layout.spacing = in.Number();
  for (std::vector<Vec2>& samples : lines.layout.samples) {
    const std::vector<double> xy = in.Numbers();
    if (xy.size() % 2 != 0) in.Fail("lane samples not in pairs");
    samples.resize(xy.size() / 2);
    for (std::size_t k = 0; k < samples.size(); ++k) samples[k] = {xy[2 * k], xy[2 * k + 1]};
  }
  if (!in.AtEnd()) in.Fail("bytes after its end");
  return lines;
}

void RaceCache::WriteLines(const std::string& key, const RaceLines& lines) const {
  BinaryOut out;
  out.Bytes(kLinesMagic, sizeof(kLinesMagic));
  out.Text(key);
  out.Number(lines.raceline_solve_time);
  for (const LanePath& path : lines.paths) {
    out.Text(path.name);
    out.Number(path.spacing);
    out.Number(path.lap_time);
    std::vector<double> points;
    points.reserve(kPointFields * path.points.size());
    for (const msgs::TrajectoryPoint& p : path.points) {
      points.insert(points.end(),
                    {p.x, p.y, p.yaw, p.curvature, p.speed, p.acceleration, p.banking});
    }
    out.Numbers(points);
    out.Numbers(path.track_s);
    out.Numbers(path.track_d);
  }
  for (const double offset : lines.layout.offsets) out.Number(offset);
  out.Number(lines.layout.spacing);
  for (const std::vector<Vec2>& samples : lines.layout.samples) {
    std::vector<double> xy;
    xy.reserve(2 * samples.size());
    for (const Vec2& p : samples) xy.insert(xy.end(), {p.x, p.y});
    out.Numbers(xy);
  }
  WriteAtomically(dir_ / ("lines-" + key + ".bin"), out.data());
}

}  // namespace slipstream
