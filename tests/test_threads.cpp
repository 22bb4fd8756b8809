// Thread-count invariance (after Cabana): the same 200-step dam break with
// 1 and with 2 threads ends with identical particles, bit for bit. The gather form
// makes this hold: every particle sums its neighbours in the same order whatever
// the thread count, and the only reductions that feed back (max speed, max
// acceleration) are exact. The same holds for ISPH and for mirror walls.
#include <doctest/doctest.h>

#include <omp.h>

#include "simulation.hpp"
#include "test_support.hpp"

using namespace wisp;

namespace {
ParticleStore run_steps(int threads, const std::vector<std::string>& overrides) {
    omp_set_num_threads(threads);
    Simulation sim(test::load("dambreak_wet.toml", overrides));
    for (int s = 0; s < 200; ++s) {
        sim.scheme().prepare(sim.world());
        sim.scheme().advance(sim.world(), 1.0);
    }
    return sim.world().ps;
}

void check_identical(const ParticleStore& a, const ParticleStore& b) {
    REQUIRE(a.size() == b.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const std::uint32_t i = a.index_of_id[k], j = b.index_of_id[k];
        differ += a.x[i] != b.x[j] || a.z[i] != b.z[j] || a.ux[i] != b.ux[j] || a.uz[i] != b.uz[j] ||
                  a.rho[i] != b.rho[j] || a.p[i] != b.p[j];
    }
    CHECK(differ == 0);
}
}  // namespace

TEST_CASE("200-step dam break: 1 and 2 threads give identical particles (summation, artificial viscosity)") {
    const std::vector<std::string> o = {"domain.dr0=0.01"};
    check_identical(run_steps(1, o), run_steps(2, o));
}

TEST_CASE("200-step dam break: 1 and 2 threads give identical particles (continuity, laminar, Wendland)") {
    const std::vector<std::string> o = {"domain.dr0=0.01", "method.density=continuity", "viscosity.model=laminar",
                                        "method.kernel=wendland", "method.h_factor=1.5"};
    const ParticleStore a = run_steps(1, o), b = run_steps(2, o);
    check_identical(a, b);
    // The run moved: the comparison is not between two resting states.
    double max_speed = 0;
    for (std::size_t i = 0; i < a.size(); ++i) max_speed = std::max(max_speed, std::hypot(a.ux[i], a.uz[i]));
    CHECK(max_speed > 0.05);
}

// ISPH: the assembly joins its blocks in row order and sorts each row's entries, and hypre
// runs on one rank, so the pressure (and all that follows) is the same for any thread count.
TEST_CASE("200-step ISPH dam break: 1 and 2 threads give identical particles (hypre Jacobi; Eigen; mirror walls)") {
    for (const std::vector<std::string>& o : std::vector<std::vector<std::string>>{
             {"domain.dr0=0.01", "method.scheme=isph"},
             {"domain.dr0=0.01", "method.scheme=isph", "isph.solver=eigen-bicgstab", "isph.variant=di"},
             {"domain.dr0=0.01", "method.scheme=isph", "boundary.treatment=mirror"},
             {"domain.dr0=0.01", "boundary.treatment=mirror"}}) {
        CAPTURE(o.size());
        check_identical(run_steps(1, o), run_steps(2, o));
    }
}
