// Tensile instability correction (Monaghan 2000): water held at negative pressure, no
// gravity, in a closed-bottom tank. Without the correction the particles pair up and
// clump (the smallest pair distance collapses); with it the lattice stays regular.
// Run for 0.12 s from a 0.02 dr0 jitter at WCSPH's default Courant number (0.3); the
// figures are docs/tests.md's ("What the tests guarantee"). The correction delays the clumping, it
// does not stop it: over three times as long (0.35 s) the corrected run clumps too (0.073
// dr0 at Courant 0.3; at Courant 0.1 it goes through the floor), which docs/evidence.md says. Over
// the same 0.12 s the Courant number hardly matters (0.536 dr0 at 0.3, 0.539 at 0.1 and 0.2).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "simulation.hpp"
#include "documented_figures.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
// Smallest distance between two fluid particles, in units of dr0, after `duration` s.
double smallest_gap_after(bool tensile, double duration) {
    Simulation sim(test::load("hydrostatic.toml", {"domain.tank=[0.2, 0.2]", "domain.fluid=[[0.0, 0.0, 0.2, 0.2]]",
                                                   "domain.dr0=0.005", "domain.initial_pressure=zero", "physics.gravity=[0.0, 0.0]",
                                                   "viscosity.model=laminar", "wcsph.c_s=10.0", "wcsph.density_diffusion=none",
                                                   "time.integrator=predictor_corrector", "wcsph.formulation=standard",
                                                   tensile ? "corrections.tensile=true" : "corrections.tensile=false"}));
    World& w = sim.world();
    ParticleStore& ps = w.ps;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> jitter(-0.02, 0.02);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] == dummy) continue;
        ps.rho[i] = 0.99 * w.settings.physics.rho0;   // P = B (0.99^7 - 1) < 0: water under tension
        if (ps.kind[i] == fluid) ps.x[i] += jitter(rng) * w.settings.domain.dr0, ps.z[i] += jitter(rng) * w.settings.domain.dr0;
    }
    while (w.t < duration) {
        sim.scheme().prepare(w);
        sim.scheme().advance(w, 1.0);
    }
    sim.scheme().prepare(w);
    double gap2 = 1e300;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid) continue;
        for (std::uint32_t k = w.neighbours.begin(i); k < w.neighbours.end(i); ++k) {
            const std::uint32_t j = w.neighbours.data()[k];
            if (j == i || ps.kind[j] != fluid) continue;
            gap2 = std::min(gap2, (ps.x[i] - ps.x[j]) * (ps.x[i] - ps.x[j]) + (ps.z[i] - ps.z[j]) * (ps.z[i] - ps.z[j]));
        }
    }
    return std::sqrt(gap2) / w.settings.domain.dr0;
}
}  // namespace

TEST_CASE("negative pressure: particles clump without the tensile correction, stay regular with it") {
    // The predictor-corrector at its default Courant number, 0.3.
    CHECK(wisp::test::load("hydrostatic.toml", {"time.integrator=predictor_corrector"}).time.courant == 0.3);
    test::figure("tensile.without", smallest_gap_after(false, 0.12));
    test::figure("tensile.with", smallest_gap_after(true, 0.12));
}
