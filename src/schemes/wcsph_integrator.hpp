#pragma once
// WCSPH's steps in time over the particle arrays: Monaghan's (1989) predictor-corrector and
// position Verlet (Zhang, Rezavand & Hu 2020). Functions of the density mode alone, so that
// the compiler makes them twice, not once per variant of the force pass (wcsph_dispatch.hpp).
// Fluid particles move; with continuity, fluid and wall particles integrate their density
// too (fluid alone where the walls' pressure is extrapolated: their density follows from it).
#include <cstdint>
#include <vector>

#include "cell_grid.hpp"
#include "world.hpp"

namespace wisp::wcsph_integrator {

template <DensityMode density_mode>
bool integrates_density(const ParticleStore& ps, std::uint32_t i, bool fixed_walls) {
    if constexpr (density_mode == DensityMode::continuity)
        return ps.kind[i] == fluid || (ps.kind[i] == wall && !fixed_walls);
    return false;
}

// Several ranks: what a stage moved, for the passes and the sort that follow.
template <DensityMode density_mode>
void share_state(World& w) {
    w.share(w.ps.x, w.ps.z, w.ps.ux, w.ps.uz);
    if constexpr (density_mode == DensityMode::continuity) w.share(w.ps.rho);
}

// Predictor: phi^(n+1/2) = phi^n + dt/2 (D phi/Dt)^n, keeping u^n (and rho^n) for the corrector.
template <DensityMode density_mode>
void predict(World& w, double dt, bool fixed_walls) {
    ParticleStore& ps = w.ps;
    for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i) {
            if (ps.kind[i] == fluid) {
                ps.ux_n[i] = ps.ux[i], ps.uz_n[i] = ps.uz[i];
                ps.x[i] += 0.5 * dt * ps.ux[i];
                ps.z[i] += 0.5 * dt * ps.uz[i];
                ps.ux[i] += 0.5 * dt * ps.ax[i];
                ps.uz[i] += 0.5 * dt * ps.az[i];
            }
            if (integrates_density<density_mode>(ps, i, fixed_walls))
                ps.rho_n[i] = ps.rho[i], ps.rho[i] += 0.5 * dt * ps.drho[i];
        }
    });
    share_state<density_mode>(w);
}

// Corrector: phi^(n+1) = 2 phi^(n+1/2) - phi^n = phi^n + dt (D phi/Dt)^(n+1/2); positions
// with the averaged velocity (Eq. 11), r^n + dt/2 (u^n + u^(n+1)), taken from
// r^(n+1/2) = r^n + dt/2 u^n, so that r^n need not be kept.
template <DensityMode density_mode>
void correct(World& w, double dt, bool fixed_walls) {
    ParticleStore& ps = w.ps;
    for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i) {
            if (ps.kind[i] == fluid) {
                ps.ux[i] = ps.ux_n[i] + dt * ps.ax[i];
                ps.uz[i] = ps.uz_n[i] + dt * ps.az[i];
                ps.x[i] += 0.5 * dt * ps.ux[i];
                ps.z[i] += 0.5 * dt * ps.uz[i];
            }
            if (integrates_density<density_mode>(ps, i, fixed_walls)) ps.rho[i] = ps.rho_n[i] + dt * ps.drho[i];
        }
    });
    share_state<density_mode>(w);
}

// Position Verlet (Zhang, Rezavand & Hu 2020) in its leapfrog form: the density lives at
// half steps. A step from (r^n, u^n, rho^(n-1/2)):
//   leap_density: rho^(n+1/2) = rho^(n-1/2) + (dt_(n-1) + dt_n) / 2 (D rho/Dt)(r^n, u^n)
//                 (dt_(-1) = 0: the first step's rho^(1/2) = rho^0 + dt/2 D rho/Dt);
//   drift:        r^(n+1/2) = r^n + dt/2 u^n;
//   kick:         u^(n+1) = u^n + dt a(r^(n+1/2), rho^(n+1/2), u*), u* = u^n + dt/2 a^(n-1/2)
//                 (half_kick: the velocity the viscous terms see, at the step's middle to
//                 O(dt^2) from the acceleration carried from the last step);
//   drift:        r^(n+1) = r^(n+1/2) + dt/2 u^(n+1).
// The rates carried into the next step: the momentum pass's acceleration and its D rho/Dt
// (with u*, at the step's middle), for the half kick and the continuity pass's density.
// Second order in time, and symplectic for the pressure terms. Measured on the elliptical
// drop (tests/test_verlet.cpp): the viscous terms with u^n, as in Zhang et al., and the
// diffusion term with rho^(n-1/2) were each first order; D rho/Dt at r^(n+1/2) with
// u^(n+1), on the momentum pass's kernel factors, first order too; its mean with u^n's,
// unstable.
template <DensityMode density_mode>
void leap_density(World& w, const std::vector<double>& rate, double dt_span, bool fixed_walls) {
    ParticleStore& ps = w.ps;
    for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i)
            if (integrates_density<density_mode>(ps, i, fixed_walls)) ps.rho[i] += dt_span * rate[i];
    });
    w.share(w.ps.rho);
}

inline void drift(World& w, double half_dt) {
    ParticleStore& ps = w.ps;
    for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i)
            if (ps.kind[i] == fluid) ps.x[i] += half_dt * ps.ux[i], ps.z[i] += half_dt * ps.uz[i];
    });
    w.share(w.ps.x, w.ps.z);
}

inline void half_kick(World& w, double dt) {
    ParticleStore& ps = w.ps;
    for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i)
            if (ps.kind[i] == fluid) {
                ps.ux_n[i] = ps.ux[i], ps.uz_n[i] = ps.uz[i];
                ps.ux[i] += 0.5 * dt * ps.ax[i], ps.uz[i] += 0.5 * dt * ps.az[i];
            }
    });
    w.share(w.ps.ux, w.ps.uz);
}

inline void kick(World& w, double dt) {
    ParticleStore& ps = w.ps;
    for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i)
            if (ps.kind[i] == fluid) ps.ux[i] = ps.ux_n[i] + dt * ps.ax[i], ps.uz[i] = ps.uz_n[i] + dt * ps.az[i];
    });
    w.share(w.ps.ux, w.ps.uz);
}

}  // namespace wisp::wcsph_integrator
