#pragma once
// ISPH's DI source (isph.variant = "di", docs/accuracy.md): the density-error part of
// (rho0 - rho*) / (rho0 dt^2), with rho* = rho^n - rho0 dt div(u*) (Eq. 14 over the step),
// is (rho_rest - rho^n) / rho_rest per unit dt^2; the PPE's assembly divides by dt^2 and
// adds div(u*) / dt. rho_rest is the kernel's own summation density on a lattice of
// spacing dr0. Near the free surface (a surface particle in the support) the summation
// density is low from kernel truncation, not expansion, so those rows keep the DV source
// alone, but for a compression into a wall (compressed_near_surface); so do massless rows
// (the paper's repulsive walls, whose density is not summed).
//
// Three settings shape it:
// - isph.di_relaxation scales the error: at 1 (the bare formula, which undoes the whole
//   error in one step) the dry dam break diverges at t = 0.08 s, at 0.5 at 0.21 s, at
//   0.3 at 0.28 s; at 0.1 (the default) it runs.
// - isph.di_smoothing: the error is then averaged over the kernel (Shepard's
//   normalisation, weights W_ij m_j / rho_j) among the rows that carry it, once per pass.
//   The summation density of disordered particles carries an error at the particle scale
//   that, undone each step, is pressure noise; what the source is for, the fluid's slow
//   drift from its rest density, is smooth and passes through (a uniform error exactly).
// - isph.di_timescale = "gravity": di_relaxation is the share undone in a step of
//   C_t sqrt(h / |g|) (C_t: time.courant, 0.1 by default), the step gravity alone allowed
//   by Eq. 23's one coefficient (still water's, when it was measured); a shorter step
//   undoes a share in proportion, so the error relaxes at one rate in time whatever the
//   step. With "step", or without gravity, every step undoes di_relaxation.
#include <cmath>
#include <cstdint>
#include <vector>

#include "cell_grid.hpp"
#include "neighbour_list.hpp"
#include "settings.hpp"
#include "world.hpp"

namespace wisp {

class DensityErrorSource {
public:
    // Near the surface truncation only lowers the summation density, so a row there that
    // lies above this times rho_rest beside a wall is compressed into it, and carries what
    // lies beyond (continuous in rho). 1.02: below it the still tank's rows stay (the tests'
    // figures did not move), and a particle pressed into a wall's corner passes it within
    // 0.06 s (docs/accuracy.md, "DI beside the surface"); at 1.00 and 1.01 the still tank
    // from the hydrostatic start rose from 0.45 % to 1.08 % and 0.64 % of rho0 g H. Only
    // beside a dummy wall's particle: a thin jet up a mirror wall (test_walls) diverged
    // (before PressurePoisson::pin_islands, which may have been the cause).
    static constexpr double compressed_near_surface = 1.02;

    DensityErrorSource(const Settings& s, double rho_rest)
        : rho_rest_(rho_rest), relaxation_(s.isph.di_relaxation),
          passes_(s.isph.variant == IsphVariant::di ? s.isph.di_smoothing : 0),
          reference_step_(reference_step(s)) {}

    // Whether compute() needs W per list entry (the smoothing's weights; never with DV).
    bool needs_pair_W() const { return passes_ > 0; }

    // The source of every fluid and wall row at the current positions and summation
    // densities (ps.rho, ps.surface), before the step's share is known; 0 elsewhere.
    // W_self is W(0) as pair_W holds W (density_pass.hpp, self_W).
    void compute(World& w, const PairFactors& pair_W, float W_self) {
        const ParticleStore& ps = w.ps;
        const std::uint32_t* nbr = w.neighbours.data();
        source_.assign(ps.size(), 0.0);
        carries_.assign(ps.size(), 0);
        for_each_particle(w.grid, fluid, wall, [&](std::uint32_t i) {
            bool near_surface = ps.surface[i];
            for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e && !near_surface; ++k)
                near_surface = ps.surface[nbr[k]] && ps.kind[nbr[k]] != dummy;
            carries_[i] = !near_surface && ps.mass[i] > 0;   // the paper's repulsive walls are massless
            const double beyond_band = ps.rho[i] - compressed_near_surface * rho_rest_;
            const bool compressed = near_surface && !ps.surface[i] && ps.mass[i] > 0 && beyond_band > 0.0 &&
                                    beside_wall_particle(w, i);
            source_[i] = carries_[i]  ? relaxation_ * (rho_rest_ - ps.rho[i]) / rho_rest_
                         : compressed ? -relaxation_ * beyond_band / rho_rest_
                                      : 0.0;
        });
        w.share(carries_, source_);   // the smoothing reads the neighbours'
        for (int pass = 0; pass < passes_; ++pass) {
            unsmoothed_.assign(source_.begin(), source_.end());
            for_each_particle(w.grid, fluid, wall, [&](std::uint32_t i) {
                if (!carries_[i]) return;
                // i's own term first (the list leaves it out), so weight > 0.
                double weight = W_self * ps.mass[i] / ps.rho[i], sum = weight * unsmoothed_[i];
                for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
                    const std::uint32_t j = nbr[k];
                    if (!carries_[j]) continue;   // dummies, spilled and massless particles, rows near the surface
                    const double wj = pair_W[k] * ps.mass[j] / ps.rho[j];
                    sum += wj * unsmoothed_[j], weight += wj;
                }
                source_[i] = sum / weight;
            });
            w.share(source_);
        }
    }

    // The step's source: compute()'s scaled by its share for a step dt (di_timescale), in
    // place, so once per compute().
    const std::vector<double>& for_step(const World& w, double dt) {
        if (dt < reference_step_) {
            const double share = dt / reference_step_;
            for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
                for (std::uint32_t i = begin; i < end; ++i) source_[i] *= share;
            });
        }
        return source_;
    }

    // The step that undoes all of di_relaxation; 0 where every step does.
    static double reference_step(const Settings& s) {
        const double g = std::hypot(s.physics.gx, s.physics.gz);
        if (!s.isph.di_gravity_timescale || g == 0.0) return 0.0;
        return s.time.courant * std::sqrt(s.h() / g);   // Eq. 23's one C_t with f_a = g: still water's step
    }

private:
    // Whether a dummy wall's particle (with mass) lies in i's support.
    static bool beside_wall_particle(const World& w, std::uint32_t i) {
        const std::uint32_t* nbr = w.neighbours.data();
        for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k)
            if (w.ps.kind[nbr[k]] == wall && w.ps.mass[nbr[k]] > 0) return true;
        return false;
    }

    double rho_rest_, relaxation_;
    int passes_;
    double reference_step_;
    std::vector<double> source_, unsmoothed_;
    std::vector<std::uint8_t> carries_;   // rows that carry the density error (not near the surface)
};

}  // namespace wisp
