#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <thread>
#include <vector>

#include "race/race_env.h"

namespace slipstream {

/// n RaceEnvs stepped together, each on one of `threads` threads (the caller's included), with
/// Gymnasium's "next step" autoreset: an environment whose race ended is reset by the step after,
/// which ignores its action and returns the reset's observation with reward 0. Environment i is
/// seeded with seed + i on Reset and advances by n per autoreset, so the n never share an episode
/// and each gives what a RaceEnv of its own would (tested).
///
/// The step is a barrier: the threads spin briefly for the next batch and then sleep, so that a
/// 50 Hz tick of ~20 µs is not dominated by waking threads up.
class VectorRaceEnv {
 public:
  /// `threads` ≤ 0: one per core, at most n. Throws InputError as RaceEnv does.
  VectorRaceEnv(int n, const RaceEnvOptions& options, int threads = 0);
  ~VectorRaceEnv();
  VectorRaceEnv(const VectorRaceEnv&) = delete;
  VectorRaceEnv& operator=(const VectorRaceEnv&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  RaceEnv& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }
  const RaceEnv& env(int i) const { return *envs_[static_cast<std::size_t>(i)]; }

  /// Resets every environment (i with seed + i when a seed is given).
  void Reset(std::optional<std::uint64_t> seed = std::nullopt);
  /// One tick of every environment; `actions` holds n of them. Checks all of them first: a bad
  /// one throws InputError "env I: action...." and steps nothing. `out` gets n results; an
  /// environment reset by this step (autoreset) has `reset[i]` true.
  void Step(std::span<const RaceEnvAction> actions, std::span<RaceEnvStep> out,
            std::span<std::uint8_t> reset);

 private:
  void RunOn(int thread);  // this thread's share of the current batch
  void Worker(int thread);
  void Dispatch(std::function<void(int)> job);

  std::vector<std::unique_ptr<RaceEnv>> envs_;
  std::vector<std::uint8_t> needs_reset_;
  std::vector<std::thread> workers_;
  std::function<void(int)> job_;  // the batch: called with each env index
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> pending_{0};
  std::atomic<bool> stop_{false};
  std::vector<std::exception_ptr> errors_;
};

}  // namespace slipstream
