// Case-file reader: TOML -> Settings, with --set overrides and a clear error for
// every bad key (docs/design.md "Case files"). Each error names the file, the key and
// what was expected; nothing is written before the whole case has been checked.
#include "case_file.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "case_keys.hpp"
#include "solid_walls.hpp"
#include "toml_parser.hpp"

#include "errors.hpp"

namespace wisp {
namespace {

std::string repr(const toml::node& n) { return toml_text(n); }

// Walks the parsed table by dotted key, remembers which keys were read, and
// turns every wrong type or value into an InputError that names file and key.
class KeyReader {
public:
    KeyReader(const toml::table& root, std::string file) : root_(root), file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw InputError(file_ + ": key '" + key + "': " + what);
    }

    const toml::node* find(const std::string& key) const {
        const toml::node* cur = &root_;
        std::size_t start = 0;
        while (cur) {
            const std::size_t dot = key.find('.', start);
            const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
            const toml::table* t = cur->as_table();
            cur = t ? t->get(part) : nullptr;
            if (dot == std::string::npos) break;
            start = dot + 1;
        }
        return cur;
    }

    bool has(const std::string& key) const { return find(key) != nullptr; }

    double number(const std::string& key, double def) {
        const toml::node* n = mark(key);
        if (!n) return def;
        if (!n->is_number()) fail(key, "expected a number, got " + repr(*n));
        return *n->value<double>();
    }

    double number_at_least(const std::string& key, double def, double lo, bool strict) {
        const double v = number(key, def);
        if (strict ? !(v > lo) : !(v >= lo)) {
            std::ostringstream os;
            os << "expected a number " << (strict ? "> " : ">= ") << lo << ", got " << v;
            fail(key, os.str());
        }
        return v;
    }

    long integer(const std::string& key, long def, long lo) {
        const toml::node* n = mark(key);
        if (!n) return def;
        if (!n->is_integer()) fail(key, "expected an integer, got " + repr(*n));
        const long v = static_cast<long>(*n->value<int64_t>());
        if (v < lo) fail(key, "expected an integer >= " + std::to_string(lo) + ", got " + std::to_string(v));
        return v;
    }

    bool boolean(const std::string& key, bool def) {
        const toml::node* n = mark(key);
        if (!n) return def;
        if (!n->is_boolean()) fail(key, "expected true or false, got " + repr(*n));
        return *n->value<bool>();
    }

    std::string string(const std::string& key, const std::string& def) {
        const toml::node* n = mark(key);
        if (!n) return def;
        if (!n->is_string()) fail(key, "expected a string, got " + repr(*n));
        return *n->value<std::string>();
    }

    // A named choice.
    template <class Enum>
    Enum choice(const std::string& key, Enum def, const std::vector<std::pair<std::string, Enum>>& names) {
        const toml::node* n = find(key);
        if (!n) { mark(key); return def; }
        const std::string v = string(key, "");
        for (const auto& [name, value] : names)
            if (name == v) return value;
        std::string expected;
        for (const auto& [name, value] : names) expected += (expected.empty() ? "\"" : ", \"") + name + "\"";
        fail(key, "expected one of " + expected + ", got \"" + v + "\"");
    }

    std::vector<double> numbers(const std::string& key, std::size_t count) {
        const toml::node* n = mark(key);
        std::vector<double> out;
        if (!n) return out;
        const toml::array* a = n->as_array();
        if (!a || (count && a->size() != count))
            fail(key, "expected an array of " + std::to_string(count) + " numbers, got " + repr(*n));
        for (const auto& e : *a) {
            if (!e.is_number()) fail(key, "expected numbers, got " + repr(e));
            out.push_back(*e.value<double>());
        }
        return out;
    }

    const toml::node* mark(const std::string& key) {
        if (!is_case_key(key)) throw std::logic_error("io/case_keys.cpp does not list the key '" + key + "' the reader reads");
        used_.insert(key);
        return find(key);
    }

    // Every key in the file must have been read: an unknown key is an error.
    void reject_unknown(const toml::table& t, const std::string& prefix) const {
        for (const auto& [k, v] : t) {
            const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
            if (used_.count(key)) continue;
            if (const toml::table* sub = v.as_table()) reject_unknown(*sub, key);
            else fail(key, "unknown key (see docs/case-keys.md, or wisp check --keys, for the keys a case file can hold)");
        }
    }

    const std::string& file() const { return file_; }

private:
    const toml::table& root_;
    std::string file_;
    std::set<std::string> used_;
};

// toml::parse, made safe for any input. toml++ 3.3.0's test for Unicode whitespace reaches
// __builtin_unreachable for most of U+00A1..U+0499 (Latin-1 to Cyrillic), which is
// undefined behaviour, and it makes that test on a character beyond ASCII wherever it
// reads one outside a string or comment (an e acute starting a line is enough), in the
// token of a syntax error, and after a backslash in a string (found by tests/fuzz). So the
// text is first parsed with every such character replaced by '?', which TOML allows only in
// strings and comments: if that fails, its error is reported (same line and column); if
// not, every one of them sits in a string or comment, where toml++ reads it safely.
toml::table parse_toml(const std::string& text, const std::string& origin) {
    std::string ascii;
    ascii.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            ascii += text[i];
            if (c != '\\') continue;
            std::size_t k = i + 1;   // a backslash, then maybe whitespace: toml++ tests what follows
            while (k < text.size() && std::strchr(" \t\r\n", text[k]) && text[k] != '\0') ++k;
            if (k < text.size() && static_cast<unsigned char>(text[k]) >= 0x80)
                throw InputError(origin + ":" + std::to_string(1 + std::count(text.begin(), text.begin() + i, '\n')) +
                                 ": a backslash before a character beyond ASCII (write it as \\uXXXX)");
        } else if ((c & 0xC0) != 0x80) {
            ascii += '?';   // one per character: columns stay where they were
        }
    }
    const bool beyond_ascii = ascii.size() != text.size() || ascii != text;
    try {
        if (beyond_ascii) static_cast<void>(toml::parse(ascii, origin));
        return toml::parse(text, origin);
    } catch (const toml::parse_error& e) {
        std::ostringstream os;
        os << origin << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
        if (beyond_ascii) os << " (characters beyond ASCII shown as ?)";
        throw InputError(os.str());
    }
}

// --set KEY=VALUE: VALUE is read as a TOML value; if it is not one, as a string
// (so that --set method.scheme=isph needs no quotes).
void apply_override(toml::table& root, const std::string& file, const std::string& assignment) {
    const std::size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set '" + assignment + "': expected KEY=VALUE, for example --set time.t_end=0.5");
    const std::string key = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    toml::table parsed;
    try {
        parsed = parse_toml("v = " + text, "--set " + key);
    } catch (const InputError&) {
        parsed = toml::table{{"v", text}};   // not a TOML value: a string, as above
    }
    toml::table* cur = &root;
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
        const std::string part = key.substr(start, dot - start);
        if (!cur->contains(part)) cur->insert(part, toml::table{});
        cur = cur->get_as<toml::table>(part);
        if (!cur) throw InputError(file + ": --set " + key + ": '" + part + "' is not a table");
    }
    const std::string last = key.substr(start);
    parsed.get("v")->visit([&](const auto& value) { cur->insert_or_assign(last, value); });
}

ProbeKind parse_probe(KeyReader& r, const toml::table& t, std::size_t index, ProbeSpec& p) {
    const std::string where = "probes[" + std::to_string(index) + "]";
    for (const auto& [k, v] : t) {
        const std::string_view key = k.str();
        if (key != "name" && key != "kind" && key != "position" && key != "min_fill")
            r.fail(where + "." + std::string(key), "unknown key (a probe has name, kind, position, min_fill)");
    }
    const auto name = t["name"].value<std::string>();
    if (!name || name->empty()) r.fail(where + ".name", "expected a non-empty string");
    p.name = *name;
    const auto kind = t["kind"].value<std::string>();
    if (!kind) r.fail(where + ".kind", "expected \"pressure\", \"front\" or \"height\"");
    const toml::array* pos = t["position"].as_array();
    auto coord = [&](std::size_t i) {
        if (!pos || pos->size() <= i || !(*pos)[i].is_number())
            r.fail(where + ".position", *kind == "pressure" ? "expected [x, z] in m" : "expected [x] in m");
        return *(*pos)[i].value<double>();
    };
    if (t.contains("min_fill") && *kind != "pressure") r.fail(where + ".min_fill", "applies to pressure probes only");
    if (*kind == "pressure") {
        p.x = coord(0), p.z = coord(1);
        if (t.contains("min_fill")) {
            const auto fill = t["min_fill"].value<double>();
            if (!fill || !(*fill >= 0.0 && *fill <= 1.0)) r.fail(where + ".min_fill", "expected a number in [0, 1]");
            p.min_fill = *fill;
        }
        return ProbeKind::pressure;
    }
    if (*kind == "height") { p.x = coord(0); return ProbeKind::height; }
    if (*kind == "front") {
        if (pos) r.fail(where + ".position", "a front probe takes no position");
        return ProbeKind::front;
    }
    r.fail(where + ".kind", "expected \"pressure\", \"front\" or \"height\", got \"" + *kind + "\"");
}

