#pragma once
// The summation-density pass shared by the schemes (Eq. 13): for every fluid and wall
// particle, rho_sum = sum_j m_j W_ij over its neighbour list, and on the way the
// kernel gradient factor F = (1/r) dW/dr of every list entry, kept for the passes
// that follow at the same positions.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cell_grid.hpp"
#include "pair_terms.hpp"
#include "world.hpp"

namespace wisp {

inline constexpr std::uint32_t neighbour_chunk = 32;   // neighbours per vectorised batch

// Calls finish(i, rho_sum_i) for each fluid and wall particle, on its owning thread.
// With pair_W, also keeps W per list entry (the tensile correction needs it).
// Targets are fluid and wall particles, or fluid alone with last_target = fluid.
template <class Kernel, class Finish>
void summation_density(World& w, const Kernel& kernel, std::vector<double>& pair_F, Finish&& finish,
                       std::vector<double>* pair_W = nullptr, Kind last_target = wall) {
    const ParticleStore& ps = w.ps;
    const std::uint32_t* nbr = w.neighbours.data();
    pair_F.resize(w.neighbours.pair_count());
    double* F_all = pair_F.data();
    if (pair_W) pair_W->resize(w.neighbours.pair_count());
    double* W_all = pair_W ? pair_W->data() : nullptr;
    for_each_particle(w.grid, fluid, last_target, [&](std::uint32_t i) {
        const double xi = ps.x[i], zi = ps.z[i];
        double sum = 0.0;
        // Gather the neighbours' values into small contiguous buffers, then evaluate the
        // kernel over them in a loop the compiler vectorises (sqrt and division dominate).
        double r2[neighbour_chunk], m[neighbour_chunk], term[neighbour_chunk];
        for (std::uint32_t k0 = w.neighbours.begin(i), e = w.neighbours.end(i); k0 < e; k0 += neighbour_chunk) {
            const std::uint32_t count = std::min<std::uint32_t>(neighbour_chunk, e - k0);
            for (std::uint32_t c = 0; c < count; ++c) {
                const std::uint32_t j = nbr[k0 + c];
                const double dx = xi - ps.x[j], dz = zi - ps.z[j];
                r2[c] = dx * dx + dz * dz;
                m[c] = ps.mass[j];
            }
            double* F_out = F_all + k0;
            for (std::uint32_t c = 0; c < count; ++c) {
                const KernelValues k = kernel.W_and_F(std::sqrt(r2[c]));
                term[c] = pair::density(m[c], k.W);
                F_out[c] = k.F;
                if (W_all) W_all[k0 + c] = k.W;   // loop-invariant test: the compiler unswitches it
            }
            for (std::uint32_t c = 0; c < count; ++c) sum += term[c];   // in order: the same sum on any build
        }
        finish(i, sum);
    });
}

// Dummy particles copy density and pressure from their wall particle (METHOD.md section 9),
// the pressure plus the hydrostatic offset with boundary.dummy_pressure = "hydrostatic".
inline void copy_to_dummies(World& w) {
    ParticleStore& ps = w.ps;
    for_each_particle(w.grid, dummy, dummy, [&](std::uint32_t i) {
        const std::uint32_t a = ps.index_of_id[ps.anchor[i]];
        ps.rho[i] = ps.rho[a];
        ps.p[i] = ps.p[a] + w.dummy_offset(i, a);
        ps.p_rho2[i] = ps.p[i] / (ps.rho[i] * ps.rho[i]);
    });
}

}  // namespace wisp
