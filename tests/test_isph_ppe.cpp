// ISPH's pressure Poisson equation (METHOD.md section 5) through the production
// assembly (CSR, one row per fluid and wall particle) and hypre BiCGSTAB, on still
// water from rest: the projection must give the hydrostatic pressure, since
// div(u*) / dt with u* = g dt is what the walls hold back. The first projection is
// 4.4 % low (the velocity field it starts from is not yet discretely consistent);
// from the second on the pressure is within 0.6 % (measured: 0.61, 0.44, 0.46 %).
// The ISPH time loop itself is not yet stable beyond about 10 steps here (see
// src/scheme_dispatch.cpp), so this checks three steps.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>

#include "isph.hpp"
#include "ppe_solver.hpp"
#include "pressure_poisson.hpp"
#include "kernel_cubic.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
double hydrostatic_rms(const ParticleStore& ps, double H, double dr0, std::size_t& count) {
    double sum2 = 0;
    count = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid || ps.z[i] > H - 3.0 * dr0) continue;
        const double err = ps.p[i] - 1000.0 * 9.81 * (H - ps.z[i]);
        sum2 += err * err;
        ++count;
    }
    return std::sqrt(sum2 / count) / (1000.0 * 9.81 * H);
}
}  // namespace

TEST_CASE_TEMPLATE("ISPH projections of still water give the hydrostatic pressure (Jacobi and BoomerAMG)", P, std::integral_constant<int, 0>,
                   std::integral_constant<int, 1>) {
    const bool amg = P::value == 1;
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation",
                                                       "domain.initial_pressure=zero", "viscosity.model=laminar",
                                                       "isph.tol=1e-8", amg ? "isph.preconditioner=boomeramg" : "isph.preconditioner=jacobi"});
    World w(s);
    Isph<CubicSpline, ViscosityModel::laminar> isph(s);
    for (int step = 0; step < 3; ++step) {
        isph.prepare(w);
        CHECK(isph.advance(w, 1.0) > 0.0);
    }
    const SolveReport r = isph.last_solve();
    MESSAGE((amg ? std::string("boomeramg") : std::string("jacobi")) << ": " << r.iterations << " iterations, ||r||/||b|| = " << r.residual);
    CHECK(r.converged);
    CHECK(r.residual <= 1e-8);
    CHECK(r.iterations > 0);
    std::size_t count = 0;
    const double rms = hydrostatic_rms(w.ps, 0.3, s.domain.dr0, count);
    MESSAGE("RMS pressure error / (rho0 g H) = " << rms << " over " << count << " particles");
    CHECK(count > 1000);
    CHECK(rms < 0.01);
    // Surface particles hold P = 0 exactly; dummies hold their wall particle's pressure.
    for (std::size_t i = 0; i < w.ps.size(); ++i) {
        if (w.ps.surface[i] && w.ps.kind[i] != dummy) CHECK(w.ps.p[i] == 0.0);
        if (w.ps.kind[i] == dummy) CHECK(w.ps.p[i] == w.ps.p[w.ps.index_of_id[w.ps.anchor[i]]]);
    }
}

TEST_CASE("a PPE solve that cannot converge within isph.max_iter is reported, and fails the run when asked") {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation",
                                                       "domain.initial_pressure=zero", "viscosity.model=laminar",
                                                       "isph.tol=1e-12", "isph.max_iter=2", "isph.on_no_converge=fail"});
    World w(s);
    Isph<CubicSpline, ViscosityModel::laminar> isph(s);
    isph.prepare(w);
    CHECK_THROWS_AS(isph.advance(w, 1.0), RunFailure);
    CHECK_FALSE(isph.last_solve().converged);
    CHECK(isph.last_solve().iterations == 2);
}

TEST_CASE("hypre and Eigen BiCGSTAB give the same pressure on the same PPE system") {
    const Settings s = test::load("hydrostatic.toml", {"method.scheme=isph", "method.density=summation",
                                                       "domain.initial_pressure=zero", "viscosity.model=laminar"});
    World w(s);
    std::vector<double> pair_F;
    test::perturb_and_prepare(w, pair_F);   // irregular positions: a system with some structure
    const double dt = 1e-3;
    for (std::size_t i = 0; i < w.ps.size(); ++i)
        if (w.ps.kind[i] == fluid) w.ps.uz[i] = -9.81 * dt;   // u* after one prediction from rest
    PressurePoisson ppe;
    LinearSystem a, b;
    ppe.assemble(w, pair_F, s.physics.rho0, 0.01 * s.h() * s.h(), dt, nullptr, a);
    b = a;
    const SolveReport ra = make_ppe_solver(PpeBackendKind::hypre_bicgstab, Preconditioner::jacobi, 1e-10, 5000)->solve(a);
    const SolveReport rb = make_ppe_solver(PpeBackendKind::eigen_bicgstab, Preconditioner::jacobi, 1e-10, 5000)->solve(b);
    MESSAGE("hypre " << ra.iterations << " iterations (" << ra.residual << "), Eigen " << rb.iterations << " ("
                     << rb.residual << ")");
    CHECK(ra.converged);
    CHECK(rb.converged);
    double diff2 = 0, norm2 = 0;
    for (int k = 0; k < a.rows(); ++k) {
        diff2 += (a.solution[k] - b.solution[k]) * (a.solution[k] - b.solution[k]);
        norm2 += a.solution[k] * a.solution[k];
    }
    CHECK(norm2 > 0);
    CHECK(std::sqrt(diff2 / norm2) < 1e-6);
}
