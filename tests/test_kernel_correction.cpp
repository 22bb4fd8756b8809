// Kernel gradient correction (Eq. 19): with L_i from the production pass, the gradient
// of any linear field is exact to rounding on a randomly perturbed lattice, next to the
// free surface as well as inside; without it, it is not.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>

#include "test_support.hpp"

using namespace wisp;

TEST_CASE("the corrected gradient of a linear field is exact to 1e-10, also at the free surface") {
    World w(test::load("hydrostatic.toml"));
    ParticleStore& ps = w.ps;
    std::vector<double> pair_F;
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
    CHECK(worst_corrected < 1e-10);
    CHECK(worst_plain_surface > 0.1);
}
