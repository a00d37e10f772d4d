#include "eval/mot_metrics.h"

#include <cmath>

#include "perception/assignment.h"

namespace slipstream {

double MotSummary::Mota() const {
  if (truths == 0) return 0.0;
  return 1.0 -
         static_cast<double>(misses + false_positives + switches) / static_cast<double>(truths);
}
double MotSummary::Motp() const {
  return matches > 0 ? distance_sum / static_cast<double>(matches) : 0.0;
}
double MotSummary::PositionRmse() const {
  return matches > 0 ? std::sqrt(squared_distance_sum / static_cast<double>(matches)) : 0.0;
}

std::vector<std::pair<std::size_t, std::size_t>> MotAccumulator::Update(
    std::span<const MotObject> truths, std::span<const MotObject> hypotheses) {
  std::vector<int> truth_to_hypothesis(truths.size(), -1);
  std::vector<bool> hypothesis_taken(hypotheses.size(), false);
  // 1. Last frame's pairs that still hold.
  for (std::size_t g = 0; g < truths.size(); ++g) {
    const auto it = truths_.find(truths[g].id);
    if (it == truths_.end() || it->second.last_hypothesis < 0) continue;
    for (std::size_t h = 0; h < hypotheses.size(); ++h) {
      if (hypotheses[h].id != it->second.last_hypothesis || hypothesis_taken[h]) continue;
      if (Norm(truths[g].position - hypotheses[h].position) <= gate_) {
        truth_to_hypothesis[g] = static_cast<int>(h);
        hypothesis_taken[h] = true;
      }
    }
  }
  // 2. The rest by minimum total distance within the gate.
  std::vector<std::size_t> rows, cols;
  for (std::size_t g = 0; g < truths.size(); ++g)
    if (truth_to_hypothesis[g] < 0) rows.push_back(g);
  for (std::size_t h = 0; h < hypotheses.size(); ++h)
    if (!hypothesis_taken[h]) cols.push_back(h);
  std::vector<double> cost(rows.size() * cols.size(), INFINITY);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const double d = Norm(truths[rows[r]].position - hypotheses[cols[c]].position);
      if (d <= gate_) cost[r * cols.size() + c] = d;
    }
  }
  const Assignment a =
      SolveAssignment(cost, static_cast<int>(rows.size()), static_cast<int>(cols.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int c = a.row_to_column[r];
    if (c < 0) continue;
    truth_to_hypothesis[rows[r]] = static_cast<int>(cols[static_cast<std::size_t>(c)]);
    hypothesis_taken[cols[static_cast<std::size_t>(c)]] = true;
  }
  // 3. Count.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  summary_.truths += static_cast<long long>(truths.size());
  for (std::size_t g = 0; g < truths.size(); ++g) {
    TruthState& state = truths_[truths[g].id];
    const int h = truth_to_hypothesis[g];
    if (h < 0) {
      ++summary_.misses;
      if (state.ever_matched) state.gap = true;
      continue;
    }
    const MotObject& hyp = hypotheses[static_cast<std::size_t>(h)];
    const double d = Norm(truths[g].position - hyp.position);
    ++summary_.matches;
    summary_.distance_sum += d;
    summary_.squared_distance_sum += d * d;
    if (state.last_hypothesis >= 0 && state.last_hypothesis != hyp.id) ++summary_.switches;
    if (state.ever_matched && state.gap) ++summary_.fragmentations;
    state.last_hypothesis = hyp.id;
    state.ever_matched = true;
    state.gap = false;
    pairs.emplace_back(g, static_cast<std::size_t>(h));
  }
  for (std::size_t h = 0; h < hypotheses.size(); ++h)
    summary_.false_positives += hypothesis_taken[h] ? 0 : 1;
  return pairs;
}

}  // namespace slipstream
