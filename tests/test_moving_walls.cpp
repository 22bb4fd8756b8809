// Moving [[walls]] (src/walls/wall_motion.hpp; docs/guide.md, "Obstacles, slopes and plates"):
//  - a gate lifted at a constant speed and a paddle on a sinusoid: every particle of the
//    shape where the law has it, at its velocity then, and the solid with it (the health
//    check's and the probes' inside);
//  - the extrapolated wall pressure with the wall's acceleration (Adami et al. 2012): exact
//    on the field p = c + rho0 (g - a) . r, whose gradient an accelerating wall holds up;
//  - cases/dambreak_gate.toml by both schemes: nothing through a wall, the water out under
//    the gate;
//  - the motion keys' errors.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "errors.hpp"
#include "kernel_cubic.hpp"
#include "scheme.hpp"
#include "simulation.hpp"
#include "tait_equation.hpp"
#include "test_support.hpp"
#include "wall_pressure.hpp"

using namespace wisp;

namespace {
const char* const paddle = "walls=[{name = \"paddle\", polygon = [[0.1, 0.08], [0.2, 0.08], [0.2, 0.14], [0.1, 0.14]], "
                           "motion = \"sinusoid\", amplitude = [0.01, 0.004], period = 0.2, start = 0.01}]";

// Every moving particle where shape k's law has it at time t, at its velocity; the largest
// miss in m and in m/s.
std::pair<double, double> worst_placement(const World& w, double t) {
    double position = 0, velocity = 0;
    for (std::size_t n = 0; n < w.moving.ids.size(); ++n) {
        const WallMotion& m = w.settings.walls[w.moving.shape[n]].motion;
        const std::uint32_t i = w.ps.index_of_id[w.moving.ids[n]];
        const WallMotion::Vec d = m.displacement(t), v = m.velocity(t);
        position = std::max(position, std::hypot(w.ps.x[i] - w.moving.x0[n] - d.x, w.ps.z[i] - w.moving.z0[n] - d.z));
        velocity = std::max(velocity, std::hypot(w.ps.ux[i] - v.x, w.ps.uz[i] - v.z));
    }
    return {position, velocity};
}
}  // namespace

TEST_CASE("a lifted gate and a sinusoidal paddle: their particles and their solids where the law has them") {
    struct Case {
        const char* file;
        std::vector<std::string> set;
    };
    for (const Case& c : {Case{"dambreak_gate.toml", {"domain.dr0=0.0073", "time.t_end=0.05"}},
                          Case{"still_water_obstacles.toml", {"domain.dr0=0.01", "time.t_end=0.06", paddle}}}) {
        CAPTURE(c.file);
        Simulation sim(test::load(c.file, c.set));
        const World& w = sim.world();
        REQUIRE(w.moving.ids.size() > 50);
        const RunSummary r = sim.run(nullptr, false);
        CHECK(r.status == "completed");
        const auto [position, velocity] = worst_placement(w, w.t);
        CHECK(position < 1e-15);
        CHECK(velocity < 1e-15);
        // The solid moved too: a point just inside its moved outline is inside, and where the
        // outline stood at the start, outside.
        const WallMotion& m = w.settings.walls[0].motion;
        const WallMotion::Vec d = m.displacement(w.t);
        const WallShape& shape = w.settings.walls[0];
        const double x = shape.x[0] + (shape.closed ? 0.5 : 2.0) * w.settings.domain.dr0, z = shape.z[0] + 0.5 * w.settings.domain.dr0;
        CHECK(w.solids.contains(x + d.x, z + d.z));
        if (std::hypot(d.x, d.z) > 2 * w.settings.domain.dr0) CHECK(!w.solids.contains(x, z));
    }
}

TEST_CASE("extrapolated wall pressure on an accelerating wall: exact on p = c + rho0 (g - a) . r") {
    Simulation sim(test::load("still_water_obstacles.toml", {"domain.dr0=0.01", paddle, "boundary.wall_pressure=extrapolated"}));
    World& w = sim.world();
    make_scheme(w.settings)->prepare(w);
    const double t = 0.01 + 0.03;   // a quarter period after the start: the paddle at its largest acceleration
    w.place_walls(t);
    const WallMotion::Vec a = w.settings.walls[0].motion.acceleration(t);
    REQUIRE(std::hypot(a.x, a.z) > 5.0);
    ParticleStore& ps = w.ps;
    const double rho0 = w.settings.physics.rho0, gx = 0.0, gz = -9.81, c = 3000.0;
    const auto field = [&](double x, double z) { return c + rho0 * ((gx - a.x) * x + (gz - a.z) * z); };
    for (std::uint32_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) ps.rho[i] = rho0, ps.p[i] = field(ps.x[i], ps.z[i]);
    extrapolate_wall_pressure(w, CubicSpline(w.settings.h()), TaitEquation(w.settings));
    std::size_t checked = 0;
    double worst = 0;
    for (std::uint32_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != wall || w.moving.shape_of_id[ps.id[i]] != 0) continue;
        worst = std::max(worst, std::fabs(ps.p[i] - field(ps.x[i], ps.z[i])));
        ++checked;
    }
    MESSAGE(checked << " paddle wall particles: largest miss " << worst << " Pa");
    CHECK(checked > 20);
    CHECK(worst < 1e-9);   // measured 1.8e-12 Pa: round-off on pressures of 3 kPa
}

TEST_CASE("the gate case by both schemes: nothing through a wall, the water out under the gate") {
    for (const char* scheme : {"wcsph", "isph"}) {
        CAPTURE(scheme);
        Simulation sim(test::load("dambreak_gate.toml", {std::string("method.scheme=") + scheme, "domain.dr0=0.0073", "time.t_end=0.2",
                                                         "output.every=0"}));
        const RunSummary r = sim.run(nullptr, false);
        CHECK(r.status == "completed");
        CHECK(r.fluid_outside == 0);
        CHECK(r.fluid_in_walls == 0);
        const ParticleStore& ps = sim.world().ps;
        const double gate_east = 0.146 + 2 * sim.world().solids.layer_depth();
        std::size_t out = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) out += ps.kind[i] == fluid && ps.x[i] > gate_east;
        MESSAGE(std::string(scheme) << ": " << out << " fluid particles past the gate at 0.2 s, " << r.steps << " steps");
        CHECK(out > 100);
    }
}

TEST_CASE("a wall's motion keys: each refused where it does not apply, naming it") {
    const auto refuse = [](const std::string& walls, const std::string& key) {
        CAPTURE(walls);
        CHECK_THROWS_WITH_AS(test::load("dambreak_gate.toml", {"walls=[{polyline = [[0.146, 0.0], [0.146, 0.35]], " + walls + "}]"}),
                             doctest::Contains(("key '" + key + "'").c_str()), InputError);
    };
    refuse("motion = \"translate\"", "walls[0].velocity");
    refuse("motion = \"translate\", velocity = [0.0, 1.0], period = 1.0", "walls[0].period");
    refuse("motion = \"sinusoid\", amplitude = [0.01, 0.0]", "walls[0].period");
    refuse("motion = \"sinusoid\", amplitude = [0.01, 0.0], period = 0.5, velocity = [0.0, 1.0]", "walls[0].velocity");
    refuse("motion = \"spin\"", "walls[0].motion");
    refuse("velocity = [0.0, 1.0]", "walls[0].velocity");
    refuse("motion = \"translate\", velocity = [0.0, 1.0], start = -1.0", "walls[0].start");
}
