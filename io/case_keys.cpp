#include "case_keys.hpp"

#include <algorithm>

namespace wisp {

const std::vector<std::string>& case_keys() {
    static const std::vector<std::string> keys = {
        "case.name", "case.description",
        "domain.tank", "domain.fluid", "domain.circles", "domain.initial_velocity_gradient", "domain.dr0",
        "domain.initial_pressure", "domain.max_particles",
        "physics.rho0", "physics.nu", "physics.gravity", "physics.gravity_ramp",
        "method.scheme", "method.kernel", "method.h_factor", "method.density", "method.surface_detection",
        "method.surface_beta", "method.surface_div_threshold",
        "viscosity.model", "viscosity.alpha", "viscosity.alpha_wall", "viscosity.turbulence", "viscosity.cs",
        "viscosity.surface", "viscosity.alpha_s",
        "corrections.kernel_gradient", "corrections.tensile",
        "boundary.treatment", "boundary.slip", "boundary.wall_pressure", "boundary.dummy_pressure", "boundary.layers",
        "boundary.r_b", "boundary.D",
        "wcsph.c_s", "wcsph.c_factor", "wcsph.u_ref", "wcsph.gamma", "wcsph.density_diffusion", "wcsph.delta",
        "wcsph.surface_pressure",
        "isph.variant", "isph.di_relaxation", "isph.di_smoothing", "isph.di_timescale", "isph.surface_correction",
        "isph.pressure_gradient", "isph.surface_laplacian", "isph.negative_pressure", "isph.solver", "isph.preconditioner", "isph.tol",
        "isph.max_iter", "isph.amg_reuse_steps", "isph.on_no_converge", "isph.shifting", "isph.shifting_a",
        "isph.shifting_cap",
        "time.t_end", "time.courant", "time.courant_force", "time.courant_viscous", "time.dt_max", "time.max_steps",
        "output.file", "output.every", "output.fields",
        "probes"};
    return keys;
}

bool is_case_key(const std::string& key) {
    const auto& keys = case_keys();
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

std::vector<InertKey> inert_keys(const Settings& s) {
    std::vector<InertKey> out;
    const auto add = [&](const char* key, const std::string& reason) {   // the first reason found, once a key
        for (const InertKey& k : out)
            if (k.key == key) return;
        out.push_back({key, reason});
    };
    const bool isph = s.method.scheme == SchemeKind::isph;
    const bool artificial = s.viscosity.model == ViscosityModel::artificial;
    const bool laminar_term = !artificial || s.viscosity.variable();   // Eq. 17, alone or beside Eq. 21
    const bool artificial_on = artificial && s.viscosity.alpha > 0;

    // Beside artificial viscosity the laminar term carries only the turbulent and surface
    // viscosities (src/schemes/wcsph.hpp, src/schemes/isph.hpp), never physics.nu.
    if (artificial) add("physics.nu", "viscosity.model = \"artificial\" has no molecular viscosity (a laminar term beside it, "
                                      "with viscosity.turbulence or viscosity.surface, carries only theirs)");
    if (s.physics.gx == 0 && s.physics.gz == 0) {
        add("physics.gravity_ramp", "physics.gravity is zero");
        if (s.has_walls()) add("domain.initial_pressure", "physics.gravity is zero: the hydrostatic pressure is 0");
        if (s.has_walls() && s.boundary.treatment != BoundaryTreatment::repulsive)
            add("boundary.dummy_pressure", "physics.gravity is zero: the hydrostatic offset is 0");
    }
    if (!artificial) {
        add("viscosity.alpha", "viscosity.model = \"laminar\" has no artificial viscosity");
        add("viscosity.alpha_wall", "viscosity.model = \"laminar\" has no artificial viscosity");
    } else if (!artificial_on) {
        add("viscosity.alpha_wall", "viscosity.alpha = 0 switches artificial viscosity off, at the walls too");
    } else if (!s.has_walls()) {
        add("viscosity.alpha_wall", "an open domain has no walls");
    } else if (s.boundary.treatment == BoundaryTreatment::repulsive) {
        add("viscosity.alpha_wall", "repulsive wall particles are massless, so no viscous force acts between them and the fluid");
    }
    if (!s.viscosity.smagorinsky) add("viscosity.cs", "viscosity.turbulence = \"none\"");
    // Eq. 23's viscous bound h^2 / nu_max needs a viscosity.
    const bool viscous_bound = s.viscosity.variable() || (artificial ? artificial_on : s.physics.nu > 0);
    if (!viscous_bound)
        add("time.courant_viscous", "this case has no viscosity (viscosity.alpha = 0, or physics.nu = 0 with laminar viscosity), "
                                    "so Eq. 23 has no viscous bound");
    if (!s.viscosity.surface) add("viscosity.alpha_s", "viscosity.surface = false");
    if (s.boundary.treatment == BoundaryTreatment::mirror && !laminar_term)
        add("boundary.slip", "only the laminar viscous terms see no-slip images, and this case has none (viscosity.model = "
                             "\"artificial\" without viscosity.turbulence or viscosity.surface)");
    if (s.boundary.treatment != BoundaryTreatment::dummy)
        add("boundary.wall_pressure", "a setting of dummy walls (mirror images carry their fluid particle's pressure, "
                                      "repulsive walls have none, an open domain no walls)");
    else if (isph && s.has_walls())
        add("boundary.wall_pressure", "ISPH solves its wall particles' pressure in the PPE");
    if (isph && s.has_walls() && s.boundary.treatment != BoundaryTreatment::repulsive)
        add("boundary.dummy_pressure", "ISPH's wall rows already carry the fluid's weight (src/pressure/pressure_poisson.hpp), so "
                                       "its dummies copy their wall particle's pressure");
    if (s.wcsph.c_s > 0) {
        add("wcsph.c_factor", "wcsph.c_s is given");
        add("wcsph.u_ref", "wcsph.c_s is given");
    }
    if (isph) {
        add("method.density", "ISPH solves for the pressure and uses the summation density (Eq. 13) for its "
                              "free-surface test and its DI source");
        add("wcsph.gamma", "ISPH has no equation of state");
        add("wcsph.density_diffusion", "a term of WCSPH's continuity equation; ISPH has no density equation");
        add("wcsph.delta", "a term of WCSPH's continuity equation; ISPH has no density equation");
        add("wcsph.surface_pressure", "ISPH's free surface is the P = 0 condition of its pressure equation");
        if (!artificial_on) {
            const std::string why = "ISPH uses the sound speed only in artificial viscosity, which this case does not have";
            add("wcsph.c_s", why);
            if (s.wcsph.c_s <= 0) add("wcsph.c_factor", why), add("wcsph.u_ref", why);
        }
        if (s.isph.difference_gradient)
            add("isph.surface_correction", "isph.pressure_gradient = \"difference\" is kernel-corrected everywhere, the "
                                           "free surface included");
        if (s.isph.solver == PpeBackendKind::eigen_bicgstab)
            add("isph.preconditioner", "isph.solver = \"eigen-bicgstab\" has only its diagonal (Jacobi) preconditioner");
        if (s.isph.preconditioner != Preconditioner::boomeramg)   // "auto" chose Jacobi (an explicit one refuses the key)
            add("isph.amg_reuse_steps", "the PPE is preconditioned by Jacobi here (isph.preconditioner = \"auto\" chose it)");
    }
    return out;
}

}  // namespace wisp
