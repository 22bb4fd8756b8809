// Kernel gradient correction (Eq. 19): with L_i from the production pass, the gradient
// of any linear field is exact to rounding on a randomly perturbed lattice, next to the
// free surface as well as inside; without it, it is not. In ISPH the same holds for the
// divergence of the PPE's right-hand side, and for the pressure gradient on the free
// surface (isph.surface_correction).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "documented_figures.hpp"
#include "isph.hpp"
#include "kernel_cubic.hpp"
#include "pressure_poisson.hpp"
#include "test_support.hpp"

using namespace wisp;

TEST_CASE("the corrected gradient of a linear field is exact to 1e-10, also at the free surface") {
    World w(test::load("hydrostatic.toml"));
    ParticleStore& ps = w.ps;
    PairFactors pair_F;
    test::perturb_and_prepare(w, pair_F);

    auto f = [](double x, double z) { return 3.0 * x - 2.0 * z + 1.0; };
    double worst_corrected = 0.0, worst_plain_surface = 0.0;
    std::size_t checked = 0, surface_checked = 0, fallbacks = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid) continue;
        const bool identity = ps.L_xx[i] == 1.0 && ps.L_xz[i] == 0.0 && ps.L_zx[i] == 0.0 && ps.L_zz[i] == 1.0;
        if (identity) {
            ++fallbacks;
            continue;
        }
        double gx = 0, gz = 0, px = 0, pz = 0;
        for (std::uint32_t k = w.neighbours.begin(i); k < w.neighbours.end(i); ++k) {
            const std::uint32_t j = w.neighbours.data()[k];
            const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
            const double vdf = ps.mass[j] / ps.rho[j] * (f(ps.x[j], ps.z[j]) - f(ps.x[i], ps.z[i])) * pair_F[k];
            gx += vdf * (ps.L_xx[i] * dx + ps.L_xz[i] * dz);
            gz += vdf * (ps.L_zx[i] * dx + ps.L_zz[i] * dz);
            px += vdf * dx, pz += vdf * dz;
        }
        worst_corrected = std::max(worst_corrected, std::hypot(gx - 3.0, gz + 2.0) / std::hypot(3.0, 2.0));
        if (ps.surface[i]) {
            worst_plain_surface = std::max(worst_plain_surface, std::hypot(px - 3.0, pz + 2.0) / std::hypot(3.0, 2.0));
            ++surface_checked;
        }
        ++checked;
    }
    MESSAGE(checked << " particles (" << surface_checked << " on the free surface), " << fallbacks
                    << " identity fallbacks; worst relative error " << worst_corrected
                    << " corrected, " << worst_plain_surface << " uncorrected on the surface");
    CHECK(checked + fallbacks == w.fluid_count);
    CHECK(surface_checked >= 30);
    CHECK(fallbacks == 0);
    CHECK(worst_corrected < 1e-13);   // measured 4.7e-15
    CHECK(worst_plain_surface > 0.19);   // measured 0.38
}

