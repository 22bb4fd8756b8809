#pragma once
// Shared helpers of the tests: lattices, and cases loaded from the project's cases/.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <random>

#include "case_file.hpp"
#include "density_pass.hpp"
#include "kernel_correction.hpp"
#include "kernel_cubic.hpp"
#include "simulation.hpp"
#include "world.hpp"

namespace wisp::test {

inline std::string case_path(const std::string& name) { return std::string(WISP_SOURCE_DIR) + "/cases/" + name; }

// A file in the build folder's scratch directory: tests leave nothing in /tmp.
inline std::string scratch_path(const std::string& name) { return std::string(WISP_TEST_SCRATCH) + "/" + name; }

inline Settings load(const std::string& name, const std::vector<std::string>& overrides = {}) {
    return load_case(case_path(name), overrides);
}

// Points of a square lattice of spacing dr0 around the origin, (2n+1)^2 of them;
// the origin is index 0.
struct Lattice {
    std::vector<double> x, z;
};

inline Lattice square_lattice(double dr0, int n) {
    Lattice l;
    l.x.push_back(0.0);
    l.z.push_back(0.0);
    for (int i = -n; i <= n; ++i)
        for (int k = -n; k <= n; ++k)
            if (i || k) l.x.push_back(i * dr0), l.z.push_back(k * dr0);
    return l;
}

// Jitters the fluid of `w` by up to 0.2 dr0 (seeded), then runs the production passes
// a scheme runs before its forces: sort, neighbour list, summation density (into rho),
// free-surface flags, dummies, kernel correction. pair_F receives (1/r) dW/dr per entry.
inline void perturb_and_prepare(World& w, PairFactors& pair_F, double jitter_dr0 = 0.2) {
    ParticleStore& ps = w.ps;
    const double dr0 = w.settings.domain.dr0;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> jitter(-jitter_dr0 * dr0, jitter_dr0 * dr0);
    for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.kind[i] == fluid) ps.x[i] += jitter(rng), ps.z[i] += jitter(rng);
    w.sort();
    w.find_neighbours(0.0);
    const CubicSpline kernel(w.settings.h());
    summation_density(w, kernel, pair_F, [&](std::uint32_t i, double sum) {
        ps.rho[i] = sum;
        ps.surface[i] = sum < w.settings.method.surface_beta * w.settings.physics.rho0;
    });
    copy_to_dummies(w);
    compute_kernel_correction(w, pair_F);
}

// Still water of the hydrostatic case (0.3 m deep in a 0.4 m tank): the RMS of
// P - rho0 g (H - z) more than 3 dr0 below the surface, over rho0 g H, and the fluid
// particles outside the tank.
struct Profile {
    double rms = 0;               // RMS of P - rho0 g (H - z) below H - 3 dr0, over rho0 g H
    std::size_t count = 0, outside = 0;
};

inline Profile hydrostatic_profile(const ParticleStore& ps, const Settings& s) {
    const double H = 0.3, dr0 = s.domain.dr0, g = 9.81, rho0 = s.physics.rho0;
    Profile r;
    double sum2 = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid) continue;
        r.outside += !(ps.x[i] > 0.0 && ps.x[i] < 0.4 && ps.z[i] > 0.0);
        if (ps.z[i] > H - 3.0 * dr0) continue;
        const double err = ps.p[i] - rho0 * g * (H - ps.z[i]);
        sum2 += err * err;
        ++r.count;
    }
    r.rms = std::sqrt(sum2 / r.count) / (rho0 * g * H);
    return r;
}

inline double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// ISPH's still water, settled: one instant meets the one-step kicks of surface flags that
// flip, so its figures are medians over instants. Runs `sim` to t = 0.75, 0.775, ..., 1 s
// (11 instants), calls measure() at each, and returns the last run's summary.
template <class Measure>
RunSummary run_to_settled_instants(Simulation& sim, Measure&& measure) {
    RunSummary r;
    for (int k = 0; k <= 10; ++k) {
        sim.world().settings.time.t_end = 0.75 + 0.025 * k;
        r = sim.run(nullptr, false);
        CHECK(r.status == "completed");
        measure();
    }
    return r;
}

}  // namespace wisp::test
