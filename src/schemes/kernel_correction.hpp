#pragma once
// Kernel gradient correction (docs/method.md section 3, Eq. 19; Bonet & Lok 1999, Khayyer
// et al. 2008): L_i = [sum_j V_j (r_j - r_i) (x) grad_i W_ij]^(-1), V_j = m_j / rho_j,
// and the corrected gradient L_i grad_i W_ij, with which the gradient of any linear
// field is exact. Where the matrix is near singular (det < kernel_correction_min_det:
// a particle with few neighbours on one side only, such as a splash) L_i is the
// identity. For scale: det = 0.98 inside a lattice at h = 1.2 dr0, about 0.45 on a
// flat free surface.
#include <cstdint>
#include <utility>
#include <vector>

#include "cell_grid.hpp"
#include "world.hpp"

namespace wisp {

inline constexpr double kernel_correction_min_det = 0.1;

// The moment matrix sum_j V_j (r_j - r_i) (x) grad_i W_ij of particle i, the inverse of
// L_i; volume(j) gives V_j.
struct Moments {
    double xx = 0, xz = 0, zx = 0, zz = 0;
    double det() const { return xx * zz - xz * zx; }
    // L_i v, the inverse of this matrix times v: the corrected gradient from the
    // uncorrected sums v; v itself where det < kernel_correction_min_det.
    std::pair<double, double> corrected(double vx, double vz) const {
        const double d = det();
        if (d < kernel_correction_min_det) return {vx, vz};
        return {(zz * vx - xz * vz) / d, (xx * vz - zx * vx) / d};
    }
};

template <class Volume>
Moments moment_matrix(const World& w, std::uint32_t i, const PairFactors& pair_F, Volume&& volume) {
    const ParticleStore& ps = w.ps;
    const std::uint32_t* nbr = w.neighbours.data();
    Moments a;
    for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
        const std::uint32_t j = nbr[k];
        const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
        const double vf = volume(j) * pair_F[k];   // V_j F; grad W = F r_ij, r_j - r_i = -r_ij
        a.xx -= vf * dx * dx, a.xz -= vf * dx * dz, a.zx -= vf * dz * dx, a.zz -= vf * dz * dz;
    }
    return a;
}

// Fills ps.L_* for fluid and wall particles with the volumes volume(j). pair_F is
// (1/r) dW/dr per list entry.
template <class Volume>
void compute_kernel_correction(World& w, const PairFactors& pair_F, Volume&& volume) {
    ParticleStore& ps = w.ps;
    for (auto* L : {&ps.L_xx, &ps.L_xz, &ps.L_zx, &ps.L_zz}) ps.use(*L);
    for_each_particle(w.grid, fluid, wall, [&](std::uint32_t i) {
        const Moments a = moment_matrix(w, i, pair_F, volume);
        const double det = a.det();
        const bool usable = det >= kernel_correction_min_det;
        ps.L_xx[i] = usable ? a.zz / det : 1.0;
        ps.L_xz[i] = usable ? -a.xz / det : 0.0;
        ps.L_zx[i] = usable ? -a.zx / det : 0.0;
        ps.L_zz[i] = usable ? a.xx / det : 1.0;
    });
}

// The same with V_j = m_j / rho_j: ps.rho must hold every particle's density (dummies included).
inline void compute_kernel_correction(World& w, const PairFactors& pair_F) {
    const ParticleStore& ps = w.ps;
    compute_kernel_correction(w, pair_F, [&](std::uint32_t j) { return ps.mass[j] / ps.rho[j]; });
}

}  // namespace wisp
