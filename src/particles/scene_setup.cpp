#include "scene_setup.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "errors.hpp"
#include "solid_walls.hpp"
#include "tait_equation.hpp"

namespace wisp {

namespace {

bool inside_fluid(const Settings& s, double x, double z) {
    for (const Rect& r : s.domain.fluid)
        if (x > r.x0 && x < r.x0 + r.width && z > r.z0 && z < r.z0 + r.height) return true;
    for (const Circle& c : s.domain.circles)
        if ((x - c.xc) * (x - c.xc) + (z - c.zc) * (z - c.zc) < c.radius * c.radius) return true;
    for (const WallShape& f : s.domain.fluid_polygons)
        if (inside_polygon(f.x, f.z, x, z)) return true;
    return false;
}

// The lattice columns i and rows k whose points (i + 1/2, k + 1/2) dr0 can lie in a fluid
// shape: [i0, i1) x [k0, k1).
struct LatticeRange {
    long i0, i1, k0, k1;
};

LatticeRange fluid_lattice(const Settings& s) {
    double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
    for (const Rect& r : s.domain.fluid)
        xmin = std::min(xmin, r.x0), xmax = std::max(xmax, r.x0 + r.width), zmin = std::min(zmin, r.z0),
        zmax = std::max(zmax, r.z0 + r.height);
    for (const Circle& c : s.domain.circles)
        xmin = std::min(xmin, c.xc - c.radius), xmax = std::max(xmax, c.xc + c.radius), zmin = std::min(zmin, c.zc - c.radius),
        zmax = std::max(zmax, c.zc + c.radius);
    for (const WallShape& f : s.domain.fluid_polygons)
        for (std::size_t k = 0; k < f.x.size(); ++k)
            xmin = std::min(xmin, f.x[k]), xmax = std::max(xmax, f.x[k]), zmin = std::min(zmin, f.z[k]), zmax = std::max(zmax, f.z[k]);
    const double dr0 = s.domain.dr0;
    return {std::lround(std::floor(xmin / dr0)) - 1, std::lround(std::ceil(xmax / dr0)) + 1,
            std::lround(std::floor(zmin / dr0)) - 1, std::lround(std::ceil(zmax / dr0)) + 1};
}

void push(ParticleStore& ps, double x, double z, Kind kind, double mass, double rho0) {
    ps.x.push_back(x);
    ps.z.push_back(z);
    ps.ux.push_back(0.0);
    ps.uz.push_back(0.0);
    ps.rho.push_back(rho0);
    ps.p.push_back(0.0);
    ps.mass.push_back(mass);
    ps.kind.push_back(kind);
    ps.surface.push_back(0);
    const auto id = static_cast<std::uint32_t>(ps.id.size());
    ps.id.push_back(id);
    ps.anchor.push_back(id);
}

// Each dummy particle takes its pressure from the nearest wall particle of its body (a
// moving [[walls]] shape, or the rest: body[i], -1); the walls move rigidly, so the pairing
// is found once here (ties go to the smaller id).
void anchor_dummies(ParticleStore& ps, const std::vector<int>& body) {
    std::vector<std::uint32_t> walls;
    for (std::uint32_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == wall) walls.push_back(i);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != dummy) continue;
        double best = std::numeric_limits<double>::infinity();
        for (std::uint32_t w : walls) {
            if (body[w] != body[i]) continue;
            const double d = std::hypot(ps.x[i] - ps.x[w], ps.z[i] - ps.z[w]);
            if (d < best - 1e-12 * d) best = d, ps.anchor[i] = ps.id[w];
        }
    }
}

// Height of the fluid column above x: the highest top of the rectangles and polygons over x.
double column_top(const Settings& s, double x) {
    double top = 0.0;
    for (const Rect& r : s.domain.fluid)
        if (x >= r.x0 && x <= r.x0 + r.width) top = std::max(top, r.z0 + r.height);
    for (const WallShape& f : s.domain.fluid_polygons) top = std::max(top, polygon_top(f.x, f.z, x));
    return top;
}