// [[name]]: the case's array of tables, or null where it has none.
const toml::array* tables_of(KeyReader& r, const toml::table& root, const std::string& name) {
    r.mark(name);
    const toml::node* n = root.get(name);
    if (!n) return nullptr;
    const toml::array* a = n->as_array();
    if (!a) r.fail(name, "expected an array of tables ([[" + name + "]])");
    return a;
}

void read_probes(KeyReader& r, const toml::table& root, Settings& s) {
    const toml::array* a = tables_of(r, root, "probes");
    if (!a) return;
    std::set<std::string> names;
    for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::table* t = (*a)[i].as_table();
        if (!t) r.fail("probes[" + std::to_string(i) + "]", "expected a table");
        ProbeSpec p;
        p.kind = parse_probe(r, *t, i, p);
        if (!names.insert(p.name).second) r.fail("probes[" + std::to_string(i) + "].name", "duplicate name \"" + p.name + "\"");
        s.probes.push_back(p);
    }
}

// Vertices [[x, z], ...] in m, each inside the tank where there is one (`key` names the list in
// messages).
std::pair<std::vector<double>, std::vector<double>> read_vertices(const KeyReader& r, const Settings& s, const toml::node& n,
                                                                  const std::string& key) {
    const toml::array* vertices = n.as_array();
    if (!vertices) r.fail(key, "expected vertices [[x, z], ...] in m");
    std::vector<double> xs, zs;
    const double tol = 1e-9 * std::max(s.domain.tank_length, s.domain.tank_height);
    for (const toml::node& v : *vertices) {
        const toml::array* xz = v.as_array();
        if (!xz || xz->size() != 2 || !(*xz)[0].is_number() || !(*xz)[1].is_number())
            r.fail(key, "expected vertices [[x, z], ...] in m, got " + repr(v));
        const double x = *(*xz)[0].value<double>(), z = *(*xz)[1].value<double>();
        if (s.has_walls() && (x < -tol || x > s.domain.tank_length + tol || z < -tol || z > s.domain.tank_height + tol))
            r.fail(key, "the vertex " + repr(v) + " lies outside the tank [0, " + repr(toml::value<double>(s.domain.tank_length)) +
                            "] x [0, " + repr(toml::value<double>(s.domain.tank_height)) + "]");
        xs.push_back(x), zs.push_back(z);
    }
    return {xs, zs};
}

// A [[walls]] entry's motion (src/walls/wall_motion.hpp): "none" (the default), "translate"
// with velocity = [ux, uz] in m/s, or "sinusoid" with amplitude = [ax, az] in m and period in
// s; each from start (s, default 0). A key of the other law is refused.
WallMotion read_wall_motion(const KeyReader& r, const toml::table& t, const std::string& where) {
    WallMotion m;
    const auto pair_of = [&](const char* name, const char* unit) -> std::pair<double, double> {
        const toml::array* a = t[name].as_array();
        if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
            r.fail(where + "." + name, std::string("expected [x, z] in ") + unit);
        return {*(*a)[0].value<double>(), *(*a)[1].value<double>()};
    };
    const std::string law = t.contains("motion") ? t["motion"].value<std::string>().value_or("?") : "none";
    if (law == "none") {
        for (const char* key : {"velocity", "amplitude", "period", "start"})
            if (t.contains(key)) r.fail(where + "." + key, "applies only with motion = \"translate\" or \"sinusoid\"");
        return m;
    }
    if (law != "translate" && law != "sinusoid")
        r.fail(where + ".motion", "expected one of \"none\", \"translate\", \"sinusoid\"");
    if (t.contains("start")) {
        const auto start = t["start"].value<double>();
        if (!start || !(*start >= 0)) r.fail(where + ".start", "expected a number of s >= 0");
        m.start = *start;
    }
    if (law == "translate") {
        for (const char* key : {"amplitude", "period"})
            if (t.contains(key)) r.fail(where + "." + key, "applies only with motion = \"sinusoid\"");
        m.law = WallMotion::Law::translate;
        std::tie(m.vx, m.vz) = pair_of("velocity", "m/s");
        return m;
    }
    if (t.contains("velocity")) r.fail(where + ".velocity", "applies only with motion = \"translate\"");
    m.law = WallMotion::Law::sinusoid;
    std::tie(m.amp_x, m.amp_z) = pair_of("amplitude", "m");
    const auto period = t["period"].value<double>();
    if (!period || !(*period > 0)) r.fail(where + ".period", "expected a number of s > 0");
    m.period = *period;
    return m;
}

// [[walls]] (src/walls/solid_walls.hpp): each a name and one of polygon (closed) or polyline
// (open), vertices [[x, z], ...] in m inside the tank. The dummy and repulsive treatments lay
// their particles in them; mirror walls are the tank's planes only, and the Riemann
// formulation's wall term needs a wall normal that only the tank's walls give yet.
void read_walls(KeyReader& r, const toml::table& root, Settings& s) {
    const toml::array* a = tables_of(r, root, "walls");
    if (!a) return;
    if (!s.has_walls())
        r.fail("walls", "needs a tank: boundary.treatment = \"none\" has none (obstacles in an open domain are not built)");
    if (s.boundary.treatment == BoundaryTreatment::mirror)
        r.fail("walls", "not with boundary.treatment = \"mirror\": mirror walls are the tank's planes (use \"dummy\")");
    if (s.wcsph.riemann)
        r.fail("walls", "not with wcsph.formulation = \"riemann\": its wall term needs a wall normal, which only the tank's "
                        "walls give yet");
    for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string where = "walls[" + std::to_string(i) + "]";
        const toml::table* t = (*a)[i].as_table();
        if (!t) r.fail(where, "expected a table");
        for (const auto& [k, v] : *t) {
            const std::string_view key = k.str();
            if (key != "name" && key != "polygon" && key != "polyline" && key != "motion" && key != "velocity" && key != "start" &&
                key != "amplitude" && key != "period")
                r.fail(where + "." + std::string(key), "unknown key (a wall has name, polygon or polyline, and motion with "
                                                       "velocity, amplitude, period, start)");
        }
        WallShape w;
        w.name = where;
        if (t->contains("name")) {
            const auto name = (*t)["name"].value<std::string>();
            if (!name || name->empty()) r.fail(where + ".name", "expected a non-empty string");
            w.name = *name;
        }
        if (t->contains("polygon") == t->contains("polyline"))
            r.fail(where, "expected one of polygon (a closed solid) or polyline (a plate on its right), [[x, z], ...] in m");
        w.closed = t->contains("polygon");
        const std::string key = where + (w.closed ? ".polygon" : ".polyline");
        std::tie(w.x, w.z) = read_vertices(r, s, *(*t)[w.closed ? "polygon" : "polyline"].node(), key);
        if (const std::string problem = shape_problem(w); !problem.empty()) r.fail(key, problem);
        w.motion = read_wall_motion(r, *t, where);
        s.walls.push_back(std::move(w));
    }
}

// A list of number arrays of `width` each (rectangles, circles), or none.
std::vector<std::vector<double>> read_shapes(KeyReader& r, const toml::table& root, const std::string& name, std::size_t width,
                                             const std::string& form) {
    const std::string key = "domain." + name;
    r.mark(key);
    std::vector<std::vector<double>> out;
    const toml::node* n = root["domain"][name].node();
    if (!n) return out;
    const toml::array* list = n->as_array();
    if (!list) r.fail(key, "expected a list " + form);
    for (std::size_t i = 0; i < list->size(); ++i) {
        const toml::array* shape = (*list)[i].as_array();
        const std::string item = key + "[" + std::to_string(i) + "]";
        if (!shape || shape->size() != width) r.fail(item, "expected " + form.substr(1, form.find(']')) + " in m");
        std::vector<double> v(width);
        for (std::size_t k = 0; k < width; ++k) {
            if (!(*shape)[k].is_number()) r.fail(item, "expected numbers, got " + repr((*shape)[k]));
            v[k] = *(*shape)[k].value<double>();
        }
        out.push_back(v);
    }
    return out;
}

