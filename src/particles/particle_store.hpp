#pragma once
// Structure-of-arrays particle store (docs/design.md "Data"). One flat array per field.
// The state fields - everything that lives from one step to the next - are listed
// once, in for_each_state_field(); the reorder walks that list, so a field added
// to it can never be left unsorted. Scratch fields are recomputed inside a step
// and are only resized.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wisp {

// spilled: fluid that went over the top of a side wall and so left the tank; massless and
// at rest from then on (World::spill_over_walls), it takes part in nothing.
enum Kind : std::uint8_t { fluid = 0, wall = 1, dummy = 2, spilled = 3 };
inline constexpr int kind_count = 4;

struct ParticleStore {
    // State, reordered every step.
    std::vector<double> x, z;        // m
    std::vector<double> ux, uz;      // m/s
    std::vector<double> rho;         // kg/m^3 (summation or integrated, per method.density)
    std::vector<double> p;           // Pa
    std::vector<double> mass;        // kg (per unit depth)
    std::vector<std::uint8_t> kind;     // Kind
    std::vector<std::uint8_t> surface;  // 1 where rho_sum < beta rho0 (Eq. 24)
    std::vector<std::uint32_t> id;      // stable identity across reorders and frames
    std::vector<std::uint32_t> anchor;  // dummy: id of the nearest wall particle; others: own id

    // Scratch, valid only inside a step. ax, az, ux_n, uz_n and p_rho2 every run uses; the
    // others only some options use, and they hold memory only once the pass that writes
    // them has called use() on them (a run that never needs one never allocates it).
    std::vector<double> ax, az;        // acceleration
    std::vector<double> drho;          // D rho / Dt (continuity)
    std::vector<double> ux_n, uz_n, rho_n;  // state at the start of the step
    std::vector<double> p_rho2;        // P / rho^2, per particle once per pass
    std::vector<double> rho_sum;       // Eq. 13 summation density (the surface test of Eq. 24)
    std::vector<double> div_r;         // divergence of position (method.surface_detection = "divergence")
    std::vector<double> L_xx, L_xz, L_zx, L_zz;   // kernel gradient correction matrix (Eq. 19)
    std::vector<double> nu_extra;      // turbulent + surface viscosity added to nu, m^2/s
    std::vector<double> noslip_ux, noslip_uz;   // no-slip mirror images: what the viscous terms add to u (else 0)
    std::vector<std::uint32_t> index_of_id;  // inverse of id, rebuilt after each reorder (the sort's scratch until then)

    // WCSPH's Verlet step carries its rates from one step to the next: the acceleration
    // (its viscous terms see u^n + dt/2 a, the velocity at the step's middle) and D rho/Dt
    // (its diffusion term sees rho^(n-1/2) + dt/2 D rho/Dt, the density at the step's
    // start; wcsph_integrator.hpp). Then they are state, reordered and kept in the frames.
    bool carries_rates = false;

    template <class F>
    void for_each_state_field(F&& f) {
        f(x); f(z); f(ux); f(uz); f(rho); f(p); f(mass); f(kind); f(surface); f(id); f(anchor);
        if (carries_rates) f(ax), f(az), f(drho);
    }

    std::size_t size() const { return x.size(); }

    void resize(std::size_t n) {
        for_each_state_field([n](auto& v) { v.resize(n); });
        for (auto* v : {&ax, &az, &ux_n, &uz_n, &p_rho2}) v->resize(n);
        for (auto* v : {&drho, &rho_n, &rho_sum, &div_r, &L_xx, &L_xz, &L_zx, &L_zz, &nu_extra, &noslip_ux, &noslip_uz})
            if (!v->empty()) v->resize(n);   // the options' fields: kept in step once in use
        index_of_id.resize(n);
    }

    // An option's scratch field, sized to the particles (a no-op once it is).
    void use(std::vector<double>& field) { field.resize(size()); }

    void rebuild_index_of_id() {
        const std::size_t n = size();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) index_of_id[id[i]] = static_cast<std::uint32_t>(i);
    }
};

}  // namespace wisp