// ISPH: the divergence of the PPE's right-hand side (Eq. 16) with L_i from ISPH's volumes
// m_j / rho0 is exact for a linear velocity field, next to the free surface too.
TEST_CASE("ISPH: the corrected divergence in the PPE assembly is exact for a linear velocity field") {
    World w(test::load("hydrostatic.toml", {"method.scheme=isph"}));
    ParticleStore& ps = w.ps;
    PairFactors pair_F;
    test::perturb_and_prepare(w, pair_F);
    const double rho0 = w.settings.physics.rho0, dt = 1e-3, dr0 = w.settings.domain.dr0, reach = 2.0 * w.settings.h();
    compute_kernel_correction(w, pair_F, [&](std::uint32_t j) { return ps.mass[j] / rho0; });
    for (std::size_t i = 0; i < ps.size(); ++i) ps.ux[i] = ps.x[i], ps.uz[i] = ps.z[i];   // div u = 2
    // Walls are at rest in the assembly, so only rows whose support holds fluid alone are exact.
    auto clear_of_walls = [&](std::size_t i) { return ps.x[i] > reach + dr0 && ps.x[i] < 0.4 - reach - dr0 && ps.z[i] > reach + dr0; };
    for (const bool corrected : {true, false}) {
        PressurePoisson ppe;
        LinearSystem system;
        if (corrected) ppe.assemble<true>(w, pair_F, rho0, 1e-6, dt, nullptr, system);
        else ppe.assemble<false>(w, pair_F, rho0, 1e-6, dt, nullptr, system);
        double worst = 0, worst_near_surface = 0;
        int row = -1, near_surface = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (ps.kind[i] == dummy) continue;
            ++row;
            if (ps.kind[i] != fluid || ps.surface[i] || !clear_of_walls(i)) continue;
            const double err = std::fabs(-system.rhs[row] * dt - 2.0) / 2.0;   // rhs = -div(u*) / dt
            worst = std::max(worst, err);
            if (ps.z[i] > 0.3 - reach) worst_near_surface = std::max(worst_near_surface, err), ++near_surface;
        }
        MESSAGE(std::string(corrected ? "corrected" : "plain") << ": largest relative divergence error " << worst << ", within 2h of the surface "
                                                     << worst_near_surface << " (" << near_surface << " rows)");
        CHECK(near_surface > 20);
        if (corrected) CHECK(worst < 1e-13);   // measured 4.8e-16
        else CHECK(worst_near_surface > 0.18);   // measured 0.356
    }
}

namespace {
// ISPH's still tank with its fluid jittered (test_support.hpp) and prepared: the lists,
// kernel values and flags that a step's pressure gradient reads.
struct JitteredIsphTank {
    Settings settings;
    World world;
    Isph<CubicSpline, ViscosityModel::artificial> isph;
    explicit JitteredIsphTank(const std::vector<std::string>& overrides)
        : settings(test::load("hydrostatic.toml", overrides)), world(settings), isph(settings) {
        PairFactors unused;
        test::perturb_and_prepare(world, unused);
        isph.prepare(world);
    }
};
}  // namespace

// ISPH: on a free-surface particle (P_i = 0) the kernel-corrected pressure gradient is
// exact for a linear pressure; without isph.surface_correction it is not.
TEST_CASE("ISPH: the free-surface pressure gradient is exact for a linear pressure with isph.surface_correction") {
    for (const bool on : {true, false}) {
        JitteredIsphTank tank({"method.scheme=isph", on ? "isph.surface_correction=true" : "isph.surface_correction=false"});
        const Settings& s = tank.settings;
        World& w = tank.world;
        const auto& isph = tank.isph;
        ParticleStore& ps = w.ps;
        const double ax = 3000.0, az = -9810.0, rho0 = s.physics.rho0;
        double worst = 0;
        int checked = 0;
        for (std::size_t i = 0; i < ps.size() && checked < 40; ++i) {
            if (ps.kind[i] != fluid || !ps.surface[i] || ps.x[i] < 0.05 || ps.x[i] > 0.35) continue;
            for (std::size_t j = 0; j < ps.size(); ++j) ps.p[j] = ax * (ps.x[j] - ps.x[i]) + az * (ps.z[j] - ps.z[i]);
            const auto [gx, gz] = isph.pressure_gradient(w, static_cast<std::uint32_t>(i));
            worst = std::max(worst, std::hypot(gx - ax / rho0, gz - az / rho0) / std::hypot(ax / rho0, az / rho0));
            ++checked;
        }
        MESSAGE("surface correction " << std::string(on ? "on" : "off") << ": largest relative error " << worst << " over " << checked
                                      << " surface particles");
        CHECK(checked == 40);
        if (on) CHECK(worst < 1e-13);   // measured 3.7e-16
        else CHECK(worst > 0.28);   // measured 0.555
    }
}

