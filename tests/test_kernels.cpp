// Kernel properties over a lattice (after SPlisHSPlasH's KernelTests) and
// exact values: docs/method.md sections 2 and 12.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "kernel_cubic.hpp"
#include "kernel_wendland.hpp"
#include "test_support.hpp"

using namespace wisp;

TEST_CASE_TEMPLATE("kernel: non-negative, compact, zero gradient sum, unit integral", K, CubicSpline, WendlandC2) {
    const double dr0 = 0.01, h = 1.2 * dr0;
    const K k(h);
    for (int s = 0; s <= 400; ++s) {
        const double r = s * 2.5 * h / 400;
        CHECK(k.W(r) >= 0.0);
        if (r > 2.0 * h) {
            CHECK(k.W(r) == 0.0);
            CHECK(k.F(r) == 0.0);
        }
    }
    // At r = 2h itself, 2 - r / h is 0 only to round-off: with a fused multiply-add it is
    // 2 - r * fl(1/h) unrounded, a few 1e-16 (the cubic's W then 3e-46, its F -4e-26 at
    // this h, where a kernel reaching past 2h would give about 1e-3 of W(0)).
    CHECK(std::fabs(k.W(2.0 * h)) <= 1e-30 * k.W(0.0));
    CHECK(std::fabs(k.F(2.0 * h)) <= 1e-15 * std::fabs(k.F(h)));
    // sum_j V_j grad W_ij = 0 on an interior lattice point (symmetry), V = dr0^2.
    const auto l = test::square_lattice(dr0, 4);
    double gx = 0, gz = 0;
    for (std::size_t j = 0; j < l.x.size(); ++j) {
        const double F = k.F(std::hypot(l.x[j], l.z[j]));
        gx += dr0 * dr0 * F * (0.0 - l.x[j]);
        gz += dr0 * dr0 * F * (0.0 - l.z[j]);
    }
    CHECK(std::fabs(gx) < 1e-12 / h);
    CHECK(std::fabs(gz) < 1e-12 / h);
    // Integral of W over the plane is 1 (midpoint rule in r, 2 pi r dr).
    double integral = 0.0;
    const int steps = 20000;
    const double dr = 2.0 * h / steps;
    for (int s = 0; s < steps; ++s) {
        const double r = (s + 0.5) * dr;
        integral += 2.0 * std::numbers::pi * r * k.W(r) * dr;
    }
    CHECK(integral == doctest::Approx(1.0).epsilon(1e-8));
    // F = (1/r) dW/dr, checked against a central difference.
    for (double q : {0.3, 0.9, 1.1, 1.7}) {
        const double r = q * h, e = 1e-7 * h;
        CHECK(k.F(r) == doctest::Approx((k.W(r + e) - k.W(r - e)) / (2 * e) / r).epsilon(1e-6));
    }
}

TEST_CASE("cubic spline: exact values at q = 0, 1, 2 and the lattice sum of docs/method.md") {
    const double dr0 = 0.01, h = 1.2 * dr0;
    const CubicSpline k(h);
    const double sigma = 10.0 / (7.0 * std::numbers::pi * h * h);
    CHECK(k.W(0.0) == doctest::Approx(sigma).epsilon(1e-15));
    CHECK(k.W(h) == doctest::Approx(0.25 * sigma).epsilon(1e-15));
    CHECK(k.W(2.0 * h) == 0.0);
    const auto l = test::square_lattice(dr0, 4);
    double sum = 0;
    for (std::size_t j = 0; j < l.x.size(); ++j) sum += dr0 * dr0 * k.W(std::hypot(l.x[j], l.z[j]));
    CHECK(sum == doctest::Approx(0.99976).epsilon(1e-5));
}

TEST_CASE("Wendland C2: exact values at q = 0, 1, 2 and the lattice sum of docs/method.md") {
    const double dr0 = 0.01, h = 1.2 * dr0;
    const WendlandC2 k(h);
    const double sigma = 7.0 / (4.0 * std::numbers::pi * h * h);
    CHECK(k.W(0.0) == doctest::Approx(sigma).epsilon(1e-15));
    CHECK(k.W(h) == doctest::Approx(3.0 / 16.0 * sigma).epsilon(1e-15));
    CHECK(k.W(2.0 * h) == 0.0);
    const auto l = test::square_lattice(dr0, 4);
    double sum = 0;
    for (std::size_t j = 0; j < l.x.size(); ++j) sum += dr0 * dr0 * k.W(std::hypot(l.x[j], l.z[j]));
    CHECK(sum == doctest::Approx(1.018).epsilon(1e-3));
}
