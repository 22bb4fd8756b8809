#include "case_keys.hpp"

#include <algorithm>

namespace wisp {

// The table `wisp check --keys` prints and docs/case-keys.md repeats (tests/case_keys_doc.py
// checks that the two agree). A default written as a TOML value is the one the reader
// gives where the key applies (tests/test_case_keys.cpp checks it against `wisp check`);
// one that depends on other keys is said in words.
const std::vector<CaseKey>& case_key_table() {
    static const std::vector<CaseKey> table = {
        {"case.name", "string", "file name without .toml", "any"},
        {"case.description", "string", "\"\"", "any"},
        {"domain.tank", "[length, height], m", "required with walls", "> 0"},
        {"domain.fluid", "list of [x0, z0, width, height], m", "required without circles or fluid_polygons", "inside the tank"},
        {"domain.circles", "list of [x, z, radius], m", "[]", "radius > 0, inside the tank"},
        {"domain.fluid_polygons", "list of polygons [[x, z], ...], m", "[]", "simple, inside the tank"},
        {"domain.initial_velocity_gradient", "[[dux/dx, dux/dz], [duz/dx, duz/dz]], 1/s", "[[0.0, 0.0], [0.0, 0.0]]", "any"},
        {"domain.dr0", "number, m", "required", "> 0"},
        {"domain.initial_pressure", "choice", "\"zero\"", "\"zero\", \"hydrostatic\""},
        {"domain.max_particles", "number", "2e7", ">= 1"},
        {"physics.rho0", "number, kg/m^3", "1000.0", "> 0"},
        {"physics.nu", "number, m^2/s", "1e-6", ">= 0"},
        {"physics.gravity", "[gx, gz], m/s^2", "[0.0, -9.81]", "any"},
        {"physics.gravity_ramp", "number, s", "0.0", ">= 0"},
        {"method.scheme", "choice", "\"wcsph\"", "\"wcsph\", \"isph\""},
        {"method.kernel", "choice", "\"cubic\"", "\"cubic\", \"wendland\""},
        {"method.h_factor", "number", "1.2", "1 to 4"},
        {"method.density", "choice", "\"continuity\"", "\"summation\", \"continuity\""},
        {"method.surface_detection", "choice", "\"density\"", "\"density\", \"divergence\""},
        {"method.surface_beta", "number", "0.9", "(0, 1)"},
        {"method.surface_div_threshold", "number", "1.5", "(0, 2)"},
        {"viscosity.model", "choice", "\"artificial\"", "\"artificial\", \"laminar\""},
        {"viscosity.alpha", "number", "0.1, 0 with wcsph.formulation = \"riemann\"", ">= 0"},
        {"viscosity.alpha_wall", "number", "0.0", ">= 0"},
        {"viscosity.turbulence", "choice", "\"none\"", "\"none\", \"smagorinsky\""},
        {"viscosity.cs", "number", "0.12", ">= 0"},
        {"viscosity.surface", "boolean", "false", "true, false"},
        {"viscosity.alpha_s", "number", "1.0", ">= 0"},
        {"corrections.kernel_gradient", "boolean", "false", "true, false"},
        {"corrections.tensile", "boolean", "false", "true, false"},
        {"boundary.treatment", "choice", "\"dummy\"", "\"dummy\", \"mirror\", \"repulsive\", \"none\""},
        {"boundary.slip", "choice", "\"free\"", "\"free\", \"no-slip\""},
        {"boundary.wall_pressure", "choice", "\"extrapolated\" for WCSPH with dummy walls, else \"density\"",
         "\"density\", \"extrapolated\""},
        {"boundary.dummy_pressure", "choice", "\"copy\"", "\"copy\", \"hydrostatic\""},
        {"boundary.layers", "integer", "0, enough lines to fill 2h", "0 to 20"},
        {"boundary.r_b", "number, m", "1.2 dr0", "> 0"},
        {"boundary.D", "number, m^2/s^2", "4e-4", ">= 0"},
        {"wcsph.c_s", "number, m/s", "0, which is c_factor times u_ref", ">= 0"},
        {"wcsph.c_factor", "number", "10.0", "> 0"},
        {"wcsph.u_ref", "number, m/s", "0, which is sqrt(2 g H)", ">= 0"},
        {"wcsph.gamma", "number", "7.0", ">= 1"},
        {"wcsph.density_diffusion", "choice", "\"fourtakas\" with continuity, \"none\" with summation or riemann",
         "\"none\", \"molteni\", \"antuono\", \"fourtakas\""},
        {"wcsph.delta", "number", "0.1", "> 0"},
        {"wcsph.formulation", "choice", "\"standard\"", "\"standard\", \"riemann\""},
        {"wcsph.surface_pressure", "choice", "\"tait\" with continuity, \"zero\" with summation",
         "\"zero\", \"tait\", \"tait-nonnegative\""},
        {"isph.variant", "choice", "\"di\"", "\"di\", \"dv\""},
        {"isph.di_relaxation", "number", "0.1", "(0, 1]"},
        {"isph.di_smoothing", "integer", "1", "0 to 4"},
        {"isph.di_timescale", "choice", "\"gravity\"", "\"gravity\", \"step\""},
        {"isph.surface_correction", "boolean", "true", "true, false"},
        {"isph.pressure_gradient", "choice", "\"symmetric\"", "\"symmetric\", \"difference\""},
        {"isph.surface_laplacian", "choice", "\"consistent\"", "\"consistent\", \"brookshaw\""},
        {"isph.negative_pressure", "choice", "\"zero\"", "\"zero\", \"keep\", \"walls\""},
        {"isph.solver", "choice", "\"hypre-bicgstab\"", "\"hypre-bicgstab\", \"eigen-bicgstab\""},
        {"isph.preconditioner", "choice", "\"auto\", by the solve's size and tolerance", "\"auto\", \"jacobi\", \"boomeramg\""},
        {"isph.tol", "number", "0.01", "> 0"},
        {"isph.max_iter", "integer", "500", ">= 1"},
        {"isph.amg_reuse_steps", "integer", "100", ">= 1"},
        {"isph.on_no_converge", "choice", "\"warn\"", "\"warn\", \"fail\""},
        {"isph.shifting", "choice", "\"lind\"", "\"lind\", \"none\""},
        {"isph.shifting_a", "number", "2.0", "> 0"},
        {"isph.shifting_cap", "number, dr0", "0.0", ">= 0, 0 for no cap"},
        {"time.t_end", "number, s", "required", "> 0"},
        {"time.courant", "number", "0.6 for WCSPH with dual stepping, 0.3 without, 0.1 for ISPH", "(0, 1]"},
        {"time.courant_force", "number", "0.05 for ISPH, time.courant for WCSPH", "(0, 1]"},
        {"time.courant_viscous", "number", "time.courant", "(0, 1]"},
        {"time.dt_max", "number, s", "0.0", ">= 0, 0 for no cap"},
        {"time.max_steps", "integer", "0", ">= 0, 0 for no limit"},
        {"time.integrator", "choice", "\"verlet\" with continuity (no kernel correction, no antuono), else \"predictor_corrector\"",
         "\"predictor_corrector\", \"verlet\""},
        {"time.stepping", "choice",
         "\"dual\" with Verlet where Verlet is the default (continuity, no kernel correction, no antuono), else \"single\"",
         "\"single\", \"dual\""},
        {"time.courant_advection", "number", "0.25", "(0, 1]"},
        {"time.skin", "number, h", "0.25", "(0, 1]"},
        {"time.density_reinit", "choice", "\"free-surface\"", "\"free-surface\", \"none\""},
        {"output.file", "string", "NAME.h5 from case.name", "any path"},
        {"output.every", "number, s", "0.0", ">= 0, 0 for the first and last frames"},
        {"output.fields", "list of strings", "[\"x\", \"z\", \"ux\", \"uz\", \"rho\", \"p\", \"kind\", \"id\", \"surface\"]",
         "those nine, with x, z and id"},
        {"probes", "[[probes]] tables of name, kind, position, min_fill", "none",
         "kind \"pressure\" [x, z], \"front\", \"height\" [x]; min_fill 0 to 1, default 0.5"},
        {"walls", "[[walls]] tables of name, polygon or polyline [[x, z], ...] in m, and motion", "none",
         "vertices inside the tank; dummy or repulsive walls; not with wcsph.formulation = \"riemann\"; motion \"none\", "
         "\"translate\" (velocity [ux, uz] m/s), \"sinusoid\" (amplitude [ax, az] m, period s), from start s"}};
    return table;
}

const std::vector<std::string>& case_keys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> names;
        for (const CaseKey& k : case_key_table()) names.push_back(k.key);
        return names;
    }();
    return keys;
}