// domain.fluid_polygons: fluid polygons [[[x, z], ...], ...] beside the rectangles and disks.
void read_fluid_polygons(KeyReader& r, const toml::table& root, Settings& s) {
    r.mark("domain.fluid_polygons");
    const toml::node* n = root["domain"]["fluid_polygons"].node();
    if (!n) return;
    const toml::array* list = n->as_array();
    if (!list) r.fail("domain.fluid_polygons", "expected a list of polygons [[[x, z], ...], ...] in m");
    for (std::size_t i = 0; i < list->size(); ++i) {
        WallShape f;
        f.name = "domain.fluid_polygons[" + std::to_string(i) + "]";
        std::tie(f.x, f.z) = read_vertices(r, s, (*list)[i], f.name);
        if (const std::string problem = shape_problem(f); !problem.empty()) r.fail(f.name, problem);
        s.domain.fluid_polygons.push_back(std::move(f));
    }
}

// domain.tank (none without walls), dr0, the fluid's rectangles and circles, and the
// initial velocity gradient.
void read_domain(KeyReader& r, const toml::table& root, Settings& s) {
    const bool walls = s.has_walls();
    const auto tank = r.numbers("domain.tank", 2);
    if (!walls && !tank.empty()) r.fail("domain.tank", "boundary.treatment = \"none\" has no walls, so no tank");
    if (walls && tank.empty()) r.fail("domain.tank", "required: [length, height] in m");
    if (walls && !(tank[0] > 0 && tank[1] > 0)) r.fail("domain.tank", "expected positive length and height");
    if (walls) s.domain.tank_length = tank[0], s.domain.tank_height = tank[1];
    if (!r.has("domain.dr0")) r.fail("domain.dr0", "required: the particle spacing in m");
    s.domain.dr0 = r.number_at_least("domain.dr0", 0.0, 0.0, true);

    const auto rects = read_shapes(r, root, "fluid", 4, "[[x0, z0, width, height], ...]");
    const auto circles = read_shapes(r, root, "circles", 3, "[[x_centre, z_centre, radius], ...]");
    read_fluid_polygons(r, root, s);
    if (rects.empty() && circles.empty() && s.domain.fluid_polygons.empty())
        r.fail("domain.fluid", "required: a list of rectangles [[x0, z0, width, height], ...] (or domain.circles, "
                               "domain.fluid_polygons)");
    const double tol = 1e-9 * std::max(s.domain.tank_length, s.domain.tank_height);
    const auto outside_tank = [&](double x0, double z0, double x1, double z1) {
        return walls && (x0 < -tol || z0 < -tol || x1 > s.domain.tank_length + tol || z1 > s.domain.tank_height + tol);
    };
    const std::string tank_text = "the tank [0, " + repr(toml::value<double>(s.domain.tank_length)) + "] x [0, " +
                                  repr(toml::value<double>(s.domain.tank_height)) + "]";
    for (std::size_t i = 0; i < rects.size(); ++i) {
        const auto& v = rects[i];
        const std::string key = "domain.fluid[" + std::to_string(i) + "]";
        if (!(v[2] > 0 && v[3] > 0)) r.fail(key, "expected positive width and height");
        if (outside_tank(v[0], v[1], v[0] + v[2], v[1] + v[3])) r.fail(key, "fluid lies outside " + tank_text);
        s.domain.fluid.push_back({v[0], v[1], v[2], v[3]});
    }
    for (std::size_t i = 0; i < circles.size(); ++i) {
        const auto& v = circles[i];
        const std::string key = "domain.circles[" + std::to_string(i) + "]";
        if (!(v[2] > 0)) r.fail(key, "expected a positive radius");
        if (outside_tank(v[0] - v[2], v[1] - v[2], v[0] + v[2], v[1] + v[2])) r.fail(key, "fluid lies outside " + tank_text);
        s.domain.circles.push_back({v[0], v[1], v[2]});
    }

    r.mark("domain.initial_velocity_gradient");
    if (const toml::node* n = r.find("domain.initial_velocity_gradient")) {
        const toml::array* rows = n->as_array();
        const auto row = [&](std::size_t k) -> const toml::array* {
            const toml::array* a = rows && rows->size() == 2 ? (*rows)[k].as_array() : nullptr;
            return a && a->size() == 2 && (*a)[0].is_number() && (*a)[1].is_number() ? a : nullptr;
        };
        if (!row(0) || !row(1))
            r.fail("domain.initial_velocity_gradient", "expected [[dux/dx, dux/dz], [duz/dx, duz/dz]] in 1/s, got " + repr(*n));
        s.domain.gxx = *(*row(0))[0].value<double>(), s.domain.gxz = *(*row(0))[1].value<double>();
        s.domain.gzx = *(*row(1))[0].value<double>(), s.domain.gzz = *(*row(1))[1].value<double>();
    }
}

// wcsph.density_diffusion and wcsph.delta: a term of the continuity equation (Eq. 14),
// so refused with density summation. ISPH has no density equation: as with method.density,
// the setting is accepted (so that every case runs with either scheme) and noted as
// without effect (io/case_keys.cpp).
void read_density_diffusion(KeyReader& r, Settings& s) {
    // The default: fourtakas with the continuity density (docs/evidence.md), none with summation
    // and with the Riemann formulation (its own dissipation).
    const DensityDiffusionKind by_default = s.method.density == DensityMode::continuity && !s.wcsph.riemann
                                                ? DensityDiffusionKind::fourtakas
                                                : DensityDiffusionKind::none;
    s.wcsph.density_diffusion = r.choice("wcsph.density_diffusion", by_default,
                                         {{"none", DensityDiffusionKind::none}, {"molteni", DensityDiffusionKind::molteni},
                                          {"antuono", DensityDiffusionKind::antuono},
                                          {"fourtakas", DensityDiffusionKind::fourtakas}});
    s.wcsph.delta = r.number_at_least("wcsph.delta", s.wcsph.delta, 0.0, true);
    const bool on = s.wcsph.density_diffusion != DensityDiffusionKind::none;
    if (!on && r.has("wcsph.delta")) r.fail("wcsph.delta", "applies only with a wcsph.density_diffusion other than \"none\"");
    if (!on) return;
    if (s.method.scheme == SchemeKind::isph) {   // noted by note_inert_keys
        s.wcsph.density_diffusion = DensityDiffusionKind::none;
        return;
    }
    if (s.method.density != DensityMode::continuity)
        r.fail("wcsph.density_diffusion", "needs method.density = \"continuity\": it is a term of the continuity "
                                          "equation (Eq. 14), and density summation has none");
}

// wcsph.formulation (Zhang, Hu & Adams 2017): a pair of the continuity density's momentum and
// continuity terms, so refused with summation and with what changes those terms beside it
// (the kernel and tensile corrections, massless repulsive walls). With ISPH noted as without
// effect.
void read_formulation(KeyReader& r, Settings& s) {
    s.wcsph.riemann = r.choice("wcsph.formulation", false, {{"standard", false}, {"riemann", true}});
    if (!s.wcsph.riemann) return;
    if (s.method.scheme == SchemeKind::isph) {   // noted by note_inert_keys
        s.wcsph.riemann = false;
        return;
    }
    if (s.method.density != DensityMode::continuity)
        r.fail("wcsph.formulation", "\"riemann\" needs method.density = \"continuity\": its dissipation is a term of the "
                                    "continuity equation");
    if (s.corrections.kernel_gradient) r.fail("wcsph.formulation", "\"riemann\" not with corrections.kernel_gradient");
    if (s.corrections.tensile) r.fail("wcsph.formulation", "\"riemann\" not with corrections.tensile");
    if (s.boundary.treatment == BoundaryTreatment::repulsive)
        r.fail("wcsph.formulation", "\"riemann\" needs wall particles with a pressure (not boundary.treatment = "
                                    "\"repulsive\")");
}

