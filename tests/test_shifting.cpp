// ISPH particle shifting (Lind et al. 2012, docs/accuracy.md) on the still tank's
// lattice, through ParticleShifting::apply (what Isph::prepare calls):
// - a perfect lattice moving uniformly does not shift inside (grad C = 0 by symmetry);
// - a jittered lattice becomes more regular: the RMS of grad C inside falls;
// - the top row (free surface) keeps its height: only its tangential shift is kept;
// - the velocity is carried by the first-order Taylor step with the corrected gradient:
//   a linear field u = G r stays G r at the shifted position, to round-off.
// And a run: ISPH with laminar viscosity alone keeps the dry dam break inside the tank
// with shifting (its toe goes through the floor at t = 0.22 s without).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "density_pass.hpp"
#include "kernel_cubic.hpp"
#include "particle_shifting.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {

PairFactors pair_W;   // W per entry of the list, beside the tests' pair_F

// Sort, list, W and F per pair and the density test's surface flags, as Isph::prepare does.
void prepare(World& w, PairFactors& pair_F) {
    ParticleStore& ps = w.ps;
    w.sort();
    w.find_neighbours(0.0);
    const FreeSurfaceTest surface(w.settings);
    summation_density(w, CubicSpline(w.settings.h()), pair_F,
                      [&](std::uint32_t i, double sum) { ps.surface[i] = surface(ps, i, sum); }, &pair_W);
}

// |grad C_i| h without the tensile term: sum_j V_j grad_i W_ij.
double grad_c(const World& w, const PairFactors& pair_F, std::uint32_t i) {
    const ParticleStore& ps = w.ps;
    double cx = 0, cz = 0;
    for (std::uint32_t k = w.neighbours.begin(i); k < w.neighbours.end(i); ++k) {
        const std::uint32_t j = w.neighbours.data()[k];
        const double v = ps.mass[j] / 1000.0 * pair_F[k];
        cx += v * (ps.x[i] - ps.x[j]), cz += v * (ps.z[i] - ps.z[j]);
    }
    return std::hypot(cx, cz) * w.settings.h();
}

// RMS of |grad C| h over the interior (more than 2h from walls and surface).
double interior_grad_c(const World& w, const PairFactors& pair_F) {
    const ParticleStore& ps = w.ps;
    const double h = w.settings.h();
    double sum2 = 0;
    int count = 0;
    for (std::uint32_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid || ps.z[i] > 0.3 - 2 * h || ps.z[i] < 2 * h || ps.x[i] < 2 * h || ps.x[i] > 0.4 - 2 * h) continue;
        sum2 += grad_c(w, pair_F, i) * grad_c(w, pair_F, i);
        ++count;
    }
    return std::sqrt(sum2 / count);
}

const std::vector<std::string> shifting_on = {"method.scheme=isph", "isph.shifting=lind", "domain.dr0=0.01"};

}  // namespace

TEST_CASE("a perfect lattice in uniform flow does not shift inside; the top row keeps its height") {
    World w(test::load("hydrostatic.toml", shifting_on));
    ParticleStore& ps = w.ps;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) ps.ux[i] = 1.0;
    PairFactors pair_F;
    prepare(w, pair_F);
    const std::vector<double> x0 = ps.x, z0 = ps.z;
    ParticleShifting<CubicSpline> shifting(w.settings, CubicSpline(w.settings.h()));
    shifting.apply(w, pair_F, pair_W, 1e-3);
    const double h = w.settings.h();
    double largest = 0, inside = 0, top_dz = 0, top_unprojected = 0;
    for (std::uint32_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid) continue;
        const double d = std::hypot(ps.x[i] - x0[i], ps.z[i] - z0[i]);
        largest = std::max(largest, d);
        if (z0[i] < 0.3 - 2 * h && z0[i] > 2 * h && x0[i] > 2 * h && x0[i] < 0.4 - 2 * h) inside = std::max(inside, d);
        if (z0[i] > 0.29) {   // -D grad C would lift the top row: grad C points down into the fluid
            top_dz = std::max(top_dz, std::fabs(ps.z[i] - z0[i]));
            top_unprojected = std::max(top_unprojected, 2.0 * h * 1.0 * 1e-3 * grad_c(w, pair_F, i) / h);
        }
    }
    MESSAGE("largest shift " << largest << " m; inside " << inside << " m; top row's largest vertical shift " << top_dz
                             << " m, " << top_unprojected << " m without the surface's projection");
    CHECK(inside < 1e-12 * w.settings.domain.dr0);
    CHECK(top_unprojected > 5e-4);   // measured 1.1e-3 m
    CHECK(top_dz < 1e-9 * top_unprojected);
}

TEST_CASE("a jittered lattice becomes more regular; a linear velocity field is carried exactly to first order") {
    World w(test::load("hydrostatic.toml", shifting_on));
    ParticleStore& ps = w.ps;
    const double G[2][2] = {{0.5, -0.3}, {0.2, -0.5}};   // 1/s
    PairFactors pair_F;
    test::perturb_and_prepare(w, pair_F);
    prepare(w, pair_F);
    const double before = interior_grad_c(w, pair_F);
    ParticleShifting<CubicSpline> shifting(w.settings, CubicSpline(w.settings.h()));
    double worst_velocity = 0;
    for (int pass = 0; pass < 20; ++pass) {
        for (std::size_t i = 0; i < ps.size(); ++i)
            if (ps.kind[i] == fluid) ps.ux[i] = 0.3 + G[0][0] * ps.x[i] + G[0][1] * ps.z[i], ps.uz[i] = G[1][0] * ps.x[i] + G[1][1] * ps.z[i];
        const std::vector<double> x0 = ps.x, z0 = ps.z;
        shifting.apply(w, pair_F, pair_W, 5e-3);   // |u| dt ~ 0.2 h, as at Courant 0.2
        const double h = w.settings.h();
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid || ps.z[i] > 0.3 - 2 * h || ps.z[i] < 2 * h || ps.x[i] < 2 * h || ps.x[i] > 0.4 - 2 * h) continue;
            const double sx = ps.x[i] - x0[i], sz = ps.z[i] - z0[i];
            const double change = std::hypot(G[0][0] * sx + G[0][1] * sz, G[1][0] * sx + G[1][1] * sz);   // |G dr|
            const double ex = 0.3 + G[0][0] * ps.x[i] + G[0][1] * ps.z[i], ez = G[1][0] * ps.x[i] + G[1][1] * ps.z[i];
            if (change > 0) worst_velocity = std::max(worst_velocity, std::hypot(ps.ux[i] - ex, ps.uz[i] - ez) / change);
        }
        prepare(w, pair_F);
    }
    const double after = interior_grad_c(w, pair_F);
    MESSAGE("RMS |grad C| h inside: " << before << " jittered, " << after << " after 20 shifts; Taylor step's velocity error "
            << worst_velocity << " of |G dr|");
    CHECK(after < 0.75 * before);
    CHECK(worst_velocity < 5e-10);   // the corrected gradient is exact for a linear field: measured 2.2e-10
}

TEST_CASE("ISPH with laminar viscosity alone: shifting keeps the dry dam break inside the tank") {
    Simulation sim(test::load("dambreak_dry.toml", {"method.scheme=isph", "viscosity.model=laminar", "isph.shifting=lind",
                                                    "domain.dr0=0.00608", "time.t_end=0.3"}));
    const RunSummary r = sim.run(nullptr, false);
    CHECK(r.status == "completed");
    CHECK(r.fluid_outside == 0);
        CHECK(r.fluid_in_walls == 0);
}
