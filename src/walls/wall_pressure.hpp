#pragma once
// Wall pressure extrapolated from the fluid (boundary.wall_pressure = "extrapolated",
// WCSPH with dummy walls; Adami, Hu & Adams 2012):
//   p_w = [sum_f p_f W_wf + sum_f rho_f (g - a_w) . (r_w - r_f) W_wf] / sum_f W_wf
// with a_w the wall's acceleration (a moving [[walls]] shape's; 0 at rest)
// over the fluid neighbours f of each wall particle w, and rho_w from the inverse of the
// equation of state (Eq. 4). A wall particle with no fluid within 2h gets p = 0, rho0.
// On a hydrostatic field p_f = rho0 g (H - z_f) with rho_f = rho0 this gives
// rho0 g (H - z_w) exactly, where a wall particle's own (continuity) density only
// follows the fluid through the pairs it has, and rings with every impact.
#include <cmath>
#include <cstdint>

#include "cell_grid.hpp"
#include "tait_equation.hpp"
#include "world.hpp"

namespace wisp {

template <class Kernel>
void extrapolate_wall_pressure(World& w, const Kernel& kernel, const TaitEquation& tait) {
    ParticleStore& ps = w.ps;
    const std::uint32_t* nbr = w.neighbours.data();
    const double gravity_scale = w.gravity_scale();
    const double gx_rest = w.settings.physics.gx * gravity_scale, gz_rest = w.settings.physics.gz * gravity_scale;
    const bool moving = !w.moving.empty();
    for_each_particle(w.grid, wall, wall, [&](std::uint32_t i) {
        const double xi = ps.x[i], zi = ps.z[i];
        double sum_W = 0.0, sum_pW = 0.0;
        double gx = gx_rest, gz = gz_rest;
        if (moving)
            if (const int k = w.moving.shape_of_id[ps.id[i]]; k >= 0) gx -= w.moving.acceleration[k].x, gz -= w.moving.acceleration[k].z;
        for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
            const std::uint32_t j = nbr[k];
            if (ps.kind[j] != fluid) continue;
            const double dx = xi - ps.x[j], dz = zi - ps.z[j];
            const double W = kernel.W(std::sqrt(dx * dx + dz * dz));
            sum_W += W;
            sum_pW += (ps.p[j] + ps.rho[j] * (gx * dx + gz * dz)) * W;
        }
        const double p = sum_W > 0.0 ? sum_pW / sum_W : 0.0;
        const double rho = tait.density(p);
        ps.p[i] = p, ps.rho[i] = rho;
        ps.p_rho2[i] = p / (rho * rho);
    });
}

}  // namespace wisp
