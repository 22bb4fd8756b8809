// Obstacles, slopes and plates ([[walls]], src/walls/solid_walls.hpp; docs/guide.md,
// "Obstacles, slopes and plates"):
//  - the solids' geometry: inside, depth, a plate's wedge at a bend;
//  - the scene: every lattice point one particle or none, so beside every face and every
//    kind of corner (the block's convex ones, the slope's toe and top, a plate's bends both
//    ways) a fluid particle's number density sum W dr0^2 is the full lattice's, exactly, and
//    no two particles are closer than dr0; no fluid inside a solid; a tank without [[walls]]
//    unchanged;
//  - still water over a slope and around a submerged block (cases/still_water_obstacles.toml)
//    after 1 s from the hydrostatic start: the pressure error in the fluid and on the
//    obstacles' wall particles, both schemes (figures and bounds: docs/tests.md), and the
//    probes on the block's and the slope's faces;
//  - a dam break against a block (cases/dambreak_obstacle.toml) by both schemes to 1 s.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "documented_figures.hpp"
#include "probes.hpp"
#include "errors.hpp"
#include "kernel_cubic.hpp"
#include "simulation.hpp"
#include "solid_walls.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {

WallShape shape(std::vector<double> x, std::vector<double> z, bool closed) {
    WallShape w;
    w.x = std::move(x), w.z = std::move(z), w.closed = closed;
    return w;
}

// sum_j W(r_ij) dr0^2 over every particle but i, by brute force.
double number_density(const ParticleStore& ps, std::size_t i, const CubicSpline& kernel, double dr0) {
    double sum = kernel.W(0.0);
    for (std::size_t j = 0; j < ps.size(); ++j)
        if (j != i && ps.kind[j] != spilled) sum += kernel.W(std::hypot(ps.x[i] - ps.x[j], ps.z[i] - ps.z[j]));
    return sum * dr0 * dr0;
}

// The full lattice's sum W dr0^2 (the lattice sum of docs/method.md, 0.99976 for the cubic at 1.2 dr0).
double lattice_density(const CubicSpline& kernel, double dr0) {
    double sum = 0;
    for (int i = -4; i <= 4; ++i)
        for (int k = -4; k <= 4; ++k) sum += kernel.W(dr0 * std::hypot(i, k));
    return sum * dr0 * dr0;
}

struct SceneCheck {
    std::size_t beside_walls = 0;   // fluid particles within 2h of a [[walls]] particle and 2h below the surface
    double worst_density = 0;       // the largest |number density - the lattice's| among them
    double closest_pair = 1e300;    // in dr0
};

SceneCheck check_scene(const World& w, double surface_z) {
    const ParticleStore& ps = w.ps;
    const double dr0 = w.settings.domain.dr0, h = w.settings.h();
    const CubicSpline kernel(h);
    const double full = lattice_density(kernel, dr0);
    SceneCheck c;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        for (std::size_t j = i + 1; j < ps.size(); ++j)
            c.closest_pair = std::min(c.closest_pair, std::hypot(ps.x[i] - ps.x[j], ps.z[i] - ps.z[j]) / dr0);
        if (ps.kind[i] != fluid || ps.z[i] > surface_z - 2 * h) continue;
        bool beside = false;
        for (std::size_t j = 0; j < ps.size() && !beside; ++j)
            beside = ps.kind[j] != fluid && std::hypot(ps.x[i] - ps.x[j], ps.z[i] - ps.z[j]) < 2 * h &&
                     ps.x[j] > 0 && ps.x[j] < w.extent.tank_length && ps.z[j] > 0;   // a [[walls]] particle
        if (!beside) continue;
        ++c.beside_walls;
        c.worst_density = std::max(c.worst_density, std::fabs(number_density(ps, i, kernel, dr0) - full));
    }
    return c;
}

// The RMS of P - rho0 g (H - z) over rho0 g H: the fluid more than 3 dr0 below the surface,
// and the wall line of the [[walls]] (inside the tank).
struct StillWater {
    double fluid_rms = 0, walls_rms = 0;
    std::size_t fluid_count = 0, wall_count = 0, fluid_in_solids = 0;
};

StillWater still_water(const World& w) {
    const ParticleStore& ps = w.ps;
    const double H = 0.3, g = 9.81, rho0 = w.settings.physics.rho0, dr0 = w.settings.domain.dr0, scale = rho0 * g * H;
    StillWater r;
    double fluid_sq = 0, wall_sq = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const double err = (ps.p[i] - rho0 * g * (H - ps.z[i])) / scale;
        if (ps.kind[i] == fluid) {
            r.fluid_in_solids += w.solids.contains(ps.x[i], ps.z[i]);
            if (ps.z[i] > H - 3 * dr0) continue;
            fluid_sq += err * err, ++r.fluid_count;
        } else if (ps.kind[i] == wall && ps.x[i] > 0 && ps.x[i] < w.extent.tank_length && ps.z[i] > 0) {
            wall_sq += err * err, ++r.wall_count;
        }
    }
    r.fluid_rms = 100 * std::sqrt(fluid_sq / r.fluid_count), r.walls_rms = 100 * std::sqrt(wall_sq / r.wall_count);
    return r;
}

}  // namespace

