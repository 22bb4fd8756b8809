#pragma once
// Cell grid and counting sort (docs/design.md "Data"; count, scan, permute as in Cabana's
// LinkedCellList). Cells have the kernel support 2h as size. Particles are binned by
// (cell, kind), so inside each cell fluid comes first, then wall, then dummy: a pass
// over fluid targets is a range per cell, and once sorted, the three cells x-1..x+1 of
// a row are one contiguous index range.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "particle_store.hpp"

namespace wisp {

struct IndexRange {
    std::uint32_t begin, end;
};

class CellGrid {
public:
    // Covers [xmin, xmax] x [zmin, zmax]; particles beyond it are kept in the edge cells.
    // Every particle within `reach` cells (Chebyshev) of a cell is a neighbour candidate,
    // so a search radius up to reach * cell_size is complete.
    void configure(double xmin, double zmin, double xmax, double zmax, double cell_size, int reach);

    // Counting sort by (cell, kind): order[new_index] = old_index; fills the cell offsets.
    // bin_of is scratch, each particle's bin, that the sort overwrites (World::sort lends it
    // ps.index_of_id, which reorder() rebuilds next: 4 B a particle the grid need not hold).
    void sort(const ParticleStore& ps, std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& bin_of);

    int cells_x() const { return ncx_; }
    int cells_z() const { return ncz_; }
    int cell_count() const { return ncx_ * ncz_; }
    int cell_of(double x, double z) const;

    // Particles of cell c with kind in [first, last].
    IndexRange range(int c, Kind first, Kind last) const {
        return {bin_start_[kind_count * c + first], bin_start_[kind_count * c + last + 1]};
    }
    // All particles of the cells (cx-reach..cx+reach, cz), clipped to the grid.
    IndexRange row(int cx, int cz) const;
    int reach() const { return reach_; }
    double xmin() const { return xmin_; }
    double cell_size() const { return 1.0 / inv_cell_; }

    // Calls visit(j) for every particle j of the (2 reach + 1)^2 cells around (x, z),
    // row by row, in index order.
    template <class Visit>
    void for_each_candidate(double x, double z, Visit&& visit) const {
        const int c = cell_of(x, z);
        const int cx = c % ncx_, cz = c / ncx_;
        for (int row_z = std::max(cz - reach_, 0); row_z <= std::min(cz + reach_, ncz_ - 1); ++row_z) {
            const IndexRange r = row(cx, row_z);
            visit(r.begin, r.end);
        }
    }

