// Dry-bed dam break with WCSPH and with ISPH against Martin & Moyce (1952) Table 2: the
// surge front Z = x_front / a within 15 % for 0.8 <= T <= 2.5, T = t sqrt(2 g / a), in the
// Koshizuka & Oka geometry (a = 0.146 m, n^2 = 2) at a / 24 resolution.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "probes.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
struct Curve {
    std::vector<double> T, Z;
};

Curve martin_moyce_table2() {
    std::ifstream in(std::string(WISP_SOURCE_DIR) + "/cases/reference/martin_moyce_1952_n2_2_a2.25in_table2_front.csv");
    REQUIRE(in);
    Curve c;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line[0] == 'T') continue;
        std::istringstream row(line);
        double T, Z;
        char comma;
        row >> T >> comma >> Z;
        c.T.push_back(T), c.Z.push_back(Z);
    }
    return c;
}

double interpolate(const Curve& c, double T) {
    for (std::size_t k = 1; k < c.T.size(); ++k)
        if (c.T[k] >= T) return c.Z[k - 1] + (c.Z[k] - c.Z[k - 1]) * (T - c.T[k - 1]) / (c.T[k] - c.T[k - 1]);
    return c.Z.back();
}


// Runs the case at a / 24 and compares the front with Table 2 at its 8 times in [0.8, 2.5].
// With the walls' artificial viscosity (alpha_wall = alpha = 0.1): the experiment's front
// is slowed by its gate and the floor's friction, which that viscosity stands in for. The
// engine's default (alpha_wall = 0, which converges sooner with resolution: README) runs
// ahead of the experiment by up to 16 % at T = 1.2 with ISPH, 12 % with WCSPH.
void check_front(const std::vector<std::string>& overrides) {
    const double a = 0.146, g = 9.81;
    const double T_scale = std::sqrt(2.0 * g / a);
    std::vector<std::string> all = {"domain.dr0=0.0060833333", "time.t_end=0.22", "viscosity.alpha_wall=0.1"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    Simulation sim(test::load("dambreak_dry.toml", all));
    World& w = sim.world();
    Curve run;
    sim.scheme().prepare(w);
    while (w.t < 2.55 / T_scale) {
        run.T.push_back(w.t * T_scale);
        run.Z.push_back(probe_front(w) / a);
        sim.scheme().advance(w, 1.0);
        sim.scheme().prepare(w);
    }
    const Curve mm = martin_moyce_table2();
    int compared = 0;
    for (std::size_t k = 0; k < mm.T.size(); ++k) {
        if (mm.T[k] < 0.8 || mm.T[k] > 2.5) continue;
        const double Z = interpolate(run, mm.T[k]);
        const double rel = (Z - mm.Z[k]) / mm.Z[k];
        MESSAGE("T = " << mm.T[k] << ": Z = " << Z << ", Martin & Moyce " << mm.Z[k] << ", " << 100 * rel << " %");
        CHECK(std::fabs(rel) <= 0.15);
        ++compared;
    }
    CHECK(compared == 8);
}
}  // namespace

TEST_CASE("dry dam break, WCSPH: surge front within 15 % of Martin & Moyce Table 2 for 0.8 <= T <= 2.5") {
    check_front({});
}

TEST_CASE("dry dam break, ISPH (DV and DI): surge front within 15 % of Martin & Moyce Table 2 for 0.8 <= T <= 2.5") {
    for (const char* variant : {"isph.variant=dv", "isph.variant=di"}) {
        CAPTURE(variant);
        check_front({"method.scheme=isph", variant});
    }
}
