// Repulsive walls (Eq. 25, Monaghan 1994) on the paper's case B (0.3 m box, dry dam
// break to t = 0.3 s): with r_b = 1.2 dr0 and D = 4e-4 the walls hold; with r_b =
// 0.001 m or D = 4e-6 particles go through (the paper's Fig. 10), counted as particles
// beyond the wall particles' line.
//
// Measured here, with Eq. 25 as an acceleration (force per unit mass, Monaghan 1994):
// 0 or 1 of 800 particles goes through at r_b = 1.2 dr0, D = 4e-4 (where the surge hits the
// right wall at about 2.5 m/s), 378-800 at r_b = 0.001 m (a chaotic run: 640 today, when it
// stops at step 2262; 798-800 when it runs to 0.3 s, 378 when it stops at step 1632, as the
// build and tiny changes of the input vary), 584-648 at D = 4e-6 (643 today). The
// paper reports none for the first; if its D was a force on particles of mass rho0 dr0^2
// the acceleration would be 40 times larger. The counts and their bounds are docs/tests.md's
// ("What the tests guarantee"; a weak-wall run that stops early counts what had gone
// through by then).
#include <doctest/doctest.h>

#include <string>

#include "errors.hpp"
#include "simulation.hpp"
#include "documented_figures.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
// Particles beyond the wall particles' line at t = 0.3 s. A run with walls too weak to hold
// may stop early: a particle that gets very close to a wall particle meets Eq. 25's
// repulsion at its steepest, and the run is then chaotic (with r_b = 0.001 m the double-
// precision build also stops, at step 2010, once rho0 is changed by 1e-9). Such a run
// counts what had gone through when it stopped; `weak_walls` says a stop is allowed.
std::size_t through_walls(const std::vector<std::string>& extra, bool weak_walls) {
    Simulation sim(test::load("fig10_repulsive_walls.toml", extra));
    try {
        const RunSummary r = sim.run(nullptr, false);
        REQUIRE(r.t == doctest::Approx(0.3));
        return r.fluid_outside;
    } catch (const RunFailure& stop) {
        if (!weak_walls) throw;
        MESSAGE("a weak-wall run stopped: " << std::string(stop.what()));
        return sim.world().fluid_outside();
    }
}
}  // namespace

TEST_CASE("repulsive walls: the paper's settings hold the water, weak ones let it through") {
    const std::size_t paper = through_walls({"boundary.D=4e-4"}, false);
    const std::size_t short_range = through_walls({"boundary.r_b=0.001"}, true);
    const std::size_t weak = through_walls({"boundary.D=4e-6"}, true);
    test::figure("repulsive.paper", static_cast<double>(paper));
    test::figure("repulsive.short_range", static_cast<double>(short_range));
    test::figure("repulsive.weak", static_cast<double>(weak));
}

TEST_CASE("dummy walls hold the same dam break completely") {
    Simulation sim(test::load("fig09_dummy_walls_density.toml"));
    CHECK(sim.run(nullptr, false).fluid_outside == 0);
}
