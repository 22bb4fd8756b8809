#pragma once
// The summation-density pass shared by the schemes (Eq. 13): for every fluid and wall
// particle, rho_sum = sum_j m_j W_ij over its neighbour list, and on the way the
// kernel gradient factor F = (1/r) dW/dr of every list entry, kept for the passes
// that follow at the same positions.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "cell_grid.hpp"
#include "pair_terms.hpp"
#include "world.hpp"

namespace wisp {

inline constexpr std::uint32_t neighbour_chunk = 32;   // neighbours per vectorised batch
static_assert(neighbour_chunk % pair_lanes == 0);

// The WCSPH force pass computes a batch's pairs up to padded_count(count), a whole number
// of vectors, so that the compiler emits no scalar remainder loop (a profile put a sixth
// of that pass in it: 25 neighbours are 3 vectors and a lone pair); the lanes past count
// hold copies of lane 0 (pad_lanes), finite, and are never summed. The density pass, which
// writes each pair's factors into the list's arrays, does not: through a local buffer the
// padding cost more than it saved (perf/README.md).
inline std::uint32_t padded_count(std::uint32_t count) { return (count + pair_lanes - 1) & ~(pair_lanes - 1); }

template <class... Lanes>
inline void pad_lanes(std::uint32_t count, std::uint32_t padded, Lanes*... buffers) {
    for (std::uint32_t c = count; c < padded; ++c) ((buffers[c] = buffers[0]), ...);
}

// W(0) as the density pass rounds each pair's W: the term of i itself in the sums of W
// over its neighbours, which the list leaves out (neighbour_list.hpp).
template <class Kernel>
float self_W(const Kernel& kernel) { return kernel.W_and_F(0.0f).W; }

// Calls finish(i, rho_sum_i) for each fluid and wall particle, on its owning thread.
// With pair_W, also keeps W per list entry (the tensile correction needs it).
// Targets are fluid and wall particles, or fluid alone with last_target = fluid.
// With div_r, also the divergence of position (Lee et al. 2008) of each target,
// div r_i = -sum_j V_j r_ij . grad_i W_ij with V_j = m_j / rho0 (1.98 inside a lattice at
// h = 1.2 dr0, 2 in the continuum), written before finish(i, ...) is called.
template <class Kernel, class Finish>
void summation_density(World& w, const Kernel& kernel, PairFactors& pair_F, Finish&& finish,
                       PairFactors* pair_W = nullptr, Kind last_target = wall, std::vector<double>* div_r = nullptr) {
    const ParticleStore& ps = w.ps;
    const std::uint32_t* nbr = w.neighbours.data();
    pair_F.resize(w.neighbours.pair_count());   // already so where the list build wrote distances into it
    float* F_all = pair_F.data();
    if (pair_W) pair_W->resize(w.neighbours.pair_count());
    float* W_all = pair_W ? pair_W->data() : nullptr;
    if (div_r) div_r->resize(ps.size());
    double* div_out = div_r ? div_r->data() : nullptr;
    const double inv_rho0 = 1.0 / w.settings.physics.rho0;
    // With one mass for every particle it is a constant of the pass, not gathered. Right
    // after a list build that wrote the squared distances into pair_F (NeighbourList::build),
    // they are read there rather than made from gathered positions (not with div_r, which
    // takes r^2 in double).
    const double common_mass = w.common_mass();
    const double W_self = self_W(kernel);
    const bool distances_listed = !div_out && w.neighbours.holds_distances(pair_F);
    w.neighbours.distances_taken();
    const auto pass = [&](auto uniform_mass, auto distances_in_list) {
        constexpr bool uniform = decltype(uniform_mass)::value, listed = decltype(distances_in_list)::value;
        for_each_particle(w.grid, fluid, last_target, [&](std::uint32_t i) {
            [[maybe_unused]] const double xi = ps.x[i], zi = ps.z[i];
            double sum = pair::density(uniform ? common_mass : ps.mass[i], W_self), div = 0.0;   // i's own term first
            // Gather the neighbours' values into small contiguous buffers, then evaluate the
            // kernel over them in a loop the compiler vectorises (sqrt and division dominate).
            double r2[neighbour_chunk], m[neighbour_chunk], term[neighbour_chunk], div_term[neighbour_chunk];
            for (std::uint32_t k0 = w.neighbours.begin(i), e = w.neighbours.end(i); k0 < e; k0 += neighbour_chunk) {
                const std::uint32_t count = std::min<std::uint32_t>(neighbour_chunk, e - k0);
                if constexpr (listed)
                    for (std::uint32_t c = 0; c < count; ++c) r2[c] = F_all[k0 + c];
                for (std::uint32_t c = 0; c < count; ++c) {
                    const std::uint32_t j = nbr[k0 + c];
                    if constexpr (!listed) {
                        const double dx = xi - ps.x[j], dz = zi - ps.z[j];
                        r2[c] = dx * dx + dz * dz;
                    }
                    if constexpr (!uniform) m[c] = ps.mass[j];
                }
                float* F_out = F_all + k0;
                for (std::uint32_t c = 0; c < count; ++c) {
                    const KernelValues<float> k = kernel.W_and_F(std::sqrt(static_cast<float>(r2[c])));
                    const double m_j = uniform ? common_mass : m[c];
                    term[c] = pair::density(m_j, k.W);
                    F_out[c] = k.F;
                    if (W_all) W_all[k0 + c] = k.W;   // loop-invariant tests: the compiler unswitches them
                    if (div_out) div_term[c] = -m_j * k.F * r2[c];
                }
                for (std::uint32_t c = 0; c < count; ++c) sum += term[c];   // in order: the same sum for any thread count
                if (div_out)
                    for (std::uint32_t c = 0; c < count; ++c) div += div_term[c];
            }
            if (div_out) div_out[i] = div * inv_rho0;
            finish(i, sum);
        });
    };
    const auto choose_distances = [&](auto uniform_mass) {
        if (distances_listed) pass(uniform_mass, std::true_type{});
        else pass(uniform_mass, std::false_type{});
    };
    if (common_mass > 0) choose_distances(std::true_type{});
    else choose_distances(std::false_type{});
}

// The free-surface test of method.surface_detection: Eq. 24, rho_sum < beta rho0
// ("density"), or div r < threshold ("divergence", Lee et al. 2008).
struct FreeSurfaceTest {
    bool by_divergence;
    double beta_rho0, threshold;
    explicit FreeSurfaceTest(const Settings& s)
        : by_divergence(s.method.surface_detection == SurfaceDetection::divergence),
          beta_rho0(s.method.surface_beta * s.physics.rho0), threshold(s.method.surface_div_threshold) {}
    // The divergence of position to compute in the density pass (ps.div_r), or none.
    std::vector<double>* divergence_output(ParticleStore& ps) const { return by_divergence ? &ps.div_r : nullptr; }
    bool operator()(const ParticleStore& ps, std::uint32_t i, double rho_sum) const {
        return by_divergence ? ps.div_r[i] < threshold : rho_sum < beta_rho0;
    }
};

// ISPH's density pass: the summation density into ps.rho (Eq. 13, the result files' rho)
// and the free-surface flags. A function of the kernel alone, so that the compiler makes it
// once per kernel, not once per variant of the scheme (scheme_dispatch.cpp).
template <class Kernel>
void density_and_surface(World& w, const Kernel& kernel, PairFactors& pair_F, PairFactors* pair_W, Kind last_target,
                         const FreeSurfaceTest& surface_test) {
    ParticleStore& ps = w.ps;
    summation_density(w, kernel, pair_F, [&](std::uint32_t i, double sum) {
        ps.rho[i] = sum;
        ps.surface[i] = surface_test(ps, i, sum);
    }, pair_W, last_target, surface_test.divergence_output(ps));
}

// Dummy particles copy density and pressure from their wall particle (docs/method.md section 9),
// the pressure plus the hydrostatic offset with boundary.dummy_pressure = "hydrostatic".
inline void copy_to_dummies(World& w) {
    ParticleStore& ps = w.ps;
    const double gravity_scale = w.gravity_scale();
    for_each_particle_of_all_ranks(w.grid, dummy, dummy, [&](std::uint32_t i) {   // the walls' shared
        const std::uint32_t a = ps.index_of_id[ps.anchor[i]];
        ps.rho[i] = ps.rho[a];
        ps.p[i] = ps.p[a] + w.dummy_offset(i, a, gravity_scale);
        ps.p_rho2[i] = ps.p[i] / (ps.rho[i] * ps.rho[i]);
    });
}

}  // namespace wisp