// domain.initial_pressure = "hydrostatic": P = rho0 g (H(x) - z), and the density that
// gives it by the Tait equation (Eq. 4), so a still tank starts at rest.
void set_hydrostatic(const Settings& s, double tank_length, ParticleStore& ps) {
    const double g = std::hypot(s.physics.gx, s.physics.gz);
    const TaitEquation tait(s);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const double x = std::clamp(ps.x[i], 0.0, tank_length);
        const double p = s.physics.rho0 * g * std::max(column_top(s, x) - ps.z[i], 0.0);
        ps.p[i] = p;
        ps.rho[i] = tait.density(p);
    }
}

// The lattice points (i + 1/2, k + 1/2) dr0 that fluid can take: in a tank, those between its
// side walls and above its floor; and outside every [[walls]] solid. With solids, held as a
// mask over the box the wall loop reads (the loop's box widened by `reach`). A moving shape
// leaves where it stands at the start, so the walls at rest take its points for open (its
// floor beneath it is a floor), and its own particles are laid against its own outline.
class OpenLattice {
public:
    OpenLattice(const Settings& s, const SolidWalls& solids, long nx, long nz, long reach)
        : nx_(nx), dr0_(s.domain.dr0), tank_(s.has_walls()), solids_(!solids.empty()), shapes_(solids) {
        if (!solids_) return;
        const long margin = s.dummy_layers + 1 + reach;
        i0_ = -margin, k0_ = -margin, width_ = nx + 2 * margin, height_ = nz + 2 * margin;
        mask_.assign(static_cast<std::size_t>(width_ * height_), 0);
        if (std::any_of(s.walls.begin(), s.walls.end(), [](const WallShape& w) { return w.motion.moves(); }))
            moving_.assign(mask_.size(), -1);
#pragma omp parallel for schedule(static)
        for (long k = 0; k < height_; ++k)
            for (long i = 0; i < width_; ++i) {
                const std::size_t at = k * width_ + i;
                const int shape = solids.shape_at(centre(i + i0_), centre(k + k0_));
                const bool moves = shape >= 0 && s.walls[shape].motion.moves();
                const bool tank = in_tank(i + i0_, k + k0_);
                mask_[at] = (tank && shape < 0 ? open_bit : 0) | (tank && (shape < 0 || moves) ? open_at_rest_bit : 0);
                if (moves) moving_[at] = static_cast<std::int16_t>(shape);
            }
    }

    bool open(long i, long k) const { return solids_ ? bits(i, k) & open_bit : in_tank(i, k); }

    // The Chebyshev lattice distance from (i, k) to the nearest point open to the particle
    // there: outside its own shape for a moving shape's, else open to the walls at rest;
    // reach + 1 if it is farther than reach.
    long distance(long i, long k, long reach) const {
        const int shape = solids_ ? moving_shape(i, k) : -1;
        const auto open_to_it = [&](long a, long b) {
            if (shape >= 0) return !shapes_.in_shape(shape, centre(a), centre(b));
            return solids_ ? (bits(a, b) & open_at_rest_bit) != 0 : in_tank(a, b);
        };
        for (long d = 1; d <= reach; ++d)
            for (long a = -d; a <= d; ++a)
                if (open_to_it(i + a, k - d) || open_to_it(i + a, k + d) || open_to_it(i - d, k + a) || open_to_it(i + d, k + a))
                    return d;
        return reach + 1;
    }

private:
    static constexpr std::uint8_t open_bit = 1, open_at_rest_bit = 2;
    bool in_tank(long i, long k) const { return !tank_ || (i >= 0 && i < nx_ && k >= 0); }
    double centre(long i) const { return (i + 0.5) * dr0_; }
    std::uint8_t bits(long i, long k) const {
        i -= i0_, k -= k0_;
        return i >= 0 && i < width_ && k >= 0 && k < height_ ? mask_[k * width_ + i] : 0;
    }
    int moving_shape(long i, long k) const {
        i -= i0_, k -= k0_;
        return !moving_.empty() && i >= 0 && i < width_ && k >= 0 && k < height_ ? moving_[k * width_ + i] : -1;
    }

