#include "world.hpp"

#include <omp.h>

#include <algorithm>

namespace wisp {

World::World(const Settings& s) : settings(s) {
    extent = build_scene(settings, ps);
    fluid_count = static_cast<std::size_t>(std::count(ps.kind.begin(), ps.kind.end(), fluid));
    // Cells as wide as the longest list radius, searched one cell around. (Cells of half
    // that width searched two around have fewer candidates, but measured slower here:
    // five short rows cost more than three long ones.)
    constexpr int reach = 1;
    grid.configure(extent.xmin, extent.zmin, extent.xmax, extent.zmax, (2.0 * settings.h() + max_skin()) / reach, reach);
}

void World::sort() {
    const double t0 = omp_get_wtime();
    grid.sort(ps, order);
    reorder(ps, order, reorder_buffers);
    times.sort += omp_get_wtime() - t0;
    times.neighbours += omp_get_wtime() - t0;
}

void World::find_neighbours(double skin) {
    const double t0 = omp_get_wtime();
    neighbours.build(ps, grid, 2.0 * settings.h() + skin);
    times.neighbours += omp_get_wtime() - t0;
}

}  // namespace wisp
