#pragma once
// WCSPH's fields at the current positions: density (Eq. 13, or continuity's kept beside the
// sum), free-surface flags (Eq. 24), pressure (Eq. 4) and the walls' and dummies' pressure.
// None of it depends on the force pass's template parameters (wcsph_dispatch.hpp makes 160
// force passes per kernel), so it is a class of the kernel alone: the compiler makes this
// density pass once per kernel rather than once per variant, which took most of the build.
// The choices it does see (summation, the tensile correction's W, massless walls) are read
// once per pass, outside the pair loop.

#include <algorithm>

#include "density_pass.hpp"
#include "kernel_values.hpp"
#include "tait_equation.hpp"
#include "wall_pressure.hpp"

namespace wisp {

template <class Kernel>
struct WcsphFields {
    Kernel kernel;
    TaitEquation tait;
    FreeSurfaceTest surface_test;
    bool summation;                      // method.density = "summation": rho is the sum itself
    bool keep_W;                         // the tensile correction reads W per list entry
    bool repulsive_walls;                // the paper's massless walls (Eq. 25): no density or pressure
    bool extrapolated_walls;             // boundary.wall_pressure = "extrapolated": walls take p from the fluid
    bool zero_surface_pressure;          // wcsph.surface_pressure = "zero": P = 0 where flagged (Eq. 24)
    bool nonnegative_surface_pressure;   // "tait-nonnegative": Tait's, but no tension where flagged
    PairFactors pair_F;                  // (1/r) dW/dr per neighbour-list entry, from the last density pass
    PairFactors pair_W;                  // W per entry, kept only for the tensile correction
    double rho0;
    double inv_lattice_ratio;            // 1 / the kernel's summation density at rest spacing over rho0

    explicit WcsphFields(const Settings& s)
        : kernel(s.h()),
          tait(s),
          surface_test(s), summation(s.method.density == DensityMode::summation), keep_W(s.corrections.tensile),
          repulsive_walls(s.boundary.treatment == BoundaryTreatment::repulsive),
          extrapolated_walls(s.boundary.extrapolated_walls), zero_surface_pressure(s.wcsph.zero_surface_pressure),
          nonnegative_surface_pressure(s.wcsph.nonnegative_surface_pressure), rho0(s.physics.rho0),
          inv_lattice_ratio(1.0 / lattice_density_ratio(kernel, s.domain.dr0)) {}

    // Zhang, Rezavand & Hu (2020), for a flow with a free surface: from the continuity
    // density rho and the sum rho_star (normalised to rho0 at rest spacing), the sum where
    // rho is below it; above it (at the surface, where the sum lacks neighbours, or where
    // the sum has drifted from rho) rho_star + (rho - rho_star) rho0 / rho, nearly rho.
    double reinitialised_density(double rho, double rho_star) const {
        return rho_star + std::max(0.0, rho - rho_star) * rho0 / rho;
    }

    // Density, flags and pressure of fluid and wall particles (fluid alone with massless
    // walls, whose p is 0); the walls' pressure from the fluid where extrapolated; then the
    // dummies copy their wall particle. With reinitialise (time.stepping = "dual", the
    // continuity density), the fluid's density first re-initialised from the sum.
    void update(World& w, bool reinitialise = false) {
        ParticleStore& ps = w.ps;
        double* rho_sum = summation ? ps.rho.data() : ps.rho_sum.data();
        summation_density(w, kernel, pair_F, [&](std::uint32_t i, double sum) {
            rho_sum[i] = sum;
            if (reinitialise && ps.kind[i] == fluid) ps.rho[i] = reinitialised_density(ps.rho[i], sum * inv_lattice_ratio);
            ps.surface[i] = surface_test(ps, i, sum);
            // A flagged wall particle of the paper's walls keeps P = 0 either way: its density,
            // integrated with no diffusion, would push the arriving fluid off (Buchner's end wall
            // at 32 kPa against the fluid's 4 kPa). Extrapolated walls overwrite it below.
            const bool zero = ps.surface[i] && (zero_surface_pressure || ps.kind[i] != fluid);
            ps.p[i] = zero ? 0.0 : tait.pressure(ps.rho[i]);
            if (nonnegative_surface_pressure && ps.surface[i] && ps.p[i] < 0.0) ps.p[i] = 0.0;
            ps.p_rho2[i] = ps.p[i] / (ps.rho[i] * ps.rho[i]);
        }, keep_W ? &pair_W : nullptr, repulsive_walls ? fluid : wall, surface_test.divergence_output(ps));
        if (repulsive_walls)
            for_each_particle(w.grid, wall, wall, [&](std::uint32_t i) { ps.p[i] = 0.0, ps.p_rho2[i] = 0.0; });
        // Several ranks: what the next passes read of the neighbours (a continuity density,
        // state, is shared where it is integrated).
        if (summation || reinitialise) w.share(ps.rho);
        w.share(ps.surface, ps.p, ps.p_rho2);
        if (extrapolated_walls) {
            extrapolate_wall_pressure(w, kernel, tait);
            w.share(ps.rho, ps.p, ps.p_rho2);
        }
        copy_to_dummies(w);
    }
};

}  // namespace wisp
