#pragma once
// Cubic B-spline kernel of Monaghan (1992), 2D: docs/method.md section 2.
// sigma = 10 / (7 pi h^2); support radius 2h.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel_values.hpp"

namespace wisp {

struct CubicSpline {
    double h;
    double sigma;   // 10 / (7 pi h^2)
    double inv_h;

    explicit CubicSpline(double h_) : h(h_), sigma(10.0 / (7.0 * std::numbers::pi * h_ * h_)), inv_h(1.0 / h_) {}

    static constexpr const char* name = "cubic";
    double support() const { return 2.0 * h; }

    // W(r). Branch-free so that loops over neighbours vectorise.
    double W(double r) const {
        const double q = r * inv_h;
        const double t2 = positive_part(2.0 - q);
        const double t1 = positive_part(1.0 - q);
        return sigma * 0.25 * (t2 * t2 * t2 - 4.0 * t1 * t1 * t1);
    }

    // F(r) = (1/r) dW/dr, so that grad_i W_ij = F(r) r_ij. Branch-free:
    // dW/dq = sigma (3 t1^2 - 0.75 t2^2) with t1 = max(1 - q, 0), t2 = max(2 - q, 0).
    // At r = 0 the numerator is exactly 0 (and q + 1e-300 > 0), so a pair at r = 0 contributes zero;
    // for q -> 0 the cancellation costs about 1e-16 / q in relative accuracy of F,
    // which F r_ij (proportional to q) turns into an absolute error below 1e-15 h.
    double F(double r) const { return W_and_F(r).F; }

    // Both at once, sharing q, t1 and t2 (the density pass needs both), in double or in
    // float (the density pass: twice as many lanes per vector and a faster square root and
    // division). Returned by value so that a loop over neighbours calling it still
    // vectorises. The tiny term keeps q > 0 in either precision.
    template <class Real>
    KernelValues<Real> W_and_F(Real r) const {
        const Real tiny = sizeof(Real) == sizeof(float) ? Real(1e-30) : Real(1e-300);
        const Real q = r * Real(inv_h);
        const Real t2 = positive_part(Real(2) - q);
        const Real t1 = positive_part(Real(1) - q);
        return {Real(sigma) * Real(0.25) * (t2 * t2 * t2 - Real(4) * t1 * t1 * t1),
                Real(sigma * inv_h * inv_h) * (Real(3) * t1 * t1 - Real(0.75) * t2 * t2) / (q + tiny)};
    }
};

}  // namespace wisp
