#include "decomposition.hpp"

#include <algorithm>
#include <cstdio>

#include "errors.hpp"

namespace wisp {

double Decomposition::imbalance() const {
    if (slabs.empty() || particles == 0) return 1.0;
    std::size_t largest = 0;
    for (const Slab& s : slabs) largest = std::max(largest, s.particles);
    return static_cast<double>(largest) * static_cast<double>(slabs.size()) / static_cast<double>(particles);
}

std::vector<std::size_t> particles_per_column(const World& w) {
    std::vector<std::size_t> counts(static_cast<std::size_t>(w.grid.cells_x()), 0);
    for (std::size_t i = 0; i < w.ps.size(); ++i) {
        if (w.ps.kind[i] != fluid && w.ps.kind[i] != wall) continue;
        ++counts[static_cast<std::size_t>(w.grid.cell_of(w.ps.x[i], w.ps.z[i]) % w.grid.cells_x())];
    }
    return counts;
}

Decomposition cut_into_slabs(const std::vector<std::size_t>& counts, int ranks, int halo, double x0, double cell_size) {
    const int columns = static_cast<int>(counts.size());
    if (ranks < 1) throw InputError("--ranks: expected a whole number >= 1, got " + std::to_string(ranks));
    if (static_cast<long>(ranks) * halo > columns)
        throw InputError(std::to_string(ranks) + " ranks need slabs of at least " + std::to_string(halo) +
                         " cell column" + (halo == 1 ? "" : "s") + " (the halo), and this case is " + std::to_string(columns) +
                         " cell columns wide: at most " + std::to_string(columns / halo) + " ranks");
    Decomposition d;
    d.columns = columns, d.halo_columns = halo, d.cell_size = cell_size;
    std::vector<std::size_t> before(counts.size() + 1, 0);   // particles in the columns before c
    for (int c = 0; c < columns; ++c) before[c + 1] = before[c] + counts[c];
    d.particles = before.back();
    int first = 0;
    for (int k = 1; k <= ranks; ++k) {
        int end = columns;
        if (k < ranks) {
            // The first column boundary at which k / ranks of the particles lie before it.
            const double target = static_cast<double>(d.particles) * k / ranks;
            end = first + halo;
            while (end < columns && static_cast<double>(before[end]) < target) ++end;
            end = std::min(end, columns - (ranks - k) * halo);   // room for the slabs after it
        }
        Slab s;
        s.first_column = first, s.end_column = end;
        s.x0 = x0 + first * cell_size, s.x1 = x0 + end * cell_size;
        s.particles = before[end] - before[first];
        d.slabs.push_back(s);
        first = end;
    }
    return d;
}

Decomposition decompose(const World& w, int ranks) {
    return cut_into_slabs(particles_per_column(w), ranks, w.grid.reach(), w.grid.xmin(), w.grid.cell_size());
}

std::string describe(const Decomposition& d) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line,
                  "# Decomposition over %zu ranks: slabs of cell columns along x (%d columns of %.4g m, a halo of %d), "
                  "%zu fluid and wall particles, imbalance %.3f (largest slab / mean)\n",
                  d.slabs.size(), d.columns, d.cell_size, d.halo_columns, d.particles, d.imbalance());
    out += line;
    for (std::size_t r = 0; r < d.slabs.size(); ++r) {
        const Slab& s = d.slabs[r];
        std::snprintf(line, sizeof line, "#   rank %zu: columns %d-%d, x in [%.4g, %.4g) m, %zu particles\n", r, s.first_column,
                      s.end_column - 1, s.x0, s.x1, s.particles);
        out += line;
    }
    out += "# (runs across ranks are not built yet: docs/multinode.md)\n";
    return out;
}

}  // namespace wisp
