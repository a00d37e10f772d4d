#include "perception/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace slipstream {
namespace {

constexpr double kGate = INFINITY;

// Every injective map of rows into columns or "none": the most pairs the gate allows, then the
// least cost. Exponential, for small matrices.
struct Best {
  int pairs = -1;
  double cost = 0.0;
};
void Search(const std::vector<double>& cost, int rows, int cols, int row, std::vector<bool>& taken,
            int pairs, double sum, Best& best) {
  if (row == rows) {
    if (pairs > best.pairs || (pairs == best.pairs && sum < best.cost - 1e-12)) best = {pairs, sum};
    return;
  }
  Search(cost, rows, cols, row + 1, taken, pairs, sum, best);  // row unassigned
  for (int c = 0; c < cols; ++c) {
    const double v = cost[static_cast<std::size_t>(row * cols + c)];
    if (taken[static_cast<std::size_t>(c)] || !std::isfinite(v)) continue;
    taken[static_cast<std::size_t>(c)] = true;
    Search(cost, rows, cols, row + 1, taken, pairs + 1, sum + v, best);
    taken[static_cast<std::size_t>(c)] = false;
  }
}

TEST(AssignmentTest, MatchesBruteForceOnRandomGatedMatrices) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> value(-5.0, 20.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 600; ++trial) {
    const int rows = 1 + static_cast<int>(rng() % 6), cols = 1 + static_cast<int>(rng() % 6);
    const double gated_share = (trial % 3) * 0.3;
    std::vector<double> cost(static_cast<std::size_t>(rows * cols));
    for (double& c : cost) c = unit(rng) < gated_share ? kGate : value(rng);
    const Assignment a = SolveAssignment(cost, rows, cols);
    std::vector<bool> taken(static_cast<std::size_t>(cols), false);
    Best best;
    Search(cost, rows, cols, 0, taken, 0, 0.0, best);
    int pairs = 0;
    double sum = 0.0;
    std::vector<bool> column_used(static_cast<std::size_t>(cols), false);
    for (int r = 0; r < rows; ++r) {
      const int c = a.row_to_column[static_cast<std::size_t>(r)];
      if (c < 0) continue;
      ASSERT_LT(c, cols);
      ASSERT_FALSE(column_used[static_cast<std::size_t>(c)]) << "a column twice, trial " << trial;
      column_used[static_cast<std::size_t>(c)] = true;
      ASSERT_TRUE(std::isfinite(cost[static_cast<std::size_t>(r * cols + c)])) << "a gated pair";
      ++pairs;
      sum += cost[static_cast<std::size_t>(r * cols + c)];
    }
    ASSERT_EQ(pairs, best.pairs) << "trial " << trial << " " << rows << "x" << cols;
    ASSERT_NEAR(sum, best.cost, 1e-9) << "trial " << trial;
    ASSERT_NEAR(a.cost, sum, 1e-9);
  }
}

TEST(AssignmentTest, TheGlobalOptimumIsNotTheGreedyOne) {
  // Greedy takes (0,0) = 1 and leaves row 1 with 10: 11. The optimum crosses: 2 + 2 = 4.
  const std::vector<double> cost = {1.0, 2.0, 2.0, 10.0};
  const Assignment a = SolveAssignment(cost, 2, 2);
  EXPECT_EQ(a.row_to_column, (std::vector<int>{1, 0}));
  EXPECT_DOUBLE_EQ(a.cost, 4.0);
}

TEST(AssignmentTest, EmptyAndFullyGatedInputsAssignNothing) {
  EXPECT_TRUE(SolveAssignment({}, 0, 3).row_to_column.empty());
  EXPECT_EQ(SolveAssignment({}, 2, 0).row_to_column, (std::vector<int>{-1, -1}));
  const std::vector<double> gated = {kGate, NAN, kGate, kGate};
  EXPECT_EQ(SolveAssignment(gated, 2, 2).row_to_column, (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace slipstream
