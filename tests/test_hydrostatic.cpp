// Hydrostatic tank after 1 s (docs/method.md section 12): P(z) = rho0 g (H - z) (RMS) more
// than 3 dr0 below the surface, as a share of rho0 g H, with the engine's defaults; ISPH at
// dr0 = 0.005 m (the P = 0 surface row sits dr0 / 2 below the water line, which alone is
// 1.7 % at the case's 0.01 m), ISPH's as the median over 0.75-1 s; no particle leaves the
// tank; the fluid mass stays constant.
// Dummy walls, and mirror walls. Each figure and its bound are docs/tests.md's ("What the tests
// guarantee", tests/documented_figures.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "scheme.hpp"
#include "simulation.hpp"
#include "documented_figures.hpp"
#include "test_support.hpp"
#include "wall_pressure.hpp"

using namespace wisp;

namespace {
double fluid_mass(const ParticleStore& ps) {
    double m = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) m += ps.mass[i];
    return m;
}

// ISPH's still tank: the deep particles' RMS error (% of rho0 g H) as the median of 11
// instants over 0.75-1 s (test::run_to_settled_instants; with mirror walls 0.4-1.5 % frame
// to frame at the default C_f, up to 3.4 % at others; docs/tests.md, row
// still_tank.isph_mirror). Returns the median and the last run's summary (at t = 1 s).
std::pair<double, RunSummary> isph_settled_rms(Simulation& sim) {
    World& w = sim.world();
    std::vector<double> rms;
    const RunSummary r = test::run_to_settled_instants(sim, [&] { rms.push_back(100 * test::hydrostatic_profile(w.ps, w.settings).rms); });
    return {test::median(rms), r};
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

    const test::Profile p = test::hydrostatic_profile(ps, sim.world().settings);
    MESSAGE(std::string(Corrected::value ? "with" : "without") << " kernel correction: RMS pressure error / (rho0 g H) = " << p.rms << " over " << p.count << " particles");
    CHECK(p.count > 1000);
    test::figure(Corrected::value ? "still_tank.wcsph_kernel_correction" : "still_tank.wcsph", 100 * p.rms);
    CHECK(p.outside == 0);
    CHECK(std::fabs(fluid_mass(ps) - mass0) <= 1e-12 * mass0);
    if (Corrected::value) return;
    // The default walls are extrapolated (boundary.wall_pressure): the floor's wall particles
    // carry the hydrostatic pressure too.
    CHECK(sim.world().settings.boundary.extrapolated_walls);
    const double rho0 = 1000.0, g = 9.81, H = 0.3;
    double floor_sq = 0.0;
    std::size_t floor_count = 0;
    for (std::uint32_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == wall && ps.z[i] < 0.0 && ps.x[i] > 0.05 && ps.x[i] < 0.35)   // the floor's line
            floor_sq += std::pow((ps.p[i] - rho0 * g * (H - ps.z[i])) / (rho0 * g * H), 2), ++floor_count;
    CHECK(floor_count > 20);
    test::figure("still_tank.wcsph_floor_walls", 100 * std::sqrt(floor_sq / floor_count));
}