std::string describe_case_keys() {
    const auto& table = case_key_table();
    std::size_t w[3] = {3, 4, 7};   // the header's widths: "key", "type", "default"
    for (const CaseKey& k : table) w[0] = std::max(w[0], k.key.size()), w[1] = std::max(w[1], k.type.size()),
                                   w[2] = std::max(w[2], k.default_value.size());
    std::string out;
    const auto row = [&](const std::string& a, const std::string& b, const std::string& c, const std::string& d) {
        out += a + std::string(w[0] + 2 - a.size(), ' ') + b + std::string(w[1] + 2 - b.size(), ' ') + c +
               std::string(w[2] + 2 - c.size(), ' ') + d + "\n";
    };
    row("key", "type", "default", "allowed");
    for (const CaseKey& k : table) row(k.key, k.type, k.default_value, k.allowed);
    return out;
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
    if (!isph && s.method.density == DensityMode::summation)
        add("time.density_reinit", "method.density = \"summation\": the density is the sum at every step");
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
        // Dual stepping's advection step reads u_ref too: h / max(|u|, u_ref).
        if (!s.time.dual) add("wcsph.u_ref", "wcsph.c_s is given");
    }
    if (isph) {
        add("method.density", "ISPH solves for the pressure and uses the summation density (Eq. 13) for its "
                              "free-surface test and its DI source");
        add("wcsph.gamma", "ISPH has no equation of state");
        add("wcsph.density_diffusion", "a term of WCSPH's continuity equation; ISPH has no density equation");
        add("wcsph.delta", "a term of WCSPH's continuity equation; ISPH has no density equation");
        add("wcsph.surface_pressure", "ISPH's free surface is the P = 0 condition of its pressure equation");
        add("wcsph.formulation", "WCSPH's momentum and continuity terms; ISPH's pressure comes from its PPE");
        add("time.integrator", "a WCSPH integrator; ISPH's step is its projection (Eqs. 6-11)");
        add("time.stepping", "WCSPH's; ISPH's list serves its one step");
        add("time.courant_advection", "a setting of WCSPH's time.stepping = \"dual\"");
        add("time.skin", "a setting of WCSPH's time.stepping = \"dual\"");
        add("time.density_reinit", "a setting of WCSPH's time.stepping = \"dual\"");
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
