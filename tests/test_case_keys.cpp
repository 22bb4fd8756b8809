// Every key of the engine (io/case_keys.cpp), set to a value other than its default in
// every context that can make it irrelevant: the reader either refuses it (naming it), or
// notes that it has no effect, and then the run is bit for bit the run without it; a key
// accepted without a note must change the run (docs/guide.md, "Case files": never silently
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
#include "key_walk.hpp"
#include "errors.hpp"
#include "toml_parser.hpp"
#include "simulation.hpp"

using namespace wisp;

using namespace walk;

namespace {

// The key's value as `wisp check` prints it ("" where it prints no such line).
std::string resolved_value(const Settings& s, const std::string& key) {
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) return "";   // an array of tables ([[probes]], [[walls]]) has no one line
    std::istringstream toml(settings_to_toml(s));
    std::string section = "[", name = key.substr(dot + 1);
    section.append(key, 0, dot).append("]"), name.append(" = ");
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
    const Settings s = load_case_text(tank_case, "walk.toml", {"method.scheme=isph", "isph.preconditioner=boomeramg",
                                                               "walls=[{polygon = [[0.1, 0.0], [0.18, 0.0], [0.18, 0.08]]}]"});
    std::istringstream toml(settings_to_toml(s));
    std::string section, line;
    while (std::getline(toml, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (line == "[[probes]]" || line == "[[walls]]") { section = line.substr(2, line.size() - 4); continue; }
        if (line[0] == '[') { section = line.substr(1, line.size() - 2); continue; }
        if (section == "probes" || section == "walls") continue;
        const std::string key = section + "." + line.substr(0, line.find(" ="));
        CHECK_MESSAGE(is_case_key(key), key << " is printed by wisp check but is not in io/case_keys.cpp");
    }
}

// The key table's defaults (`wisp check --keys`, docs/case-keys.md) are the reader's: each
// default written as a TOML value is what `wisp check` prints for the key in every context
// that prints it and does not set it, and at least one context prints it.
TEST_CASE("every default the key table gives as a value is the one the reader gives") {
    const char* bare_case = R"(
[domain]
tank = [1.0, 0.5]
fluid = [[0.0, 0.0, 0.3, 0.3]]
dr0 = 0.02
[time]
t_end = 0.1
)";
    const std::vector<std::vector<std::string>> settings = {
        {}, {"method.scheme=isph"}, {"method.scheme=isph", "isph.preconditioner=boomeramg"}, {"boundary.treatment=mirror"},
        {"boundary.treatment=repulsive"}, {"method.surface_detection=divergence"}, {"method.density=summation"},
        {"viscosity.model=laminar"}, {"method.scheme=isph", "boundary.treatment=mirror"},
        {"time.integrator=verlet", "time.stepping=dual"}};
    const auto value_of = [](const std::string& text) -> std::string {   // one spelling of a TOML value
        toml::table t;
        try {
            t = toml::parse("v = " + text);
        } catch (const toml::parse_error&) {
            return "";   // a default in words
        }
        std::ostringstream os;
        if (const auto d = t["v"].value<double>(); d && !t["v"].is_string()) os << *d;
        else os << toml::toml_formatter(t);
        return os.str();
    };
    int compared = 0;
    for (const CaseKey& k : case_key_table()) {
        const std::string expected = value_of(k.default_value);
        if (expected.empty()) continue;
        CAPTURE(k.key);
        int printed = 0;
        for (const auto& set : settings) {
            if (std::any_of(set.begin(), set.end(), [&](const std::string& c) { return c.rfind(k.key + "=", 0) == 0; })) continue;
            const Settings s = load_case_text(bare_case, "bare.toml", set);
            const std::string resolved = resolved_value(s, k.key);
            if (resolved.empty()) continue;
            ++printed;
            CHECK_MESSAGE(value_of(resolved) == expected, "the table gives " << k.default_value << ", wisp check prints "
                                                                             << resolved << " with " << set.size() << " keys set");
        }
        CHECK_MESSAGE(printed > 0, "no context prints the key: its default cannot be checked");
        ++compared;
    }
    MESSAGE(compared << " literal defaults checked of " << case_key_table().size() << " keys");
    CHECK(compared >= 50);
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

// docs/tests.md's table of figures ("What the tests guarantee"): every row is read by a test.
TEST_CASE("every row of docs/tests.md's table of figures is reported by a test") {
    std::string sources;
    for (const char* name : {"test_hydrostatic", "test_dambreak_dry", "test_isph_ppe", "test_tensile", "test_repulsive",
                             "test_elliptical_drop", "test_kernel_correction", "test_across_ranks", "test_verlet",
                             "test_dual_stepping", "test_riemann", "test_obstacles", "test_sloshing"}) {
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
