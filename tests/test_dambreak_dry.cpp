// Dry-bed dam break with WCSPH and with ISPH against Martin & Moyce (1952) Table 2: the
// surge front Z = x_front / a for 0.8 <= T <= 2.5, T = t sqrt(2 g / a), in the Koshizuka &
// Oka geometry (a = 0.146 m, n^2 = 2) at a / 24 resolution. The figure is the largest
// relative difference at Table 2's 8 times, and it and its bound are docs/tests.md's ("What the
// tests guarantee"): with the defaults, and with the walls' artificial viscosity.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "probes.hpp"
#include "simulation.hpp"
#include "documented_figures.hpp"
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
// The engine's default (alpha_wall = 0, which converges sooner with resolution: docs/evidence.md)
// runs ahead of the experiment, most at T = 1.2; with the walls' artificial viscosity
// (alpha_wall = alpha = 0.1) the front is slowed as the experiment's is by its gate and the
// floor's friction, which that viscosity stands in for.
void check_front(const std::string& id, const std::vector<std::string>& overrides) {
    const double a = 0.146, g = 9.81;
    const double T_scale = std::sqrt(2.0 * g / a);
    std::vector<std::string> all = {"domain.dr0=0.0060833333", "time.t_end=0.22"};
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
    double largest = 0;
    for (std::size_t k = 0; k < mm.T.size(); ++k) {
        if (mm.T[k] < 0.8 || mm.T[k] > 2.5) continue;
        const double Z = interpolate(run, mm.T[k]);
        const double rel = (Z - mm.Z[k]) / mm.Z[k];
        MESSAGE("T = " << mm.T[k] << ": Z = " << Z << ", Martin & Moyce " << mm.Z[k] << ", " << 100 * rel << " %");
        largest = std::max(largest, std::fabs(rel));
        ++compared;
    }
    CHECK(compared == 8);
    test::figure(id, 100 * largest);
}
}  // namespace

TEST_CASE("dry dam break, WCSPH: surge front against Martin & Moyce Table 2 for 0.8 <= T <= 2.5") {
    check_front("dry_front.wcsph", {});
    check_front("dry_front.wcsph_alpha_wall", {"viscosity.alpha_wall=0.1"});
}

TEST_CASE("dry dam break, ISPH (DI and DV): surge front against Martin & Moyce Table 2 for 0.8 <= T <= 2.5") {
    check_front("dry_front.isph", {"method.scheme=isph"});
    check_front("dry_front.isph_alpha_wall", {"method.scheme=isph", "viscosity.alpha_wall=0.1"});
    check_front("dry_front.isph_dv_alpha_wall", {"method.scheme=isph", "isph.variant=dv", "viscosity.alpha_wall=0.1"});
}