// Mirror walls (Colagrossi & Landrini 2003), both schemes.
TEST_CASE("hydrostatic tank with mirror walls, WCSPH and ISPH, 1 s: pressure profile, containment, mass") {
    for (const bool isph : {false, true}) {
        CAPTURE(isph);
        std::vector<std::string> overrides = {"boundary.treatment=mirror"};
        if (isph) overrides.insert(overrides.end(), {"method.scheme=isph", "domain.dr0=0.005"});
        Simulation sim(test::load("hydrostatic.toml", overrides));
        const ParticleStore& ps = sim.world().ps;
        const double mass0 = fluid_mass(ps);
        // ISPH: the median over 0.75-1 s; WCSPH: at 1 s.
        const auto [isph_rms, r] = isph ? isph_settled_rms(sim) : std::pair{0.0, sim.run(nullptr, false)};
        CHECK(r.t == 1.0);
        const test::Profile p = test::hydrostatic_profile(ps, sim.world().settings);
        const double rms = isph ? isph_rms : 100 * p.rms;
        MESSAGE(std::string(isph ? "ISPH" : "WCSPH") << " with mirror walls: RMS pressure error / (rho0 g H) = " << rms
                                                     << " %, " << r.mirror_bounces << " bounces, " << r.boundary_particles
                                                     << " images at the end");
        CHECK(p.count > 1000);
        test::figure(isph ? "still_tank.isph_mirror" : "still_tank.wcsph_mirror", rms);
        CHECK(p.outside == 0);
        CHECK(r.fluid_outside == 0);
        CHECK(r.fluid_in_walls == 0);
        CHECK(std::fabs(fluid_mass(ps) - mass0) <= 1e-12 * mass0);
    }
}

TEST_CASE_TEMPLATE("hydrostatic tank, ISPH, 1 s: pressure profile, containment, mass", DensityInvariant, std::false_type,
                   std::true_type) {
    Simulation sim(test::load("hydrostatic.toml", {"method.scheme=isph", "domain.dr0=0.005",
                                                   DensityInvariant::value ? "isph.variant=di" : "isph.variant=dv"}));
    const ParticleStore& ps = sim.world().ps;
    const double mass0 = fluid_mass(ps);
    const auto [rms, r] = isph_settled_rms(sim);   // the median over 0.75-1 s
    CHECK(r.t == 1.0);
    const test::Profile p = test::hydrostatic_profile(ps, sim.world().settings);
    MESSAGE(std::string(DensityInvariant::value ? "DI" : "DV") << ": RMS pressure error / (rho0 g H) = " << rms << " % over " << p.count
                                                    << " particles, " << r.steps << " steps, " << r.ppe_iters_mean << " PPE iterations a step");
    CHECK(p.count > 3000);
    test::figure(DensityInvariant::value ? "still_tank.isph" : "still_tank.isph_dv", rms);
    CHECK(p.outside == 0);
    CHECK(std::fabs(fluid_mass(ps) - mass0) <= 1e-12 * mass0);
}

// Water thrown over a side wall leaves the tank: a blob of 4 particles above the tank
// at its left wall, launched up and to the left, crosses x = 0 above the wall's top. It
// becomes "spilled" (massless, at rest) and the run goes on, in both schemes.
TEST_CASE("fluid thrown over a side wall is spilled and counted, and the run goes on") {
    for (const bool isph : {false, true}) {
        CAPTURE(isph);
        Simulation sim(test::load("hydrostatic.toml", {isph ? "method.scheme=isph" : "method.scheme=wcsph",
                                                       "domain.fluid=[[0.0, 0.0, 0.4, 0.2], [0.02, 0.3, 0.02, 0.02]]",
                                                       "domain.initial_pressure=zero", "method.density=summation",
                                                       "time.t_end=0.3"}));
        ParticleStore& ps = sim.world().ps;
        std::vector<std::uint32_t> blob;
        for (std::size_t i = 0; i < ps.size(); ++i)
            if (ps.kind[i] == fluid && ps.z[i] > 0.25) blob.push_back(ps.id[i]), ps.ux[i] = -0.5, ps.uz[i] = 2.5;
        REQUIRE(blob.size() == 4);
        const RunSummary r = sim.run(nullptr, false);
        CHECK(r.status == "completed");
        CHECK(r.t == 0.3);
        CHECK(r.spilled == 4);
        CHECK(r.fluid_outside == 0);
        CHECK(r.fluid_in_walls == 0);
        for (const std::uint32_t id : blob) {
            const std::uint32_t i = ps.index_of_id[id];
            CHECK(ps.kind[i] == spilled);
            CHECK(ps.mass[i] == 0.0);
            CHECK(ps.x[i] < 0.0);
        }
    }
}