TEST_CASE("solid walls: a polygon's inside and depth, a plate on a polyline's right with its wedge at a bend") {
    const SolidWalls solids({shape({0.0, 1.0, 1.0, 0.0}, {0.0, 0.0, 1.0, 1.0}, true),          // a unit square
                             shape({2.0, 3.0, 4.0}, {0.0, 0.0, 1.0}, false)},                    // a bend up to the left
                            0.1);
    CHECK(solids.contains(0.5, 0.5));
    CHECK(!solids.contains(1.01, 0.5));
    CHECK(solids.depth(0.5, 0.5) == doctest::Approx(0.5));
    CHECK(solids.depth(0.9, 0.2) == doctest::Approx(0.1));
    CHECK(solids.depth(1.5, 0.5) == 0.0);
    // The plate: 0.2 thick below the polyline, both faces walls.
    CHECK(solids.contains(2.5, -0.05));
    CHECK(solids.depth(2.5, -0.05) == doctest::Approx(0.05));
    CHECK(solids.depth(2.5, -0.15) == doctest::Approx(0.05));   // nearer the far face
    CHECK(!solids.contains(2.5, 0.05));                           // left of the line
    CHECK(!solids.contains(2.5, -0.25));                          // beyond the plate
    // At the bend (3, 0) the strips leave a wedge below the vertex: it is solid.
    CHECK(solids.contains(3.05, -0.15));
    CHECK(!solids.contains(3.0, -0.25));
    CHECK(shape_problem(shape({0.0, 1.0, 0.0, 1.0}, {0.0, 1.0, 1.0, 0.0}, true)).find("cross") != std::string::npos);
    CHECK(shape_problem(shape({0.0, 1.0, 2.0}, {0.0, 0.0, 0.0}, true)) == "the polygon has no area");
    CHECK(shape_problem(shape({0.0, 0.0}, {0.0, 0.0}, false)).find("coincide") != std::string::npos);
    CHECK(shape_problem(shape({0.0, 1.0, 2.0}, {0.0, 0.5, 0.0}, false)).empty());
}

TEST_CASE("the scene beside every kind of corner: the full lattice's number density, no gap, no doubled particle") {
    // The case file's block (four convex corners) and slope (its toe on the floor, its top at
    // the right-hand wall), and a plate bent both ways (a polyline: its wedge on the right at
    // one bend, its strips overlapping at the other), at dr0 = 0.01.
    for (const bool plate : {false, true}) {
        CAPTURE(plate);
        std::vector<std::string> set = {"domain.dr0=0.01"};
        if (plate) set.push_back("walls=[{polyline = [[0.1, 0.2], [0.25, 0.2], [0.35, 0.27], [0.45, 0.2]]}]");
        const World w(test::load("still_water_obstacles.toml", set));
        const SceneCheck c = check_scene(w, 0.3);
        MESSAGE(c.beside_walls << " fluid particles beside the [[walls]]: number density off the lattice's by at most "
                               << c.worst_density << "; closest pair " << c.closest_pair << " dr0");
        CHECK(c.beside_walls > (plate ? 40u : 100u));
        CHECK(c.worst_density < 1e-14);   // measured 2.4e-15 and 4.7e-15: the same terms summed in another order
        CHECK(c.closest_pair > 1 - 1e-12);
        std::size_t fluid_in_solids = 0;
        for (std::size_t i = 0; i < w.ps.size(); ++i) fluid_in_solids += w.ps.kind[i] == fluid && w.solids.contains(w.ps.x[i], w.ps.z[i]);
        CHECK(fluid_in_solids == 0);
    }
}

TEST_CASE("a tank without [[walls]] is laid as before: its walls by their level, its corners filled") {
    const World w(test::load("hydrostatic.toml"));
    const ParticleStore& ps = w.ps;
    const double dr0 = 0.01;
    const long layers = w.settings.dummy_layers, nx = 40;
    std::size_t walls = 0, dummies = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) walls += ps.kind[i] == wall, dummies += ps.kind[i] == dummy;
    // The wall line: the floor's nx + 2 and each side's 40 above it; the dummies: layers lines around that.
    CHECK(walls == static_cast<std::size_t>(nx + 2 + 2 * 40));
    std::size_t expected_dummies = 0;
    for (long l = 1; l <= layers; ++l) expected_dummies += (nx + 2 + 2 * l) + 2 * (40 + l);
    CHECK(dummies == expected_dummies);
    CHECK(std::all_of(ps.x.begin(), ps.x.end(), [&](double x) { return x > -(layers + 1) * dr0 && x < 0.4 + (layers + 1) * dr0; }));
}

