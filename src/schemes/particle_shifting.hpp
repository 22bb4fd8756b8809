#pragma once
// Fickian particle shifting for ISPH (Lind et al. 2012; coefficient of Skillen et al.
// 2013; docs/accuracy.md). Once per step, at its end, after the move:
//   grad C_i = sum_j V_j [1 + R (W_ij / W(dr0))^n] grad_i W_ij,  R = 0.2, n = 4, V_j = m_j / rho0,
//   delta r_i = -D grad C_i,  D = A h |u_i| dt  (dt of the last step; A = isph.shifting_a),
// over every neighbour (wall and dummy particles too, so that the fluid is not drawn
// into a wall). On a free-surface particle, and on one with a surface particle in its
// support, only the part of delta r_i along the surface is kept: with n_i = -grad C_i /
// |grad C_i|, delta r_i <- (I - n_i n_i^T) delta r_i, so the surface does not diffuse
// outwards. |delta r_i| is capped at isph.shifting_cap dr0 (0 = no cap). The velocity is
// carried to the new position by a first-order Taylor step, u_i += (grad u)_i . delta r_i,
// with the kernel-corrected (Eq. 19) gradient (grad u)_i = sum_j V_j (u_j - u_i) (x) L_i
// grad_i W_ij, exact for a linear field (the identity for L_i where its determinant is
// below kernel_correction_min_det). W and F per pair, and the surface flags, are the
// step's (from its start, before the move of at most C_t h): as DualSPHysics shifts with
// the step's interactions. So no pass is added but this one, and the next step's sort,
// list and density pass see the shifted positions.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

#include "cell_grid.hpp"
#include "kernel_correction.hpp"
#include "settings.hpp"
#include "world.hpp"

namespace wisp {

template <class Kernel>
class ParticleShifting {
public:
    ParticleShifting(const Settings& s, const Kernel& kernel)
        : a_h_(s.isph.shifting_a * s.h()), cap_(s.isph.shifting_cap * s.domain.dr0),
          inv_W_dr0_(1.0 / kernel.W(s.domain.dr0)), inv_rho0_(1.0 / s.physics.rho0) {}

    // Shifts every fluid particle; pair_F and pair_W hold (1/r) dW/dr and W per entry of
    // the current list.
    void apply(World& w, const PairFactors& pair_F, const PairFactors& pair_W, double dt) {
        ParticleStore& ps = w.ps;
        const std::size_t n = ps.size();
        shift_x_.assign(n, 0.0), shift_z_.assign(n, 0.0), new_ux_.assign(n, 0.0), new_uz_.assign(n, 0.0);
        if (!(dt > 0)) return;
        const std::uint32_t* nbr = w.neighbours.data();
        for_each_particle(w.grid, fluid, fluid, [&](std::uint32_t i) {
            const double xi = ps.x[i], zi = ps.z[i], uxi = ps.ux[i], uzi = ps.uz[i];
            double cx = 0.0, cz = 0.0;                       // grad C_i
            double gxx = 0.0, gxz = 0.0, gzx = 0.0, gzz = 0.0;   // (grad u)_i: d u_a / d x_b, uncorrected
            Moments m;                                           // the moment matrix, the inverse of L_i
            bool near_surface = ps.surface[i];
            for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
                const std::uint32_t j = nbr[k];
                if (ps.kind[j] == spilled) continue;
                const double dx = xi - ps.x[j], dz = zi - ps.z[j];
                const double W_ratio = pair_W[k] * inv_W_dr0_;
                const double w2 = W_ratio * W_ratio;
                const double vf = ps.mass[j] * inv_rho0_ * pair_F[k];   // V_j F: grad_i W_ij = F r_ij
                const double c = vf * (1.0 + 0.2 * w2 * w2);
                cx += c * dx, cz += c * dz;
                const double dux = ps.ux[j] - uxi, duz = ps.uz[j] - uzi;
                gxx += vf * dux * dx, gxz += vf * dux * dz, gzx += vf * duz * dx, gzz += vf * duz * dz;
                m.xx -= vf * dx * dx, m.xz -= vf * dx * dz, m.zz -= vf * dz * dz;
                near_surface = near_surface || (ps.surface[j] && ps.kind[j] == fluid);
            }
            const double D = a_h_ * std::sqrt(uxi * uxi + uzi * uzi) * dt;
            double sx = -D * cx, sz = -D * cz;
            const double c2 = cx * cx + cz * cz;
            if (near_surface && c2 > 0) {   // keep the part along the surface: n = -grad C / |grad C|
                const double along_n = (sx * cx + sz * cz) / c2;
                sx -= along_n * cx, sz -= along_n * cz;
            }
            const double len = std::sqrt(sx * sx + sz * sz);
            if (cap_ > 0 && len > cap_) sx *= cap_ / len, sz *= cap_ / len;
            shift_x_[i] = sx, shift_z_[i] = sz;
            // Corrected gradient: each row of (grad u) times M^-1 (M symmetric, so M^-1 times
            // the row); for u = G r the sums give G M.
            m.zx = m.xz;
            std::tie(gxx, gxz) = m.corrected(gxx, gxz);
            std::tie(gzx, gzz) = m.corrected(gzx, gzz);
            new_ux_[i] = uxi + gxx * sx + gxz * sz;
            new_uz_[i] = uzi + gzx * sx + gzz * sz;
        });
        // Applied after every particle's shift is known, so each used its neighbours' unshifted state.
        for_each_particle(w.grid, fluid, fluid, [&](std::uint32_t i) {
            ps.x[i] += shift_x_[i], ps.z[i] += shift_z_[i];
            ps.ux[i] = new_ux_[i], ps.uz[i] = new_uz_[i];
        });
        w.share(ps.x, ps.z, ps.ux, ps.uz);
    }

private:
    double a_h_, cap_, inv_W_dr0_, inv_rho0_;
    std::vector<double> shift_x_, shift_z_, new_ux_, new_uz_;
};

}  // namespace wisp