// boundary.dummy_pressure = "hydrostatic" (Adami, Hu & Adams 2012): every dummy (and mirror
// image) carries its anchor's pressure plus rho0 g . (r_d - r_anchor), positive below the
// floor; ISPH keeps the copy and says so (its wall rows already carry the fluid's weight).
TEST_CASE("hydrostatic dummies carry p_w + rho0 g . (r_d - r_w); ISPH is told it keeps the copy") {
    for (const char* walls : {"boundary.treatment=dummy", "boundary.treatment=mirror"}) {
        CAPTURE(walls);
        Simulation sim(test::load("hydrostatic.toml", {"boundary.dummy_pressure=hydrostatic", walls}));
        World& w = sim.world();
        make_scheme(w.settings)->prepare(w);
        const ParticleStore& ps = w.ps;
        std::size_t below_floor = 0;
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != dummy) continue;
            const std::uint32_t a = ps.index_of_id[ps.anchor[i]];
            CHECK(ps.p[i] == doctest::Approx(ps.p[a] + 1000.0 * 9.81 * (ps.z[a] - ps.z[i])).epsilon(1e-12));
            if (ps.z[i] < ps.z[a] - 0.5 * w.settings.domain.dr0) {
                ++below_floor;
                CHECK(ps.p[i] > ps.p[a]);
            }
        }
        CHECK(below_floor > 50);
    }
    const Settings isph = test::load("hydrostatic.toml", {"boundary.dummy_pressure=hydrostatic", "method.scheme=isph"});
    CHECK_FALSE(isph.boundary.hydrostatic_dummies);
    CHECK(std::any_of(isph.notes.begin(), isph.notes.end(),
                      [](const std::string& n) { return n.find("dummy_pressure") != std::string::npos; }));
}

// boundary.wall_pressure = "extrapolated" (Adami, Hu & Adams 2012): on a hydrostatic field
// (p_f = rho0 g (H - z_f), rho_f = rho0) every wall particle with fluid within 2h gets
// rho0 g (H - z_w) to round-off, whatever its kernel weights; one with none gets 0 and rho0;
// its density is the Tait equation's inverse. (The default, so the still tank over 1 s, the
// first test above, runs with it and checks the floor's wall particles there.)
TEST_CASE("extrapolated wall pressure: exact on a hydrostatic field") {
    Simulation sim(test::load("hydrostatic.toml", {"boundary.wall_pressure=extrapolated"}));
    World& w = sim.world();
    const Settings& s = w.settings;
    make_scheme(s)->prepare(w);
    ParticleStore& ps = w.ps;
    const double rho0 = s.physics.rho0, g = 9.81, H = 0.3, B = rho0 * s.sound_speed * s.sound_speed / s.wcsph.gamma;
    for (std::uint32_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) ps.rho[i] = rho0, ps.p[i] = rho0 * g * (H - ps.z[i]);
    extrapolate_wall_pressure(w, CubicSpline(s.h()), TaitEquation(s));
    std::size_t wet = 0, dry = 0;
    for (std::uint32_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != wall) continue;
        if (ps.z[i] > H + 2.0 * s.h()) {   // no fluid within 2h
            ++dry;
            CHECK(ps.p[i] == 0.0);
            CHECK(ps.rho[i] == rho0);
            continue;
        }
        ++wet;
        CHECK(ps.p[i] == doctest::Approx(rho0 * g * (H - ps.z[i])).epsilon(1e-12).scale(rho0 * g * H));
        CHECK(ps.rho[i] == doctest::Approx(rho0 * std::pow(1.0 + ps.p[i] / B, 1.0 / s.wcsph.gamma)).epsilon(1e-14));
    }
    CHECK(wet > 100);
    CHECK(dry > 10);

}

