#include "decomposition.hpp"

#include <algorithm>
#include <cstdio>

#include "errors.hpp"
#include "world.hpp"

namespace wisp {

double Decomposition::imbalance() const {
    if (shares.empty() || particles == 0) return 1.0;
    std::size_t largest = 0;
    for (const RankShare& s : shares) largest = std::max(largest, s.particles);
    return static_cast<double>(largest) * static_cast<double>(shares.size()) / static_cast<double>(particles);
}

Decomposition decompose(const Settings& s, int ranks) {
    if (ranks < 1) throw InputError("--ranks: expected a whole number >= 1, got " + std::to_string(ranks));
    World w(s);
    w.grid.set_ranks(ranks, 0);   // the cut every rank makes; this process plays rank 0
    w.sort();
    Decomposition d;
    d.cells_x = w.grid.cells_x(), d.cells_z = w.grid.cells_z();
    d.particles = w.ps.size();
    const int per_rank = w.grid.blocks_per_rank();
    for (int r = 0; r < ranks; ++r) {
        RankShare share;
        share.first_cell = w.grid.block_first_cell(r * per_rank);
        share.end_cell = w.grid.block_first_cell((r + 1) * per_rank);
        const auto [begin, end] = w.grid.rank_particles(r);
        share.particles = end - begin;
        share.fluid = static_cast<std::size_t>(std::count(w.ps.kind.begin() + begin, w.ps.kind.begin() + end, fluid));
        d.shares.push_back(share);
    }
    return d;
}

std::string describe(const Decomposition& d) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line,
                  "# Over %zu ranks: each computes a contiguous range of the %d x %d cells (rows along x, from the bottom up), "
                  "cut again at every step; at the first step, %zu particles, imbalance %.3f (largest share / mean)\n",
                  d.shares.size(), d.cells_x, d.cells_z, d.particles, d.imbalance());
    out += line;
    for (std::size_t r = 0; r < d.shares.size(); ++r) {
        const RankShare& s = d.shares[r];
        std::snprintf(line, sizeof line, "#   rank %zu: cells %d-%d (rows %d-%d), %zu particles, %zu of them fluid\n", r,
                      s.first_cell, s.end_cell - 1, s.first_cell / std::max(d.cells_x, 1),
                      (s.end_cell - 1) / std::max(d.cells_x, 1), s.particles, s.fluid);
        out += line;
    }
    return out;
}

}  // namespace wisp