// ISPH, isph.surface_laplacian: on the still tank's lattice, the hydrostatic pressure
// P = rho0 g (H_top - z) (zero on the flagged top row, so the dropped columns hold its true
// value) solves the PPE rows of the rows beneath the surface exactly with "consistent", and
// not with "brookshaw", whose cut-off support reads a linear field as a source.
TEST_CASE("ISPH: the consistent PPE rows near the free surface are zero on a hydrostatic pressure") {
    World w(test::load("hydrostatic.toml", {"method.scheme=isph"}));
    ParticleStore& ps = w.ps;
    PairFactors pair_F;
    test::perturb_and_prepare(w, pair_F, 0.0);
    const double rho0 = w.settings.physics.rho0, dr0 = w.settings.domain.dr0, reach = 2.0 * w.settings.h();
    double top = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) top = std::max(top, ps.z[i]);
    auto pressure = [&](std::size_t i) { return rho0 * 9.81 * (top - ps.z[i]); };
    auto clear_of_walls = [&](std::size_t i) { return ps.x[i] > reach + dr0 && ps.x[i] < 0.4 - reach - dr0; };
    for (const bool consistent : {true, false}) {
        PressurePoisson ppe;
        LinearSystem system;
        if (consistent) ppe.assemble<false, true>(w, pair_F, rho0, 1e-6, 1e-3, nullptr, system);
        else ppe.assemble<false, false>(w, pair_F, rho0, 1e-6, 1e-3, nullptr, system);
        std::vector<double> p_of_row;
        std::vector<std::size_t> particle_of_row;
        for (std::size_t i = 0; i < ps.size(); ++i)
            if (ps.kind[i] != dummy) p_of_row.push_back(pressure(i)), particle_of_row.push_back(i);
        double worst = 0.0;
        int rows = 0;
        for (std::size_t row = 0; row < p_of_row.size(); ++row) {
            const std::size_t i = particle_of_row[row];
            if (ps.kind[i] != fluid || ps.surface[i] || !clear_of_walls(i) || ps.z[i] < top - reach) continue;
            double ap = 0.0, scale = 0.0;   // (A P)_i and the size of its terms
            for (int k = system.row_start[row]; k < system.row_start[row + 1]; ++k) {
                ap += system.value[k] * p_of_row[system.col[k]];
                scale += std::fabs(system.value[k] * p_of_row[system.col[k]]);
            }
            worst = std::max(worst, std::fabs(ap) / scale);
            ++rows;
        }
        MESSAGE(std::string(consistent ? "consistent" : "brookshaw") << ": " << rows << " rows within 2h of the surface, largest |A P| / sum |A_ij P_j| " << worst);
        CHECK(rows >= 40);
        if (consistent) CHECK(worst < 1e-13);   // measured 2.0e-16
        else CHECK(worst > 5e-3);   // measured 0.0101
    }
}

