// WCSPH density diffusion (docs/accuracy.md) against its exact answers: a sine density
// perturbation decays at the rate delta h c_s k^2; the antuono variant is zero on a linear
// field to round-off (on a jittered lattice, at walls and the free surface too); the
// fourtakas variant is nearly zero on the hydrostatic field, where molteni is not.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "density_diffusion.hpp"
#include "errors.hpp"
#include "scheme.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {

// The still-water case with the given diffusion, at rest, its density set by `field`:
// the production force pass (Scheme::compute_rates) then holds in ps.drho the diffusion
// term alone (the continuity term is zero at rest). jitter: perturb the fluid first.
struct Prepared {
    World world;
    PairFactors pair_F;   // (1/r) dW/dr per entry of world's list
    explicit Prepared(const Settings& s) : world(s) {}
};

std::unique_ptr<Prepared> diffusion_of(const std::string& variant, const std::function<double(double, double)>& field,
                                       bool jitter, const std::vector<std::string>& extra = {}) {
    // The standard formulation (the Riemann one adds its own dissipation), one list a step
    // (dual stepping would re-initialise the density field set below).
    std::vector<std::string> overrides = {"wcsph.density_diffusion=" + variant, "wcsph.formulation=standard", "time.stepping=single"};
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    auto p = std::make_unique<Prepared>(test::load("hydrostatic.toml", overrides));
    World& w = p->world;
    ParticleStore& ps = w.ps;
    if (jitter) test::perturb_and_prepare(w, p->pair_F);
    for (std::size_t i = 0; i < ps.size(); ++i) ps.rho[i] = field(ps.x[i], ps.z[i]);
    const auto scheme = make_scheme(w.settings);
    scheme->prepare(w);   // sort, list, summation density (the surface test), Tait pressure
    scheme->compute_rates(w);
    w.find_neighbours(0.0);
    summation_density(w, CubicSpline(w.settings.h()), p->pair_F, [](std::uint32_t, double) {});
    return p;
}

// Fluid particles at least `margin` from every wall and from the surface (z = 0.3 m).
bool interior(const World& w, std::uint32_t i, double margin) {
    const ParticleStore& ps = w.ps;
    return ps.kind[i] == fluid && ps.x[i] > margin && ps.x[i] < 0.4 - margin && ps.z[i] > margin && ps.z[i] < 0.3 - margin;
}

}  // namespace

TEST_CASE("molteni: a sine perturbation decays at delta h c_s k^2, closer as k dr0 falls") {
    const double rho0 = 1000.0, eps = 1e-3;
    double last_error = 1.0;
    for (const double wavelength : {0.1, 0.2, 0.4}) {
        const double k = 2.0 * M_PI / wavelength;
        const auto p = diffusion_of("molteni", [&](double x, double) { return rho0 * (1.0 + eps * std::sin(k * x)); }, false,
                                    {"domain.tank=[0.8, 0.4]", "domain.fluid=[[0.0, 0.0, 0.8, 0.3]]"});
        const World& w = p->world;
        const ParticleStore& ps = w.ps;
        const double expected = w.settings.wcsph.delta * w.settings.h() * w.settings.sound_speed * k * k;
        double rate_sum = 0.0;
        int count = 0;
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            const double s = std::sin(k * ps.x[i]);
            if (!(interior(w, i, 3.0 * w.settings.h()) && ps.x[i] < 0.8 - 3.0 * w.settings.h()) || std::fabs(s) < 0.5)
                continue;
            rate_sum += -ps.drho[i] / (ps.rho[i] - rho0);   // D rho'/Dt = -rate rho'
            ++count;
        }
        const double rate = rate_sum / count, error = std::fabs(rate / expected - 1.0);
        MESSAGE("k dr0 = " << k * w.settings.domain.dr0 << ": decay rate " << rate << " 1/s, delta h c_s k^2 = " << expected
                           << ", relative error " << error);
        CHECK(count > 100);
        CHECK(error < last_error);
        last_error = error;
    }
    CHECK(last_error < 0.015);
}

