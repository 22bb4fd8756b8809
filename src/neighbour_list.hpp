#pragma once
// Neighbour list in CSR form, built once per step from the cell-sorted particles
// (rows of three cells as one index range). Its radius is the kernel support plus a
// skin, so the predictor-corrector's second stage can reuse it while no pair has
// closed the skin; neighbours of particle i are nbr[offset[i] .. offset[i+1]), in
// index order, i itself included. Dummy particles have no list: they compute nothing.
#include <cstdint>
#include <vector>

#include "cell_grid.hpp"
#include "particle_store.hpp"

namespace wisp {

class NeighbourList {
public:
    void build(const ParticleStore& ps, const CellGrid& grid, double radius);

    std::uint32_t begin(std::size_t i) const { return offset_[i]; }
    std::uint32_t end(std::size_t i) const { return offset_[i + 1]; }
    const std::uint32_t* data() const { return nbr_.data(); }
    double radius() const { return radius_; }
    std::size_t pair_count() const { return nbr_.size(); }

private:
    double radius_ = 0.0;
    std::vector<std::uint32_t> offset_;
    std::vector<std::uint32_t> nbr_;
    std::vector<std::vector<std::uint32_t>> block_nbr_;   // per block, reused between builds
};

}  // namespace wisp
