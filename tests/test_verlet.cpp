// WCSPH's position Verlet step (time.integrator = "verlet", src/schemes/wcsph_integrator.hpp)
// on the elliptical drop (cases/elliptical_drop.toml: no walls, no gravity, the continuity
// density), beside the predictor-corrector:
//  - second order in time: at a fixed dr0, runs at dt, dt/2, dt/4 and dt/8 (time.dt_max
//    below every bound of Eq. 23) end with positions whose differences between successive
//    halvings fall by the observed orders docs/tests.md gives (2 for a second-order step),
//    with the case's laminar viscosity and density diffusion and with artificial viscosity;
//  - momentum conserved to round-off: from a velocity field given a net drift, sum m u
//    keeps its value (the pressure and viscous terms are antisymmetric pair by pair).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "documented_figures.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {

// Every particle's position at the end, by id.
struct Positions {
    std::vector<double> x, z;
};

Positions run_at(const std::string& integrator, double dt, const std::vector<std::string>& more) {
    std::ostringstream dt_max;
    dt_max << "time.dt_max=" << std::setprecision(17) << dt;
    // The standard formulation, one list a step (the defaults' Riemann terms and dual stepping
    // each have rows of their own), unless `more` says otherwise.
    std::vector<std::string> overrides = {"domain.dr0=0.1", "time.integrator=" + integrator, dt_max.str(), "output.every=0",
                                          "wcsph.formulation=standard"};
    if (std::none_of(more.begin(), more.end(), [](const std::string& m) { return m.rfind("time.stepping=", 0) == 0; }))
        overrides.push_back("time.stepping=single");
    overrides.insert(overrides.end(), more.begin(), more.end());
    Simulation sim(test::load("elliptical_drop.toml", overrides));
    const RunSummary r = sim.run(nullptr, false);
    REQUIRE(r.status == "completed");
    CHECK(std::fabs(r.mean_dt / dt - 1.0) < 0.01);   // dt_max sets the step (the last two share what is left)
    const ParticleStore& ps = sim.world().ps;
    Positions p{std::vector<double>(ps.size()), std::vector<double>(ps.size())};
    for (std::size_t i = 0; i < ps.size(); ++i) p.x[ps.id[i]] = ps.x[i], p.z[ps.id[i]] = ps.z[i];
    return p;
}

double rms_difference(const Positions& a, const Positions& b) {
    double d2 = 0.0;
    for (std::size_t k = 0; k < a.x.size(); ++k) d2 += (a.x[k] - b.x[k]) * (a.x[k] - b.x[k]) + (a.z[k] - b.z[k]) * (a.z[k] - b.z[k]);
    return std::sqrt(d2 / a.x.size());
}

// Observed orders in time between successive halvings of dt from 2e-5 s (the drop's
// velocity bound at dr0 = 0.1 is 4.3e-5 s): log2(d1 / d2), log2(d2 / d3), d_k the RMS
// difference of the runs at dt / 2^(k-1) and dt / 2^k.
std::vector<double> time_orders(const std::string& integrator, const std::vector<std::string>& more = {}) {
    std::vector<Positions> runs;
    for (const double dt : {2e-5, 1e-5, 5e-6, 2.5e-6}) runs.push_back(run_at(integrator, dt, more));
    std::vector<double> d, orders;
    for (std::size_t k = 0; k + 1 < runs.size(); ++k) d.push_back(rms_difference(runs[k], runs[k + 1]));
    for (std::size_t k = 0; k + 1 < d.size(); ++k) orders.push_back(std::log2(d[k] / d[k + 1]));
    MESSAGE(integrator << ": RMS position differences " << d[0] << ", " << d[1] << ", " << d[2] << " m; orders " << orders[0]
                       << ", " << orders[1]);
    return orders;
}

}  // namespace

TEST_CASE("position Verlet is second order in time on the elliptical drop, as the predictor-corrector is") {
    const std::vector<double> verlet = time_orders("verlet"), pc = time_orders("predictor_corrector");
    test::figure("verlet.time_order_1", verlet[0]);
    test::figure("verlet.time_order_2", verlet[1]);
    test::figure("verlet.pc_time_order_2", pc[1]);
    // Artificial viscosity (the dam breaks' default), whose term reads the velocity.
    const std::vector<double> artificial = time_orders("verlet", {"viscosity.model=artificial", "viscosity.alpha=0.1"});
    test::figure("verlet.artificial_time_order_2", artificial[1]);
    // Dual stepping (time.stepping = "dual"): the list kept over several steps changes
    // nothing but round-off; the density re-initialised at each advection step's first,
    // at times that move with dt by up to a step, costs the second order.
    const std::vector<double> dual = time_orders("verlet", {"time.stepping=dual", "time.density_reinit=none"});
    test::figure("verlet.dual_time_order_2", dual[1]);
    const std::vector<double> reinit = time_orders("verlet", {"time.stepping=dual"});
    test::figure("verlet.dual_reinit_time_order_2", reinit[1]);
}

TEST_CASE("position Verlet conserves momentum to round-off without walls") {
    Simulation sim(test::load("elliptical_drop.toml", {"domain.dr0=0.1", "time.integrator=verlet", "time.t_end=0.002"}));
    ParticleStore& ps = sim.world().ps;
    // A net drift and a shear on top of the drop's field, so that sum m u is not 0 by symmetry.
    for (std::size_t i = 0; i < ps.size(); ++i) ps.ux[i] += 3.0 + 20.0 * ps.z[i], ps.uz[i] += -1.0;
    const auto momentum = [&](double& px, double& pz, double& scale) {
        px = pz = scale = 0.0;
        for (std::size_t i = 0; i < ps.size(); ++i)
            px += ps.mass[i] * ps.ux[i], pz += ps.mass[i] * ps.uz[i], scale += ps.mass[i] * std::hypot(ps.ux[i], ps.uz[i]);
    };
    double px0, pz0, scale0;
    momentum(px0, pz0, scale0);
    const RunSummary r = sim.run(nullptr, false);
    REQUIRE(r.status == "completed");
    double px, pz, scale;
    momentum(px, pz, scale);
    const double drift = std::hypot(px - px0, pz - pz0) / scale0;
    MESSAGE(r.steps << " steps: sum m u moved by " << drift << " of sum m |u| (" << px0 << ", " << pz0 << ") -> (" << px << ", "
                    << pz << ")");
    test::figure("verlet.momentum", drift);
}
