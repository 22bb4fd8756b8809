#include "neighbour_list.hpp"

#include <omp.h>

#include <algorithm>

namespace wisp {

namespace {
// Appends to `out` every particle j within `radius` of particle i, in index order.
// The compaction is branch-free (write always, advance when inside), as whether a
// candidate is inside is close to a coin toss for the branch predictor.
void gather_neighbours(const ParticleStore& ps, const CellGrid& grid, std::uint32_t i, double radius2,
                       std::vector<std::uint32_t>& out) {
    const double xi = ps.x[i], zi = ps.z[i];
    const double* x = ps.x.data();
    const double* z = ps.z.data();
    grid.for_each_candidate(xi, zi, [&](std::uint32_t begin, std::uint32_t end) {
        std::size_t k = out.size();
        out.resize(k + (end - begin) + 1);
        std::uint32_t* slot = out.data();
        for (std::uint32_t j = begin; j < end; ++j) {
            const double dx = xi - x[j], dz = zi - z[j];
            slot[k] = j;
            k += dx * dx + dz * dz < radius2;
        }
        out.resize(k);
    });
}
}  // namespace

void NeighbourList::build(const ParticleStore& ps, const CellGrid& grid, double radius) {
    radius_ = radius;
    const double radius2 = radius * radius;
    const std::size_t n = ps.size();
    offset_.resize(n + 1);
    offset_[0] = 0;
    block_nbr_.resize(grid.blocks());
    // One sweep over the candidates: each block fills its own list (and block-local
    // offsets); the blocks are contiguous in index, so their lists joined in block order
    // are the CSR list, the same for any thread count.
    for_each_block_index(grid.blocks(), [&](int b) {
        // Work on a vector of this thread's own: the vector headers of block_nbr_ share a
        // cache line, and writing them from two cores would bounce it on every append.
        std::vector<std::uint32_t> local;
        local.swap(block_nbr_[b]);
        local.clear();
        const std::uint32_t first = grid.block_first_particle(b), last = grid.block_first_particle(b + 1);
        for (std::uint32_t i = first; i < last; ++i) {
            if (ps.kind[i] == fluid || ps.kind[i] == wall) gather_neighbours(ps, grid, i, radius2, local);
            offset_[i + 1] = static_cast<std::uint32_t>(local.size());
        }
        local.swap(block_nbr_[b]);   // hand back, keeping the capacity for the next build
    });
    std::size_t total = 0;
    for (const auto& l : block_nbr_) total += l.size();
    nbr_.resize(total);
    for_each_block_index(grid.blocks(), [&](int b) {
        std::uint32_t base = 0;
        for (int k = 0; k < b; ++k) base += static_cast<std::uint32_t>(block_nbr_[k].size());
        std::copy(block_nbr_[b].begin(), block_nbr_[b].end(), nbr_.begin() + base);
        for (std::uint32_t i = grid.block_first_particle(b), e = grid.block_first_particle(b + 1); i < e; ++i)
            offset_[i + 1] += base;
    });
}

}  // namespace wisp
