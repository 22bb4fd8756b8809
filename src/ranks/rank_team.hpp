#pragma once
// The MPI ranks that run one case together (docs/multinode.md): each holds every particle,
// computes its share of them (a contiguous range of the cell-sorted arrays: the particles of
// its blocks of cells, CellGrid) and, after each pass whose results another rank's particles
// read, sends that share to every rank (share). The particle arrays are then the same on
// every rank at every step, so a result does not depend on the rank count, bit for bit
// (the pressure solve aside: hypre sums its inner products by rank). With one rank nothing
// here calls MPI.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wisp {

class RankTeam {
public:
    // One process alone: no MPI call is made for it.
    static RankTeam single() { return RankTeam(MPI_COMM_SELF, 0, 1); }
    // Every rank of `comm` (MPI initialised).
    static RankTeam of(MPI_Comm comm);

    MPI_Comm comm() const { return comm_; }
    int rank() const { return rank_; }
    int size() const { return size_; }
    bool many() const { return size_ > 1; }
    bool leads() const { return rank_ == 0; }

    // Each rank's share of the particle arrays: rank r computes [offset[r], offset[r] + count[r]).
    void set_shares(std::vector<int> counts);
    std::size_t share_begin() const { return static_cast<std::size_t>(offsets_[rank_]); }
    std::size_t share_end() const { return share_begin() + static_cast<std::size_t>(counts_[rank_]); }

    // Sends this rank's share of `field` to every rank and receives theirs (MPI_Allgatherv
    // in place); a no-op on one rank. Counts the bytes received.
    void share(std::vector<double>& field) { share_bytes(field.data(), MPI_DOUBLE, sizeof(double)); }
    void share(std::vector<std::uint8_t>& field) { share_bytes(field.data(), MPI_UNSIGNED_CHAR, 1); }

    // Reductions over the ranks, exact (so independent of the rank count); identity on one rank.
    double max(double v) const;
    std::uint32_t min(std::uint32_t v) const;
    std::size_t sum(std::size_t v) const;
    // Every rank's `mine`, joined in rank order, on every rank (MPI_Allgatherv); `mine` on one rank.
    std::vector<int> gather(const std::vector<int>& mine) const;

    double bytes_received = 0.0;     // by share(), summed over the run (World::share times it)

private:
    RankTeam(MPI_Comm comm, int rank, int size) : comm_(comm), rank_(rank), size_(size), counts_(1, 0), offsets_(1, 0) {}
    void share_bytes(void* data, MPI_Datatype type, std::size_t size);

    MPI_Comm comm_;
    int rank_, size_;
    std::vector<int> counts_, offsets_;
};

}  // namespace wisp
