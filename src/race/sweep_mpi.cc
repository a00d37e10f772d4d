#include "race/sweep_mpi.h"

#include <fmt/format.h>
#include <mpi.h>
#include <unistd.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

namespace slipstream {
namespace {

// MPI message tags: a finished race (job index, exit status, stdout, stderr, runner) and a rank's
// end.
constexpr int kTagResult = 1, kTagDone = 2;

}  // namespace

SweepMpi::SweepMpi() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (size == nullptr || std::atoi(size) < 2) return;
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
}

SweepMpi::~SweepMpi() {
  if (active_ && !finalized_) MPI_Finalize();
}

std::string SweepMpi::Runner() const {
  return active_ ? fmt::format("{}/rank{}", HostName(), rank_) : HostName();
}

std::optional<std::vector<std::size_t>> SweepMpi::Share(
    const std::optional<std::vector<std::size_t>>& pending) {
  if (!active_) return pending;
  constexpr unsigned long long kError = ~0ull;
  unsigned long long count = pending ? pending->size() : kError;
  MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  if (count == kError) return std::nullopt;
  std::vector<unsigned long long> wire(count);
  if (coordinator()) wire.assign(pending->begin(), pending->end());
  MPI_Bcast(wire.data(), static_cast<int>(count), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  return std::vector<std::size_t>(wire.begin(), wire.end());
}

std::vector<std::size_t> SweepMpi::ShareOf(const std::vector<std::size_t>& pending) const {
  std::vector<std::size_t> mine;
  for (auto i = static_cast<std::size_t>(rank_); i < pending.size();
       i += static_cast<std::size_t>(size_)) {
    mine.push_back(pending[i]);
  }
  return mine;
}

void SweepMpi::Send(std::size_t job, const ProcessResult& result) {
  const nlohmann::json j = {{"job", job},
                            {"code", result.status},
                            {"signal", result.signal},
                            {"timedOut", result.timed_out},
                            {"wall", result.wall},
                            {"stdout", result.out},
                            {"stderr", result.err},
                            {"runner", Runner()}};
  // A child that printed garbage (not UTF-8) must not stop the rank: its bytes are replaced.
  const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
}

void SweepMpi::Receive(const OnResult& on_result) {
  if (!active_ || !coordinator()) return;
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) return;
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kTagDone) {
      ++ranks_done_;
      continue;
    }
    const nlohmann::json j = nlohmann::json::parse(text);
    ProcessResult r;
    r.status = j.at("code").get<int>();
    r.signal = j.at("signal").get<int>();
    r.timed_out = j.at("timedOut").get<bool>();
    r.wall = j.at("wall").get<double>();
    r.out = j.at("stdout").get<std::string>();
    r.err = j.at("stderr").get<std::string>();
    on_result(j.at("job").get<std::size_t>(), r, j.at("runner").get<std::string>());
  }
}

void SweepMpi::Finish(const OnResult& on_result) {
  if (!active_) return;
  if (coordinator()) {
    while (ranks_done_ < size_) {
      Receive(on_result);
      usleep(20000);
    }
  } else {
    char nothing = 0;
    MPI_Send(&nothing, 0, MPI_CHAR, 0, kTagDone, MPI_COMM_WORLD);
  }
  MPI_Finalize();
  finalized_ = true;
}

}  // namespace slipstream
