#pragma once
// WCSPH's predictor-corrector in time (Monaghan 1989) over the particle arrays. Functions of
// the density mode alone, so that the compiler makes them twice, not once per variant of the
// force pass (wcsph_dispatch.hpp). Fluid particles move; with continuity, fluid and wall
// particles integrate their density too (fluid alone where the walls' pressure is
// extrapolated: their density follows from it).
#include <cstdint>

#include "cell_grid.hpp"
#include "world.hpp"

namespace wisp::wcsph_integrator {

template <DensityMode density_mode>
bool integrates_density(const ParticleStore& ps, std::uint32_t i, bool extrapolated_walls) {
    if constexpr (density_mode == DensityMode::continuity)
        return ps.kind[i] == fluid || (ps.kind[i] == wall && !extrapolated_walls);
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
void predict(World& w, double dt, bool extrapolated_walls) {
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
            if (integrates_density<density_mode>(ps, i, extrapolated_walls))
                ps.rho_n[i] = ps.rho[i], ps.rho[i] += 0.5 * dt * ps.drho[i];
        }
    });
    share_state<density_mode>(w);
}

// Corrector: phi^(n+1) = 2 phi^(n+1/2) - phi^n = phi^n + dt (D phi/Dt)^(n+1/2); positions
// with the averaged velocity (Eq. 11), r^n + dt/2 (u^n + u^(n+1)), taken from
// r^(n+1/2) = r^n + dt/2 u^n, so that r^n need not be kept.
template <DensityMode density_mode>
void correct(World& w, double dt, bool extrapolated_walls) {
    ParticleStore& ps = w.ps;
    for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i) {
            if (ps.kind[i] == fluid) {
                ps.ux[i] = ps.ux_n[i] + dt * ps.ax[i];
                ps.uz[i] = ps.uz_n[i] + dt * ps.az[i];
                ps.x[i] += 0.5 * dt * ps.ux[i];
                ps.z[i] += 0.5 * dt * ps.uz[i];
            }
            if (integrates_density<density_mode>(ps, i, extrapolated_walls)) ps.rho[i] = ps.rho_n[i] + dt * ps.drho[i];
        }
    });
    share_state<density_mode>(w);
}

}  // namespace wisp::wcsph_integrator
