#include "world.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "errors.hpp"
#include "mirror_walls.hpp"

namespace wisp {

World::World(const Settings& s, RankTeam ranks) : settings(s), team(std::move(ranks)) {
    grid.set_ranks(team.size(), team.rank());
    extent = build_scene(settings, ps);
    solids = solid_walls(settings);
    const std::vector<int> body = moving_body(settings, solids, ps);   // the store is in id order here
    for (std::uint32_t i = 0; i < ps.size(); ++i)
        if (body[i] >= 0) moving.ids.push_back(ps.id[i]), moving.shape.push_back(body[i]), moving.x0.push_back(ps.x[i]), moving.z0.push_back(ps.z[i]);
    if (!moving.empty()) {
        moving.shape_of_id = body;
        moving.shift.resize(settings.walls.size()), moving.velocity.resize(settings.walls.size());
        moving.acceleration.resize(settings.walls.size());
    }
    place_walls(0.0);
    if (s.method.scheme == SchemeKind::wcsph && s.time.verlet) ps.carries_rates = true, ps.use(ps.drho);
    fluid_count = static_cast<std::size_t>(std::count(ps.kind.begin(), ps.kind.end(), fluid));
    persistent_count = ps.size();
    mirror_walls = s.boundary.treatment == BoundaryTreatment::mirror;
    const double g = std::hypot(s.physics.gx, s.physics.gz);
    if (s.boundary.hydrostatic_dummies) dummy_rho0_gx_ = s.physics.rho0 * s.physics.gx, dummy_rho0_gz_ = s.physics.rho0 * s.physics.gz;
    const double fall_height = s.has_walls() ? s.domain.tank_height : extent.zmax - extent.zmin;
    speed_limit = g > 0 ? 10.0 * std::sqrt(2.0 * g * fall_height) : std::numeric_limits<double>::infinity();
    configure_grid(extent.xmin, extent.zmin, extent.xmax, extent.zmax);
}

void World::place_walls(double time) {
    if (moving.empty()) return;
    moving.speed = 0.0;
    for (std::size_t k = 0; k < settings.walls.size(); ++k) {
        const WallMotion& m = settings.walls[k].motion;
        if (!m.moves()) continue;
        const WallMotion::Vec d = m.displacement(time), v = m.velocity(time);
        moving.shift[k] = d, moving.velocity[k] = v, moving.acceleration[k] = m.acceleration(time);
        solids.place(k, d.x, d.z);
        moving.speed = std::max(moving.speed, std::hypot(v.x, v.z));
    }
    for (std::size_t n = 0; n < moving.ids.size(); ++n) {
        const WallMotion::Vec d = moving.shift[moving.shape[n]], v = moving.velocity[moving.shape[n]];
        const std::uint32_t i = ps.index_of_id[moving.ids[n]];
        ps.x[i] = moving.x0[n] + d.x, ps.z[i] = moving.z0[n] + d.z;
        ps.ux[i] = v.x, ps.uz[i] = v.z;
    }
}

void World::configure_grid(double xmin, double zmin, double xmax, double zmax) {
    // Cells as wide as the longest list radius, searched one cell around. (Cells of half
    // that width searched two around have fewer candidates, but measured slower here:
    // five short rows cost more than three long ones.)
    constexpr int reach = 1;
    grid.configure(xmin, zmin, xmax, zmax, (2.0 * settings.h() + max_skin()) / reach, reach);
}

// An open domain's grid covers the particles' bounding box of this step.
void World::follow_particles() {
    const auto [xmin, xmax] = std::minmax_element(ps.x.begin(), ps.x.end());
    const auto [zmin, zmax] = std::minmax_element(ps.z.begin(), ps.z.end());
    if (ps.size() == 0 || !std::isfinite(*xmin + *xmax + *zmin + *zmax)) return;   // check_health names the culprit
    configure_grid(*xmin, *zmin, *xmax, *zmax);
}

void World::sort() {
    const double t0 = omp_get_wtime();
    if (mirror_walls) regenerate_mirror_images(*this);
    if (!settings.has_walls()) follow_particles();
    grid.sort(ps, order, ps.index_of_id);   // scratch until reorder() rebuilds it
    reorder(ps, order, reorder_bytes);
    if (team.many()) {   // each rank's share: the particles of its blocks
        std::vector<int> counts(team.size());
        for (int r = 0; r < team.size(); ++r) {
            const IndexRange share = grid.rank_particles(r);
            counts[r] = static_cast<int>(share.end - share.begin);
        }
        team.set_shares(std::move(counts));
    }
    const double m0 = ps.size() > 0 ? ps.mass[0] : 0.0;
    common_mass_ = std::all_of(ps.mass.begin(), ps.mass.end(), [m0](double m) { return m == m0; }) ? m0 : 0.0;
    // The images' no-slip velocities are scratch, not reordered: made again in the new order.
    if (mirror_walls && settings.boundary.no_slip) refresh_mirror_images(*this);
    times.sort += omp_get_wtime() - t0;
    times.neighbours += omp_get_wtime() - t0;
}

World::WallSide World::tank_side(std::uint32_t i) const {
    if (!settings.has_walls()) return WallSide::inside;
    const double x = ps.x[i], z = ps.z[i], length = extent.tank_length;
    const double thickness = extent.xmax - length;   // wall particles, or the room for images
    const bool beside = x < 0.0 || x > length;       // beyond a side wall's inner face
    if (beside && z > extent.tank_height - thickness) return WallSide::over;
    const auto past = [&](double d) { return x < -d || x > length + d || z < -d; };
    const double half = 0.5 * settings.domain.dr0;
    if (mirror_walls) return past(half) ? WallSide::through : past(0.0) ? WallSide::in_wall : WallSide::inside;
    return past(thickness) ? WallSide::through : past(half) ? WallSide::in_wall : WallSide::inside;
}

World::WallSide World::wall_side(std::uint32_t i) const {
    const WallSide side = tank_side(i);
    if (side != WallSide::inside || solids.empty()) return side;
    const double depth = solids.depth(ps.x[i], ps.z[i]), half = 0.5 * settings.domain.dr0;
    return depth > solids.layer_depth() ? WallSide::through : depth > half ? WallSide::in_wall : WallSide::inside;
}

void World::spill_over_walls() {
    if (!settings.has_walls()) return;
    for (std::size_t i = 0; i < ps.size(); ++i) {   // serial: cheap beside a step, and rarely true
        if (ps.kind[i] != fluid || tank_side(static_cast<std::uint32_t>(i)) != WallSide::over) continue;   // [[walls]] have no top
        ps.kind[i] = spilled;
        ps.mass[i] = 0.0;
        ps.ux[i] = ps.uz[i] = ps.p[i] = 0.0;
        ++spilled_count;
        common_mass_ = 0.0;   // till the next sort, which may come steps later (time.stepping = "dual")
    }
}

void World::refresh_images() {
    if (mirror_walls) refresh_mirror_images(*this);
}

void World::find_neighbours(double skin, PairFactors* distances) {
    // Cells reach 2h + max_skin(): a larger radius would miss pairs in its outer ring.
    if (skin > max_skin()) throw std::logic_error("World::find_neighbours: a skin larger than max_skin()");
    const double t0 = omp_get_wtime();
    neighbours.build(ps, grid, 2.0 * settings.h() + skin, distances);
    times.neighbours += omp_get_wtime() - t0;
}

double World::max_fluid_norm(const std::vector<double>& a, const std::vector<double>& b) const {
    return std::sqrt(team.max(reduce_particles(grid, 0.0, [](double u, double v) { return std::max(u, v); }, [&](std::uint32_t i) {
        return ps.kind[i] == fluid ? a[i] * a[i] + b[i] * b[i] : 0.0;
    })));
}

std::size_t World::count_fluid(WallSide where) const {
    if (!settings.has_walls()) return 0;
    return team.sum(reduce_particles(grid, std::size_t{0}, [](std::size_t a, std::size_t b) { return a + b; }, [&](std::uint32_t i) {
        return std::size_t{ps.kind[i] == fluid && wall_side(i) == where};
    }));
}

void World::check_health(bool walls_may_leak) const {
    constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    // The lowest id of a sick fluid particle, where `side` says where a particle stands: the
    // tank's walls alone in a case without [[walls]], chosen here once.
    const auto lowest_sick = [&](auto&& side) {
        return team.min(reduce_particles(grid, none, [](std::uint32_t a, std::uint32_t b) { return std::min(a, b); },
                                         [&](std::uint32_t i) {
            if (ps.kind[i] != fluid) return none;
            const bool finite = std::isfinite(ps.x[i]) && std::isfinite(ps.z[i]) && std::isfinite(ps.ux[i]) &&
                                std::isfinite(ps.uz[i]) && std::isfinite(ps.p[i]);
            const bool inside = walls_may_leak || side(i) != WallSide::through;
            const bool plausible = ps.ux[i] * ps.ux[i] + ps.uz[i] * ps.uz[i] <= speed_limit * speed_limit;
            return finite && inside && plausible ? none : ps.id[i];
        }));
    };
    const std::uint32_t bad = solids.empty() ? lowest_sick([this](std::uint32_t i) { return tank_side(i); })
                                             : lowest_sick([this](std::uint32_t i) { return wall_side(i); });
    if (bad == none) return;
    const std::uint32_t i = ps.index_of_id[bad];
    const bool finite = std::isfinite(ps.x[i] + ps.z[i] + ps.ux[i] + ps.uz[i] + ps.p[i]);
    const bool inside = walls_may_leak || wall_side(i) != WallSide::through;
    char what[96];
    if (!finite) std::snprintf(what, sizeof what, "has a non-finite value");
    else if (!inside) std::snprintf(what, sizeof what, "went through a wall");
    else std::snprintf(what, sizeof what, "is faster than %.3g m/s (10 x free fall from the tank top)", speed_limit);
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "run diverged at step %ld, t = %.6g s: particle %u %s at x = %.6g m, z = %.6g m, "
                  "u = (%.4g, %.4g) m/s, p = %.6g Pa",
                  step, t, bad, what, ps.x[i], ps.z[i], ps.ux[i], ps.uz[i], ps.p[i]);
    throw RunFailure(msg);
}

}  // namespace wisp
