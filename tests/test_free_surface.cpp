// Free-surface detection (method.surface_detection): Eq. 24 (rho_sum < beta rho0) and the
// divergence of position (Lee et al. 2008, div r < 1.5). On the still tank's lattice div r
// is 1.98 inside (docs/accuracy.md), and both tests flag exactly the top row of the
// fluid (the wall particles above the water line too), in both schemes' own passes.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "errors.hpp"
#include "scheme.hpp"
#include "test_support.hpp"

using namespace wisp;

TEST_CASE("divergence of position: 1.98 inside the lattice, below 1.5 on the top row only") {
    for (const char* scheme : {"method.scheme=wcsph", "method.scheme=isph"}) {
        for (const char* detection : {"method.surface_detection=density", "method.surface_detection=divergence"}) {
            CAPTURE(scheme);
            CAPTURE(detection);
            World w(test::load("hydrostatic.toml", {scheme, detection}));
            make_scheme(w.settings)->prepare(w);
            const ParticleStore& ps = w.ps;
            const double dr0 = w.settings.domain.dr0, h = w.settings.h();
            const bool by_divergence = std::string(detection).find("divergence") != std::string::npos;
            std::size_t top_row = 0, flagged = 0, wrong = 0;
            for (std::uint32_t i = 0; i < ps.size(); ++i) {
                if (ps.kind[i] != fluid) continue;
                const bool top = ps.z[i] > 0.3 - dr0;
                top_row += top;
                flagged += ps.surface[i];
                wrong += ps.surface[i] != top;
                const bool deep = ps.z[i] < 0.3 - 2.0 * h && ps.z[i] > 2.0 * h && ps.x[i] > 2.0 * h && ps.x[i] < 0.4 - 2.0 * h;
                if (by_divergence && deep) CHECK(ps.div_r[i] == doctest::Approx(1.98).epsilon(2e-3));
            }
            CHECK(top_row == 40);
            CHECK(flagged == top_row);
            CHECK(wrong == 0);
        }
    }
}

TEST_CASE("surface detection keys: each criterion's threshold belongs to it") {
    CHECK_THROWS_WITH_AS(test::load("hydrostatic.toml", {"method.surface_detection=divergence", "method.surface_beta=0.8"}),
                         doctest::Contains("method.surface_beta"), InputError);
    CHECK_THROWS_WITH_AS(test::load("hydrostatic.toml", {"method.surface_div_threshold=1.6"}),
                         doctest::Contains("method.surface_div_threshold"), InputError);
    CHECK_THROWS_WITH_AS(test::load("hydrostatic.toml", {"method.surface_detection=divergence", "method.surface_div_threshold=2.5"}),
                         doctest::Contains("(0, 2)"), InputError);
    CHECK_THROWS_WITH_AS(test::load("hydrostatic.toml", {"method.surface_detection=curvature"}),
                         doctest::Contains("expected one of"), InputError);
}

// wcsph.surface_pressure: with "zero" the flagged particles carry P = 0 (Eq. 24); with
// "tait" (the default with the continuity density) every fluid particle, flagged or not,
// carries Tait's B ((rho / rho0)^gamma - 1) of its own density, here the hydrostatic start's.
TEST_CASE("WCSPH surface pressure: zero on flagged particles, or Tait's of their own density") {
    for (const char* choice : {"wcsph.surface_pressure=zero", "wcsph.surface_pressure=tait"}) {
        CAPTURE(choice);
        World w(test::load("hydrostatic.toml", {choice, "time.integrator=predictor_corrector"}));   // its prepare makes the pressure from rho
        const Settings& s = w.settings;
        make_scheme(s)->prepare(w);
        const ParticleStore& ps = w.ps;
        const double B = s.physics.rho0 * s.sound_speed * s.sound_speed / s.wcsph.gamma;
        std::size_t flagged = 0;
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid) continue;
            const double tait = B * (std::pow(ps.rho[i] / s.physics.rho0, s.wcsph.gamma) - 1.0);
            CHECK(tait > 0.0);   // the hydrostatic start: compressed everywhere
            const double expected = s.wcsph.zero_surface_pressure && ps.surface[i] ? 0.0 : tait;
            CHECK(ps.p[i] == doctest::Approx(expected).epsilon(1e-12));
            flagged += ps.surface[i];
        }
        CHECK(flagged == 40);   // the top row, flagged either way
    }
}

// "tait-nonnegative": Tait's pressure everywhere, but a flagged particle in tension carries
// P = 0. The still tank expanded by 1 % (rho = 0.99 rho0 in the fluid) is in tension
// everywhere: its unflagged particles keep Tait's negative pressure under either choice.
TEST_CASE("WCSPH surface pressure: tait-nonnegative sets the flagged particles' tension to 0, and only theirs") {
    for (const char* choice : {"wcsph.surface_pressure=tait", "wcsph.surface_pressure=tait-nonnegative"}) {
        CAPTURE(choice);
        World w(test::load("hydrostatic.toml", {choice, "time.integrator=predictor_corrector"}));   // its prepare makes the pressure from rho
        const Settings& s = w.settings;
        auto scheme = make_scheme(s);
        scheme->prepare(w);
        ParticleStore& ps = w.ps;
        for (std::uint32_t i = 0; i < ps.size(); ++i)
            if (ps.kind[i] == fluid) ps.rho[i] = 0.99 * s.physics.rho0;
        scheme->prepare(w);
        const double B = s.physics.rho0 * s.sound_speed * s.sound_speed / s.wcsph.gamma;
        const double tension = B * (std::pow(0.99, s.wcsph.gamma) - 1.0);
        std::size_t flagged = 0;
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid) continue;
            const bool cleared = s.wcsph.nonnegative_surface_pressure && ps.surface[i];
            CHECK(ps.p[i] == doctest::Approx(cleared ? 0.0 : tension).epsilon(1e-12));
            flagged += ps.surface[i];
        }
        CHECK(flagged == 40);   // the top row
    }
}

TEST_CASE("WCSPH surface pressure: a flagged wall particle of the paper's walls keeps P = 0 with tait") {
    World w(test::load("hydrostatic.toml", {"wcsph.surface_pressure=tait", "boundary.wall_pressure=density"}));
    auto scheme = make_scheme(w.settings);
    scheme->prepare(w);
    ParticleStore& ps = w.ps;
    for (std::uint32_t i = 0; i < ps.size(); ++i)   // compressed walls, dry ones too: Tait's P > 0
        if (ps.kind[i] == wall) ps.rho[i] *= 1.01;
    scheme->prepare(w);
    std::size_t flagged_walls = 0, pressed_walls = 0;
    for (std::uint32_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != wall) continue;
        if (ps.surface[i]) {
            CHECK(ps.p[i] == 0.0);
            ++flagged_walls;
        } else {
            pressed_walls += ps.p[i] > 0.0;
        }
    }
    CHECK(flagged_walls > 0);   // the dry side walls above the water
    CHECK(pressed_walls > 0);   // the wetted ones take Tait's pressure
}
