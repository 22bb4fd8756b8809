// Smagorinsky turbulence (docs/method.md section 1) and the modified surface viscosity
// (Eq. 22) through the production pass, on a perturbed lattice with the kernel
// correction on (so that linear velocity fields have exact gradients).
#include <doctest/doctest.h>

#include <cmath>

#include "effective_viscosity.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
World prepared(const std::vector<std::string>& overrides, PairFactors& pair_F) {
    std::vector<std::string> o = {"viscosity.model=laminar", "corrections.kernel_gradient=true"};
    o.insert(o.end(), overrides.begin(), overrides.end());
    World w(test::load("hydrostatic.toml", o));
    test::perturb_and_prepare(w, pair_F);
    return w;
}

// A fluid particle whose support holds no wall particle (walls stay at rest, so only
// these see a linear velocity field in full); the tank of hydrostatic.toml is 0.4 m long.
bool clear_of_walls(const World& w, std::size_t i) {
    const double reach = 2.0 * w.settings.h();
    return w.ps.kind[i] == fluid && w.ps.x[i] > reach && w.ps.x[i] < 0.4 - reach && w.ps.z[i] > reach;
}

template <class Velocity>
void set_velocity(World& w, Velocity&& u) {
    for (std::size_t i = 0; i < w.ps.size(); ++i)
        if (w.ps.kind[i] == fluid) u(w.ps.x[i], w.ps.z[i], w.ps.ux[i], w.ps.uz[i]);
}
}  // namespace

TEST_CASE("|S| = sqrt(2 S_ab S_ab): zero for a rigid rotation, the shear rate for a simple shear") {
    CHECK(strain_rate({0.0, -3.0, 3.0, 0.0}) == 0.0);
    CHECK(strain_rate({0.0, 5.0, 0.0, 0.0}) == doctest::Approx(5.0).epsilon(1e-15));
    CHECK(strain_rate({2.0, 0.0, 0.0, -2.0}) == doctest::Approx(4.0).epsilon(1e-15));   // sqrt(2 (2^2 + 2^2))
}

TEST_CASE("Smagorinsky: nu_T = 0 for a rigid rotation, (cs dr0)^2 gamma for a shear u = (gamma z, 0)") {
    PairFactors pair_F;
    World w = prepared({"viscosity.turbulence=smagorinsky"}, pair_F);
    const double omega = 2.0, gamma = 3.0, cs = w.settings.viscosity.cs, dr0 = w.settings.domain.dr0;
    set_velocity(w, [&](double x, double z, double& ux, double& uz) { ux = -omega * (z - 0.15), uz = omega * (x - 0.2); });
    compute_extra_viscosity<true>(w, pair_F);
    double worst_rotation = 0;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < w.ps.size(); ++i)
        if (clear_of_walls(w, i)) worst_rotation = std::max(worst_rotation, std::fabs(w.ps.nu_extra[i])), ++checked;
    set_velocity(w, [&](double, double z, double& ux, double& uz) { ux = gamma * z, uz = 0.0; });
    compute_extra_viscosity<true>(w, pair_F);
    const double expected = cs * dr0 * cs * dr0 * gamma;
    double worst_shear = 0;
    for (std::size_t i = 0; i < w.ps.size(); ++i)
        if (clear_of_walls(w, i)) worst_shear = std::max(worst_shear, std::fabs(w.ps.nu_extra[i] - expected) / expected);
    MESSAGE(checked << " particles: rotation nu_T up to " << worst_rotation << " m^2/s, shear relative error " << worst_shear);
    CHECK(checked > 500);
    CHECK(worst_rotation < 1e-10 * expected);
    CHECK(worst_shear < 1e-13);   // measured 2.7e-15
}

TEST_CASE("surface viscosity: nothing on a uniform flow; alpha_s dr0^2 (|u| / U_max) |div u| on a diverging one") {
    PairFactors pair_F;
    World w = prepared({"viscosity.surface=true", "viscosity.alpha_s=1.5"}, pair_F);
    ParticleStore& ps = w.ps;
    const double dr0 = w.settings.domain.dr0, alpha_s = 1.5, a = 4.0;
    set_velocity(w, [&](double, double, double& ux, double& uz) { ux = 0.7, uz = -0.2; });
    compute_extra_viscosity<true>(w, pair_F);
    double worst_uniform = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (clear_of_walls(w, i)) worst_uniform = std::max(worst_uniform, std::fabs(ps.nu_extra[i]));
    CHECK(worst_uniform < 1e-14);

    set_velocity(w, [&](double x, double z, double& ux, double& uz) { ux = a * (x - 0.2), uz = a * (z - 0.1); });
    compute_extra_viscosity<true>(w, pair_F);
    double u_max = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) u_max = std::max(u_max, std::hypot(ps.ux[i], ps.uz[i]));
    std::size_t surface = 0;
    double worst = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (!clear_of_walls(w, i)) continue;
        const double expected = ps.surface[i] ? alpha_s * dr0 * dr0 * std::hypot(ps.ux[i], ps.uz[i]) / u_max * 2.0 * a : 0.0;
        worst = std::max(worst, std::fabs(ps.nu_extra[i] - expected) / (alpha_s * dr0 * dr0 * 2.0 * a));
        surface += ps.surface[i];
    }
    MESSAGE(surface << " surface particles; worst error relative to alpha_s dr0^2 |div u|: " << worst);
    CHECK(surface >= 20);
    CHECK(worst < 1e-13);   // measured 1.8e-16
}
