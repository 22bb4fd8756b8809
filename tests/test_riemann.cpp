// WCSPH's Riemann formulation (wcsph.formulation = "riemann", Zhang, Hu & Adams 2017): its
// pair terms with exact answers (a uniform state, the limiter, the dissipation's sign), the
// pressure gradient at rest on a lattice, no dissipation from a hydrostatic field, and the
// still tank after 1 s. Its momentum conservation is in test_operators, its convergence on
// the elliptical drop in test_elliptical_drop. Figures and bounds are docs/tests.md's ("What the tests guarantee").
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel_cubic.hpp"
#include "pair_terms.hpp"
#include "scheme.hpp"
#include "simulation.hpp"
#include "documented_figures.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
const double dr0 = 0.01, h = 1.2 * dr0, rho = 1000.0, m = rho * dr0 * dr0, V = dr0 * dr0;
const double c_s = 20.0, Z = rho * c_s;   // the impedance rho0 c_s
const CubicSpline kernel(h);
}  // namespace

TEST_CASE("Riemann pair terms: the mean pressure in a uniform state, the limiter's three regimes, the dissipation's sign") {
    const double F = kernel.F(0.8 * dr0), p_i = 3000.0, p_j = 5000.0, mean = 0.5 * (p_i + p_j);
    const auto with_star = [&](double p_star) { return m * 2.0 * p_star * F / (rho * rho); };
    // At rest, or separating (du < 0), the interface pressure is the mean: Eq. 15 at equal densities.
    CHECK(pair::riemann_pressure_gradient(m, p_i, p_i, rho, rho, F, 0.0, Z, 1.0 / c_s) ==
          doctest::Approx(pair::pressure_gradient(m, p_i / (rho * rho), p_i / (rho * rho), F)).epsilon(1e-15));
    CHECK(pair::riemann_pressure_gradient(m, p_i, p_j, rho, rho, F, -0.5, Z, 1.0 / c_s) ==
          doctest::Approx(with_star(mean)).epsilon(1e-15));
    // Closing slowly (du < c_s / 3): beta = 3 du / c_s, so P* = mean + 3 Z du^2 / (2 c_s).
    const double slow = 0.1;
    CHECK(pair::riemann_pressure_gradient(m, p_i, p_j, rho, rho, F, slow, Z, 1.0 / c_s) ==
          doctest::Approx(with_star(mean + 1.5 * Z * slow * slow / c_s)).epsilon(1e-14));
    // Closing fast (du >= c_s / 3): beta = 1, the acoustic P* = mean + Z du / 2.
    const double fast = 0.5 * c_s;
    CHECK(pair::riemann_pressure_gradient(m, p_i, p_j, rho, rho, F, fast, Z, 1.0 / c_s) ==
          doctest::Approx(with_star(mean + 0.5 * Z * fast)).epsilon(1e-14));
    // The continuity term's dissipation lowers the density of the higher pressure (F < 0).
    const double r = 0.8 * dr0;
    CHECK(pair::riemann_density_dissipation(m, rho, rho, F, r, p_j - p_i, 1.0 / Z) < 0.0);
    CHECK(pair::riemann_density_dissipation(m, rho, rho, F, r, p_j - p_i, 1.0 / Z) ==
          doctest::Approx(m * F * r * (p_j - p_i) / Z).epsilon(1e-15));
    CHECK(pair::riemann_density_dissipation(m, rho, rho, F, r, 0.0, 1.0 / Z) == 0.0);
}

// At rest the pair's P* is the mean, so on a lattice a linear pressure's gradient comes out as
// Eq. 15's: the lattice's moment, 0.9908 times the exact one (test_operators).
TEST_CASE("Riemann pressure gradient at rest: a linear pressure on a lattice gives 0.9908 grad p / rho") {
    const auto lattice = test::square_lattice(dr0, 4);
    const double gx = 300.0, gz = -9810.0;   // grad p, Pa/m
    double ax = 0, az = 0;
    for (std::size_t j = 0; j < lattice.x.size(); ++j) {
        const double rx = -lattice.x[j], rz = -lattice.z[j], r = std::hypot(rx, rz);
        if (r == 0.0) continue;
        const double p_j = gx * lattice.x[j] + gz * lattice.z[j];
        const double s = pair::riemann_pressure_gradient(m, 0.0, p_j, rho, rho, kernel.F(r), 0.0, Z, 1.0 / c_s);
        ax -= s * rx, az -= s * rz;
    }
    CHECK(-ax * rho == doctest::Approx(0.9908 * gx).epsilon(1e-4));
    CHECK(-az * rho == doctest::Approx(0.9908 * gz).epsilon(1e-4));
}

// The dissipation spreads the pressure's difference less its hydrostatic part rho0 g . r_ij:
// in the still tank's hydrostatic start (Tait's pressure rho0 g (H - z)) the fluid particles
// away from the walls get no D rho/Dt from it. Without the hydrostatic part taken off, each
// would get about rho0 g / c_s times the lattice's sum: hundreds of kg/m^3/s.
TEST_CASE("Riemann formulation: no dissipation from a hydrostatic field") {
    World w(test::load("hydrostatic.toml", {"wcsph.formulation=riemann"}));
    const auto scheme = make_scheme(w.settings);
    scheme->prepare(w);
    scheme->compute_rates(w);
    const ParticleStore& ps = w.ps;
    const double margin = 3.0 * w.settings.h(), H = 0.3, L = w.extent.tank_length;
    double largest = 0.0;
    std::size_t interior = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid && ps.x[i] > margin && ps.x[i] < L - margin && ps.z[i] > margin && ps.z[i] < H - margin)
            largest = std::max(largest, std::fabs(ps.drho[i])), ++interior;
    const double scale = w.settings.physics.rho0 * 9.81 / w.settings.sound_speed;
    MESSAGE("largest |D rho/Dt| of " << interior << " interior fluid particles: " << largest << " kg/m^3/s (rho0 g / c_s = "
                                     << scale << ")");
    CHECK(interior > 500);
    CHECK(largest < 1e-9 * scale);
}

// The still tank of test_hydrostatic by the Riemann formulation alone (no artificial viscosity,
// its default, which the case file's alpha = 0.1 would add to; no density diffusion), after 1 s.
TEST_CASE("hydrostatic tank, WCSPH with the Riemann formulation, 1 s: pressure profile, containment, stillness") {
    // By the predictor-corrector (test_dual_stepping has the still tank by dual stepping).
    Simulation sim(test::load("hydrostatic.toml", {"wcsph.formulation=riemann", "viscosity.alpha=0",
                                                   "time.integrator=predictor_corrector"}));
    const RunSummary r = sim.run(nullptr, false);
    CHECK(r.t == 1.0);
    const ParticleStore& ps = sim.world().ps;
    const test::Profile p = test::hydrostatic_profile(ps, sim.world().settings);
    double u_max = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) u_max = std::max(u_max, std::hypot(ps.ux[i], ps.uz[i]));
    const double u_scale = std::sqrt(9.81 * 0.3);
    MESSAGE("RMS pressure error / (rho0 g H) = " << p.rms << ", largest speed / sqrt(g H) = " << u_max / u_scale);
    CHECK(p.outside == 0);
    test::figure("still_tank.wcsph_riemann", 100 * p.rms);
    test::figure("still_tank.wcsph_riemann_speed", u_max / u_scale);
}
