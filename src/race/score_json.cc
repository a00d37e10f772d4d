#include "race/score_json.h"

#include <fmt/format.h>

namespace slipstream {

nlohmann::ordered_json ScoreJson(const RaceScore& s) {
  nlohmann::ordered_json j;
  j["time"] = s.time;
  j["rawTime"] = s.raw_time;
  j["contactPenalty"] = s.contact_penalty;
  j["trackLimitPenalty"] = s.track_limit_penalty;
  j["hasFinished"] = s.has_finished ? 1 : 0;
  j["contacts"] = s.contacts;
  j["overtakes"] = s.overtakes;
  j["npcs"] = s.npcs;
  j["avgSpeed"] = s.avg_speed;
  j["peakSpeed"] = s.peak_speed;
  j["distance"] = s.distance;
  return j;
}

void PrintScoreTable(const RaceScore& s) {
  fmt::print("time         {:.4f} s{}\n", s.time, s.has_finished ? "" : "  (did not finish)");
  fmt::print("raw time     {:.4f} s\n", s.raw_time);
  fmt::print("penalties    contact {:.1f} s ({} contacts), track limit {:.3f} s\n",
             s.contact_penalty, s.contacts, s.track_limit_penalty);
  fmt::print("overtakes    {}/{}\n", s.overtakes, s.npcs);
  fmt::print("speed        avg {:.2f} m/s, peak {:.2f} m/s\n", s.avg_speed, s.peak_speed);
}

}  // namespace slipstream
