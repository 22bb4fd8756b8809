#pragma once
// How a run across P MPI ranks shares out the work (rank_team.hpp): the cell grid, in its
// order (rows of cells along x, from the bottom up), is cut into P contiguous ranges of
// cells with equal shares of the particles, and rank r computes the particles of range r.
// The cut is made again at every step's cell sort, so it follows the fluid as it sweeps
// across the tank: a rank's share is off the mean by at most the particles of one cell.
// `wisp check --ranks P` prints the cut of the case's first step.
#include <cstddef>
#include <string>
#include <vector>

#include "settings.hpp"

namespace wisp {

struct RankShare {
    int first_cell = 0, end_cell = 0;   // [first, end) in the grid's order
    std::size_t particles = 0, fluid = 0;
};

struct Decomposition {
    std::vector<RankShare> shares;
    int cells_x = 0, cells_z = 0;
    std::size_t particles = 0;
    // Largest share over the mean: 1 is perfect balance.
    double imbalance() const;
};

// The cut of the case's first step over `ranks` ranks (InputError below 1).
Decomposition decompose(const Settings& s, int ranks);

// Lines for `wisp check --ranks P`, each starting with "# " (TOML comments).
std::string describe(const Decomposition& d);

}  // namespace wisp