// wcsph.surface_pressure: whether WCSPH sets P = 0 on the particles its free-surface test
// flags (Eq. 24, the paper's) or takes every particle's pressure from Tait's equation, as
// the delta-SPH family and DualSPHysics do, or Tait's with the flagged particles' tension
// set to 0 ("tait-nonnegative": a free surface carries no tension). Tait's needs the
// continuity density: a summation density is low near the surface by the kernel's
// truncation alone, and would read as tension there. The default follows
// (docs/evidence.md): "tait" with continuity.
void read_surface_pressure(KeyReader& r, Settings& s) {
    const bool continuity = s.method.density == DensityMode::continuity;
    const std::string choice =
        r.choice("wcsph.surface_pressure", continuity ? std::string("tait") : std::string("zero"),
                 {{"zero", std::string("zero")}, {"tait", std::string("tait")},
                  {"tait-nonnegative", std::string("tait-nonnegative")}});
    s.wcsph.zero_surface_pressure = choice == "zero";
    s.wcsph.nonnegative_surface_pressure = choice == "tait-nonnegative";
    if (s.method.scheme == SchemeKind::isph) {   // noted by note_inert_keys
        s.wcsph.zero_surface_pressure = true;
        s.wcsph.nonnegative_surface_pressure = false;
        return;
    }
    if (!continuity && !s.wcsph.zero_surface_pressure)
        r.fail("wcsph.surface_pressure", "\"" + choice + "\" needs method.density = \"continuity\": a summation density "
                                         "is low near the free surface by the kernel's truncation, which would read as tension");
}

void check_probe_positions(const KeyReader& r, const Settings& s) {
    if (!s.has_walls()) return;   // an open domain: a probe may be anywhere
    for (std::size_t i = 0; i < s.probes.size(); ++i) {
        const ProbeSpec& p = s.probes[i];
        const bool x_out = p.x < 0 || p.x > s.domain.tank_length;
        const bool z_out = p.kind == ProbeKind::pressure && (p.z < 0 || p.z > s.domain.tank_height);
        if (p.kind != ProbeKind::front && (x_out || z_out))
            r.fail("probes[" + std::to_string(i) + "].position", "lies outside the tank");
    }
}

// About how many particles a case makes (its fluid lattice and wall particles), against
// domain.max_particles: a dr0 typed a digit short must not start a run that fills the
// memory. The sizes per particle are those measured at 350 k particles (perf/history.md, "Memory").
struct ParticleEstimate {
    double fluid = 0, walls = 0, wall_lines = 0;   // walls: the wall line and its dummies; wall_lines: the wall line alone
};

ParticleEstimate estimate_particles(const Settings& s) {
    const double dr0 = s.domain.dr0, cell = dr0 * dr0;
    ParticleEstimate e;
    for (const Rect& f : s.domain.fluid) e.fluid += f.width * f.height / cell;
    for (const Circle& c : s.domain.circles) e.fluid += 3.141592653589793 * c.radius * c.radius / cell;
    for (const WallShape& f : s.domain.fluid_polygons) e.fluid += polygon_area(f.x, f.z) / cell;
    const double lines = s.dummy_layers + 1.0, perimeter = (s.domain.tank_length + 2.0 * s.domain.tank_height) / dr0;
    e.walls = s.has_walls() ? lines * (perimeter + 2.0 * lines) : 0.0;
    e.wall_lines = s.has_walls() && s.boundary.treatment != BoundaryTreatment::mirror ? perimeter + 2.0 : 0.0;
    for (const WallShape& w : s.walls) {   // a polygon's outline, or both faces of a plate
        const double faces = (w.closed ? 1.0 : 2.0) * outline_length(w) / dr0;
        e.walls += lines * faces, e.wall_lines += faces;
    }
    return e;
}

// isph.preconditioner = "auto": BoomerAMG where it is the faster over a run, measured on case A
// (perf/history.md, "Jacobi or BoomerAMG"): below tol 1e-3 at any size (at 1e-3 the two tie at
// 17 k rows; at 1e-6 BoomerAMG is 1.8-2.7 times faster), and from 2e5 rows, where Jacobi's
// iterations from a cold start grow as N^0.35 while BoomerAMG's stay near 2; else Jacobi
// (at tol 0.01 1.3-1.6 times faster over 0.3 s of case A from 1.8 k to 60 k rows). Eigen has
// only Jacobi.
void resolve_preconditioner(Settings& s) {
    if (!s.isph.preconditioner_auto || s.method.scheme != SchemeKind::isph) return;
    const ParticleEstimate e = estimate_particles(s);
    s.isph.ppe_rows_estimate = e.fluid + e.wall_lines;
    const bool amg = s.isph.tol < Settings::amg_below_tol || s.isph.ppe_rows_estimate >= Settings::amg_from_rows;
    s.isph.preconditioner = amg && s.isph.solver == PpeBackendKind::hypre_bicgstab ? Preconditioner::boomeramg : Preconditioner::jacobi;
}

void check_particle_count(KeyReader& r, const Settings& s) {
    const ParticleEstimate e = estimate_particles(s);
    const double fluid = e.fluid, walls = e.walls, dr0 = s.domain.dr0;
    if (fluid + walls <= s.domain.max_particles) return;
    const double kb = s.method.scheme == SchemeKind::isph ? (s.ppe_read_in_place() ? 0.9 : 1.3) : 0.45;
    std::ostringstream os;
    os.precision(3);
    os << "dr0 = " << dr0 << " m makes about " << fluid + walls << " particles (" << fluid << " fluid, " << walls
       << " wall), more than domain.max_particles = " << s.domain.max_particles << " (about " << (fluid + walls) * kb / 1e6
       << " GB for this scheme); raise domain.max_particles to run it";
    r.fail("domain.dr0", os.str());
}

// One note for each key the case sets that has no effect in it (io/case_keys.cpp).
void note_inert_keys(const KeyReader& r, Settings& s) {
    for (const InertKey& k : inert_keys(s))
        if (r.has(k.key)) s.notes.push_back(s.source_file + ": " + k.key + " has no effect here: " + k.reason);
}

void resolve_derived(Settings& s) {
    double top = 0.0;
    for (const Rect& f : s.domain.fluid) top = std::max(top, f.z0 + f.height);
    for (const Circle& c : s.domain.circles) top = std::max(top, c.zc + c.radius);
    for (const WallShape& f : s.domain.fluid_polygons) top = std::max(top, *std::max_element(f.z.begin(), f.z.end()));
    const double g = std::hypot(s.physics.gx, s.physics.gz);
    if (s.wcsph.u_ref <= 0.0) s.wcsph.u_ref = std::sqrt(2.0 * g * top);
    s.sound_speed = s.wcsph.c_s > 0.0 ? s.wcsph.c_s : s.wcsph.c_factor * s.wcsph.u_ref;
    const int needed = static_cast<int>(std::ceil(2.0 * s.h() / s.domain.dr0 - 1e-9));
    // Mirror walls have no dummies, but their extent leaves room for the images.
    const bool layered = s.boundary.treatment == BoundaryTreatment::dummy || s.boundary.treatment == BoundaryTreatment::mirror;
    s.dummy_layers = !layered ? 0 : s.boundary.layers > 0 ? s.boundary.layers : needed;
}

}  // namespace

namespace {
Settings settings_from(toml::table root, const std::string& path, const std::vector<std::string>& overrides);
std::string num(double v);
const char* density_diffusion_name(DensityDiffusionKind k);
}

Settings load_case(const std::string& path, const std::vector<std::string>& overrides) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such case file");
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw InputError(path + ": cannot be read");
    return load_case_text(text.str(), path, overrides);
}

Settings load_case_text(const std::string& text, const std::string& origin, const std::vector<std::string>& overrides) {
    return settings_from(parse_toml(text, origin), origin, overrides);
}

