#pragma once
// The cut of a case into slabs of cell columns along x, one a rank (docs/multinode.md,
// "Decomposition"): each slab holds about an equal share of the particles that carry work
// (fluid and wall particles; dummies copy their wall particle), and is at least as wide
// as the halo it needs from each neighbour (the grid's search reach, in columns). Today
// `wisp check --ranks P` prints it; the runs across ranks that will use it are not built
// yet (issue 33).
#include <cstddef>
#include <string>
#include <vector>

#include "world.hpp"

namespace wisp {

struct Slab {
    int first_column = 0, end_column = 0;   // [first, end) of the grid's cell columns
    double x0 = 0, x1 = 0;                  // m, the columns' extent
    std::size_t particles = 0;              // fluid and wall particles in it
};

struct Decomposition {
    std::vector<Slab> slabs;
    int columns = 0, halo_columns = 0;
    double cell_size = 0;
    std::size_t particles = 0;
    // Largest slab over the mean: 1 is perfect balance.
    double imbalance() const;
};

// Per column, the fluid and wall particles of the world as it stands.
std::vector<std::size_t> particles_per_column(const World& w);

// Cuts `counts` (particles per column) into `ranks` slabs, each at least `halo` columns
// wide: cut k at the first column where the running count reaches k / ranks of the total,
// moved right where a slab would be narrower than the halo. Throws InputError, naming the
// rank count and the width in columns, when ranks * halo columns do not fit.
Decomposition cut_into_slabs(const std::vector<std::size_t>& counts, int ranks, int halo, double x0, double cell_size);

Decomposition decompose(const World& w, int ranks);

// Lines for `wisp check --ranks P`, each starting with "# " (TOML comments).
std::string describe(const Decomposition& d);

}  // namespace wisp