TEST_CASE("antuono: zero on a linear density field to round-off, the renormalised gradient exact") {
    const double rho0 = 1000.0, a = 30.0, b = -70.0;   // kg/m^4
    for (const bool jitter : {false, true}) {
        CAPTURE(jitter);
        const auto p = diffusion_of("antuono", [&](double x, double z) { return rho0 + a * x + b * z; }, jitter);
        World& w = p->world;
        const ParticleStore& ps = w.ps;
        // Scale: the Molteni term of the same gradient over one spacing, delta h c_s |grad rho| / dr0.
        const double scale = w.settings.wcsph.delta * w.settings.h() * w.settings.sound_speed * std::hypot(a, b) / w.settings.domain.dr0;
        std::vector<double> grad_x, grad_z;
        renormalised_density_gradient(w, p->pair_F, grad_x, grad_z);
        double worst = 0.0, worst_gradient = 0.0;
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid) continue;
            worst = std::max(worst, std::fabs(ps.drho[i]) / scale);
            worst_gradient = std::max({worst_gradient, std::fabs(grad_x[i] - a) / std::hypot(a, b),
                                       std::fabs(grad_z[i] - b) / std::hypot(a, b)});
        }
        MESSAGE("largest |D rho/Dt| over delta h c_s |grad rho| / dr0: " << worst << "; gradient error " << worst_gradient);
        CHECK(worst < 1e-12);            // measured 2.7e-13, 4.9e-13
        CHECK(worst_gradient < 1e-12);   // measured 1.1e-13, 1.9e-13
    }
}

// Fourtakas' hydrostatic part is the Tait density of the pair's pressure difference taken
// about rho0, not about rho_i: on the exact hydrostatic field its pair difference is off at
// second order, rho0 g (H - z) / B (3 % at the floor here) of the first-order part, which
// cancels over a full support and is left over where the support is cut (floor, surface).
TEST_CASE("fourtakas: nearly zero on the hydrostatic density, where molteni is not") {
    const Settings s = test::load("hydrostatic.toml");
    const double rho0 = s.physics.rho0, g = 9.81, H = 0.3;
    const double B = rho0 * s.sound_speed * s.sound_speed / s.wcsph.gamma;
    const auto hydrostatic = [&](double, double z) { return rho0 * std::pow(1.0 + rho0 * g * (H - z) / B, 1.0 / s.wcsph.gamma); };
    double largest[2] = {0.0, 0.0}, largest_inside[2] = {0.0, 0.0};
    const char* names[2] = {"molteni", "fourtakas"};
    for (int v = 0; v < 2; ++v) {
        const auto p = diffusion_of(names[v], hydrostatic, false);
        const ParticleStore& ps = p->world.ps;
        for (std::uint32_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] != fluid) continue;
            largest[v] = std::max(largest[v], std::fabs(ps.drho[i]));
            if (interior(p->world, i, 2.0 * s.h())) largest_inside[v] = std::max(largest_inside[v], std::fabs(ps.drho[i]));
        }
    }
    // For scale: the hydrostatic density changes by rho0 g dr0 rho0 / (gamma B) per spacing.
    const double per_spacing = rho0 * g * s.domain.dr0 * rho0 / (s.wcsph.gamma * B);
    const double scale = s.wcsph.delta * s.h() * s.sound_speed * per_spacing / s.domain.dr0;
    MESSAGE("largest |D rho/Dt| over delta h c_s (d rho_H/dz) / dr0: molteni " << largest[0] / scale << " (inside "
            << largest_inside[0] / scale << "), fourtakas " << largest[1] / scale << " (inside " << largest_inside[1] / scale << ")");
    CHECK(largest[0] / scale > 45.0);      // truncated support at the floor and the surface: measured 93
    CHECK(largest[1] < 0.04 * largest[0]);
    CHECK(largest_inside[1] < 1.5e-4 * largest[0]);   // measured 6.9e-5
}

TEST_CASE("density diffusion needs the continuity density; ISPH is told it has no effect") {
    CHECK_THROWS_WITH_AS(test::load("hydrostatic.toml", {"wcsph.density_diffusion=molteni", "method.density=summation",
                                                         "domain.initial_pressure=zero"}),
                         doctest::Contains("wcsph.density_diffusion"), InputError);
    CHECK_THROWS_WITH_AS(test::load("hydrostatic.toml", {"wcsph.density_diffusion=moltenni"}),
                         doctest::Contains("expected one of \"none\""), InputError);
    CHECK_THROWS_WITH_AS(test::load("hydrostatic.toml", {"wcsph.density_diffusion=none", "wcsph.delta=0.2"}),
                         doctest::Contains("wcsph.delta"), InputError);
    const Settings s = test::load("hydrostatic.toml", {"wcsph.density_diffusion=fourtakas", "method.scheme=isph"});
    CHECK(std::any_of(s.notes.begin(), s.notes.end(), [](const std::string& n) { return n.find("no effect") != std::string::npos; }));
}
