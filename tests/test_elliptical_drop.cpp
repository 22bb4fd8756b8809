// The evolving elliptical drop (Monaghan 1994; cases/elliptical_drop.toml), a case with an
// exact answer: the semi-axes X, Z from Euler's equations (RK4 below), and, the flow being
// affine, every particle's position x = X x0, z = Z z0. Measured: the semi-axes from the
// fluid's second moments (for an affine map sqrt(<x^2> / <x0^2>) is X exactly, whatever
// the lattice), and the RMS distance of the particles from their exact positions, over R.
// The position error must fall at each refinement; the observed orders and the semi-axes
// errors at the finest resolution, and their bounds, are docs/tests.md's ("What the tests guarantee").
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "simulation.hpp"
#include "documented_figures.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {

struct Axes {
    double X, Z;
};

// dA/dt = A^2 (X^4 - 1) / (X^4 + 1), dX/dt = -A X, A(0) = 100 1/s, X(0) = 1; Z = 1 / X.
Axes exact_axes(double t_end) {
    const int n = 20000;
    const double dt = t_end / n;
    double A = 100.0, X = 1.0;
    const auto f = [](double a, double x, double& da, double& dx) {
        const double x4 = x * x * x * x;
        da = a * a * (x4 - 1.0) / (x4 + 1.0), dx = -a * x;
    };
    for (int k = 0; k < n; ++k) {
        double a1, x1, a2, x2, a3, x3, a4, x4;
        f(A, X, a1, x1);
        f(A + 0.5 * dt * a1, X + 0.5 * dt * x1, a2, x2);
        f(A + 0.5 * dt * a2, X + 0.5 * dt * x2, a3, x3);
        f(A + dt * a3, X + dt * x3, a4, x4);
        A += dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
        X += dt / 6.0 * (x1 + 2 * x2 + 2 * x3 + x4);
    }
    return {X, 1.0 / X};
}

struct DropError {
    double X, Z;          // relative errors of the semi-axes
    double position;      // RMS distance from the exact positions, over R = 1 m
    double wall_s;
};

DropError run_drop(const std::vector<std::string>& overrides) {
    Simulation sim(test::load("elliptical_drop.toml", overrides));
    const ParticleStore& ps = sim.world().ps;
    std::vector<double> x0(ps.size()), z0(ps.size());
    double x0_2 = 0, z0_2 = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) x0[ps.id[i]] = ps.x[i], z0[ps.id[i]] = ps.z[i];
    const RunSummary r = sim.run(nullptr, false);
    REQUIRE(r.status == "completed");
    const Axes e = exact_axes(r.t);
    double x2 = 0, z2 = 0, d2 = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const std::uint32_t id = ps.id[i];
        x2 += ps.x[i] * ps.x[i], z2 += ps.z[i] * ps.z[i];
        x0_2 += x0[id] * x0[id], z0_2 += z0[id] * z0[id];
        const double dx = ps.x[i] - e.X * x0[id], dz = ps.z[i] - e.Z * z0[id];
        d2 += dx * dx + dz * dz;
    }
    return {std::sqrt(x2 / x0_2) / e.X - 1.0, std::sqrt(z2 / z0_2) / e.Z - 1.0, std::sqrt(d2 / ps.size()), r.wall_s};
}

// The docs/tests.md rows it reports: the observed order at each refinement, then the semi-axes.
struct DropFigures {
    std::vector<std::string> orders;
    std::string minor_axis, major_axis;
};

void check_convergence(const std::string& scheme, const std::vector<double>& dr0s, const DropFigures& figures,
                       const std::string& option = {}) {
    double last = 1.0;
    DropError finest{};
    for (std::size_t k = 0; k < dr0s.size(); ++k) {
        std::vector<std::string> overrides = {"method.scheme=" + scheme, "domain.dr0=" + std::to_string(dr0s[k])};
        if (!option.empty()) overrides.push_back(option);
        const DropError e = run_drop(overrides);
        const double order = k ? std::log(last / e.position) / std::log(dr0s[k - 1] / dr0s[k]) : 0.0;
        MESSAGE(scheme << " " << option << " dr0 = " << dr0s[k] << ": X " << 100 * e.X << " %, Z " << 100 * e.Z << " %, position RMS / R "
                       << e.position << (k ? ", observed order " + std::to_string(order) : std::string()) << ", "
                       << e.wall_s << " s");
        CHECK(e.position < last);
        if (k) test::figure(figures.orders.at(k - 1), order);
        last = e.position;
        finest = e;
    }
    test::figure(figures.minor_axis, 100 * std::fabs(finest.X));
    test::figure(figures.major_axis, 100 * std::fabs(finest.Z));
}

}  // namespace

TEST_CASE("exact semi-axes at t = 0.0076 s: 0.5143 and 1.9445 (Monaghan 1994)") {
    const Axes e = exact_axes(0.0076);
    CHECK(e.X == doctest::Approx(0.5143).epsilon(2e-4));
    CHECK(e.Z == doctest::Approx(1.9445).epsilon(2e-4));
}

TEST_CASE("elliptical drop, ISPH: positions converge, semi-axes near the exact ones") {
    check_convergence("isph", {0.05, 0.025, 0.0167},
                      {{"drop.isph_order_1", "drop.isph_order_2"}, "drop.isph_minor_axis", "drop.isph_major_axis"});
}

TEST_CASE("elliptical drop, WCSPH: positions converge, semi-axes near the exact ones") {
    check_convergence("wcsph", {0.05, 0.0333, 0.025},
                      {{"drop.wcsph_order_1", "drop.wcsph_order_2"}, "drop.wcsph_minor_axis", "drop.wcsph_major_axis"});
}

// The Riemann formulation in place of Eqs. 14-15 (its dissipation, without density diffusion).
TEST_CASE("elliptical drop, WCSPH with the Riemann formulation: positions converge, semi-axes near the exact ones") {
    check_convergence("wcsph", {0.05, 0.0333, 0.025},
                      {{"drop.riemann_order_1", "drop.riemann_order_2"}, "drop.riemann_minor_axis", "drop.riemann_major_axis"},
                      "wcsph.formulation=riemann");
}
