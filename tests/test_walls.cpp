// Walls: inside, in a wall, over, through (World::wall_side, docs/design.md). One
// definition serves spilling, the health check, fluid_outside and fluid_in_walls:
//  - placed particles land where the definition says, at each wall, corner and the floor;
//  - a jet driven over each top corner spills and the run goes on, for dummy and mirror
//    walls and both schemes; nothing goes through a wall;
//  - a particle put beyond a side wall's outermost particles, below the corner region,
//    stops the run, and the message names it.
#include <doctest/doctest.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "errors.hpp"
#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {

// A 0.1 x 0.1 m tank at dr0 = 0.005 m, with the fluid and initial velocity given.
Settings small_tank(const std::string& fluid, const std::string& velocity_gradient, std::vector<std::string> more = {}) {
    const std::string path = test::scratch_path("small_tank.toml");
    std::ofstream(path) << "[domain]\ntank = [0.1, 0.1]\ndr0 = 0.005\nfluid = " << fluid
                        << "\ninitial_velocity_gradient = " << velocity_gradient << "\n[time]\nt_end = 0.12\n";
    return load_case(path, more);
}

World::WallSide side_at(World& w, double x, double z) {
    w.ps.x[0] = x, w.ps.z[0] = z;
    return w.wall_side(0);
}

}  // namespace

TEST_CASE("wall_side: inside, in a wall, over (a side wall's top corner region) and through, at every wall") {
    for (const std::string treatment : {"dummy", "mirror"}) {
        CAPTURE(treatment);
        World w(small_tank("[[0.0, 0.0, 0.05, 0.05]]", "[[0.0, 0.0], [0.0, 0.0]]", {"boundary.treatment=" + treatment}));
        REQUIRE(w.ps.kind[0] == fluid);
        const double L = 0.1, H = 0.1, dr0 = 0.005, thickness = w.extent.xmax - L;
        CHECK(thickness >= 2 * dr0);
        // Dummy walls: in a wall past the first wall particles' line (dr0 / 2 out), through
        // past the outermost ones; mirror walls: in past the plane, through dr0 / 2 past it.
        const bool mirror = treatment == "mirror";
        const double in = mirror ? 0.1 * dr0 : 0.6 * dr0, through = mirror ? 0.6 * dr0 : thickness + 0.1 * dr0;
        using S = World::WallSide;
        CHECK(side_at(w, 0.05, 0.05) == S::inside);
        CHECK(side_at(w, 0.05, H + 0.3) == S::inside);                  // a splash above the tank
        CHECK(side_at(w, -0.4 * dr0, 0.05) == (mirror ? S::in_wall : S::inside));
        for (const auto& [x, z] : {std::pair{L + in, 0.05}, {-in, 0.05}, {0.05, -in}, {L + in, H - thickness - 0.1 * dr0}}) {
            CAPTURE(x);
            CAPTURE(z);
            CHECK(side_at(w, x, z) == S::in_wall);
        }
        for (const auto& [x, z] : {std::pair{L + through, 0.05}, {-through, 0.05}, {0.05, -through}, {-through, H - thickness - 0.1 * dr0}}) {
            CAPTURE(x);
            CAPTURE(z);
            CHECK(side_at(w, x, z) == S::through);   // the floor has no corner region
        }
        CHECK(side_at(w, L + through, H - thickness + 0.1 * dr0) == S::over);   // rounding the top corner
        CHECK(side_at(w, -through, H - thickness + 0.1 * dr0) == S::over);
        CHECK(side_at(w, L + 0.1 * dr0, H - 0.5 * dr0) == S::over);
        CHECK(side_at(w, L + 3.0 * dr0, H + 0.01) == S::over);          // beyond a wall, above its top
        CHECK(side_at(w, -1.0, H + 0.5) == S::over);
    }
}

