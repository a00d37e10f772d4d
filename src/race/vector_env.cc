#include "race/vector_env.h"

#include <fmt/format.h>

#include <algorithm>

#include "common/input_error.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace slipstream {
namespace {

// How many times a thread polls for the next batch (or the end of this one) before it sleeps:
// about 50-100 µs, a few control ticks, so that a Python loop's own work between steps does not
// put the workers to sleep, while an idle environment does not hold a core for long.
constexpr int kSpins = 20000;

inline void CpuRelax() {
#if defined(__x86_64__)
  _mm_pause();
#endif
}

}  // namespace

VectorRaceEnv::VectorRaceEnv(int n, const RaceEnvOptions& options, int threads) {
  if (n < 1) throw InputError(fmt::format("n = {}: must be >= 1 environment", n));
  RaceEnvOptions each = options;
  each.seed_stride =
      static_cast<std::uint64_t>(n) * std::max<std::uint64_t>(1, options.seed_stride);
  for (int i = 0; i < n; ++i) envs_.push_back(std::make_unique<RaceEnv>(each));
  needs_reset_.assign(static_cast<std::size_t>(n), 0);
  errors_.resize(static_cast<std::size_t>(n));
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int count = std::clamp(threads > 0 ? threads : cores, 1, n);
  for (int t = 1; t < count; ++t) workers_.emplace_back([this, t] { Worker(t); });
}

VectorRaceEnv::~VectorRaceEnv() {
  stop_.store(true);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void VectorRaceEnv::RunOn(int thread) {
  const int stride = threads();
  for (int i = thread; i < size(); i += stride) {
    try {
      job_(i);
    } catch (...) {
      errors_[static_cast<std::size_t>(i)] = std::current_exception();
    }
  }
}

void VectorRaceEnv::Worker(int thread) {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t now = generation_.load(std::memory_order_acquire);
    for (int spin = 0; now == seen && spin < kSpins; ++spin) {
      CpuRelax();
      now = generation_.load(std::memory_order_acquire);
    }
    while (now == seen) {
      generation_.wait(seen, std::memory_order_acquire);
      now = generation_.load(std::memory_order_acquire);
    }
    seen = now;
    if (stop_.load()) return;
    RunOn(thread);
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

void VectorRaceEnv::Dispatch(std::function<void(int)> job) {
  job_ = std::move(job);
  std::fill(errors_.begin(), errors_.end(), nullptr);
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  RunOn(0);
  for (int spin = 0; pending_.load(std::memory_order_acquire) != 0; ++spin) {
    if (spin < kSpins) {
      CpuRelax();
    } else {
      std::this_thread::yield();
    }
  }
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

void VectorRaceEnv::Reset(std::optional<std::uint64_t> seed) {
  // The first reset without a seed starts from the scenario's own, each environment on its own.
  if (!seed && !envs_[0]->simulation_started()) {
    seed = envs_[0]->seed();
  }
  Dispatch([this, seed](int i) {
    if (seed) {
      envs_[static_cast<std::size_t>(i)]->Reset(*seed + static_cast<std::uint64_t>(i));
    } else {
      envs_[static_cast<std::size_t>(i)]->Reset();
    }
  });
  std::fill(needs_reset_.begin(), needs_reset_.end(), 0);
}

void VectorRaceEnv::Step(std::span<const RaceEnvAction> actions, std::span<RaceEnvStep> out,
                         std::span<std::uint8_t> reset) {
  const std::size_t n = envs_.size();
  if (actions.size() != n || out.size() != n || reset.size() != n) {
    throw InputError(fmt::format("actions: {} given for {} environments", actions.size(), n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!envs_[i]->simulation_started()) throw std::logic_error("VectorRaceEnv: step before reset");
    if (needs_reset_[i]) continue;  // its action is ignored
    if (std::string error = envs_[i]->CheckAction(actions[i]); !error.empty()) {
      throw InputError(fmt::format("env {}: {}", i, error));
    }
  }
  Dispatch([&](int index) {
    const auto i = static_cast<std::size_t>(index);
    if (needs_reset_[i]) {
      envs_[i]->Reset();
      needs_reset_[i] = 0;
      out[i] = {};
      reset[i] = 1;
      return;
    }
    out[i] = envs_[i]->Step(actions[i]);
    reset[i] = 0;
    needs_reset_[i] = out[i].terminated || out[i].truncated ? 1 : 0;
  });
}

}  // namespace slipstream
