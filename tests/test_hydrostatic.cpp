// Hydrostatic tank with WCSPH after 1 s (METHOD.md "How to know it is right"):
// P(z) = rho0 g (H - z) within 5 % of rho0 g H (RMS) more than 3 dr0 below the
// surface; no particle leaves the tank; the fluid mass stays constant.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <type_traits>

#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
double fluid_mass(const ParticleStore& ps) {
    double m = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) m += ps.mass[i];
    return m;
}
}  // namespace

TEST_CASE_TEMPLATE("hydrostatic tank, WCSPH, 1 s: pressure profile, containment, mass", Corrected,
                   std::false_type, std::true_type) {
    Simulation sim(test::load("hydrostatic.toml", {Corrected::value ? "corrections.kernel_gradient=true"
                                                                   : "corrections.kernel_gradient=false"}));
    const ParticleStore& ps = sim.world().ps;
    const double mass0 = fluid_mass(ps);
    const RunSummary r = sim.run(nullptr, false);
    CHECK(r.t == 1.0);

    const Settings& s = sim.world().settings;
    const double H = 0.3, dr0 = s.domain.dr0, g = 9.81, rho0 = s.physics.rho0;
    double sum2 = 0;
    std::size_t count = 0, outside = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid) continue;
        outside += !(ps.x[i] > 0.0 && ps.x[i] < 0.4 && ps.z[i] > 0.0);
        if (ps.z[i] > H - 3.0 * dr0) continue;
        const double err = ps.p[i] - rho0 * g * (H - ps.z[i]);
        sum2 += err * err;
        ++count;
    }
    const double rms = std::sqrt(sum2 / count) / (rho0 * g * H);
    MESSAGE(std::string(Corrected::value ? "with" : "without") << " kernel correction: RMS pressure error / (rho0 g H) = " << rms << " over " << count << " particles");
    CHECK(count > 1000);
    CHECK(rms < 0.05);
    CHECK(outside == 0);
    CHECK(std::fabs(fluid_mass(ps) - mass0) <= 1e-12 * mass0);
}
