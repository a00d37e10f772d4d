#include "track/lanelet2_map.h"

#include <fmt/format.h>

#include <GeographicLib/UTMUPS.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <pugixml.hpp>
#include <unordered_map>
#include <vector>

#include "common/input_error.h"
#include "common/text_file.h"

namespace slipstream {
namespace {

struct RawNode {
  std::optional<double> lat, lon, local_x, local_y;
  double ele = 0.0;
};

struct Lanelet {
  long long id = 0;
  std::vector<long long> left;  // node ids in driving order
  std::vector<long long> right;
};

[[noreturn]] void Fail(const std::string& name, const std::string& what) {
  throw InputError(fmt::format("{}: {}", name, what));
}

std::optional<double> ParseNumber(const char* text) {
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

int LineOf(std::string_view text, std::ptrdiff_t offset) {
  const auto end = text.begin() +
                   std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

}  // namespace

Lanelet2Options AiChallenge2021MapOptions() {
  Lanelet2Options options;
  options.origin = GeoOrigin{39.79315700413092, -86.23891597525278};
  options.origin_offset_lat_deg = -5.239983224214484e-06;
  options.origin_offset_lon_deg = 4.5845488187978845e-06;
  options.projector = Lanelet2Projector::kUtm;
  return options;
}

BoundsSource ParseLanelet2Loop(std::string_view xml, const std::string& name,
                               const Lanelet2Options& options) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
  if (!parsed) {
    Fail(name, fmt::format("line {}: not valid XML: {}", LineOf(xml, parsed.offset),
                           parsed.description()));
  }
  const pugi::xml_node osm = doc.child("osm");
  if (!osm) Fail(name, "not an OSM file: no <osm> element");

  std::unordered_map<long long, RawNode> nodes;
  for (const pugi::xml_node node : osm.children("node")) {
    RawNode raw;
    raw.lat = ParseNumber(node.attribute("lat").value());
    raw.lon = ParseNumber(node.attribute("lon").value());
    for (const pugi::xml_node tag : node.children("tag")) {
      const std::string_view key = tag.attribute("k").value();
      const auto value = ParseNumber(tag.attribute("v").value());
      if (key == "local_x") raw.local_x = value;
      if (key == "local_y") raw.local_y = value;
      if (key == "ele" && value) raw.ele = *value;
    }
    nodes[node.attribute("id").as_llong()] = raw;
  }
  std::unordered_map<long long, std::vector<long long>> ways;
  for (const pugi::xml_node way : osm.children("way")) {
    std::vector<long long>& refs = ways[way.attribute("id").as_llong()];
    for (const pugi::xml_node nd : way.children("nd"))
      refs.push_back(nd.attribute("ref").as_llong());
  }

  // Map-frame projection.
  Lanelet2Projector projector = options.projector;
  if (projector == Lanelet2Projector::kAuto) {
    projector = options.origin ? Lanelet2Projector::kUtm : Lanelet2Projector::kLocal;
  }
  if (projector == Lanelet2Projector::kUtm && !options.origin) {
    Fail(name, "UTM projection needs the map origin (latitude, longitude)");
  }
  int zone = 0;
  bool northp = true;
  double origin_e = 0.0, origin_n = 0.0;
  if (options.origin) {
    const double lat0 = options.origin->latitude_deg + options.origin_offset_lat_deg;
    const double lon0 = options.origin->longitude_deg + options.origin_offset_lon_deg;
    if (!(std::abs(lat0) <= 84.0) || !(std::abs(lon0) <= 180.0)) {
      Fail(name,
           fmt::format("map origin ({}, {}) is outside the UTM domain (|lat| <= 84, |lon| <= 180)",
                       lat0, lon0));
    }
    double gamma = 0.0, k = 0.0;
    GeographicLib::UTMUPS::Forward(lat0, lon0, zone, northp, origin_e, origin_n, gamma, k);
  }
  const auto project = [&](long long id) -> Vec3 {
    const auto it = nodes.find(id);
    if (it == nodes.end())
      Fail(name, fmt::format("way refers to node {}, which is not in the file", id));
    const RawNode& raw = it->second;
    if (projector == Lanelet2Projector::kUtm) {
      if (!raw.lat || !raw.lon) Fail(name, fmt::format("node {} has no valid lat/lon", id));
      double e = 0.0, n = 0.0, gamma = 0.0, k = 0.0;
      int node_zone = 0;
      bool node_northp = true;
      try {
        GeographicLib::UTMUPS::Forward(*raw.lat, *raw.lon, node_zone, node_northp, e, n, gamma, k,
                                       zone);
      } catch (const GeographicLib::GeographicErr&) {
        // A node too far from the origin for its UTM zone (GeographicLib allows ~9 degrees of
        // longitude outside it): not a map of one circuit.
        Fail(name,
             fmt::format("node {} at ({}, {}) cannot be projected into the origin's UTM zone {}",
                         id, *raw.lat, *raw.lon, zone));
      }
      return {e - origin_e, n - origin_n, raw.ele};
    }
    if (!raw.local_x || !raw.local_y) {
      Fail(name, fmt::format("node {} has no local_x/local_y tags (give the map origin to project "
                             "lat/lon instead)",
                             id));
    }
    // local_x/local_y are metres within the node's 100 km MGRS square.
    const double e0 = options.origin ? std::fmod(origin_e, 100000.0) : 0.0;
    const double n0 = options.origin ? std::fmod(origin_n, 100000.0) : 0.0;
    return {*raw.local_x - e0, *raw.local_y - n0, raw.ele};
  };

  // Lanelets, with the right bound turned to run the same way as the left one if needed.
  std::vector<Lanelet> lanelets;
  for (const pugi::xml_node rel : osm.children("relation")) {
    bool is_lanelet = false;
    for (const pugi::xml_node tag : rel.children("tag")) {
      if (std::string_view(tag.attribute("k").value()) == "type" &&
          std::string_view(tag.attribute("v").value()) == "lanelet") {
        is_lanelet = true;
      }
    }
    if (!is_lanelet) continue;
    Lanelet lanelet;
    lanelet.id = rel.attribute("id").as_llong();
    for (const pugi::xml_node member : rel.children("member")) {
      const std::string_view role = member.attribute("role").value();
      if (role != "left" && role != "right") continue;
      const long long ref = member.attribute("ref").as_llong();
      const auto way = ways.find(ref);
      if (way == ways.end() || way->second.size() < 2) {
        Fail(name,
             fmt::format("lanelet {}: its {} bound, way {}, is missing or has fewer than 2 nodes",
                         lanelet.id, role, ref));
      }
      (role == "left" ? lanelet.left : lanelet.right) = way->second;
    }
    if (lanelet.left.empty() || lanelet.right.empty()) {
      Fail(name, fmt::format("lanelet {} needs both a left and a right bound", lanelet.id));
    }
    const auto d = [&](long long a, long long b) {
      return Norm(project(a).xy() - project(b).xy());
    };
    if (d(lanelet.left.front(), lanelet.right.back()) +
            d(lanelet.left.back(), lanelet.right.front()) <
        d(lanelet.left.front(), lanelet.right.front()) +
            d(lanelet.left.back(), lanelet.right.back())) {
      std::reverse(lanelet.right.begin(), lanelet.right.end());
    }
    lanelets.push_back(std::move(lanelet));
  }
  if (lanelets.empty()) Fail(name, "no lanelets (relations with type=lanelet)");

  // Successor graph: b follows a when both bounds continue.
  const auto joins = [&](long long end_id, long long start_id) {
    return end_id == start_id || Norm(project(end_id).xy() - project(start_id).xy()) < 0.01;
  };
  const std::size_t count = lanelets.size();
  std::vector<std::vector<std::size_t>> successors(count);
  for (std::size_t a = 0; a < count; ++a) {
    for (std::size_t b = 0; b < count; ++b) {
      if (a != b && joins(lanelets[a].left.back(), lanelets[b].left.front()) &&
          joins(lanelets[a].right.back(), lanelets[b].right.front())) {
        successors[a].push_back(b);
      }
    }
  }
  // Depth-first search for a cycle through the start lanelet, preferring successors in file order.
  std::vector<std::size_t> loop;
  for (std::size_t start = 0; start < count && loop.empty(); ++start) {
    std::vector<std::size_t> path = {start};
    std::vector<bool> on_path(count, false);
    on_path[start] = true;
    std::function<bool(std::size_t)> search = [&](std::size_t at) {
      for (const std::size_t next : successors[at]) {
        if (next == start) return true;
        if (on_path[next]) continue;
        on_path[next] = true;
        path.push_back(next);
        if (search(next)) return true;
        path.pop_back();
        on_path[next] = false;
      }
      return false;
    };
    if (search(start)) loop = path;
  }
  if (loop.empty()) {
    std::size_t dead_end = 0;
    while (dead_end < count && !successors[dead_end].empty()) ++dead_end;
    Fail(name, dead_end < count ? fmt::format("no closed lanelet loop: lanelet {} has no successor",
                                              lanelets[dead_end].id)
                                : std::string("no closed lanelet loop"));
  }

  BoundsSource source;
  source.name = name;
  for (const std::size_t index : loop) {
    const Lanelet& lanelet = lanelets[index];
    std::vector<Vec3> left, right;
    for (const long long id : lanelet.left) left.push_back(project(id));
    for (const long long id : lanelet.right) right.push_back(project(id));
    // Bounds without each lanelet's last node: it is the next lanelet's first.
    source.left.insert(source.left.end(), left.begin(), left.end() - 1);
    source.right.insert(source.right.end(), right.begin(), right.end() - 1);

    const auto cumulative = [](const std::vector<Vec3>& poly) {
      std::vector<double> s(poly.size(), 0.0);
      for (std::size_t i = 1; i < poly.size(); ++i)
        s[i] = s[i - 1] + Norm(poly[i].xy() - poly[i - 1].xy());
      return s;
    };
    const std::vector<double> sl = cumulative(left), sr = cumulative(right);
    const auto at = [](const std::vector<Vec3>& poly, const std::vector<double>& s, double f) {
      const double target = f * s.back();
      const auto it = std::upper_bound(s.begin(), s.end(), target);
      const std::size_t i = std::min<std::size_t>(
          static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s.begin(), 1)), s.size() - 1);
      const double seg = s[i] - s[i - 1];
      const double t = seg > 0.0 ? (target - s[i - 1]) / seg : 0.0;
      return poly[i - 1].xy() + (poly[i].xy() - poly[i - 1].xy()) * std::clamp(t, 0.0, 1.0);
    };
    // Centre points. Maps usually place their nodes in pairs across the road (equal counts on both
    // bounds): pairing node i with node i keeps the midline on the surveyed points. Otherwise pair
    // at the fractions of length where either bound has a node. Nodes lie on the real edge, points
    // between them on chords; the smoothing spline in track_builder does the rest.
    if (left.size() == right.size()) {
      for (std::size_t i = 0; i + 1 < left.size(); ++i) {
        source.center.push_back((left[i].xy() + right[i].xy()) * 0.5);
      }
      continue;
    }
    std::vector<double> fractions;
    for (const auto* s : {&sl, &sr}) {
      for (const double v : *s) fractions.push_back(s->back() > 0.0 ? v / s->back() : 0.0);
    }
    std::sort(fractions.begin(), fractions.end());
    double last = -1.0;
    for (const double f : fractions) {
      if (f >= 1.0 || f - last < 1e-3) continue;  // 1.0 is the next lanelet's 0
      source.center.push_back((at(left, sl, f) + at(right, sr, f)) * 0.5);
      last = f;
    }
  }
  return source;
}

Track LoadLanelet2Track(const std::string& path, const Lanelet2Options& options,
                        const TrackBuildOptions& build) {
  return BuildTrack(ParseLanelet2Loop(ReadTextFile(path), path, options), build);
}

}  // namespace slipstream