    long nx_;
    double dr0_;
    bool tank_, solids_;
    const SolidWalls& shapes_;
    long i0_ = 0, k0_ = 0, width_ = 0, height_ = 0;
    std::vector<std::uint8_t> mask_;
    std::vector<std::int16_t> moving_;   // the moving shape each point lies in, or -1 (empty where none moves)
};

// Calls add(x, z, kind) for every particle of the scene, in the order of their ids.
// Fluid: lattice points (i + 1/2, k + 1/2) dr0 strictly inside a fluid rectangle or circle
// and open (OpenLattice), row by row. Walls: the same lattice continued outside the tank
// (left, right, floor) of nx x nz cells and into the [[walls]] solids: a point that is not
// open and lies within `layers` + 1 of an open one, by the Chebyshev lattice distance d, is
// the wall line's (d = 1) or one of the dummies behind it (d = 2 .. layers + 1). Every
// lattice point is one particle or none, so no face, corner or join of solids leaves a gap
// or a doubled particle; in a tank without [[walls]] d is the tank's level (its distance
// from the interior, corners filled) plus one. Mirror walls have no particles of their own:
// their images are made each step (mirror_walls.hpp).
template <class Add>
void for_each_scene_particle(const Settings& s, const SolidWalls& solids, const OpenLattice& lattice_open, long nx, long nz,
                             Add&& add) {
    const double dr0 = s.domain.dr0;
    const long layers = s.dummy_layers, reach = layers + 1;
    const LatticeRange lattice = fluid_lattice(s);
    for (long k = lattice.k0; k < lattice.k1; ++k)
        for (long i = lattice.i0; i < lattice.i1; ++i) {
            const double x = (i + 0.5) * dr0, z = (k + 0.5) * dr0;
            if (inside_fluid(s, x, z) && (solids.empty() || lattice_open.open(i, k))) add(x, z, fluid);
        }
    const bool mirror = s.boundary.treatment == BoundaryTreatment::mirror;
    for (long k = -(layers + 1); k < nz && !mirror && s.has_walls(); ++k)
        for (long i = -(layers + 1); i < nx + layers + 1; ++i) {
            if (lattice_open.open(i, k)) continue;
            const long d = lattice_open.distance(i, k, reach);
            if (d <= reach) add((i + 0.5) * dr0, (k + 0.5) * dr0, d == 1 ? wall : dummy);
        }
}

// A fluid rectangle or disk wholly inside the [[walls]] is refused: it would make nothing.
void check_fluid_kept(const Settings& s, const SolidWalls& solids) {
    const double dr0 = s.domain.dr0;
    const auto kept = [&](double x0, double z0, double x1, double z1, auto&& in_shape) {
        for (long k = std::lround(std::floor(z0 / dr0)); (k + 0.5) * dr0 < z1; ++k)
            for (long i = std::lround(std::floor(x0 / dr0)); (i + 0.5) * dr0 < x1; ++i) {
                const double x = (i + 0.5) * dr0, z = (k + 0.5) * dr0;
                if (in_shape(x, z) && !solids.contains(x, z)) return true;
            }
        return false;
    };
    for (std::size_t n = 0; n < s.domain.fluid.size(); ++n) {
        const Rect& r = s.domain.fluid[n];
        if (!kept(r.x0, r.z0, r.x0 + r.width, r.z0 + r.height, [&](double x, double z) {
                return x > r.x0 && x < r.x0 + r.width && z > r.z0 && z < r.z0 + r.height;
            }))
            throw InputError(s.source_file + ": key 'domain.fluid[" + std::to_string(n) + "]': every particle of it lies inside [[walls]]");
    }
    for (const WallShape& f : s.domain.fluid_polygons) {
        const auto [x0, x1] = std::minmax_element(f.x.begin(), f.x.end());
        const auto [z0, z1] = std::minmax_element(f.z.begin(), f.z.end());
        if (!kept(*x0, *z0, *x1, *z1, [&](double x, double z) { return inside_polygon(f.x, f.z, x, z); }))
            throw InputError(s.source_file + ": key '" + f.name + "': every particle of it lies inside [[walls]]");
    }
    for (std::size_t n = 0; n < s.domain.circles.size(); ++n) {
        const Circle& c = s.domain.circles[n];
        if (!kept(c.xc - c.radius, c.zc - c.radius, c.xc + c.radius, c.zc + c.radius, [&](double x, double z) {
                return (x - c.xc) * (x - c.xc) + (z - c.zc) * (z - c.zc) < c.radius * c.radius;
            }))
            throw InputError(s.source_file + ": key 'domain.circles[" + std::to_string(n) + "]': every particle of it lies inside [[walls]]");
    }
}

}  // namespace