TEST_CASE("a fluid shape inside the [[walls]] is refused, naming it") {
    const std::vector<std::string> set = {"domain.fluid=[[0.0, 0.0, 0.6, 0.3], [0.12, 0.1, 0.05, 0.03]]"};
    CHECK_THROWS_WITH_AS(World(test::load("still_water_obstacles.toml", set)),
                         doctest::Contains("key 'domain.fluid[1]': every particle of it lies inside [[walls]]"), InputError);
}

TEST_CASE("still water over a slope and around a submerged block, 1 s from the hydrostatic start") {
    for (const bool isph : {false, true}) {
        CAPTURE(isph);
        Simulation sim(test::load("still_water_obstacles.toml", {isph ? "method.scheme=isph" : "method.scheme=wcsph"}));
        // WCSPH at 1 s; ISPH the median over 0.75-1 s, as its still tank's (test_hydrostatic).
        std::vector<double> fluid_rms, walls_rms;
        const auto measure = [&] {
            const StillWater s = still_water(sim.world());
            CHECK(s.fluid_count > 5000);
            CHECK(s.wall_count > 100);
            CHECK(s.fluid_in_solids == 0);
            fluid_rms.push_back(s.fluid_rms), walls_rms.push_back(s.walls_rms);
        };
        const RunSummary r = isph ? test::run_to_settled_instants(sim, measure) : sim.run(nullptr, false);
        if (!isph) measure();
        CHECK(r.status == "completed");
        CHECK(r.t == 1.0);
        const double fluid = test::median(fluid_rms), walls = test::median(walls_rms);
        MESSAGE(std::string(isph ? "ISPH" : "WCSPH") << ": pressure error " << fluid << " % in the fluid, " << walls
                                                      << " % on the obstacles' wall particles, " << r.steps << " steps");
        test::figure(isph ? "obstacles.isph" : "obstacles.wcsph", fluid);
        test::figure(isph ? "obstacles.isph_walls" : "obstacles.wcsph_walls", walls);
        CHECK(r.fluid_outside == 0);
        CHECK(r.fluid_in_walls == 0);
        // The case's pressure probes sit on the block's top face and the slope's face, where
        // their kernel reaches fluid on one side only: they read the hydrostatic pressure there
        // within 3 % (measured: WCSPH -0.09 and +0.33 %, ISPH -2.37 and -0.09 %, at 1 s).
        std::vector<double> probes;
        evaluate_probes(sim.world(), probes);
        const World& w = sim.world();
        for (std::size_t k = 0; k < w.settings.probes.size(); ++k) {
            const ProbeSpec& p = w.settings.probes[k];
            const double exact = w.settings.physics.rho0 * 9.81 * (0.3 - p.z);
            MESSAGE(p.name << ": " << probes[k] << " Pa against " << exact << " Pa, " << 100 * (probes[k] - exact) / exact << " %");
            CHECK(std::fabs(probes[k] - exact) < 0.03 * exact);
        }
    }
}

// cases/dambreak_obstacle.toml (Koshizuka, Tamako & Oka 1995): the surge strikes the block at
// about 0.13 s and is thrown over it. At a / 20 to 1 s by both schemes, no particle goes
// through a wall or stays in one (deeper than dr0 / 2), and water lands beyond the block (perf: docs/guide.md,
// "Obstacles, slopes and plates", has the three resolutions).
TEST_CASE("a dam break against a block, both schemes to 1 s: nothing through a wall, water beyond the block") {
    for (const bool isph : {false, true}) {
        CAPTURE(isph);
        Simulation sim(test::load("dambreak_obstacle.toml", {isph ? "method.scheme=isph" : "method.scheme=wcsph",
                                                             "domain.dr0=0.0073", "output.every=0"}));
        const RunSummary r = sim.run(nullptr, false);
        CHECK(r.status == "completed");
        CHECK(r.t == 1.0);
        CHECK(r.fluid_outside == 0);
        CHECK(r.fluid_in_walls == 0);
        const ParticleStore& ps = sim.world().ps;
        std::size_t beyond = 0, inside = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid) continue;
            beyond += ps.x[i] > 0.316;
            inside += sim.world().solids.contains(ps.x[i], ps.z[i]);
        }
        MESSAGE(std::string(isph ? "ISPH" : "WCSPH") << ": " << beyond << " fluid particles beyond the block at 1 s, " << inside
                                                      << " inside it, " << r.spilled << " spilled, " << r.steps << " steps");
        CHECK(beyond > 100);
        CHECK(inside <= 2);   // within dr0 / 2 of a face, where the wall pushes it back (measured 0 and 1)
    }
}