namespace {
// The one reader behind both: overrides, then every key checked and the derived values filled.
Settings settings_from(toml::table root, const std::string& path, const std::vector<std::string>& overrides) {
    for (const std::string& o : overrides) apply_override(root, path, o);

    KeyReader r(root, path);
    Settings s;
    s.source_file = path;

    s.case_info.name = r.string("case.name", std::filesystem::path(path).stem().string());
    s.case_info.description = r.string("case.description", "");
    // The wall treatment first: without walls the domain has no tank.
    s.boundary.treatment = r.choice("boundary.treatment", BoundaryTreatment::dummy,
                                    {{"dummy", BoundaryTreatment::dummy}, {"repulsive", BoundaryTreatment::repulsive},
                                     {"mirror", BoundaryTreatment::mirror}, {"none", BoundaryTreatment::none}});
    read_domain(r, root, s);

    s.domain.hydrostatic_start = r.string("domain.initial_pressure", "zero") == "hydrostatic";
    if (!s.domain.hydrostatic_start && r.string("domain.initial_pressure", "zero") != "zero")
        r.fail("domain.initial_pressure", "expected \"zero\" or \"hydrostatic\", got \"" + r.string("domain.initial_pressure", "") + "\"");

    s.physics.rho0 = r.number_at_least("physics.rho0", s.physics.rho0, 0.0, true);
    s.physics.nu = r.number_at_least("physics.nu", s.physics.nu, 0.0, false);
    if (r.has("physics.gravity")) {
        const auto g = r.numbers("physics.gravity", 2);
        s.physics.gx = g[0];
        s.physics.gz = g[1];
    } else {
        r.mark("physics.gravity");
    }
    s.physics.gravity_ramp = r.number_at_least("physics.gravity_ramp", s.physics.gravity_ramp, 0.0, false);

    s.method.scheme = r.choice("method.scheme", SchemeKind::wcsph, {{"wcsph", SchemeKind::wcsph}, {"isph", SchemeKind::isph}});
    s.method.kernel = r.choice("method.kernel", KernelKind::cubic,
                               {{"cubic", KernelKind::cubic}, {"wendland", KernelKind::wendland}});
    s.method.h_factor = r.number_at_least("method.h_factor", s.method.h_factor, 1.0, false);
    // The paper uses 1 to 2.4; beyond 4 a particle has over 200 neighbours and the wall
    // layers grow with it (a huge value once overflowed their count: tests/fuzz).
    if (s.method.h_factor > 4.0) r.fail("method.h_factor", "expected a number in [1, 4], got " + repr(toml::value<double>(s.method.h_factor)));
    s.method.density = r.choice("method.density", DensityMode::continuity,
                                {{"summation", DensityMode::summation}, {"continuity", DensityMode::continuity}});
    s.method.surface_detection = r.choice("method.surface_detection", SurfaceDetection::density,
                                          {{"density", SurfaceDetection::density}, {"divergence", SurfaceDetection::divergence}});
    const bool by_divergence = s.method.surface_detection == SurfaceDetection::divergence;
    if (by_divergence && r.has("method.surface_beta"))
        r.fail("method.surface_beta", "applies to method.surface_detection = \"density\" only");
    if (!by_divergence && r.has("method.surface_div_threshold"))
        r.fail("method.surface_div_threshold", "applies to method.surface_detection = \"divergence\" only");
    s.method.surface_beta = r.number_at_least("method.surface_beta", s.method.surface_beta, 0.0, true);
    if (s.method.surface_beta >= 1.0) r.fail("method.surface_beta", "expected a number in (0, 1)");
    s.method.surface_div_threshold = r.number_at_least("method.surface_div_threshold", s.method.surface_div_threshold, 0.0, true);
    if (s.method.surface_div_threshold >= 2.0)
        r.fail("method.surface_div_threshold", "expected a number in (0, 2): div r is 2 inside the fluid");

    s.corrections.kernel_gradient = r.boolean("corrections.kernel_gradient", false);
    s.corrections.tensile = r.boolean("corrections.tensile", false);
    s.viscosity.smagorinsky = r.choice("viscosity.turbulence", false, {{"none", false}, {"smagorinsky", true}});
    s.viscosity.cs = r.number_at_least("viscosity.cs", s.viscosity.cs, 0.0, false);
    s.viscosity.surface = r.boolean("viscosity.surface", false);
    s.viscosity.alpha_s = r.number_at_least("viscosity.alpha_s", s.viscosity.alpha_s, 0.0, false);
    s.viscosity.model = r.choice("viscosity.model", ViscosityModel::artificial,
                                 {{"laminar", ViscosityModel::laminar}, {"artificial", ViscosityModel::artificial}});
    read_formulation(r, s);
    // The Riemann formulation dissipates by itself: no artificial viscosity unless asked for.
    s.viscosity.alpha = r.number_at_least("viscosity.alpha", s.wcsph.riemann ? 0.0 : s.viscosity.alpha, 0.0, false);
    // Without artificial viscosity (laminar, or alpha = 0) noted rather than refused, so that
    // a paper case (which sets it) runs with --set viscosity.model=laminar.
    s.viscosity.alpha_wall = r.number_at_least("viscosity.alpha_wall", 0.0, 0.0, false);   // docs/evidence.md

    const bool repulsive = s.boundary.treatment == BoundaryTreatment::repulsive;
    const bool mirror = s.boundary.treatment == BoundaryTreatment::mirror;
    if (!mirror && r.has("boundary.slip")) r.fail("boundary.slip", "applies to boundary.treatment = \"mirror\" only");
    if (mirror && r.has("boundary.layers")) r.fail("boundary.layers", "mirror walls have no dummy layers");
    s.boundary.no_slip = r.choice("boundary.slip", false, {{"free", false}, {"no-slip", true}});
    if (repulsive && r.has("boundary.dummy_pressure"))
        r.fail("boundary.dummy_pressure", "repulsive walls have no dummy particles or images");
    s.boundary.hydrostatic_dummies = r.choice("boundary.dummy_pressure", false, {{"copy", false}, {"hydrostatic", true}});
    // Extrapolated is WCSPH's default with dummy walls (docs/evidence.md); the paper's case
    // files ask for "density". Another wall treatment has no wall particles with a pressure
    // of their own: "extrapolated" is refused there, "density" (a paper file run with
    // --set boundary.treatment=...) is noted as without effect.
    const bool dummy_walls = s.boundary.treatment == BoundaryTreatment::dummy;
    s.boundary.extrapolated_walls = r.choice("boundary.wall_pressure", dummy_walls && s.method.scheme == SchemeKind::wcsph,
                                             {{"density", false}, {"extrapolated", true}});
    if (!dummy_walls && r.has("boundary.wall_pressure") && s.boundary.extrapolated_walls)
        r.fail("boundary.wall_pressure", "applies to boundary.treatment = \"dummy\" only (mirror images carry their "
                                         "fluid particle's pressure, repulsive walls have none)");
    if (!repulsive)
        for (const char* key : {"boundary.r_b", "boundary.D"})
            if (r.has(key)) r.fail(key, "applies to boundary.treatment = \"repulsive\" only");
    if (repulsive && r.has("boundary.layers")) r.fail("boundary.layers", "repulsive walls have no dummy layers");
    if (!s.has_walls())
        for (const char* key : {"boundary.layers", "boundary.dummy_pressure"})
            if (r.has(key)) r.fail(key, "boundary.treatment = \"none\" has no walls");
    s.boundary.layers = static_cast<int>(std::min(r.integer("boundary.layers", 0, 0), 1000L));
    if (s.boundary.layers > 20) r.fail("boundary.layers", "expected at most 20 lines of dummies (2h needs at most 8)");
    s.boundary.r_b = r.number_at_least("boundary.r_b", 1.2 * s.domain.dr0, 0.0, true);
    s.boundary.D = r.number_at_least("boundary.D", s.boundary.D, 0.0, false);

    s.wcsph.c_s = r.number_at_least("wcsph.c_s", s.wcsph.c_s, 0.0, false);
    s.wcsph.c_factor = r.number_at_least("wcsph.c_factor", s.wcsph.c_factor, 0.0, true);
    s.wcsph.u_ref = r.number_at_least("wcsph.u_ref", s.wcsph.u_ref, 0.0, false);
    s.wcsph.gamma = r.number_at_least("wcsph.gamma", s.wcsph.gamma, 1.0, false);
    read_density_diffusion(r, s);
    read_surface_pressure(r, s);
    if (s.wcsph.riemann) {   // what a user adds to its own dissipation, said
        if (s.viscosity.model == ViscosityModel::artificial && s.viscosity.alpha > 0)
            s.notes.push_back(path + ": viscosity.alpha = " + num(s.viscosity.alpha) +
                              " adds artificial viscosity to the Riemann formulation's own dissipation");
        if (s.wcsph.density_diffusion != DensityDiffusionKind::none)
            s.notes.push_back(path + ": wcsph.density_diffusion = \"" + density_diffusion_name(s.wcsph.density_diffusion) +
                              "\" adds density diffusion to the Riemann formulation's own dissipation");
    }

    if (s.method.scheme != SchemeKind::isph)
        for (const char* key : {"isph.variant", "isph.di_relaxation", "isph.di_smoothing", "isph.di_timescale",
                                "isph.negative_pressure", "isph.surface_correction", "isph.pressure_gradient",
                                "isph.surface_laplacian",
                                "isph.solver", "isph.preconditioner", "isph.tol", "isph.max_iter", "isph.amg_reuse_steps",
                                "isph.on_no_converge",
                                "isph.shifting", "isph.shifting_a", "isph.shifting_cap"})
            if (r.has(key)) r.fail(key, "applies to method.scheme = \"isph\" only");
    s.isph.variant = r.choice("isph.variant", s.isph.variant, {{"dv", IsphVariant::dv}, {"di", IsphVariant::di}});
    s.isph.di_relaxation = r.number_at_least("isph.di_relaxation", s.isph.di_relaxation, 0.0, true);
    if (s.isph.di_relaxation > 1.0) r.fail("isph.di_relaxation", "expected a number in (0, 1]");
    const long di_passes = r.integer("isph.di_smoothing", s.isph.di_smoothing, 0);
    if (di_passes > 4) r.fail("isph.di_smoothing", "expected 0 to 4 passes, got " + std::to_string(di_passes));
    s.isph.di_smoothing = static_cast<int>(di_passes);   // checked before the narrowing
    s.isph.di_gravity_timescale = r.choice("isph.di_timescale", s.isph.di_gravity_timescale, {{"gravity", true}, {"step", false}});
    for (const char* key : {"isph.di_relaxation", "isph.di_smoothing", "isph.di_timescale"})
        if (r.has(key) && s.isph.variant != IsphVariant::di) r.fail(key, "applies to isph.variant = \"di\" only");
    s.isph.surface_correction = r.boolean("isph.surface_correction", true);
    s.isph.consistent_laplacian =
        r.choice("isph.surface_laplacian", s.isph.consistent_laplacian, {{"consistent", true}, {"brookshaw", false}});
    const std::string negative = r.choice("isph.negative_pressure", std::string("zero"),
                                          {{"zero", std::string("zero")}, {"keep", std::string("keep")}, {"walls", std::string("walls")}});
    s.isph.zero_negative_pressure = negative == "zero";
    s.isph.zero_negative_wall_pressure = negative != "keep";
    s.isph.difference_gradient = r.choice("isph.pressure_gradient", false, {{"symmetric", false}, {"difference", true}});
    if (s.isph.difference_gradient && s.corrections.tensile)
        r.fail("corrections.tensile", "the tensile correction is a term of the symmetric pressure gradient (Eq. 15); "
                                      "isph.pressure_gradient = \"difference\" has no such term");
    s.isph.solver = r.choice("isph.solver", PpeBackendKind::hypre_bicgstab,
                             {{"hypre-bicgstab", PpeBackendKind::hypre_bicgstab}, {"eigen-bicgstab", PpeBackendKind::eigen_bicgstab}});
    // "auto" (the default) is resolved once the case's size is known (resolve_preconditioner).
    const std::string preconditioner = r.choice("isph.preconditioner", std::string("auto"),
                                                {{"auto", std::string("auto")}, {"jacobi", std::string("jacobi")},
                                                 {"boomeramg", std::string("boomeramg")}});
    s.isph.preconditioner_auto = preconditioner == "auto";
    s.isph.preconditioner = preconditioner == "boomeramg" ? Preconditioner::boomeramg : Preconditioner::jacobi;
    if (s.isph.solver == PpeBackendKind::eigen_bicgstab && s.isph.preconditioner == Preconditioner::boomeramg)
        r.fail("isph.preconditioner", "\"boomeramg\" needs isph.solver = \"hypre-bicgstab\"");
    s.isph.tol = r.number_at_least("isph.tol", s.isph.tol, 0.0, true);
    s.isph.max_iter = r.integer("isph.max_iter", s.isph.max_iter, 1);
    if (r.has("isph.amg_reuse_steps") && !s.isph.preconditioner_auto && s.isph.preconditioner != Preconditioner::boomeramg)
        r.fail("isph.amg_reuse_steps", "applies to isph.preconditioner = \"boomeramg\" (or \"auto\") only");
    s.isph.amg_reuse_steps = r.integer("isph.amg_reuse_steps", s.isph.amg_reuse_steps, 1);
    s.isph.fail_on_no_converge = r.choice("isph.on_no_converge", false, {{"warn", false}, {"fail", true}});
    s.isph.shifting = r.choice("isph.shifting", true, {{"none", false}, {"lind", true}});
    if (!s.isph.shifting)
        for (const char* key : {"isph.shifting_a", "isph.shifting_cap"})
            if (r.has(key)) r.fail(key, "applies to isph.shifting = \"lind\" only");
    s.isph.shifting_a = r.number_at_least("isph.shifting_a", s.isph.shifting_a, 0.0, true);
    s.isph.shifting_cap = r.number_at_least("isph.shifting_cap", s.isph.shifting_cap, 0.0, false);
    // So that every case file runs with --set method.scheme=isph, WCSPH's wall settings are
    // accepted with ISPH and noted as without effect (note_inert_keys).
    if (s.method.scheme == SchemeKind::isph) s.boundary.extrapolated_walls = false, s.boundary.hydrostatic_dummies = false;

    if (!r.has("time.t_end")) r.fail("time.t_end", "required: the simulated time in s");
    s.time.t_end = r.number_at_least("time.t_end", 0.0, 0.0, true);
    // WCSPH with the continuity density steps by Verlet with dual stepping by default (docs/
    // evidence.md, time.stepping: perf/run_vs_error.py --combinations), where Verlet applies
    // (not with the kernel correction or antuono's diffusion); otherwise, and with summation
    // (the paper's), by the predictor-corrector.
    const bool by_verlet = s.method.scheme == SchemeKind::wcsph && s.method.density == DensityMode::continuity &&
                           !s.corrections.kernel_gradient && s.wcsph.density_diffusion != DensityDiffusionKind::antuono;
    s.time.verlet = r.choice("time.integrator", by_verlet, {{"predictor_corrector", false}, {"verlet", true}});
    s.time.dual = r.choice("time.stepping", by_verlet && s.time.verlet, {{"single", false}, {"dual", true}});
    // WCSPH's default is 0.6 with dual stepping (its list's skin leaves room for it), 0.3
    // otherwise: measured by perf/run_vs_error.py's time-step axis, its dry dam break front
    // moves by under 1 % and case A's probe noise by under 15 % from 0.1 to 0.3, at a third of
    // the steps; ISPH keeps 0.1 (at 0.2 its front moves 3.5-4.4 %, at 0.3 the dry dam break
    // diverges). The paper's case files set 0.1 themselves.
    const double default_courant = s.method.scheme != SchemeKind::wcsph ? 0.1 : s.time.dual ? 0.6 : 0.3;
    s.time.courant = r.number_at_least("time.courant", default_courant, 0.0, true);
    if (s.time.courant > 1.0) r.fail("time.courant", "expected a number in (0, 1]");
    // Eq. 23 applies one C_t to its three bounds; each may have its own (by default courant's,
    // but ISPH's force bound on the whole acceleration: 0.05, measured on perf/stability.py's
    // grid of case A, where 12 of 18 runs complete against 6 with courant's, for 1 % more
    // steps on the dry dam break (its front within 0.4 %), 3-7 % more on Buchner's and 12 % more
    // on case A; 0.025 completes the same 12 at 40 % more on case A and moved Buchner's
    // impact and back-wave beyond their spread; docs/evidence.md, time.courant_force).
    const double default_courant_force = s.method.scheme == SchemeKind::isph ? 0.05 : s.time.courant;
    for (auto [key, value, default_value] :
         {std::tuple{"time.courant_force", &s.time.courant_force, default_courant_force},
          std::tuple{"time.courant_viscous", &s.time.courant_viscous, s.time.courant}}) {
        *value = r.number_at_least(key, default_value, 0.0, true);
        if (*value > 1.0) r.fail(key, "expected a number in (0, 1]");
    }
    s.time.dt_max = r.number_at_least("time.dt_max", s.time.dt_max, 0.0, false);
    s.time.max_steps = r.integer("time.max_steps", 0, 0);
    // Verlet's continuity pass runs at the step's start, half a step from the density pass
    // that makes the correction matrices and antuono's density gradients.
    if (s.time.verlet && s.method.scheme == SchemeKind::wcsph && s.method.density == DensityMode::continuity) {
        if (s.corrections.kernel_gradient)
            r.fail("corrections.kernel_gradient", "not with time.integrator = \"verlet\": its continuity pass runs half a step "
                                                  "from the positions the correction is made at");
        if (s.wcsph.density_diffusion == DensityDiffusionKind::antuono)
            r.fail("wcsph.density_diffusion", "\"antuono\" not with time.integrator = \"verlet\": its continuity pass runs half "
                                              "a step from the positions its density gradients are made at");
    }
    // The dual criteria (Zhang, Rezavand & Hu 2020): the list once an advection step, the
    // acoustic steps inside it by Verlet, which needs no second list stage.
    if (s.time.dual && s.method.scheme == SchemeKind::wcsph && !s.time.verlet)
        r.fail("time.stepping", "\"dual\" needs time.integrator = \"verlet\" (the predictor-corrector's second stage reads "
                                "distances its list stored)");
    if (!s.time.dual)
        for (const char* key : {"time.courant_advection", "time.skin", "time.density_reinit"})
            if (r.has(key)) r.fail(key, "applies to time.stepping = \"dual\" only");
    s.time.courant_advection = r.number_at_least("time.courant_advection", s.time.courant_advection, 0.0, true);
    if (s.time.courant_advection > 1.0) r.fail("time.courant_advection", "expected a number in (0, 1]");
    s.time.skin = r.number_at_least("time.skin", s.time.skin, 0.0, true);
    if (s.time.skin > 1.0) r.fail("time.skin", "expected a number in (0, 1] (in h)");
    s.time.density_reinit = r.choice("time.density_reinit", true, {{"free-surface", true}, {"none", false}});
    if (s.method.density == DensityMode::summation) s.time.density_reinit = false;   // noted by note_inert_keys
    if (s.method.scheme == SchemeKind::isph) s.time.dual = false;   // noted by note_inert_keys

    s.output.file = r.string("output.file", s.case_info.name + ".h5");
    s.output.every = r.number_at_least("output.every", 0.0, 0.0, false);
    r.mark("output.fields");
    if (const toml::node* n = r.find("output.fields")) {
        const toml::array* a = n->as_array();
        if (!a) r.fail("output.fields", "expected an array of field names");
        for (const auto& e : *a) {
            const auto name = e.value<std::string>();
            const auto& all = all_frame_fields();
            if (!name || std::find(all.begin(), all.end(), *name) == all.end())
                r.fail("output.fields", "unknown field " + repr(e) + "; fields are x, z, ux, uz, rho, p, kind, id, surface");
            s.output.fields.push_back(*name);
        }
        for (const char* required : {"x", "z", "id"})
            if (std::find(s.output.fields.begin(), s.output.fields.end(), required) == s.output.fields.end())
                r.fail("output.fields", std::string("must include \"") + required + "\" (every frame carries positions and ids)");
    } else {
        s.output.fields = all_frame_fields();
    }

    if (s.domain.hydrostatic_start && (!s.has_walls() || !s.domain.circles.empty()))
        r.fail("domain.initial_pressure", "\"hydrostatic\" needs a tank and rectangles or polygons of fluid (its depth is "
                                          "measured from the top of the fluid shapes above each particle)");
    if (s.domain.hydrostatic_start && s.physics.gravity_ramp > 0)
        r.fail("physics.gravity_ramp", "a ramp starts without gravity, so it needs domain.initial_pressure = \"zero\" "
                                       "(the hydrostatic start already carries the full weight)");
    if (s.domain.hydrostatic_start && s.method.density == DensityMode::summation && s.method.scheme == SchemeKind::wcsph)
        r.fail("domain.initial_pressure", "\"hydrostatic\" needs method.density = \"continuity\": density summation "
                                          "recomputes the density from the positions, so a start pressure would be lost");
    read_probes(r, root, s);
    read_walls(r, root, s);
    s.domain.max_particles = r.number_at_least("domain.max_particles", s.domain.max_particles, 1.0, false);
    check_probe_positions(r, s);
    r.reject_unknown(root, "");
    resolve_derived(s);
    resolve_preconditioner(s);
    note_inert_keys(r, s);
    check_particle_count(r, s);
    const bool needs_c_s = s.method.scheme == SchemeKind::wcsph || s.viscosity.model == ViscosityModel::artificial;
    if (needs_c_s && !(s.sound_speed > 0))
        r.fail(s.wcsph.c_s > 0 ? "wcsph.c_s" : "wcsph.u_ref",
               "the sound speed resolves to 0 (u_ref = sqrt(2 g H) is 0 without gravity): set wcsph.c_s, or wcsph.u_ref");
    return s;
}
}  // namespace

