#pragma once
// The walk over every case key (test_case_keys) and its runs, which test_across_ranks
// repeats on several MPI ranks: two small bases (a tank, an open domain), a value other
// than the default for every key, the contexts that can make a key irrelevant, and a run's
// fingerprint (what 12 steps leave, every particle's state in id order, or the failure).
#include <algorithm>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "errors.hpp"
#include "simulation.hpp"

namespace wisp::walk {

// A dam break whose column also starts to spread (so that it has tension and a moving
// surface within a few steps), close enough to the right wall for its images.
inline const char* const tank_case = R"(
[domain]
tank = [0.18, 0.4]
fluid = [[0.0, 0.0, 0.16, 0.3]]
circles = [[0.1, 0.36, 0.025]]
dr0 = 0.02
initial_velocity_gradient = [[1.0, 0.0], [0.0, 0.0]]
[time]
t_end = 1.0
max_steps = 12
)";

// An open domain: a falling, spreading block with no walls.
inline const char* const open_case = R"(
[domain]
fluid = [[0.0, 0.0, 0.16, 0.2]]
circles = [[0.3, 0.1, 0.05]]
dr0 = 0.02
initial_velocity_gradient = [[5.0, 0.0], [0.0, -5.0]]
[boundary]
treatment = "none"
[wcsph]
c_s = 20.0
[time]
t_end = 1.0
max_steps = 12
)";

// A value other than the default, (`needs`) what both runs also set so that the key can
// bite at all in 12 steps (on_no_converge matters only when a solve fails), and (`with`)
// what only the run with the key can also set (a key that the value makes valid).
struct KeyValue {
    std::string key, value;
    std::vector<std::string> needs, with = {};
};

inline const std::vector<KeyValue>& walked_keys() {
    static const std::vector<KeyValue> keys = {
        {"domain.tank", "[0.2, 0.4]", {}},
        {"domain.fluid", "[[0.0, 0.0, 0.12, 0.3]]", {}},
        {"domain.circles", "[[0.1, 0.35, 0.03]]", {}},
        {"domain.fluid_polygons", "[[[0.16, 0.0], [0.18, 0.0], [0.18, 0.05]]]", {}},
        {"domain.initial_velocity_gradient", "[[2.0, 0.0], [0.0, -2.0]]", {}},
        {"domain.dr0", "0.025", {}},
        {"domain.initial_pressure", "\"hydrostatic\"", {}},
        {"physics.rho0", "1010.0", {}},
        {"physics.nu", "1e-2", {}},
        {"physics.gravity", "[0.0, -5.0]", {}},
        {"physics.gravity_ramp", "0.01", {}},
        {"method.scheme", "\"isph\"", {}},
        {"method.kernel", "\"wendland\"", {}},
        {"method.h_factor", "1.5", {}},
        {"method.density", "\"summation\"", {}},
        {"method.surface_detection", "\"divergence\"", {}, {"method.surface_div_threshold=1.95"}},
        {"method.surface_beta", "0.995", {}},
        {"method.surface_div_threshold", "1.9", {"method.surface_detection=divergence"}},
        {"viscosity.model", "\"laminar\"", {}},
        {"viscosity.alpha", "0.3", {}},
        {"viscosity.alpha_wall", "0.3", {}},
        {"viscosity.turbulence", "\"smagorinsky\"", {}},
        {"viscosity.cs", "0.5", {}},
        {"viscosity.surface", "true", {}},
        {"viscosity.alpha_s", "50.0", {}},
        {"corrections.kernel_gradient", "true", {}},
        {"corrections.tensile", "true", {}},
        {"boundary.treatment", "\"mirror\"", {}},
        {"boundary.slip", "\"no-slip\"", {}},
        {"boundary.wall_pressure", "\"density\"", {}},
        {"boundary.dummy_pressure", "\"hydrostatic\"", {}},
        {"boundary.layers", "4", {}},
        {"boundary.r_b", "0.03", {}},
        {"boundary.D", "1e-2", {}},
        {"wcsph.c_s", "30.0", {}},
        {"wcsph.c_factor", "12.0", {}},
        {"wcsph.u_ref", "30.0", {}},   // above the flows' speeds: it bites in dual stepping's advection step too
        {"wcsph.gamma", "4.0", {}},
        {"wcsph.density_diffusion", "\"antuono\"", {}},
        {"wcsph.delta", "0.3", {}},
        {"wcsph.surface_pressure", "\"zero\"", {}},
        {"wcsph.formulation", "\"riemann\"", {}},
        {"isph.variant", "\"dv\"", {}},
        {"isph.di_relaxation", "0.5", {}},
        {"isph.di_smoothing", "3", {}},
        {"isph.di_timescale", "\"step\"", {}},
        {"isph.surface_correction", "false", {}},
        {"isph.pressure_gradient", "\"difference\"", {}},
        {"isph.surface_laplacian", "\"brookshaw\"", {}},
        {"isph.negative_pressure", "\"keep\"", {}},
        {"isph.solver", "\"eigen-bicgstab\"", {}},
        {"isph.preconditioner", "\"boomeramg\"", {}},
        {"isph.tol", "1e-6", {}},
        {"isph.max_iter", "2", {"isph.tol=1e-10"}},
        {"isph.amg_reuse_steps", "1", {"isph.preconditioner=boomeramg"}},
        {"isph.on_no_converge", "\"fail\"", {"isph.max_iter=1", "isph.tol=1e-12"}},
        {"isph.shifting", "\"none\"", {}},
        {"isph.shifting_a", "6.0", {}},
        {"isph.shifting_cap", "1e-4", {}},
        {"time.courant", "0.15", {}},
        {"time.courant_force", "1e-4", {}},     // small enough to set the step from rest
        {"time.courant_viscous", "1e-7", {}},   // and laminar viscosity's bound (h^2 / nu: minutes)
        {"time.dt_max", "1e-5", {}},
        // Away from the defaults of the continuity density (a value that is already the
        // context's is skipped); the contexts below step back to them from the others.
        {"time.integrator", "\"predictor_corrector\"", {}},
        {"time.stepping", "\"single\"", {}},
        // Within 12 steps it bites through the density's re-initialisation (with the
        // summation density, only where a new list's sort reorders a cell).
        {"time.courant_advection", "0.05", {"time.integrator=verlet", "time.stepping=dual", "method.density=continuity"}},
        {"time.skin", "0.6", {"time.integrator=verlet", "time.stepping=dual"}},
        {"time.density_reinit", "\"none\"", {"time.integrator=verlet", "time.stepping=dual"}},
        // A wedge in the tank's right-hand corner, under the fluid.
        {"walls", "[{polygon = [[0.1, 0.0], [0.18, 0.0], [0.18, 0.08]]}]", {}},
    };
    return keys;
}

