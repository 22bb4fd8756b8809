#pragma once
// Density diffusion for WCSPH with the continuity density (docs/accuracy.md): a term
// added to Eq. 14,
//   D rho_i / Dt += delta h c_s sum_j V_j psi_ij . grad_i W_ij,   V_j = m_j / rho_j,
// that damps the high-frequency pressure noise of weakly compressible SPH.
// - molteni (Molteni & Colagrossi 2009): psi_ij . grad W = -2 (rho_j - rho_i) F, i.e.
//   delta h c_s times the Brookshaw Laplacian of rho.
// - antuono (delta-SPH, Antuono et al. 2010): the renormalised gradients of i and j
//   taken off the pair difference, so that each pair's term vanishes on a linear field.
// - fourtakas (Fourtakas et al. 2019): the pair difference taken on rho minus its
//   hydrostatic part rho0 [(1 + rho0 g . (r_j - r_i) / B)^(1/gamma) - 1].
// Pairs: fluid with fluid only (as DualSPHysics' default density diffusion). Each pair's
// term is antisymmetric (V_i term_ij = -V_j term_ji; for fourtakas to first order in the
// hydrostatic part), so the diffusion moves density between fluid particles without
// changing their volume-weighted sum; a wall particle's density, which under continuity
// carries the wall's pressure rather than the fluid's field, is never diffused into the
// fluid, and wall particles get no diffusion of their own.
// The pair term lives in the WCSPH force pass (wcsph.hpp), where the variant is a
// template parameter; this file holds its constants and antuono's gradient pass.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

#include "cell_grid.hpp"
#include "density_pass.hpp"
#include "kernel_correction.hpp"
#include "settings.hpp"
#include "tait_equation.hpp"
#include "world.hpp"

namespace wisp {

struct DensityDiffusionConstants {
    double coefficient;          // delta h c_s
    double rho0, inv_gamma;
    double hydro_gx, hydro_gz;   // rho0 g / B, B = rho0 c_s^2 / gamma: rho0 g . (r_j - r_i) / B is fourtakas' x

    explicit DensityDiffusionConstants(const Settings& s)
        : coefficient(s.wcsph.delta * s.h() * s.sound_speed), rho0(s.physics.rho0), inv_gamma(1.0 / s.wcsph.gamma) {
        const double tait_b = TaitEquation(s).B;
        full_hydro_gx_ = hydro_gx = s.physics.rho0 * s.physics.gx / tait_b;
        full_hydro_gz_ = hydro_gz = s.physics.rho0 * s.physics.gz / tait_b;
    }

    // Fourtakas' hydrostatic part follows the gravity of the moment (World::gravity_scale).
    void set_gravity_scale(double scale) { hydro_gx = scale * full_hydro_gx_, hydro_gz = scale * full_hydro_gz_; }

private:
    double full_hydro_gx_, full_hydro_gz_;
};

// Antuono's <grad rho>_i = L_i sum_j V_j (rho_j - rho_i) grad_i W_ij over fluid neighbours,
// with L_i the kernel correction (Eq. 19) of the same fluid neighbours (the identity where
// its determinant is below kernel_correction_min_det): exact on a linear field, also near
// a wall or a free surface. Fills grad_x, grad_z for fluid particles (0 for the others).
inline void renormalised_density_gradient(World& w, const PairFactors& pair_F, std::vector<double>& grad_x,
                                          std::vector<double>& grad_z) {
    const ParticleStore& ps = w.ps;
    grad_x.assign(ps.size(), 0.0);
    grad_z.assign(ps.size(), 0.0);
    const std::uint32_t* nbr = w.neighbours.data();
    for_each_particle(w.grid, fluid, fluid, [&](std::uint32_t i) {
        const double xi = ps.x[i], zi = ps.z[i], rhoi = ps.rho[i];
        Moments a;   // over fluid neighbours only
        double gx = 0.0, gz = 0.0;
        // Gathered into small buffers, then summed in a loop that vectorises (in order:
        // the same sums for any thread count).
        constexpr std::uint32_t chunk = neighbour_chunk;
        double dx[chunk], dz[chunk], vf[chunk], d[chunk];
        for (std::uint32_t k0 = w.neighbours.begin(i), e = w.neighbours.end(i); k0 < e; k0 += chunk) {
            const std::uint32_t count = std::min<std::uint32_t>(chunk, e - k0);
            for (std::uint32_t c = 0; c < count; ++c) {
                const std::uint32_t j = nbr[k0 + c];
                dx[c] = xi - ps.x[j], dz[c] = zi - ps.z[j];
                vf[c] = ps.kind[j] == fluid ? ps.mass[j] / ps.rho[j] * pair_F[k0 + c] : 0.0;   // V_j F, fluid only
                d[c] = ps.rho[j] - rhoi;
            }
            for (std::uint32_t c = 0; c < count; ++c) {
                a.xx -= vf[c] * dx[c] * dx[c], a.xz -= vf[c] * dx[c] * dz[c], a.zz -= vf[c] * dz[c] * dz[c];
                gx += vf[c] * d[c] * dx[c], gz += vf[c] * d[c] * dz[c];
            }
        }
        a.zx = a.xz;
        std::tie(grad_x[i], grad_z[i]) = a.corrected(gx, gz);
    });
    w.share(grad_x, grad_z);   // the force pass reads the neighbours'
}

}  // namespace wisp