namespace {
// Shortest text that reads back as the same double.
std::string num(double v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    std::string out(buf, res.ptr);
    if (out.find_first_of(".eEn") == std::string::npos) out += ".0";
    return out;
}
// A TOML basic string: double quotes, with backslash, quote and control characters escaped.
std::string str(const std::string& v) {
    std::string out = "\"";
    for (const char c : v) {
        if (c == '"' || c == '\\') out += '\\', out += c;
        else if (c == '\n') out += "\\n";
        else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else out += c;
    }
    return out + "\"";
}
const char* density_diffusion_name(DensityDiffusionKind k) {
    switch (k) {
        case DensityDiffusionKind::molteni: return "molteni";
        case DensityDiffusionKind::antuono: return "antuono";
        case DensityDiffusionKind::fourtakas: return "fourtakas";
        default: return "none";
    }
}
}  // namespace

std::string auto_preconditioner_choice(const Settings& s) {
    if (s.method.scheme != SchemeKind::isph || !s.isph.preconditioner_auto) return "";
    std::ostringstream os;
    os.precision(3);
    os << "isph.preconditioner = \"auto\" chose \"" << (s.isph.preconditioner == Preconditioner::boomeramg ? "boomeramg" : "jacobi")
       << "\": about " << s.isph.ppe_rows_estimate << " rows at tol " << s.isph.tol << " (BoomerAMG from "
       << Settings::amg_from_rows << " rows or below tol " << Settings::amg_below_tol << ")";
    if (s.isph.solver == PpeBackendKind::eigen_bicgstab) os << "; Eigen has only Jacobi";
    return os.str();
}

