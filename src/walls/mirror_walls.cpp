#include "mirror_walls.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "world.hpp"

namespace wisp {

namespace {

// Which walls an image is mirrored across, read from where it lies (images are outside
// the tank, their fluid particles inside).
struct Across {
    bool left, right, floor;
};

Across across_of(double x, double z, double length) { return {x < 0.0, x > length, z < 0.0}; }

// The image of fluid particle a across `c`, written into slot i. Its velocity is the
// free-slip mirror (normal component reversed), which the continuity equation, the PPE's
// divergence and artificial viscosity see; with no slip, the tangential component's
// reversal goes to ps.noslip_ux / noslip_uz, which only the laminar viscous terms add
// (Adami, Hu & Adams 2012 use the no-slip wall velocity in the viscous term alone).
void place_image(ParticleStore& ps, std::size_t i, std::size_t a, Across c, double length, bool no_slip) {
    ps.x[i] = c.left ? -ps.x[a] : c.right ? 2.0 * length - ps.x[a] : ps.x[a];
    ps.z[i] = c.floor ? -ps.z[a] : ps.z[a];
    const bool flip_x = c.left || c.right, flip_z = c.floor;
    ps.ux[i] = flip_x ? -ps.ux[a] : ps.ux[a];
    ps.uz[i] = flip_z ? -ps.uz[a] : ps.uz[a];
    if (no_slip) {   // no-slip velocity minus free-slip velocity: the unflipped components reversed
        ps.noslip_ux[i] = flip_x ? 0.0 : -2.0 * ps.ux[a];
        ps.noslip_uz[i] = flip_z ? 0.0 : -2.0 * ps.uz[a];
    }
}

}  // namespace

void regenerate_mirror_images(World& w) {
    ParticleStore& ps = w.ps;
    const double length = w.extent.tank_length;
    const double reach = 2.0 * w.settings.h() + w.max_skin();
    const bool no_slip = w.settings.boundary.no_slip;

    // A fluid particle that has crossed a wall plane in the last step (the toe of a surge,
    // whose P = 0 image cannot hold it up) is reflected back, its normal velocity reversed.
    for (std::size_t a = 0; a < ps.size(); ++a) {
        if (ps.kind[a] != fluid) continue;
        const Across c = across_of(ps.x[a], ps.z[a], length);
        if (!(c.left || c.right || c.floor)) continue;
        if (c.left || c.right) ps.x[a] = c.left ? -ps.x[a] : 2.0 * length - ps.x[a], ps.ux[a] = -ps.ux[a];
        if (c.floor) ps.z[a] = -ps.z[a], ps.uz[a] = -ps.uz[a];
        ++w.mirror_bounces;
    }

    // Drop the images, keeping the order of the rest.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == dummy) continue;
        if (kept != i) ps.for_each_state_field([&](auto& field) { field[kept] = field[i]; });
        ++kept;
    }
    ps.for_each_state_field([&](auto& field) { field.resize(kept); });

    // Every fluid particle near a wall: one image per wall within reach, and the double
    // image where two are.
    // In the order of the particles' ids, not of the arrays: a run restarted from a frame
    // then makes the same images in the same order, and continues bit for bit.
    std::vector<std::pair<std::uint32_t, Across>> images;
    for (std::uint32_t i = 0; i < kept; ++i) ps.index_of_id[ps.id[i]] = i;
    for (std::uint32_t id = 0; id < kept; ++id) {
        const std::uint32_t a = ps.index_of_id[id];
        if (ps.kind[a] != fluid) continue;
        const bool left = ps.x[a] < reach, right = ps.x[a] > length - reach, floor = ps.z[a] < reach;
        if (left) images.push_back({a, {true, false, false}});
        if (right) images.push_back({a, {false, true, false}});
        if (floor) images.push_back({a, {false, false, true}});
        if (floor && left) images.push_back({a, {true, false, true}});
        if (floor && right) images.push_back({a, {false, true, true}});
    }
    const std::size_t n = kept + images.size();
    ps.for_each_state_field([&](auto& field) { field.resize(n); });
    for (std::size_t k = 0; k < images.size(); ++k) {
        const std::size_t i = kept + k, a = images[k].first;
        ps.for_each_state_field([&](auto& field) { field[i] = field[a]; });   // mass, rho, p, surface
        place_image(ps, i, a, images[k].second, length, false);   // no-slip parts: after the reorder (World::sort)
        ps.kind[i] = dummy;
        ps.id[i] = static_cast<std::uint32_t>(w.persistent_count + k);
        ps.anchor[i] = ps.id[a];
    }
    ps.resize(n);
    ps.rebuild_index_of_id();
    if (no_slip) ps.noslip_ux.assign(n, 0.0), ps.noslip_uz.assign(n, 0.0);
}

void refresh_mirror_images(World& w) {
    ParticleStore& ps = w.ps;
    const double length = w.extent.tank_length;
    const bool no_slip = w.settings.boundary.no_slip;
    for_each_particle_of_all_ranks(w.grid, dummy, dummy, [&](std::uint32_t i) {   // the fluid shared
        const std::uint32_t a = ps.index_of_id[ps.anchor[i]];
        place_image(ps, i, a, across_of(ps.x[i], ps.z[i], length), length, no_slip);
    });
}

}  // namespace wisp
