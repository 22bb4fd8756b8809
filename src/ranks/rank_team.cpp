#include "rank_team.hpp"

#include <cstdlib>
#include <numeric>

#include "launch.hpp"

namespace wisp {

void initialise_mpi() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit([] {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised) MPI_Finalize();
    });
}

RankTeam RankTeam::of(MPI_Comm comm) {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    return RankTeam(comm, rank, size);
}

void RankTeam::set_shares(std::vector<int> counts) {
    counts_ = std::move(counts);
    offsets_.assign(counts_.size(), 0);
    std::exclusive_scan(counts_.begin(), counts_.end(), offsets_.begin(), 0);
}

void RankTeam::share_bytes(void* data, MPI_Datatype type, std::size_t size) {
    if (!many()) return;
    MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, data, counts_.data(), offsets_.data(), type, comm_);
    const long others = std::accumulate(counts_.begin(), counts_.end(), 0L) - counts_[rank_];
    bytes_received += static_cast<double>(others) * static_cast<double>(size);
}

double RankTeam::max(double v) const {
    if (!many()) return v;
    double result = v;
    MPI_Allreduce(&v, &result, 1, MPI_DOUBLE, MPI_MAX, comm_);
    return result;
}

std::uint32_t RankTeam::min(std::uint32_t v) const {
    if (!many()) return v;
    std::uint32_t result = v;
    MPI_Allreduce(&v, &result, 1, MPI_UINT32_T, MPI_MIN, comm_);
    return result;
}

std::vector<int> RankTeam::gather(const std::vector<int>& mine) const {
    if (!many()) return mine;
    std::vector<int> counts(size_), at(size_, 0);
    const int count = static_cast<int>(mine.size());
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
    std::exclusive_scan(counts.begin(), counts.end(), at.begin(), 0);
    std::vector<int> all(at.back() + counts.back());
    MPI_Allgatherv(mine.data(), count, MPI_INT, all.data(), counts.data(), at.data(), MPI_INT, comm_);
    return all;
}

std::size_t RankTeam::sum(std::size_t v) const {
    if (!many()) return v;
    unsigned long long in = v, result = 0;
    MPI_Allreduce(&in, &result, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
    return static_cast<std::size_t>(result);
}

}  // namespace wisp