std::string settings_to_toml(const Settings& s) {
    std::ostringstream os;
    const auto vertices = [&os](const WallShape& shape) {   // [[x, z], ...]
        os << "[";
        for (std::size_t v = 0; v < shape.x.size(); ++v) os << (v ? ", " : "") << "[" << num(shape.x[v]) << ", " << num(shape.z[v]) << "]";
        os << "]";
    };
    const char* scheme = s.method.scheme == SchemeKind::wcsph ? "wcsph" : "isph";
    const char* kernel = s.method.kernel == KernelKind::cubic ? "cubic" : "wendland";
    const char* density = s.method.density == DensityMode::summation ? "summation" : "continuity";
    const char* viscosity = s.viscosity.model == ViscosityModel::laminar ? "laminar" : "artificial";
    os << "[case]\nname = " << str(s.case_info.name) << "\ndescription = " << str(s.case_info.description) << "\n\n";
    os << "[domain]\n";
    if (s.has_walls()) os << "tank = [" << num(s.domain.tank_length) << ", " << num(s.domain.tank_height) << "]\n";
    os << "fluid = [";
    for (std::size_t k = 0; k < s.domain.fluid.size(); ++k) {
        const Rect& f = s.domain.fluid[k];
        os << (k ? ", " : "") << "[" << num(f.x0) << ", " << num(f.z0) << ", " << num(f.width) << ", " << num(f.height) << "]";
    }
    os << "]\ncircles = [";
    for (std::size_t k = 0; k < s.domain.circles.size(); ++k) {
        const Circle& c = s.domain.circles[k];
        os << (k ? ", " : "") << "[" << num(c.xc) << ", " << num(c.zc) << ", " << num(c.radius) << "]";
    }
    os << "]\nfluid_polygons = [";
    for (std::size_t k = 0; k < s.domain.fluid_polygons.size(); ++k) os << (k ? ", " : ""), vertices(s.domain.fluid_polygons[k]);
    os << "]\ninitial_velocity_gradient = [[" << num(s.domain.gxx) << ", " << num(s.domain.gxz) << "], [" << num(s.domain.gzx)
       << ", " << num(s.domain.gzz) << "]]";
    os << "\ndr0 = " << num(s.domain.dr0) << "\ninitial_pressure = \"" << (s.domain.hydrostatic_start ? "hydrostatic" : "zero")
       << "\"\nmax_particles = " << num(s.domain.max_particles) << "\n\n";
    os << "[physics]\nrho0 = " << num(s.physics.rho0) << "\nnu = " << num(s.physics.nu) << "\ngravity = ["
       << num(s.physics.gx) << ", " << num(s.physics.gz) << "]\ngravity_ramp = " << num(s.physics.gravity_ramp) << "\n\n";
    os << "[method]\nscheme = \"" << scheme << "\"\nkernel = \"" << kernel << "\"\nh_factor = " << num(s.method.h_factor)
       << "\ndensity = \"" << density << "\"\n";
    if (s.method.surface_detection == SurfaceDetection::divergence)
        os << "surface_detection = \"divergence\"\nsurface_div_threshold = " << num(s.method.surface_div_threshold) << "\n\n";
    else
        os << "surface_detection = \"density\"\nsurface_beta = " << num(s.method.surface_beta) << "\n\n";
    os << "[viscosity]\nmodel = \"" << viscosity << "\"\nalpha = " << num(s.viscosity.alpha) << "\n"
       << (s.viscosity.model == ViscosityModel::artificial ? "alpha_wall = " + num(s.viscosity.alpha_wall) + "\n" : std::string())
       << "turbulence = \""
       << (s.viscosity.smagorinsky ? "smagorinsky" : "none") << "\"\ncs = " << num(s.viscosity.cs)
       << "\nsurface = " << (s.viscosity.surface ? "true" : "false") << "\nalpha_s = " << num(s.viscosity.alpha_s) << "\n\n";
    os << "[corrections]\nkernel_gradient = " << (s.corrections.kernel_gradient ? "true" : "false")
       << "\ntensile = " << (s.corrections.tensile ? "true" : "false") << "\n\n";
    if (s.boundary.treatment == BoundaryTreatment::repulsive)
        os << "[boundary]\ntreatment = \"repulsive\"\nr_b = " << num(s.boundary.r_b) << "\nD = " << num(s.boundary.D) << "\n\n";
    else if (s.boundary.treatment == BoundaryTreatment::mirror)
        os << "[boundary]\ntreatment = \"mirror\"\nslip = \"" << (s.boundary.no_slip ? "no-slip" : "free") << "\"\n";
    else if (s.boundary.treatment == BoundaryTreatment::none)
        os << "[boundary]\ntreatment = \"none\"\n";
    else
        os << "[boundary]\ntreatment = \"dummy\"\nlayers = " << s.dummy_layers << "\nwall_pressure = \""
           << (s.boundary.extrapolated_walls ? "extrapolated" : "density") << "\"\n";
    if (s.boundary.treatment == BoundaryTreatment::none) os << "\n";
    else if (s.boundary.treatment != BoundaryTreatment::repulsive)
        os << "dummy_pressure = \"" << (s.boundary.hydrostatic_dummies ? "hydrostatic" : "copy") << "\"\n\n";
    os << "[wcsph]\nc_s = " << num(s.sound_speed) << "\nc_factor = " << num(s.wcsph.c_factor) << "\nu_ref = "
       << num(s.wcsph.u_ref) << "\ngamma = " << num(s.wcsph.gamma) << "\ndensity_diffusion = \""
       << density_diffusion_name(s.wcsph.density_diffusion) << "\"\n"
       << (s.wcsph.density_diffusion != DensityDiffusionKind::none ? "delta = " + num(s.wcsph.delta) + "\n" : std::string())
       << "surface_pressure = \""
       << (s.wcsph.zero_surface_pressure ? "zero" : s.wcsph.nonnegative_surface_pressure ? "tait-nonnegative" : "tait")
       << "\"\nformulation = \"" << (s.wcsph.riemann ? "riemann" : "standard") << "\"\n"
       << "\n";
    if (s.method.scheme == SchemeKind::isph)
        os << "[isph]\nvariant = \"" << (s.isph.variant == IsphVariant::dv ? "dv" : "di") << "\"\n"
           << (s.isph.variant == IsphVariant::di
                   ? "di_relaxation = " + num(s.isph.di_relaxation) + "\ndi_smoothing = " + std::to_string(s.isph.di_smoothing) +
                         "\ndi_timescale = \"" + (s.isph.di_gravity_timescale ? "gravity" : "step") + "\"\n"
                   : std::string())
           << "surface_correction = " << (s.isph.surface_correction ? "true" : "false") << "\nsurface_laplacian = \""
           << (s.isph.consistent_laplacian ? "consistent" : "brookshaw") << "\"\nnegative_pressure = \""
           << (s.isph.zero_negative_pressure ? "zero" : s.isph.zero_negative_wall_pressure ? "walls" : "keep") << "\"\npressure_gradient = \""
           << (s.isph.difference_gradient ? "difference" : "symmetric") << "\"\nsolver = \""
           << (s.isph.solver == PpeBackendKind::hypre_bicgstab ? "hypre-bicgstab" : "eigen-bicgstab") << "\"\npreconditioner = \""
       << (s.isph.preconditioner == Preconditioner::jacobi ? "jacobi" : "boomeramg") << "\"\ntol = " << num(s.isph.tol)
       << "\nmax_iter = " << s.isph.max_iter
       << (s.isph.preconditioner == Preconditioner::boomeramg ? "\namg_reuse_steps = " + std::to_string(s.isph.amg_reuse_steps) : std::string())
       << "\non_no_converge = \"" << (s.isph.fail_on_no_converge ? "fail" : "warn")
       << "\"\nshifting = \"" << (s.isph.shifting ? "lind" : "none") << "\"\n"
       << (s.isph.shifting ? "shifting_a = " + num(s.isph.shifting_a) + "\nshifting_cap = " + num(s.isph.shifting_cap) + "\n"
                           : std::string())
       << "\n";
    os << "[time]\nt_end = " << num(s.time.t_end) << "\ncourant = " << num(s.time.courant) << "\ncourant_force = "
       << num(s.time.courant_force) << "\ncourant_viscous = " << num(s.time.courant_viscous) << "\ndt_max = "
       << num(s.time.dt_max) << "\nmax_steps = " << s.time.max_steps << "\nintegrator = \""
       << (s.time.verlet ? "verlet" : "predictor_corrector") << "\"\nstepping = \"" << (s.time.dual ? "dual" : "single") << "\"\n"
       << (s.time.dual ? "courant_advection = " + num(s.time.courant_advection) + "\nskin = " + num(s.time.skin) +
                             "\ndensity_reinit = \"" + (s.time.density_reinit ? "free-surface" : "none") + "\"\n"
                       : std::string())
       << "\n";
    os << "[output]\nfile = " << str(s.output.file) << "\nevery = " << num(s.output.every) << "\nfields = [";
    for (std::size_t k = 0; k < s.output.fields.size(); ++k) os << (k ? ", " : "") << str(s.output.fields[k]);
    os << "]\n";
    for (const ProbeSpec& p : s.probes) {
        os << "\n[[probes]]\nname = " << str(p.name) << "\n";
        if (p.kind == ProbeKind::pressure)
            os << "kind = \"pressure\"\nposition = [" << num(p.x) << ", " << num(p.z) << "]\nmin_fill = " << num(p.min_fill) << "\n";
        if (p.kind == ProbeKind::height) os << "kind = \"height\"\nposition = [" << num(p.x) << "]\n";
        if (p.kind == ProbeKind::front) os << "kind = \"front\"\n";
    }
    for (const WallShape& w : s.walls) {
        os << "\n[[walls]]\nname = " << str(w.name) << "\n" << (w.closed ? "polygon" : "polyline") << " = ";
        vertices(w);
        os << "\n";
        const WallMotion& m = w.motion;
        if (m.law == WallMotion::Law::translate)
            os << "motion = \"translate\"\nvelocity = [" << num(m.vx) << ", " << num(m.vz) << "]\nstart = " << num(m.start) << "\n";
        if (m.law == WallMotion::Law::sinusoid)
            os << "motion = \"sinusoid\"\namplitude = [" << num(m.amp_x) << ", " << num(m.amp_z) << "]\nperiod = " << num(m.period)
               << "\nstart = " << num(m.start) << "\n";
    }
    return os.str();
}

}  // namespace wisp
