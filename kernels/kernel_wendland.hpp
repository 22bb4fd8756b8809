#pragma once
// Wendland C2 kernel, 2D (Dehnen & Aly 2012): docs/method.md section 2.
// W = 7 / (4 pi h^2) (1 - q/2)^4 (2q + 1), 0 <= q <= 2.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel_values.hpp"

namespace wisp {

struct WendlandC2 {
    double h;
    double sigma;   // 7 / (4 pi h^2)
    double inv_h;

    explicit WendlandC2(double h_) : h(h_), sigma(7.0 / (4.0 * std::numbers::pi * h_ * h_)), inv_h(1.0 / h_) {}

    static constexpr const char* name = "wendland";
    double support() const { return 2.0 * h; }

    double W(double r) const {
        const double q = r * inv_h;
        const double t = positive_part(1.0 - 0.5 * q);
        const double t2 = t * t;
        return sigma * t2 * t2 * (2.0 * q + 1.0);
    }

    // F(r) = (1/r) dW/dr = -5 sigma / h^2 (1 - q/2)^3; finite at r = 0.
    double F(double r) const {
        const double q = r * inv_h;
        const double t = positive_part(1.0 - 0.5 * q);
        return -5.0 * sigma * inv_h * inv_h * t * t * t;
    }

    // Both at once, in double or float, as the cubic's.
    template <class Real>
    KernelValues<Real> W_and_F(Real r) const {
        const Real q = r * Real(inv_h);
        const Real t = positive_part(Real(1) - Real(0.5) * q);
        const Real t3 = t * t * t;
        return {Real(sigma) * t3 * t * (Real(2) * q + Real(1)), Real(-5) * Real(sigma * inv_h * inv_h) * t3};
    }
};

}  // namespace wisp