// Keys the walk leaves out, and why: each is in effect whatever else a case sets.
inline const std::map<std::string, std::string>& unwalked_keys() {
    static const std::map<std::string, std::string> keys = {
        {"case.name", "names the run and its default result file"},
        {"case.description", "recorded in the result file"},
        {"domain.max_particles", "a guard: it refuses a case, it never changes a run"},
        {"time.t_end", "the run's length"},
        {"time.max_steps", "the run's length"},
        {"output.file", "where the result goes"},
        {"output.every", "the frames written (and the steps that land on them)"},
        {"output.fields", "the frames' fields"},
        {"probes", "the probes' own output"},
    };
    return keys;
}

// The contexts: the choices that can make a key irrelevant, alone and together.
inline const std::vector<std::vector<std::string>> contexts = {
    {},
    {"method.scheme=isph"},
    {"viscosity.model=laminar"},
    {"method.scheme=isph", "viscosity.model=laminar"},
    {"viscosity.alpha=0"},
    {"method.scheme=isph", "viscosity.alpha=0"},
    {"method.density=summation"},
    {"boundary.treatment=mirror"},
    {"method.scheme=isph", "boundary.treatment=mirror"},
    {"boundary.treatment=mirror", "viscosity.model=laminar"},
    {"boundary.treatment=repulsive"},
    {"viscosity.turbulence=smagorinsky", "viscosity.surface=true"},
    {"wcsph.c_s=20.0"},
    {"method.scheme=isph", "wcsph.c_s=20.0"},
    {"physics.gravity=[0.0, 0.0]", "wcsph.c_s=20.0", "domain.initial_velocity_gradient=[[3.0, 0.0], [0.0, -3.0]]"},
    {"method.scheme=isph", "domain.initial_pressure=hydrostatic"},
    {"method.scheme=isph", "isph.solver=eigen-bicgstab"},
    {"method.scheme=isph", "isph.preconditioner=boomeramg"},
    {"method.scheme=isph", "isph.pressure_gradient=difference"},
    {"wcsph.formulation=riemann"},
    // Massless repulsive walls by dual stepping: their density is not integrated (it once
    // read a stale rate, and differed between 1 and 3 ranks).
    {"boundary.treatment=repulsive", "time.integrator=verlet", "time.stepping=dual", "time.courant=0.6"},
    {"time.integrator=predictor_corrector"},
    {"method.density=summation", "time.integrator=verlet"},
};

// What 12 steps leave, in particle-id order, or the failure; on `ranks` (one by default).
inline std::string run_fingerprint(const Settings& s, RankTeam ranks = RankTeam::single()) {
    Simulation sim(s, std::move(ranks));
    std::ostringstream out;
    out.precision(17);
    try {
        sim.run(nullptr, false);
    } catch (const RunFailure& e) {
        return std::string("failed: ") + e.what();
    }
    const ParticleStore& ps = sim.world().ps;
    std::vector<std::uint32_t> order(ps.size());
    for (std::uint32_t i = 0; i < ps.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return ps.id[a] < ps.id[b]; });
    out << sim.world().t << ' ' << ps.size() << '\n';
    for (const std::uint32_t i : order)
        out << ps.id[i] << ' ' << ps.x[i] << ' ' << ps.z[i] << ' ' << ps.ux[i] << ' ' << ps.uz[i] << ' ' << ps.rho[i] << ' '
            << ps.p[i] << ' ' << int(ps.surface[i]) << '\n';
    return out.str();
}

}  // namespace wisp::walk
