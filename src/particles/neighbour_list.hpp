#pragma once
// Neighbour list in CSR form, built once per step from the cell-sorted particles
// (rows of three cells as one index range). Its radius is the kernel support plus a
// skin, so the predictor-corrector's second stage can reuse it while no pair has
// closed the skin; neighbours of particle i are nbr[begin(i) .. end(i)), in
// index order, i itself left out: its term is 0 in every pass over the list but the
// sums of W (the summation density, DI's average), which add it on their own
// (density_pass.hpp, self_W). Dummy particles have no list: they compute nothing.
// The list is one array in which each block of cells has a region (with a little room
// to spare between them), so a build writes each entry once and keeps no second copy.
#include <cstdint>
#include <vector>

#include "cell_grid.hpp"
#include "particle_store.hpp"

namespace wisp {

// Kernel values kept per neighbour-list entry ((1/r) dW/dr, and W where a pass needs it),
// in single precision: the list's largest arrays, at half the memory. Each value is
// computed in double and rounded once; every use widens it again, and the entries of i's
// and j's lists for one pair round alike, so pair forces stay antisymmetric.
using PairFactors = std::vector<float>;

// The force pass's pair loop runs over whole vectors of pair_lanes doubles (an AVX-512
// register), reading kernel factors up to pair_lanes - 1 entries past a particle's last
// (density_pass.hpp, padded_count); the list, and every array sized by pair_count(), ends
// in that many spare entries.
inline constexpr std::uint32_t pair_lanes = 8;

class NeighbourList {
public:
    // With distances, also writes every entry's squared distance, rounded to float, into
    // it (sized like the list), for the density pass that follows at these positions: it
    // reads them there instead of gathering the neighbours' positions, and overwrites them
    // with the kernel's factors (density_pass.hpp).
    void build(const ParticleStore& ps, const CellGrid& grid, double radius, PairFactors* distances = nullptr);
    // Whether `values` holds the squared distances of the last build, not yet taken.
    bool holds_distances(const PairFactors& values) const { return distances_ == &values; }
    void distances_taken() { distances_ = nullptr; }

    std::uint32_t begin(std::size_t i) const { return begin_[i]; }
    std::uint32_t end(std::size_t i) const { return end_[i]; }
    const std::uint32_t* data() const { return nbr_.data(); }
    double radius() const { return radius_; }
    // Entries the per-pair arrays need: the list, with the gaps between the blocks' regions.
    std::size_t pair_count() const { return nbr_.size(); }

private:
    double radius_ = 0.0;
    const PairFactors* distances_ = nullptr;   // where the last build wrote them, until taken
    std::vector<std::uint32_t> begin_, end_;   // per particle: its entries in nbr_
    std::vector<std::uint32_t> nbr_;            // the blocks' regions, one after another
    std::vector<std::size_t> region_;           // blocks + 1 region starts in nbr_
    std::vector<std::size_t> block_needed_;     // entries each block needed at the last build
    std::vector<std::size_t> block_widest_row_; // its most candidates in one row of cells
    std::vector<char> block_fits_;              // whether each block's list fitted its region
};

}  // namespace wisp
