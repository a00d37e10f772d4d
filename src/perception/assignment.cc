#include "perception/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slipstream {

Assignment SolveAssignment(std::span<const double> cost, int rows, int cols) {
  Assignment result;
  result.row_to_column.assign(static_cast<std::size_t>(std::max(rows, 0)), -1);
  if (rows <= 0 || cols <= 0) return result;
  // Square it: dummy rows or columns cost 0 (an unassigned real one); a gated pair costs more than
  // every allowed pair together, so the cheapest square assignment has the fewest gated pairs
  // (the most real ones) and, among those, the least cost.
  const int n = std::max(rows, cols);
  double spread = 1.0;
  for (const double c : cost) {
    if (std::isfinite(c)) spread += std::abs(c);
  }
  const double gated = 2.0 * spread;
  const auto at = [&](int r, int c) {  // 0-based, in the square
    if (r >= rows || c >= cols) return 0.0;
    const double v = cost[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                          static_cast<std::size_t>(c)];
    return std::isfinite(v) ? v : gated;
  };
  // Shortest augmenting paths from each row in turn, keeping the reduced costs
  // c(r, c) - u[r] - v[c] >= 0 (dual feasibility). Index 0 is the virtual column the path starts
  // from; column_row[c] is the row column c holds (1-based, 0 = free).
  const auto size = static_cast<std::size_t>(n) + 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(size, 0.0), v(size, 0.0), min_to(size);
  std::vector<int> column_row(size, 0), previous(size, 0);
  std::vector<char> used(size);
  for (int r = 1; r <= n; ++r) {
    column_row[0] = r;
    int column = 0;
    std::fill(min_to.begin(), min_to.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[static_cast<std::size_t>(column)] = 1;
      const int row = column_row[static_cast<std::size_t>(column)];
      double delta = inf;
      int next = 0;
      for (int c = 1; c <= n; ++c) {
        const auto uc = static_cast<std::size_t>(c);
        if (used[uc]) continue;
        const double reduced = at(row - 1, c - 1) - u[static_cast<std::size_t>(row)] - v[uc];
        if (reduced < min_to[uc]) {
          min_to[uc] = reduced;
          previous[uc] = column;
        }
        if (min_to[uc] < delta) {
          delta = min_to[uc];
          next = c;
        }
      }
      for (int c = 0; c <= n; ++c) {
        const auto uc = static_cast<std::size_t>(c);
        if (used[uc]) {
          u[static_cast<std::size_t>(column_row[uc])] += delta;
          v[uc] -= delta;
        } else {
          min_to[uc] -= delta;
        }
      }
      column = next;
    } while (column_row[static_cast<std::size_t>(column)] != 0);
    // Flip the path back to the virtual column.
    do {
      const int back = previous[static_cast<std::size_t>(column)];
      column_row[static_cast<std::size_t>(column)] = column_row[static_cast<std::size_t>(back)];
      column = back;
    } while (column != 0);
  }
  for (int c = 1; c <= n; ++c) {
    const int r = column_row[static_cast<std::size_t>(c)] - 1;
    if (r >= rows || c - 1 >= cols) continue;
    const double v_rc = cost[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                             static_cast<std::size_t>(c - 1)];
    if (!std::isfinite(v_rc)) continue;  // gated: left unassigned
    result.row_to_column[static_cast<std::size_t>(r)] = c - 1;
    result.cost += v_rc;
  }
  return result;
}

}  // namespace slipstream