    // Each thread owns one contiguous block of cells, and so one contiguous range of
    // particle indices, with about the same number of particles; every pass uses the
    // same blocks, so a particle's data stays in the cache of the core that owns it.
    // With several MPI ranks (src/ranks/rank_team.hpp) the blocks are ranks x threads, cut
    // alike on every rank, and rank r computes the threads' blocks from r x threads on:
    // its blocks [first_block(), end_block()), one contiguous range of particles.
    void set_ranks(int ranks, int rank) { ranks_ = ranks, rank_ = rank; }
    int blocks() const { return static_cast<int>(block_cell_.size()) - 1; }
    int blocks_per_rank() const { return blocks() / ranks_; }
    int first_block() const { return rank_ * blocks_per_rank(); }
    int end_block() const { return first_block() + blocks_per_rank(); }
    // The particles rank r computes: its blocks' index range.
    IndexRange rank_particles(int r) const {
        return {block_first_particle(r * blocks_per_rank()), block_first_particle((r + 1) * blocks_per_rank())};
    }
    int block_first_cell(int b) const { return block_cell_[b]; }
    std::uint32_t block_first_particle(int b) const { return bin_start_[kind_count * block_cell_[b]]; }

private:
    double xmin_ = 0, zmin_ = 0, inv_cell_ = 1;
    int ncx_ = 0, ncz_ = 0, reach_ = 1;
    int ranks_ = 1, rank_ = 0;
    std::vector<std::uint32_t> bin_start_;  // kind_count * cells + 1 offsets
    std::vector<int> block_cell_;           // blocks() + 1 cell offsets, set by sort()
};

// Runs body(b) for every block of cells b = first .. end - 1, spread over the team OpenMP
// gives. Asked for one thread per block, it usually gets them, and each thread keeps its
// block's particles in its cache from pass to pass; a smaller team (OMP_DYNAMIC, a thread
// limit, a nested region) takes several blocks per thread. A block writes only its own
// outputs, so the result is the same, bit for bit, for any team.
template <class Body>
void for_each_block_index(int first, int end, Body&& body) {
#pragma omp parallel num_threads(end - first)
    {
        const int team = omp_get_num_threads();
        for (int b = first + omp_get_thread_num(); b < end; b += team) body(b);
    }
}

// This rank's blocks (all of them on one rank).
template <class Body>
void for_each_block_index(const CellGrid& grid, Body&& body) {
    for_each_block_index(grid.first_block(), grid.end_block(), body);
}

// Runs body(i) for every particle of a kind in [first, last] of this rank's blocks, block
// by block. Each call writes only particle i's outputs (gather form): no atomics, and the
// result is the same for any thread count.
template <class Body>
void for_each_particle(const CellGrid& grid, Kind first, Kind last, Body&& body) {
    for_each_block_index(grid, [&](int b) {
        for (int c = grid.block_first_cell(b); c < grid.block_first_cell(b + 1); ++c) {
            const IndexRange r = grid.range(c, first, last);
            for (std::uint32_t i = r.begin; i < r.end; ++i) body(i);
        }
    });
}

// The same over every rank's blocks, on this rank: for cheap passes that read what other
// ranks' particles hold once it is shared (a dummy copies its wall particle, a mirror image
// its fluid particle), which is then cheaper done everywhere than shared again.
template <class Body>
void for_each_particle_of_all_ranks(const CellGrid& grid, Kind first, Kind last, Body&& body) {
    const int per_rank = grid.blocks_per_rank();
    for_each_block_index(0, per_rank, [&](int t) {
        for (int b = t; b < grid.blocks(); b += per_rank)
            for (int c = grid.block_first_cell(b); c < grid.block_first_cell(b + 1); ++c) {
                const IndexRange r = grid.range(c, first, last);
                for (std::uint32_t i = r.begin; i < r.end; ++i) body(i);
            }
    });
}

// Combines value(i) over every particle of this rank's blocks with `combine` (an exact one
// such as max or min, so the result does not depend on the thread count), block by block;
// World combines the ranks' results (World::max_fluid_norm).
template <class T, class Combine, class Value>
T reduce_particles(const CellGrid& grid, T init, Combine&& combine, Value&& value) {
    std::vector<T> partial(grid.blocks(), init);
    for_each_block_index(grid, [&](int b) {
        T acc = init;
        for (std::uint32_t i = grid.block_first_particle(b), e = grid.block_first_particle(b + 1); i < e; ++i)
            acc = combine(acc, value(i));
        partial[b] = acc;
    });
    T result = init;
    for (const T& v : partial) result = combine(result, v);
    return result;
}

// Runs body(begin, end) once per block of this rank over its particle index range.
template <class Body>
void for_each_block(const CellGrid& grid, Body&& body) {
    for_each_block_index(grid,
                         [&](int b) { body(grid.block_first_particle(b), grid.block_first_particle(b + 1)); });
}

// Permutes every state field of `ps` so that new index i holds old index order[i], then
// rebuilds ps.index_of_id. Each field is gathered into a scratch array and swapped with
// it: the doubles through ps.ax and the 32-bit fields through ps.index_of_id, which
// nothing reads before they are written again (ax by the next force pass, index_of_id
// here at the end), so the sort keeps no buffers of its own for them (12 B a particle);
// the byte fields go through `bytes`, reused from call to call.
void reorder(ParticleStore& ps, const std::vector<std::uint32_t>& order, std::vector<std::uint8_t>& bytes);

}  // namespace wisp
