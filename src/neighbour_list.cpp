#include "neighbour_list.hpp"

namespace wisp {

namespace {
// Calls visit(j) for every particle j within `radius` of particle i, in index order.
template <class Visit>
void scan_candidates(const ParticleStore& ps, const CellGrid& grid, std::uint32_t i, double radius2, Visit&& visit) {
    const int c = grid.cell_of(ps.x[i], ps.z[i]);
    const int cx = c % grid.cells_x(), cz = c / grid.cells_x();
    const double xi = ps.x[i], zi = ps.z[i];
    for (int dz = -1; dz <= 1; ++dz) {
        if (cz + dz < 0 || cz + dz >= grid.cells_z()) continue;
        const IndexRange r = grid.row(cx, cz + dz);
        for (std::uint32_t j = r.begin; j < r.end; ++j) {
            const double dx = xi - ps.x[j], dzz = zi - ps.z[j];
            if (dx * dx + dzz * dzz < radius2) visit(j);
        }
    }
}
}  // namespace

void NeighbourList::build(const ParticleStore& ps, const CellGrid& grid, double radius) {
    radius_ = radius;
    const double radius2 = radius * radius;
    const std::size_t n = ps.size();
    offset_.assign(n + 1, 0);
    // Count, scan, fill: two sweeps over the candidates, no per-particle allocation.
    for_each_particle(grid, fluid, wall, [&](std::uint32_t i) {
        std::uint32_t count = 0;
        scan_candidates(ps, grid, i, radius2, [&](std::uint32_t) { ++count; });
        offset_[i + 1] = count;
    });
    for (std::size_t i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
    nbr_.resize(offset_[n]);
    for_each_particle(grid, fluid, wall, [&](std::uint32_t i) {
        std::uint32_t k = offset_[i];
        scan_candidates(ps, grid, i, radius2, [&](std::uint32_t j) { nbr_[k++] = j; });
    });
}

}  // namespace wisp