std::vector<int> moving_body(const Settings& s, const SolidWalls& solids, const ParticleStore& ps) {
    std::vector<int> body(ps.size(), -1);
    if (std::none_of(s.walls.begin(), s.walls.end(), [](const WallShape& w) { return w.motion.moves(); })) return body;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == fluid) continue;
        const int k = solids.shape_at(ps.x[i], ps.z[i]);
        if (k >= 0 && s.walls[k].motion.moves()) body[i] = k;
    }
    return body;
}

SceneExtent build_scene(const Settings& s, ParticleStore& ps) {
    const double dr0 = s.domain.dr0;
    const long nx = std::lround(s.domain.tank_length / dr0);
    const long nz = std::lround(s.domain.tank_height / dr0);
    SceneExtent e{};
    e.tank_length = nx * dr0;
    e.tank_height = nz * dr0;
    const double mass = s.physics.rho0 * dr0 * dr0;
    const SolidWalls solids = solid_walls(s);
    if (!solids.empty()) check_fluid_kept(s, solids);
    const OpenLattice lattice_open(s, solids, nx, nz, s.dummy_layers + 1);
    ps = ParticleStore{};
    // Counted first, so that the store is allocated once at its size: grown by push_back,
    // its fields held half as much again, resident, from the freed buffers of each growth.
    std::size_t count = 0;
    for_each_scene_particle(s, solids, lattice_open, nx, nz, [&](double, double, Kind) { ++count; });
    ps.for_each_state_field([count](auto& field) { field.reserve(count); });
    for_each_scene_particle(s, solids, lattice_open, nx, nz, [&](double x, double z, Kind kind) {
        // Repulsive walls (Eq. 25) act by their force alone: massless, they add nothing
        // to the density, pressure or viscous sums of the fluid.
        const bool massless = kind != fluid && s.boundary.treatment == BoundaryTreatment::repulsive;
        push(ps, x, z, kind, massless ? 0.0 : mass, s.physics.rho0);
        if (kind != fluid) return;
        ps.ux.back() = s.domain.gxx * x + s.domain.gxz * z;   // u = G r (domain.initial_velocity_gradient)
        ps.uz.back() = s.domain.gzx * x + s.domain.gzz * z;
    });
    anchor_dummies(ps, moving_body(s, solids, ps));
    if (s.domain.hydrostatic_start) set_hydrostatic(s, e.tank_length, ps);
    ps.resize(ps.x.size());
    ps.rebuild_index_of_id();

    if (!s.has_walls()) {   // an open domain: the fluid's lattice box (World's grid follows the particles)
        const LatticeRange lattice = fluid_lattice(s);
        e.xmin = lattice.i0 * dr0, e.xmax = lattice.i1 * dr0, e.zmin = lattice.k0 * dr0, e.zmax = lattice.k1 * dr0;
        return e;
    }
    const double margin = (s.dummy_layers + 1) * dr0;   // the wall lines, or room for mirror walls' images
    e.xmin = -margin;
    e.zmin = -margin;
    e.xmax = e.tank_length + margin;
    e.zmax = e.tank_height;
    return e;
}

}  // namespace wisp
