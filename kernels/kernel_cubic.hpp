#pragma once
// Cubic B-spline kernel of Monaghan (1992), 2D: METHOD.md section 2.
// sigma = 10 / (7 pi h^2); support radius 2h.
#include <cmath>
#include <numbers>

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
        const double t2 = std::fmax(2.0 - q, 0.0);
        const double t1 = std::fmax(1.0 - q, 0.0);
        return sigma * 0.25 * (t2 * t2 * t2 - 4.0 * t1 * t1 * t1);
    }

    // F(r) = (1/r) dW/dr, so that grad_i W_ij = F(r) r_ij. Finite at r = 0,
    // which lets the self pair contribute exactly zero without a branch.
    double F(double r) const {
        const double q = r * inv_h;
        const double s = sigma * inv_h * inv_h;
        const double inner = s * (-3.0 + 2.25 * q);                 // 0 <= q < 1
        const double t2 = 2.0 - q;
        const double outer = -0.75 * s * t2 * t2 / std::fmax(q, 1.0); // 1 <= q < 2
        return q < 1.0 ? inner : (q < 2.0 ? outer : 0.0);
    }
};

}  // namespace wisp
