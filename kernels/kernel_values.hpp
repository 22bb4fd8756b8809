#pragma once
#include <cmath>

namespace wisp {
// A kernel's value W(r) and gradient factor F(r) = (1/r) dW/dr at one distance, in the
// precision the kernel was evaluated in (float in the density pass, docs: density_pass.hpp).
template <class Real>
struct KernelValues {
    Real W, F;
};

// max(v, 0), exactly, without a branch or a select: v + |v| is 2v or 0. Plain SSE2 has
// no blend, so a select would keep GCC from vectorising the loops over neighbours.
inline double positive_part(double v) { return 0.5 * (v + std::fabs(v)); }
inline float positive_part(float v) { return 0.5f * (v + std::fabs(v)); }

// sum_j W(|r_ij|) dr0^2 over a full square lattice of spacing dr0: the summation density of
// a particle at rest spacing, over rho0 (0.99976 for the cubic spline at h = 1.2 dr0, 1.0180
// for Wendland C2). Both kernels reach 2h; the lattice is taken out to 3h.
template <class Kernel>
double lattice_density_ratio(const Kernel& kernel, double dr0) {
    const int reach = static_cast<int>(std::ceil(3.0 * kernel.h / dr0));
    double sum = 0.0;
    for (int a = -reach; a <= reach; ++a)
        for (int b = -reach; b <= reach; ++b) sum += kernel.W(dr0 * std::hypot(a, b));
    return sum * dr0 * dr0;
}
}  // namespace wisp
