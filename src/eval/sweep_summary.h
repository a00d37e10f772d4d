#pragma once

#include <string>
#include <vector>

#include "io/results_db.h"

namespace slipstream {

/// One strategy/parameter set of a sweep, over all its races.
struct SetSummary {
  std::string strategy;
  std::string params;  ///< "" for the defaults
  int races = 0;
  double finish_rate = 0.0;   ///< races finished / races
  double contact_rate = 0.0;  ///< races with at least one contact / races
  double mean_contacts = 0.0;
  double mean_overtakes = 0.0;
  /// Race time / free lap over the finished races: nearest-rank percentiles and the worst.
  double p50 = 0.0, p90 = 0.0, worst = 0.0;
};

/// A set against the first (the baseline) on the scenarios both raced.
struct SetComparison {
  std::string strategy, params;
  int paired = 0;              ///< scenarios raced (and finished) by both
  double mean_delta = 0.0;     ///< mean of (time / free lap) − the baseline's, same scenario
  int faster = 0, slower = 0;  ///< scenarios where this set's time / free lap is lower / higher
  double contact_delta = 0.0;  ///< mean contacts per race − the baseline's, same scenarios
};

/// The p-th percentile (0 < p ≤ 100) by nearest rank: the smallest value with at least p % of the
/// values at or below it. 0 for no values.
double NearestRankPercentile(std::vector<double> values, double p);

/// Groups rows by (strategy, params): the default parameters first (params ""), then by params;
/// within the same params the paper strategy first. The first set is the baseline.
std::vector<SetSummary> SummarizeSets(const std::vector<RaceRow>& rows);
/// Each set after the first (the baseline) against it.
std::vector<SetComparison> CompareSets(const std::vector<RaceRow>& rows);

}  // namespace slipstream