// Still water started from P = 0 (not from the hydrostatic answer), after 2 s: the RMS
// error and the largest speed as medians over 1.75-2 s, since single instants meet the
// one-step kicks of surface flags that flip (docs/evidence.md, "Long runs"). ISPH with its defaults
// (hypre Jacobi to 0.01, Courant 0.1) misses the 0.5 % the issue asked for; with a converged
// solve (BoomerAMG to 1e-6) at Courant 0.05 it meets it. docs/tests.md says both, a row each.
// WCSPH (dr0 = 0.01): with gravity switched on at once the start launches the column's
// acoustic mode, which density diffusion damps (second part below), slowly. With gravity
// raised over 0.5 s (physics.gravity_ramp, ten acoustic periods) the mode is hardly
// excited: the RMS error and the largest speed at their largest over the last 0.25 s.
TEST_CASE("still water from P = 0, 2 s: ISPH settles to rho0 g (H - z); WCSPH's density diffusion damps the start") {
    const double sqrt_gH = std::sqrt(9.81 * 0.3);
    const auto max_speed = [](const ParticleStore& ps) {
        double u = 0;
        for (std::size_t i = 0; i < ps.size(); ++i)
            if (ps.kind[i] == fluid) u = std::max(u, std::hypot(ps.ux[i], ps.uz[i]));
        return u;
    };
    // The deep particles' RMS error (in % of rho0 g H) and the largest speed / sqrt(g H),
    // sampled from `first` to t = 2 s every `every` s by running the simulation on.
    const auto settled_samples = [&](Simulation& sim, double first, double every) {
        World& w = sim.world();
        std::pair<std::vector<double>, std::vector<double>> samples;
        for (double t = first; t < 2.0 + 1e-9; t += every) {
            w.settings.time.t_end = t;
            sim.run(nullptr, false);
            samples.first.push_back(100 * test::hydrostatic_profile(w.ps, w.settings).rms);
            samples.second.push_back(max_speed(w.ps) / sqrt_gH);
        }
        return samples;
    };
    const std::vector<std::string> isph_from_rest = {"method.scheme=isph", "domain.dr0=0.005", "domain.initial_pressure=zero",
                                                     "time.t_end=1.75"};
    for (const bool converged : {false, true}) {
        std::vector<std::string> overrides = isph_from_rest;
        if (converged) overrides.insert(overrides.end(), {"isph.preconditioner=boomeramg", "isph.tol=1e-6", "time.courant=0.05"});
        Simulation sim(test::load("hydrostatic.toml", overrides));
        sim.run(nullptr, false);
        const auto [rms, u] = settled_samples(sim, 1.775, 0.025);
        test::figure(converged ? "still_water_from_rest.isph_converged_rms" : "still_water_from_rest.isph_rms", test::median(rms));
        test::figure(converged ? "still_water_from_rest.isph_converged_speed" : "still_water_from_rest.isph_speed", test::median(u));
    }
    {
        Simulation sim(test::load("hydrostatic.toml", {"domain.initial_pressure=zero", "physics.gravity_ramp=0.5", "time.t_end=1.75"}));
        sim.run(nullptr, false);
        const auto [rms_samples, u_samples] = settled_samples(sim, 1.75, 0.007);   // their largest
        test::figure("still_water_from_rest.wcsph_ramp_rms", *std::max_element(rms_samples.begin(), rms_samples.end()));
        test::figure("still_water_from_rest.wcsph_ramp_speed", *std::max_element(u_samples.begin(), u_samples.end()));
    }
    // WCSPH: the deep particles' RMS error at its largest over a quarter second (five
    // periods of the column's acoustic mode, 4H/c = 0.05 s), sampled every 7 ms: the mode's
    // envelope (one instant shows its phase rather than its size). Density diffusion adds
    // the decay rate delta h c_s k^2 to the fundamental, k = pi / (2H): 0.8 / s here. The
    // added rate, from the envelopes over 0.25-0.5 s and 1.75-2 s, must be at least half
    // of that (near the floor, the surface and the walls the diffusion's kernel is cut).
    double early[2], late[2];
    const char* diffusion[2] = {"wcsph.density_diffusion=none", "wcsph.density_diffusion=fourtakas"};
    double theory_rate = 0.0;
    for (int k = 0; k < 2; ++k) {
        // By the predictor-corrector: dual stepping's density re-initialisation damps the mode too.
        Simulation sim(test::load("hydrostatic.toml", {"domain.initial_pressure=zero", "time.t_end=0.25", diffusion[k],
                                                       "time.integrator=predictor_corrector"}));
        World& w = sim.world();
        const double wave_number = 3.141592653589793 / (2.0 * 0.3);
        theory_rate = 0.1 * w.settings.h() * w.settings.sound_speed * wave_number * wave_number;
        early[k] = late[k] = 0.0;
        for (double t = 0.25; t < 2.0 + 1e-9; t += 0.007) {
            w.settings.time.t_end = t;
            sim.run(nullptr, false);
            const double rms = test::hydrostatic_profile(w.ps, w.settings).rms;
            if (t < 0.5) early[k] = std::max(early[k], rms);
            if (t >= 1.75) late[k] = std::max(late[k], rms);
        }
        MESSAGE("WCSPH from P = 0, " << std::string(diffusion[k]) << ": RMS at its largest over 0.25-0.5 s " << early[k]
                                     << ", over 1.75-2 s " << late[k] << " of rho0 g H; largest speed at 2 s "
                                     << max_speed(w.ps) / sqrt_gH << " sqrt(g H)");
    }
    const double added_rate = std::log(early[1] / late[1]) / 1.5 - std::log(early[0] / late[0]) / 1.5;
    MESSAGE("decay rate density diffusion adds: " << added_rate << " / s (delta h c_s k^2 = " << theory_rate << " / s)");
    CHECK(late[1] < late[0]);
    CHECK(theory_rate == doctest::Approx(0.798).epsilon(1e-3));   // the bound below is half of it
    test::figure("still_water_from_rest.wcsph_diffusion_decay_rate", added_rate);
}