// isph.pressure_gradient = "difference": (1 / rho0) L_i sum_j V_j (P_j - P_i) grad W. On a
// jittered still tank (walls, dummies and the free surface in the supports) it is exact for
// a linear pressure at every fluid particle whose moment matrix is regular, the surface and
// the rows beside the walls included; a uniform pressure gives no force at all.
TEST_CASE("ISPH's difference pressure gradient: exact for a linear pressure everywhere, zero for a uniform one") {
    JitteredIsphTank tank({"method.scheme=isph", "isph.pressure_gradient=difference"});
    const Settings& s = tank.settings;
    World& w = tank.world;
    const auto& isph = tank.isph;
    ParticleStore& ps = w.ps;
    const double ax = 3000.0, az = -9810.0, rho0 = s.physics.rho0, scale = std::hypot(ax, az) / rho0;
    for (std::size_t j = 0; j < ps.size(); ++j) ps.p[j] = 5.0e4 + ax * ps.x[j] + az * ps.z[j];
    double worst = 0, worst_surface = 0, worst_wall_side = 0;
    std::size_t checked = 0, surface = 0, wall_side = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid) continue;
        const auto [gx, gz] = isph.pressure_gradient(w, static_cast<std::uint32_t>(i));
        const double err = std::hypot(gx - ax / rho0, gz - az / rho0) / scale;
        worst = std::max(worst, err), ++checked;
        if (ps.surface[i]) worst_surface = std::max(worst_surface, err), ++surface;
        if (ps.x[i] < 0.02 || ps.x[i] > 0.38 || ps.z[i] < 0.02) worst_wall_side = std::max(worst_wall_side, err), ++wall_side;
    }
    MESSAGE("difference form, linear pressure: largest relative error " << worst << " over " << checked << " fluid particles ("
            << worst_surface << " over " << surface << " on the surface, " << worst_wall_side << " over " << wall_side
            << " within 2 dr0 of a wall)");
    CHECK(checked > 1000);
    CHECK(surface > 30);
    CHECK(wall_side > 100);
    CHECK(worst < 2e-13);   // measured 7.0e-14: P_j - P_i of P about 5e4 Pa loses digits
    for (std::size_t j = 0; j < ps.size(); ++j) ps.p[j] = -2.0e4;   // a uniform tension
    double largest = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) {
            const auto [gx, gz] = isph.pressure_gradient(w, static_cast<std::uint32_t>(i));
            largest = std::max(largest, std::hypot(gx, gz));
        }
    CHECK(largest == 0.0);   // every P_j - P_i is exactly 0
    // The symmetric form (Eq. 15) turns the same uniform tension into forces wherever the
    // support is cut: that is what pulls particles together under tension.
    Isph<CubicSpline, ViscosityModel::artificial> symmetric(test::load("hydrostatic.toml", {"method.scheme=isph"}));
    symmetric.prepare(w);   // its own kernel values over the same particles
    for (std::size_t j = 0; j < ps.size(); ++j) ps.p[j] = -2.0e4;
    double largest_symmetric = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) {
            const auto [gx, gz] = symmetric.pressure_gradient(w, static_cast<std::uint32_t>(i));
            largest_symmetric = std::max(largest_symmetric, std::hypot(gx, gz));
        }
    MESSAGE("a uniform P = -2e4 Pa: largest |grad P / rho| " << largest << " (difference), " << largest_symmetric << " m/s^2 (symmetric)");
    CHECK(largest_symmetric > 10.0);
}

// What the difference form costs: it does not conserve momentum pair by pair. On a jittered
// drop (no walls, no gravity) with a pressure that is not linear, sum_i m_i (grad P / rho)_i
// is a share of sum_i m_i |grad P / rho|_i that the symmetric form keeps at round-off
// (without its Eq. 19 on the surface, which breaks the pairs' symmetry there too).
TEST_CASE("ISPH's difference pressure gradient does not conserve momentum; the symmetric one does") {
    double share[2];
    for (const bool difference : {false, true}) {
        const Settings s = test::load("elliptical_drop.toml", {"method.scheme=isph", "domain.dr0=0.1",
                                                               difference ? "isph.pressure_gradient=difference"
                                                                          : "isph.surface_correction=false"});
        World w(s);
        ParticleStore& ps = w.ps;
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> jitter(-0.02, 0.02);
        for (std::size_t i = 0; i < ps.size(); ++i) ps.x[i] += jitter(rng), ps.z[i] += jitter(rng);
        Isph<CubicSpline, ViscosityModel::laminar> isph(s);
        isph.prepare(w);
        for (std::size_t j = 0; j < ps.size(); ++j) ps.p[j] = 1000.0 * (1.0 - ps.x[j] * ps.x[j] - ps.z[j] * ps.z[j]);
        double px = 0, pz = 0, sum = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            const auto [gx, gz] = isph.pressure_gradient(w, static_cast<std::uint32_t>(i));
            px += ps.mass[i] * gx, pz += ps.mass[i] * gz, sum += ps.mass[i] * std::hypot(gx, gz);
        }
        share[difference] = std::hypot(px, pz) / sum;
    }
    MESSAGE("|sum m grad P / rho| / sum m |grad P / rho|: symmetric " << share[0] << ", difference " << share[1]);
    CHECK(share[0] < 1e-14);
    test::figure("isph_gradient.difference_momentum", 100 * share[1]);
}
