#include "eval/sweep_summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace slipstream {
namespace {

using SetKey = std::pair<std::string, std::string>;

// The default parameters first, then by parameters; within them the paper's strategy first.
std::vector<SetKey> SetsInOrder(const std::vector<RaceRow>& rows) {
  std::vector<SetKey> sets;
  for (const RaceRow& r : rows) {
    const SetKey k{r.strategy, r.params};
    if (std::find(sets.begin(), sets.end(), k) == sets.end()) sets.push_back(k);
  }
  const auto rank = [](const SetKey& k) {
    return std::make_tuple(!k.second.empty(), k.second, k.first != "paper", k.first);
  };
  std::sort(sets.begin(), sets.end(),
            [&](const SetKey& a, const SetKey& b) { return rank(a) < rank(b); });
  return sets;
}

}  // namespace

double NearestRankPercentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank =
      static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::vector<SetSummary> SummarizeSets(const std::vector<RaceRow>& rows) {
  std::vector<SetSummary> out;
  for (const SetKey& set : SetsInOrder(rows)) {
    SetSummary s;
    s.strategy = set.first;
    s.params = set.second;
    std::vector<double> ratios;
    int finished = 0, with_contact = 0, contacts = 0, overtakes = 0;
    for (const RaceRow& r : rows) {
      if (SetKey{r.strategy, r.params} != set) continue;
      ++s.races;
      finished += r.has_finished ? 1 : 0;
      with_contact += r.contacts > 0 ? 1 : 0;
      contacts += r.contacts;
      overtakes += r.overtakes;
      if (r.has_finished && r.free_lap_time > 0.0) ratios.push_back(r.time_over_free_lap);
    }
    const double n = static_cast<double>(s.races);
    s.finish_rate = finished / n;
    s.contact_rate = with_contact / n;
    s.mean_contacts = contacts / n;
    s.mean_overtakes = overtakes / n;
    s.p50 = NearestRankPercentile(ratios, 50.0);
    s.p90 = NearestRankPercentile(ratios, 90.0);
    s.worst = ratios.empty() ? 0.0 : *std::max_element(ratios.begin(), ratios.end());
    out.push_back(s);
  }
  return out;
}

std::vector<SetComparison> CompareSets(const std::vector<RaceRow>& rows) {
  const std::vector<SetKey> sets = SetsInOrder(rows);
  std::vector<SetComparison> out;
  if (sets.size() < 2) return out;
  std::map<std::string, const RaceRow*> baseline;  // by scenario hash
  for (const RaceRow& r : rows) {
    if (SetKey{r.strategy, r.params} == sets[0]) baseline[r.scenario_hash] = &r;
  }
  for (std::size_t i = 1; i < sets.size(); ++i) {
    SetComparison c;
    c.strategy = sets[i].first;
    c.params = sets[i].second;
    double delta = 0.0, contact_delta = 0.0;
    int contact_pairs = 0;
    for (const RaceRow& r : rows) {
      if (SetKey{r.strategy, r.params} != sets[i]) continue;
      const auto it = baseline.find(r.scenario_hash);
      if (it == baseline.end()) continue;
      const RaceRow& b = *it->second;
      contact_delta += r.contacts - b.contacts;
      ++contact_pairs;
      if (!r.has_finished || !b.has_finished) continue;
      const double d = r.time_over_free_lap - b.time_over_free_lap;
      delta += d;
      ++c.paired;
      c.faster += d < 0.0 ? 1 : 0;
      c.slower += d > 0.0 ? 1 : 0;
    }
    c.mean_delta = c.paired > 0 ? delta / c.paired : 0.0;
    c.contact_delta = contact_pairs > 0 ? contact_delta / contact_pairs : 0.0;
    out.push_back(c);
  }
  return out;
}

}  // namespace slipstream