// physics.gravity_ramp: the share of gravity is (1 - cos(pi t / T)) / 2 up to T, then 1;
// it reaches every use of g. At rest from P = 0 a fluid particle away from the walls and
// the surface feels exactly that share of g (its pressure gradient is zero), and an
// extrapolated wall particle carries that share of its full-gravity pressure.
TEST_CASE("gravity_ramp: gravity rises as (1 - cos(pi t / T)) / 2 and reaches the fluid and the walls") {
    // The predictor-corrector: its prepare makes the fields at every call (dual stepping's only
    // when an advection step starts).
    World w(test::load("hydrostatic.toml", {"domain.initial_pressure=zero", "physics.gravity_ramp=0.4",
                                            "time.integrator=predictor_corrector"}));
    const double pi = 3.141592653589793;
    w.t = 0.0;
    CHECK(w.gravity_scale() == 0.0);
    w.t = 0.2;
    CHECK(w.gravity_scale() == doctest::Approx(0.5).epsilon(1e-15));
    w.t = 0.4;
    CHECK(w.gravity_scale() == 1.0);
    w.t = 3.0;
    CHECK(w.gravity_scale() == 1.0);
    CHECK(World(test::load("hydrostatic.toml")).gravity_scale() == 1.0);

    const auto scheme = make_scheme(w.settings);
    const auto wall_pressures = [&](double t) {
        w.t = t;
        scheme->prepare(w);
        scheme->compute_rates(w);
        std::vector<double> p;
        for (std::uint32_t i = 0; i < w.ps.size(); ++i)
            if (w.ps.kind[i] == wall) p.push_back(w.ps.p[i]);
        return p;
    };
    const std::vector<double> full = wall_pressures(1.0);
    const std::vector<double> part = wall_pressures(0.1);   // the order is unchanged: nothing moved
    const double share = 0.5 * (1.0 - std::cos(pi * 0.1 / 0.4));
    REQUIRE(full.size() == part.size());
    std::size_t loaded = 0;
    for (std::size_t k = 0; k < full.size(); ++k) {
        CHECK(part[k] == doctest::Approx(share * full[k]).epsilon(1e-12).scale(1.0));
        loaded += full[k] > 10.0;   // about rho0 g dr0 below the fluid
    }
    CHECK(loaded > 40);   // the floor's line and more
    const ParticleStore& ps = w.ps;
    const double reach = 2.0 * w.settings.h();
    std::size_t inner = 0;
    for (std::uint32_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid || ps.z[i] < reach || ps.z[i] > 0.3 - reach || ps.x[i] < reach || ps.x[i] > 0.4 - reach) continue;
        ++inner;
        CHECK(ps.az[i] == doctest::Approx(share * -9.81).epsilon(1e-12));
        CHECK(std::fabs(ps.ax[i]) < 1e-12);
    }
    CHECK(inner > 500);
}

