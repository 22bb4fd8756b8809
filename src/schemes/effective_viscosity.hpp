#pragma once
// The viscosity that adds to the physical nu in the laminar term (Eq. 17), per particle:
// - Smagorinsky sub-particle-scale turbulence (docs/method.md section 1):
//   nu_T = (cs dr0)^2 |S|, |S| = sqrt(2 S_ab S_ab), S = (grad u + grad u^T) / 2;
// - modified surface viscosity (Eq. 22, Akbari 2017), on free-surface fluid particles only:
//   nu_sart = alpha_s dr0^2 (|u_i| / U_max) |div u_i|, U_max the largest fluid speed.
// The velocity gradient is grad u_i = sum_j V_j (u_j - u_i) (x) grad_i W_ij, with the
// corrected kernel gradient where the kernel correction is on.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cell_grid.hpp"
#include "world.hpp"

namespace wisp {

struct VelocityGradient {
    double xx, xz, zx, zz;   // d u_x / d x, d u_x / d z, d u_z / d x, d u_z / d z
};

// |S| = sqrt(2 S_ab S_ab) of a velocity gradient.
inline double strain_rate(const VelocityGradient& g) {
    const double s_xz = 0.5 * (g.xz + g.zx);
    return std::sqrt(2.0 * (g.xx * g.xx + g.zz * g.zz + 2.0 * s_xz * s_xz));
}

// Fills ps.nu_extra for every particle (0 for dummies). With kernel_corrected, ps.L_*
// must be up to date.
template <bool kernel_corrected>
void compute_extra_viscosity(World& w, const PairFactors& pair_F) {
    ParticleStore& ps = w.ps;
    ps.use(ps.nu_extra);
    const Settings& s = w.settings;
    const double dr0 = s.domain.dr0;
    const double smagorinsky = s.viscosity.smagorinsky ? (s.viscosity.cs * dr0) * (s.viscosity.cs * dr0) : 0.0;
    const double surface = s.viscosity.surface ? s.viscosity.alpha_s * dr0 * dr0 : 0.0;
    const double u_max = w.max_fluid_norm(ps.ux, ps.uz);
    const std::uint32_t* nbr = w.neighbours.data();
    for_each_particle(w.grid, fluid, wall, [&](std::uint32_t i) {
        VelocityGradient g{0, 0, 0, 0};
        const double l_xx = kernel_corrected ? ps.L_xx[i] : 1.0, l_xz = kernel_corrected ? ps.L_xz[i] : 0.0;
        const double l_zx = kernel_corrected ? ps.L_zx[i] : 0.0, l_zz = kernel_corrected ? ps.L_zz[i] : 1.0;
        for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
            const std::uint32_t j = nbr[k];
            const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
            const double vf = ps.mass[j] / ps.rho[j] * pair_F[k];
            const double gwx = vf * (l_xx * dx + l_xz * dz), gwz = vf * (l_zx * dx + l_zz * dz);
            const double dux = ps.ux[j] - ps.ux[i], duz = ps.uz[j] - ps.uz[i];
            g.xx += dux * gwx, g.xz += dux * gwz, g.zx += duz * gwx, g.zz += duz * gwz;
        }
        double nu = smagorinsky * strain_rate(g);
        if (surface > 0 && ps.surface[i] && ps.kind[i] == fluid && u_max > 0)
            nu += surface * std::hypot(ps.ux[i], ps.uz[i]) / u_max * std::fabs(g.xx + g.zz);
        ps.nu_extra[i] = nu;
    });
    for_each_particle(w.grid, dummy, dummy, [&](std::uint32_t i) { ps.nu_extra[i] = 0.0; });
    w.share(ps.nu_extra);   // the force pass reads the neighbours'
}

// The largest turbulent + surface viscosity of the step (ps.nu_extra filled), for the
// viscous limit of Eq. 23. An exact reduction: the same for any thread count.
inline double max_extra_viscosity(const World& w) {
    return w.team.max(reduce_particles(w.grid, 0.0, [](double a, double b) { return std::max(a, b); },
                                       [&](std::uint32_t i) { return w.ps.nu_extra[i]; }));
}

}  // namespace wisp
