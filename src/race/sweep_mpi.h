#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "race/process_pool.h"

namespace slipstream {

/// The sweep's ranks under `mpirun -np K` (OpenMPI sets OMPI_COMM_WORLD_SIZE): rank 0 decides
/// which races are pending, every rank runs its share (every size-th), and rank 0 stores every
/// row. Without mpirun (or with one rank) MPI is not initialized and this is rank 0 of 1.
class SweepMpi {
 public:
  using OnResult =
      std::function<void(std::size_t job, const ProcessResult& result, const std::string& runner)>;

  SweepMpi();
  ~SweepMpi();
  SweepMpi(const SweepMpi&) = delete;
  SweepMpi& operator=(const SweepMpi&) = delete;

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool coordinator() const { return rank_ == 0; }
  /// Where a race ran: the host, and the rank under mpirun.
  std::string Runner() const;

  /// Rank 0's pending jobs, to every rank (collective). Rank 0 passes nullopt when it failed
  /// before it had them: every rank then gets nullopt (and rank 0 reports the error) instead of
  /// waiting for a list that never comes.
  std::optional<std::vector<std::size_t>> Share(
      const std::optional<std::vector<std::size_t>>& pending);
  /// This rank's share of `pending`: every size-th job from its rank.
  std::vector<std::size_t> ShareOf(const std::vector<std::size_t>& pending) const;

  /// A rank other than 0: a finished race to rank 0.
  void Send(std::size_t job, const ProcessResult& result);
  /// Rank 0: the results the other ranks have sent so far.
  void Receive(const OnResult& on_result);
  /// Every rank once its races are done: the others tell rank 0, rank 0 receives until every
  /// rank has; then MPI ends.
  void Finish(const OnResult& on_result);

 private:
  bool active_ = false;
  bool finalized_ = false;
  int rank_ = 0, size_ = 1;
  int ranks_done_ = 1;
};

}  // namespace slipstream
