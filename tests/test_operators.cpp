// The SPH operators of docs/method.md section 3 on an interior lattice point, with the
// numbers of "How to know it is right", and the pair terms' symmetries.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "kernel_cubic.hpp"
#include "pair_terms.hpp"
#include "scheme.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
const double dr0 = 0.01, h = 1.2 * dr0, rho = 1000.0, m = rho * dr0 * dr0, V = dr0 * dr0;
const CubicSpline kernel(h);
const auto lattice = test::square_lattice(dr0, 4);
}  // namespace

TEST_CASE("sum_j V_j (r_j - r_i) (x) grad_i W_ij = 0.9908 I") {
    double a[2][2] = {{0, 0}, {0, 0}};
    for (std::size_t j = 1; j < lattice.x.size(); ++j) {
        const double rx = -lattice.x[j], rz = -lattice.z[j];   // r_ij = r_i - r_j, r_i = 0
        const double F = kernel.F(std::hypot(rx, rz));
        const double d[2] = {-rx, -rz}, g[2] = {F * rx, F * rz};
        for (int p = 0; p < 2; ++p)
            for (int q = 0; q < 2; ++q) a[p][q] += V * d[p] * g[q];
    }
    CHECK(a[0][0] == doctest::Approx(0.9908).epsilon(1e-4));
    CHECK(a[1][1] == doctest::Approx(0.9908).epsilon(1e-4));
    CHECK(std::fabs(a[0][1]) < 1e-12);
    CHECK(std::fabs(a[1][0]) < 1e-12);
}

TEST_CASE("Eq. 16 divergence of u = (x, z) is 1.98; Eq. 14 continuity gives -rho times it") {
    double div = 0, drho = 0;
    for (std::size_t j = 0; j < lattice.x.size(); ++j) {
        const double rx = -lattice.x[j], rz = -lattice.z[j];
        const double F = kernel.F(std::hypot(rx, rz));
        const double ux_ij = -lattice.x[j], uz_ij = -lattice.z[j];   // u_i - u_j with u = r
        div += V * F * (-ux_ij * rx - uz_ij * rz);                  // V_j (u_j - u_i) . grad W
        drho += pair::continuity(m, F, ux_ij * rx + uz_ij * rz);
    }
    CHECK(div == doctest::Approx(1.98).epsilon(2e-3));
    CHECK(drho == doctest::Approx(-rho * div).epsilon(1e-12));
}

TEST_CASE("Eq. 18 Laplacian of x^2 + z^2 is 3.92 (exact 4)") {
    const double eta2 = 0.01 * h * h;
    const double Pi = 0.0;   // P at the origin
    double lap = 0;
    for (std::size_t j = 1; j < lattice.x.size(); ++j) {
        const double rx = -lattice.x[j], rz = -lattice.z[j], r2 = rx * rx + rz * rz;
        const double Pj = lattice.x[j] * lattice.x[j] + lattice.z[j] * lattice.z[j];
        const double F = kernel.F(std::sqrt(r2));
        // div(grad P / rho) = sum m_j 8 / (rho_i + rho_j)^2 (P_i - P_j) r . grad W / (r^2 + eta^2); times rho.
        lap += rho * m * 8.0 / (4.0 * rho * rho) * (Pi - Pj) * F * r2 / (r2 + eta2);
    }
    CHECK(lap == doctest::Approx(3.92).epsilon(3e-3));
}

TEST_CASE("Eq. 15 pressure gradient: zero for uniform pressure at an interior point, antisymmetric per pair") {
    const double pr2 = 5000.0 / (rho * rho);
    double gx = 0, gz = 0;
    for (std::size_t j = 0; j < lattice.x.size(); ++j) {
        const double rx = -lattice.x[j], rz = -lattice.z[j];
        const double s = pair::pressure_gradient(m, pr2, pr2, kernel.F(std::hypot(rx, rz)));
        gx += s * rx, gz += s * rz;
    }
    CHECK(std::fabs(gx) < 1e-9);
    CHECK(std::fabs(gz) < 1e-9);
    // Eq. 15's pair factor, m_j (P_i / rho_i^2 + P_j / rho_j^2) F, with every input distinct.
    const double F = kernel.F(0.8 * dr0);
    CHECK(pair::pressure_gradient(0.3, 2.0, 5.0, F) == doctest::Approx(0.3 * 7.0 * F).epsilon(1e-15));
}

