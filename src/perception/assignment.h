#pragma once

#include <span>
#include <vector>

namespace slipstream {

/// The result of a rectangular assignment: `row_to_column[r]` is the column row r is given, -1
/// when none (more rows than columns, or every allowed column went elsewhere or cost more than
/// leaving both unassigned).
struct Assignment {
  std::vector<int> row_to_column;
  double cost = 0.0;  ///< the sum of the assigned pairs' costs
};

/// Minimum-cost assignment of rows to columns (the Hungarian method, Kuhn 1955 / Munkres 1957, in
/// the O(n³) shortest-augmenting-path form with row and column potentials: Jonker & Volgenant
/// 1987, Burkard, Dell'Amico & Martello, "Assignment Problems" §4.4). `cost` is row-major, rows ×
/// cols; an infinite (or NaN) entry is a pair that may not be assigned — the gate. Pairs are
/// taken to minimize the total cost of the assigned pairs, every row and column assigned at most
/// once, and as many pairs as the gate allows are assigned (a gated assignment: among assignments
/// of the largest size, the cheapest). `scratch`-free: allocates O(rows + cols) per call.
Assignment SolveAssignment(std::span<const double> cost, int rows, int cols);

}  // namespace slipstream