// Two blocks thrown up and outwards: the right one (u = (20 x, 60 x) 1/s) runs up the right
// wall, the left one (u = (-30 z, 80 z) 1/s) up the left one; both go over the top.
TEST_CASE("a jet over each top corner spills and the run goes on: dummy and mirror walls, both schemes") {
    const std::string right = "[[0.07, 0.0, 0.03, 0.05]]", left = "[[0.0, 0.03, 0.03, 0.03]]";
    struct Jet {
        std::string name, fluid, gradient;
    };
    const Jet jets[] = {{"right", right, "[[20.0, 0.0], [60.0, 0.0]]"}, {"left", left, "[[0.0, -30.0], [0.0, 80.0]]"}};
    for (const Jet& jet : jets)
        for (const std::string treatment : {"dummy", "mirror"})
            for (const std::string scheme : {"wcsph", "isph"}) {
                CAPTURE(jet.name);
                CAPTURE(treatment);
                CAPTURE(scheme);
                Simulation sim(small_tank(jet.fluid, jet.gradient,
                                          {"boundary.treatment=" + treatment, "method.scheme=" + scheme}));
                RunSummary r;
                CHECK_NOTHROW(r = sim.run(nullptr, false));
                MESSAGE(jet.name << " jet, " << treatment << " walls, " << scheme << ": " << r.spilled << " of " << r.particles
                                 << " particles spilled by t = " << r.t << " s");
                CHECK(r.t == doctest::Approx(0.12));
                CHECK(r.spilled > r.particles / 5);   // measured 17 of 36 to 58 of 60
                CHECK(r.fluid_outside == 0);
                const ParticleStore& ps = sim.world().ps;
                long on_its_side = 0;   // (some splash high and fall beside the other wall)
                for (std::size_t i = 0; i < ps.size(); ++i)
                    on_its_side += ps.kind[i] == spilled && (jet.name == "right" ? ps.x[i] > 0.1 : ps.x[i] < 0.0);
                CHECK(on_its_side > 0);
            }
}

TEST_CASE("a particle through a side wall below the corner region stops the run, named") {
    Simulation sim(small_tank("[[0.0, 0.0, 0.05, 0.05]]", "[[0.0, 0.0], [0.0, 0.0]]", {"time.max_steps=3"}));
    World& w = sim.world();
    const std::uint32_t id = w.ps.id[0];
    w.ps.x[0] = w.extent.xmax + 0.001;   // beyond the right wall's outermost particles, at z = 2.5 mm
    try {
        sim.run(nullptr, false);
        FAIL("the run went on");
    } catch (const RunFailure& e) {
        const std::string what = e.what();
        MESSAGE(what);
        CHECK(what.find("particle " + std::to_string(id) + " went through a wall") != std::string::npos);
    }
}

// ISPH's DI beside the surface (density_error_source.hpp, docs/accuracy.md "DI beside the
// surface"): case A at dr0 = 0.01 m has a wet bed two particles deep, so every row of it has
// a surface neighbour and carried no density error. At h = 1.5 dr0 the bed's particle in the
// far wall's corner (id 87) then sank into the wall at rest, from t = 0, and went through
// the floor at t = 0.27 s. A row beside a wall now carries its compression beyond the band.
// Run at the step it was found with (time.courant_force = 0.1): a tighter force bound (0.025,
// ISPH's default for a day; today's 0.05 not tried) held that particle up too, and would
// hide the DI change's absence.
TEST_CASE("ISPH: the wet bed's particle in the far corner stays out of the walls (case A, dr0 = 0.01, h = 1.5 dr0)") {
    Simulation sim(test::load("dambreak.toml", {"method.scheme=isph", "method.h_factor=1.5", "time.courant=0.1",
                                                "time.courant_force=0.1", "viscosity.alpha_wall=0.0", "domain.dr0=0.01",
                                                "time.t_end=0.5"}));
    RunSummary r;
    REQUIRE_NOTHROW(r = sim.run(nullptr, false));
    CHECK(r.t == doctest::Approx(0.5));
    CHECK(sim.world().fluid_outside() == 0);
    const ParticleStore& ps = sim.world().ps;
    std::size_t corner = 0;
    while (ps.id[corner] != 87) ++corner;
    MESSAGE("the corner's particle at t = 0.5 s: x = " << ps.x[corner] << " m, z = " << ps.z[corner] << " m");
    CHECK(ps.z[corner] > 0.0);   // above the floor's face (it starts at x = 0.875, z = 0.005 m)
}
