// Sloshing's first mode (cases/sloshing.toml; perf/sloshing.py runs three resolutions): water
// 0.2 m deep in a 0.4 m tank released from a free surface tilted by +-0.01 m. The fluid's
// centre of mass x_c weighs the odd modes n as 1 / n^2 of their amplitude, so it oscillates
// at the first mode's period; the period is twice the mean time between its crossings of
// L / 2, by linear interpolation between samples 0.01 s apart, against linear theory's
// 2 pi / sqrt(g k tanh(k H)), k = pi / L (0.7474 s). Both schemes at dr0 = L / 80, to 1.5 s
// (two periods), by the defaults, whose symmetric pressure gradient (Eq. 15) at h = 1.2 dr0
// makes the lattice stiff against shear and the period short (docs/accuracy.md, "Sloshing's
// first mode"), and ISPH with the difference gradient. Figures and bounds: docs/tests.md.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "documented_figures.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {

double fluid_centre_x(const ParticleStore& ps) {
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) sum += ps.x[i], ++count;
    return sum / count;
}

}  // namespace

TEST_CASE("sloshing from a tilted free surface: the first mode's period against linear theory") {
    const double L = 0.4, H = 0.2, g = 9.81, k = M_PI / L;
    const double theory = 2 * M_PI / std::sqrt(g * k * std::tanh(k * H));
    struct Variant {
        std::string figure;
        std::vector<std::string> set;
    };
    for (const Variant& v : {Variant{"sloshing.wcsph_period", {"method.scheme=wcsph"}}, Variant{"sloshing.isph_period", {"method.scheme=isph"}},
                             Variant{"sloshing.isph_difference_period", {"method.scheme=isph", "isph.pressure_gradient=difference"}}}) {
        CAPTURE(v.figure);
        Simulation sim(test::load("sloshing.toml", v.set));
        std::vector<double> t, d;
        for (int n = 0; n <= 150; ++n) {
            if (n > 0) {
                sim.world().settings.time.t_end = 0.01 * n;
                REQUIRE(sim.run(nullptr, false).status == "completed");
            }
            t.push_back(sim.world().t), d.push_back(fluid_centre_x(sim.world().ps) - L / 2);
        }
        std::vector<double> crossings;
        for (std::size_t n = 0; n + 1 < d.size(); ++n)
            if (d[n] * d[n + 1] < 0) crossings.push_back(t[n] - d[n] * (t[n + 1] - t[n]) / (d[n + 1] - d[n]));
        REQUIRE(crossings.size() >= 3);
        const double period = 2 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
        const double error = 100 * (period - theory) / theory;
        MESSAGE(v.figure << ": period " << period << " s against " << theory << " s, " << error << " %, from " << crossings.size()
                         << " crossings");
        test::figure(v.figure, error);
    }
}
