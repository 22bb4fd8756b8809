// Every key of the engine (io/case_keys.cpp), set to a value other than its default in
// every context that can make it irrelevant: the reader either refuses it (naming it), or
// notes that it has no effect, and then the run is bit for bit the run without it; a key
// accepted without a note must change the run (README, "Case files": never silently
// ignored). A run is 12 steps of a small dam break; what it leaves (every particle's
// position, velocity, density, pressure and surface flag, or its failure) is compared.
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "case_keys.hpp"
#include "documented_figures.hpp"
#include "errors.hpp"
#include "simulation.hpp"

using namespace wisp;

namespace {

// A dam break whose column also starts to spread (so that it has tension and a moving
// surface within a few steps), close enough to the right wall for its images.
const char* const tank_case = R"(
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
const char* const open_case = R"(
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

const std::vector<KeyValue>& walked_keys() {
    static const std::vector<KeyValue> keys = {
        {"domain.tank", "[0.2, 0.4]", {}},
        {"domain.fluid", "[[0.0, 0.0, 0.12, 0.3]]", {}},
        {"domain.circles", "[[0.1, 0.35, 0.03]]", {}},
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
        {"wcsph.u_ref", "3.0", {}},
        {"wcsph.gamma", "4.0", {}},
        {"wcsph.density_diffusion", "\"antuono\"", {}},
        {"wcsph.delta", "0.3", {}},
        {"wcsph.surface_pressure", "\"zero\"", {}},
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
    };
    return keys;
}

// Keys the walk leaves out, and why: each is in effect whatever else a case sets.
const std::map<std::string, std::string>& unwalked_keys() {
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
const std::vector<std::vector<std::string>> contexts = {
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
};

// What 12 steps leave, in particle-id order, or the failure.
std::string run_fingerprint(const Settings& s) {
    Simulation sim(s);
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

// The key's value as `wisp check` prints it ("" where it prints no such line).
std::string resolved_value(const Settings& s, const std::string& key) {
    std::istringstream toml(settings_to_toml(s));
    const std::string section = "[" + key.substr(0, key.find('.')) + "]", name = key.substr(key.find('.') + 1) + " = ";
    std::string current, line;
    while (std::getline(toml, line)) {
        if (!line.empty() && line[0] == '[') current = line;
        else if (current == section && line.rfind(name, 0) == 0) return line.substr(name.size());
    }
    return "";
}

bool noted(const Settings& s, const std::string& key) {
    return std::any_of(s.notes.begin(), s.notes.end(), [&](const std::string& n) {
        return n.find(": " + key + " has no effect here") != std::string::npos;
    });
}

}  // namespace

TEST_CASE("every key of the engine is walked or said why not, and the reader reads no key the list lacks") {
    std::set<std::string> covered;
    for (const KeyValue& k : walked_keys()) CHECK_MESSAGE(covered.insert(k.key).second, k.key << " is walked twice");
    for (const auto& [key, why] : unwalked_keys()) CHECK_MESSAGE(covered.insert(key).second, key << " is walked and left out");
    const std::set<std::string> all(case_keys().begin(), case_keys().end());
    CHECK(covered == all);
    // Every key that `wisp check` prints is a key of the list.
    const Settings s = load_case_text(tank_case, "walk.toml", {"method.scheme=isph", "isph.preconditioner=boomeramg"});
    std::istringstream toml(settings_to_toml(s));
    std::string section, line;
    while (std::getline(toml, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (line == "[[probes]]") { section = "probes"; continue; }
        if (line[0] == '[') { section = line.substr(1, line.size() - 2); continue; }
        if (section == "probes") continue;
        const std::string key = section + "." + line.substr(0, line.find(" ="));
        CHECK_MESSAGE(is_case_key(key), key << " is printed by wisp check but is not in io/case_keys.cpp");
    }
}

TEST_CASE("every key in every context: refused by name, or noted and without effect, or in effect") {
    int refused = 0, noted_count = 0, effective = 0;
    for (const char* base : {tank_case, open_case}) {
        for (const auto& context : contexts) {
            for (const KeyValue& k : walked_keys()) {
                if (std::any_of(context.begin(), context.end(), [&](const std::string& c) { return c.rfind(k.key + "=", 0) == 0; }))
                    continue;   // the context sets this key itself
                std::vector<std::string> without = context;
                without.insert(without.end(), k.needs.begin(), k.needs.end());
                std::vector<std::string> with = without;
                with.push_back(k.key + "=" + k.value);
                with.insert(with.end(), k.with.begin(), k.with.end());
                std::string where = std::string(base == tank_case ? "tank" : "open domain") + ", " + k.key + "=" + k.value;
                for (const std::string& c : without) where += ", " + c;
                CAPTURE(where);
                Settings s_without, s_with;
                try {
                    s_without = load_case_text(base, "walk.toml", without);
                } catch (const InputError&) {
                    continue;   // the context itself does not apply to this base (a tank key in an open domain)
                }
                try {
                    s_with = load_case_text(base, "walk.toml", with);
                } catch (const InputError& e) {
                    // It names the key, a key of its context it conflicts with, or a key it makes required.
                    const std::string message = e.what();
                    bool named = message.find("'" + k.key) != std::string::npos || message.find("required") != std::string::npos;
                    for (const std::string& c : without) named = named || message.find("'" + c.substr(0, c.find('=')) + "'") != std::string::npos;
                    CHECK_MESSAGE(named, "refused without naming the key or what it conflicts with: " << message);
                    ++refused;
                    continue;
                }
                // A value that is already this context's (wcsph.surface_pressure = "zero" with
                // summation) changes nothing and needs no note: `wisp check` prints it as set.
                if (!noted(s_with, k.key) && resolved_value(s_without, k.key) == k.value) continue;
                const bool same = run_fingerprint(s_with) == run_fingerprint(s_without);
                if (noted(s_with, k.key)) {
                    CHECK_MESSAGE(same, "noted as without effect, but the run changed");
                    ++noted_count;
                } else {
                    CHECK_MESSAGE(!same, "accepted without a note, and the run is bit for bit the run without it");
                    ++effective;
                }
            }
        }
    }
    MESSAGE(refused << " refused, " << noted_count << " noted, " << effective << " in effect");
    CHECK(noted_count > 30);
}

// README's table of figures ("What the tests guarantee"): every row is read by a test.
TEST_CASE("every row of README's table of figures is reported by a test") {
    std::string sources;
    for (const char* name : {"test_hydrostatic", "test_dambreak_dry", "test_isph_ppe", "test_tensile", "test_repulsive",
                             "test_elliptical_drop", "test_kernel_correction"}) {
        std::ifstream in(std::string(WISP_SOURCE_DIR) + "/tests/" + name + ".cpp");
        sources += std::string(std::istreambuf_iterator<char>(in), {});
    }
    for (const auto& [id, figure] : test::documented_figures()) {
        CAPTURE(id);
        CHECK(figure.hi >= figure.lo);
        CHECK_MESSAGE(sources.find('"' + id + '"') != std::string::npos, "no test reports figure " << id);
    }
    CHECK(test::documented_figures().size() >= 30);
}

TEST_CASE("a documented figure is an interval: its last digit's rounding, a ± or a range") {
    const auto f = test::detail::parse_row("1.64", "< 3.3", "here");
    CHECK(f.lo == doctest::Approx(1.635));
    CHECK(f.hi == doctest::Approx(1.645));
    CHECK(f.bound_op == "<");
    CHECK(f.bound == 3.3);
    CHECK(test::detail::parse_row("640", ">= 300", "here").hi == doctest::Approx(640.5));
    CHECK(test::detail::parse_row("0.0099 ± 0.003", "< 0.02", "here").lo == doctest::Approx(0.0069));
    CHECK(test::detail::parse_row("0 to 1", "<= 2", "here").hi == 1.0);
    CHECK(test::detail::parse_row("2e-4", "< 1", "here").hi == doctest::Approx(2.5e-4));
    CHECK_THROWS(test::detail::parse_row("1", "about 2", "here"));
}
