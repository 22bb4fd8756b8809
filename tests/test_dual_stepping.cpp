// WCSPH's dual criteria (time.stepping = "dual", Zhang, Rezavand & Hu 2020; src/schemes/wcsph.hpp):
//  - the neighbour list of an advection step holds, at every acoustic step inside it, every
//    pair within 2h (counted against all pairs), on case A through the bore's impact at
//    Courant 0.6, while each list serves several steps;
//  - with a list every step and no re-initialisation, plain Verlet bit for bit;
//  - the density's re-initialisation: the sum normalised to rho0 at rest spacing, the sum where
//    the continuity density is below it, rho* + (rho - rho*) rho0 / rho above it;
//  - the still tank from the hydrostatic start keeps its pressure, as with one list a step.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "documented_figures.hpp"
#include "kernel_cubic.hpp"
#include "scheme.hpp"
#include "simulation.hpp"
#include "test_support.hpp"
#include "wcsph_fields.hpp"

using namespace wisp;

namespace {
// Fluid targets whose list lacks a particle within 2h, counted against all pairs.
std::size_t incomplete_lists(const World& w) {
    const ParticleStore& ps = w.ps;
    const double support2 = 4.0 * w.settings.h() * w.settings.h();
    std::size_t incomplete = 0;
    for (std::uint32_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid) continue;
        std::size_t near = 0, listed = 0;
        for (std::uint32_t j = 0; j < ps.size(); ++j)
            if (j != i && std::pow(ps.x[i] - ps.x[j], 2) + std::pow(ps.z[i] - ps.z[j], 2) < support2) ++near;
        for (std::uint32_t k = w.neighbours.begin(i); k < w.neighbours.end(i); ++k) {
            const std::uint32_t j = w.neighbours.data()[k];
            if (std::pow(ps.x[i] - ps.x[j], 2) + std::pow(ps.z[i] - ps.z[j], 2) < support2) ++listed;
        }
        incomplete += listed != near;
    }
    return incomplete;
}

// Every particle's state at the end, in id order, to the last bit.
std::vector<double> end_state(const std::vector<std::string>& overrides) {
    Simulation sim(test::load("dambreak.toml", overrides));
    REQUIRE(sim.run(nullptr, false).status.rfind("stopped", 0) == 0);
    const ParticleStore& ps = sim.world().ps;
    std::vector<double> state(5 * ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        double* at = &state[5 * ps.id[i]];
        at[0] = ps.x[i], at[1] = ps.z[i], at[2] = ps.ux[i], at[3] = ps.uz[i], at[4] = ps.rho[i];
    }
    return state;
}
}  // namespace

TEST_CASE("an advection step's list holds every pair within 2h at each of its acoustic steps") {
    const Settings s = test::load("dambreak.toml", {"domain.dr0=0.01", "time.integrator=verlet", "time.stepping=dual",
                                                    "time.courant=0.6"});
    World w(s);
    const std::unique_ptr<Scheme> scheme = make_scheme(s);
    scheme->prepare(w);
    std::size_t checked = 0, incomplete = 0;
    while (w.t < 0.6) {   // the bore meets the right wall at about 0.5 s
        scheme->advance(w, 1.0);
        scheme->prepare(w);
        if (w.step % 3 == 0) incomplete += incomplete_lists(w), ++checked;
    }
    const double per_list = double(w.step) / w.advection_steps;
    MESSAGE(w.step << " acoustic steps on " << w.advection_steps << " lists (" << per_list << " a list), " << checked
                   << " of them checked against all pairs: " << incomplete << " fluid particles' lists incomplete");
    CHECK(checked > 100);
    CHECK(incomplete == 0);
    test::figure("dual.steps_per_list", per_list);
}

TEST_CASE("dual stepping with a list every step and no re-initialisation is plain Verlet, bit for bit") {
    // The same cells (2.05 h) and a list every step (an advection step far shorter than a
    // step): the dual list's pairs beyond the single one's radius have W = F = 0 and add
    // exact zeros.
    const std::vector<std::string> base = {"domain.dr0=0.01", "time.integrator=verlet", "time.stepping=single", "time.courant=0.3",
                                           "time.max_steps=150"};
    std::vector<std::string> dual = base;
    dual.insert(dual.end(), {"time.stepping=dual", "time.skin=0.05", "time.courant_advection=1e-6", "time.density_reinit=none"});
    const std::vector<double> plain = end_state(base), by_dual = end_state(dual);
    CHECK(plain == by_dual);
}

TEST_CASE("the re-initialised density: the normalised sum below it, nearly the continuity density above it") {
    const Settings s = test::load("dambreak.toml", {"domain.dr0=0.01"});
    const WcsphFields<CubicSpline> f(s);
    CHECK(f.reinitialised_density(990.0, 1000.0) == 1000.0);
    CHECK(f.reinitialised_density(1000.0, 1000.0) == 1000.0);
    CHECK(f.reinitialised_density(1010.0, 1000.0) == doctest::Approx(1000.0 + 10.0 * 1000.0 / 1010.0).epsilon(1e-15));
    // At rest spacing, inside the fluid, the sum normalised is rho0.
    World w(s);
    w.sort();
    w.find_neighbours(0.0);
    WcsphFields<CubicSpline> fields(s);
    w.ps.use(w.ps.rho_sum);
    fields.update(w);
    double worst = 0.0;
    for (std::uint32_t i = 0; i < w.ps.size(); ++i)
        if (w.ps.kind[i] == fluid && w.ps.x[i] > 0.05 && w.ps.x[i] < 0.2 && w.ps.z[i] > 0.05 && w.ps.z[i] < 0.2)
            worst = std::max(worst, std::fabs(w.ps.rho_sum[i] * fields.inv_lattice_ratio / 1000.0 - 1.0));
    MESSAGE("inside the column at rest spacing: |rho_sum / lattice ratio / rho0 - 1| <= " << worst);
    CHECK(worst < 1e-6);   // the density pass's W is float
}

TEST_CASE("the still tank by dual stepping, 1 s: the hydrostatic pressure kept") {
    // The standard formulation (the defaults, with the Riemann one: test_hydrostatic's row).
    Simulation sim(test::load("hydrostatic.toml", {"time.integrator=verlet", "time.stepping=dual", "wcsph.formulation=standard"}));
    const RunSummary r = sim.run(nullptr, false);
    REQUIRE(r.status == "completed");
    const test::Profile p = test::hydrostatic_profile(sim.world().ps, sim.world().settings);
    MESSAGE("RMS pressure error / (rho0 g H) = " << p.rms << " over " << p.count << " particles; " << r.steps
                                                 << " steps on " << r.advection_steps << " lists");
    CHECK(p.outside == 0);
    test::figure("still_tank.wcsph_dual", 100 * p.rms);
}
