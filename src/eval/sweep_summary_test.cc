#include "eval/sweep_summary.h"

#include <gtest/gtest.h>

namespace slipstream {
namespace {

RaceRow Row(std::string strategy, std::string params, std::string scenario, double ratio,
            int contacts, bool finished = true) {
  RaceRow r;
  r.strategy = std::move(strategy);
  r.params = std::move(params);
  r.scenario_hash = std::move(scenario);
  r.has_finished = finished;
  r.free_lap_time = 100.0;
  r.time_over_free_lap = ratio;
  r.time = 100.0 * ratio;
  r.contacts = contacts;
  return r;
}

TEST(SweepSummary, NearestRankPercentiles) {
  EXPECT_EQ(NearestRankPercentile({}, 50.0), 0.0);
  EXPECT_EQ(NearestRankPercentile({3.0}, 90.0), 3.0);
  // 1..10: p50 is the 5th value, p90 the 9th, p100 the largest.
  std::vector<double> v = {10, 9, 8, 7, 6, 5, 4, 3, 2, 1};
  EXPECT_EQ(NearestRankPercentile(v, 50.0), 5.0);
  EXPECT_EQ(NearestRankPercentile(v, 90.0), 9.0);
  EXPECT_EQ(NearestRankPercentile(v, 100.0), 10.0);
  EXPECT_EQ(NearestRankPercentile(v, 1.0), 1.0);
}

TEST(SweepSummary, RatesAndPercentilesPerSet) {
  const std::vector<RaceRow> rows = {
      Row("paper", "", "a", 1.00, 0),        Row("paper", "", "b", 1.10, 2),
      Row("paper", "", "c", 1.20, 0, false), Row("lanes", "", "a", 1.05, 1),
      Row("lanes", "", "b", 1.02, 0),        Row("lanes", "", "c", 1.30, 0)};
  const std::vector<SetSummary> sets = SummarizeSets(rows);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].strategy, "paper");
  EXPECT_EQ(sets[0].races, 3);
  EXPECT_NEAR(sets[0].finish_rate, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(sets[0].contact_rate, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(sets[0].mean_contacts, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(sets[0].p50, 1.00);  // over the two finished races only
  EXPECT_EQ(sets[0].worst, 1.10);
  EXPECT_EQ(sets[1].p90, 1.30);
  EXPECT_EQ(sets[1].finish_rate, 1.0);
}

TEST(SweepSummary, TheBaselineIsTheDefaultParametersWithThePaperStrategy) {
  const std::vector<RaceRow> rows = {
      Row("lanes", "grip-scale=0.9", "a", 1.0, 0), Row("lanes", "", "a", 1.0, 0),
      Row("paper", "grip-scale=0.9", "a", 1.0, 0), Row("paper", "", "a", 1.0, 0)};
  const std::vector<SetSummary> sets = SummarizeSets(rows);
  ASSERT_EQ(sets.size(), 4u);
  EXPECT_EQ(sets[0].strategy + "|" + sets[0].params, "paper|");
  EXPECT_EQ(sets[1].strategy + "|" + sets[1].params, "lanes|");
  EXPECT_EQ(sets[2].strategy + "|" + sets[2].params, "paper|grip-scale=0.9");
  EXPECT_EQ(sets[3].strategy + "|" + sets[3].params, "lanes|grip-scale=0.9");
}

TEST(SweepSummary, ComparisonPairsScenarios) {
  const std::vector<RaceRow> rows = {
      Row("paper", "", "a", 1.00, 0),        Row("paper", "", "b", 1.10, 2),
      Row("paper", "", "c", 1.20, 0, false), Row("lanes", "", "a", 1.05, 1),
      Row("lanes", "", "b", 1.02, 0),        Row("lanes", "", "c", 1.30, 0),
      Row("lanes", "", "d", 1.00, 0)};  // no baseline race on d: not paired
  const std::vector<SetComparison> c = CompareSets(rows);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].paired, 2);  // c: the baseline did not finish
  EXPECT_NEAR(c[0].mean_delta, (0.05 - 0.08) / 2.0, 1e-12);
  EXPECT_EQ(c[0].faster, 1);
  EXPECT_EQ(c[0].slower, 1);
  EXPECT_NEAR(c[0].contact_delta, (1 - 2 + 0) / 3.0, 1e-12);
}

}  // namespace
}  // namespace slipstream