// Mirror walls with no slip: the images' tangential velocity is reversed for the laminar
// viscous terms only (Adami, Hu & Adams 2012); the continuity equation and artificial
// viscosity see the free-slip mirror. A uniform stream over the floor: with free slip the
// viscous term is zero everywhere; with no slip it brakes the rows within 2h of a wall and
// nothing else (away from the side walls, which stop the stream), and D rho/Dt is the
// same as with free slip.
TEST_CASE("no-slip mirror walls brake a uniform stream in the viscous term only") {
    std::vector<double> ax[2], drho[2], x[2], z[2];
    const char* slips[2] = {"boundary.slip=free", "boundary.slip=no-slip"};
    for (int k = 0; k < 2; ++k) {
        World w(test::load("hydrostatic.toml", {"boundary.treatment=mirror", slips[k], "viscosity.model=laminar",
                                                "physics.nu=1e-2", "physics.gravity=[0.0, 0.0]", "wcsph.c_s=20.0", "domain.initial_pressure=zero",
                                                "domain.tank=[2.0, 0.4]", "domain.fluid=[[0.0, 0.0, 2.0, 0.3]]"}));
        ParticleStore& ps = w.ps;
        for (std::size_t i = 0; i < ps.size(); ++i)
            if (ps.kind[i] == fluid) ps.ux[i] = 1.0;
        const auto scheme = make_scheme(w.settings);
        scheme->prepare(w);
        scheme->compute_rates(w);
        for (auto* v : {&ax[k], &drho[k], &x[k], &z[k]}) v->assign(w.fluid_count, 0.0);
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid) continue;
            const std::uint32_t id = ps.id[i];
            ax[k][id] = ps.ax[i], drho[k][id] = ps.drho[i], x[k][id] = ps.x[i], z[k][id] = ps.z[i];
        }
    }
    const double reach = 2.0 * 1.2 * 0.01;
    double free_worst = 0, braked = 0, drho_diff = 0, far_diff = 0;
    for (std::size_t id = 0; id < ax[0].size(); ++id) {
        drho_diff = std::max(drho_diff, std::fabs(drho[1][id] - drho[0][id]));
        if (x[1][id] < reach || x[1][id] > 2.0 - reach) continue;   // the side walls stop the stream: not a shear
        free_worst = std::max(free_worst, std::fabs(ax[0][id]));
        if (z[1][id] < 0.01) braked = std::min(braked, ax[1][id]);   // the bottom row
        if (z[1][id] > reach) far_diff = std::max(far_diff, std::fabs(ax[1][id] - ax[0][id]));
    }
    MESSAGE("free slip: largest |ax| " << free_worst << " m/s^2; no slip: bottom row's " << braked << " m/s^2");
    CHECK(free_worst < 1e-9);
    CHECK(braked < -90.0);   // measured -179 m/s^2
    CHECK(drho_diff < 1e-9);
    CHECK(far_diff < 1e-9);
}