// The force of j on i is minus that of i on j, so the production force pass conserves
// momentum: on a jittered drop with unequal densities (and so pressures and masses that
// differ from pair to pair), no walls and no gravity, sum_i m_i a_i vanishes to round-off
// against sum_i m_i |a_i|, pressure and artificial viscosity together, and laminar viscosity;
// and by the Riemann formulation, whose interface pressure is the same seen from i and from j.
TEST_CASE("the WCSPH force pass conserves momentum: sum_i m_i a_i = 0 with unequal densities and masses") {
    for (const char* variant : {"viscosity.model=artificial", "viscosity.model=laminar", "wcsph.formulation=riemann"}) {
        CAPTURE(variant);
        World w(test::load("elliptical_drop.toml", {"domain.dr0=0.1", variant, "physics.nu=1e-3"}));
        ParticleStore& ps = w.ps;
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> jitter(-0.2, 0.2);
        for (std::size_t i = 0; i < ps.size(); ++i) {
            ps.x[i] += 0.1 * jitter(rng), ps.z[i] += 0.1 * jitter(rng);
            ps.rho[i] *= 1.0 + 0.05 * jitter(rng);
            ps.mass[i] *= 1.0 + jitter(rng);
        }
        const auto scheme = make_scheme(w.settings);
        scheme->prepare(w);
        scheme->compute_rates(w);
        double px = 0, pz = 0, scale = 0;
        for (std::size_t i = 0; i < ps.size(); ++i)
            px += ps.mass[i] * ps.ax[i], pz += ps.mass[i] * ps.az[i], scale += ps.mass[i] * std::hypot(ps.ax[i], ps.az[i]);
        MESSAGE("|sum m a| / sum m |a| = " << std::hypot(px, pz) / scale);
        CHECK(scale > 0);
        CHECK(std::hypot(px, pz) < 1e-12 * scale);
    }
}

TEST_CASE("Eq. 21 artificial viscosity acts only on approaching pairs; Eq. 17 is the Morris form") {
    const double rx = 0.8 * dr0, rz = 0.3 * dr0, r2 = rx * rx + rz * rz, F = kernel.F(std::sqrt(r2));
    const double alpha_cs_h = 0.1 * 20.0 * h;
    CHECK(pair::artificial_viscosity(m, alpha_cs_h, rho, rho, F, +0.5 * dr0, r2, h * h) == 0.0);
    const double approaching = pair::artificial_viscosity(m, alpha_cs_h, rho, rho, F, -0.5 * dr0, r2, h * h);
    // Pi_ij = -alpha c_s h (u.r) / (r^2 + 0.01 h^2) / rho_bar > 0, so -m Pi F r pushes i away from j (F < 0).
    const double pi_ij = -alpha_cs_h * (-0.5 * dr0) / (r2 + 0.01 * h * h) / rho;
    CHECK(approaching == doctest::Approx(m * pi_ij * F));
    // Uniform density and viscosity: 4 m (2 mu) r.gradW / (4 rho^2 (r^2 + eta^2)) = 2 m nu F r^2 / (rho (r^2 + eta^2)).
    const double nu = 1e-6, eta2 = 0.01 * h * h;
    CHECK(pair::laminar_viscosity(m, rho * nu, rho * nu, rho, rho, F * r2, r2, eta2) ==
          doctest::Approx(2.0 * m * nu * F * r2 / (rho * (r2 + eta2))));
}
