#include "restart.hpp"

#include <hdf5.h>
#include "toml_parser.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "cell_grid.hpp"
#include "errors.hpp"
#include "hdf5_util.hpp"
#include "result_file.hpp"

namespace wisp {

namespace {

// The fields a step needs from a frame; x, z, id are always written.
const char* const state_fields[] = {"x", "z", "ux", "uz", "rho", "p", "kind", "sort_order"};

// An open result file, closed on every path out.
class OpenFile {
public:
    explicit OpenFile(const std::string& path) {
        if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such result file");
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        if (H5Fis_hdf5(path.c_str()) <= 0)
            throw InputError(path + ": not a readable HDF5 file (truncated, or not HDF5 at all)");
        id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        if (id_ < 0) throw InputError(path + ": cannot be opened (damaged, or open for writing by a running wisp)");
        if (!h5::has_attr(id_, "wisp_version") || !h5::has_attr(id_, "case_toml") || !h5::exists(id_, "frames")) {
            H5Fclose(id_);
            throw InputError(path + ": not a wisp result file (no wisp_version, case_toml or /frames)");
        }
    }
    ~OpenFile() { H5Fclose(id_); }
    OpenFile(const OpenFile&) = delete;
    OpenFile& operator=(const OpenFile&) = delete;
    hid_t id() const { return id_; }

private:
    hid_t id_ = -1;
};

class OpenGroup {
public:
    OpenGroup(hid_t loc, const std::string& name) : id_(H5Gopen2(loc, name.c_str(), H5P_DEFAULT)) {}
    ~OpenGroup() {
        if (id_ >= 0) H5Gclose(id_);
    }
    OpenGroup(const OpenGroup&) = delete;
    OpenGroup& operator=(const OpenGroup&) = delete;
    hid_t id() const { return id_; }

private:
    hid_t id_;
};

// The frames that are complete (they have their time and step, written last), in order.
std::vector<int> complete_frames(hid_t file, const std::string& path) {
    std::vector<int> out;
    const OpenGroup frames(file, "frames");
    for (const std::string& name : h5::children(frames.id())) {
        const OpenGroup g(frames.id(), name);
        const bool numbered = !name.empty() && name.size() <= 9 && name.find_first_not_of("0123456789") == std::string::npos;
        if (!numbered) throw InputError(path + ": /frames/" + name + " is not a frame wisp writes (they are numbered 000000, ...)");
        if (g.id() >= 0 && h5::has_attr(g.id(), "t") && h5::has_attr(g.id(), "step")) out.push_back(std::stoi(name));
    }
    return out;
}

// Every leaf of a TOML table as "dotted.key" -> its value as text (arrays whole).
void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out) {
    for (const auto& [k, node] : t) {
        const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (const toml::table* sub = node.as_table()) {
            flatten(*sub, key, out);
        } else {
            out[key] = toml_text(node);
        }
    }
}

// "key: old -> new" for each key whose resolved value differs.
std::vector<std::string> differences(const Settings& before, const Settings& after) {
    std::map<std::string, std::string> a, b;
    flatten(toml::parse(settings_to_toml(before)), "", a);
    flatten(toml::parse(settings_to_toml(after)), "", b);
    std::vector<std::string> out;
    for (const auto& [key, value] : b) {
        const auto it = a.find(key);
        const std::string old = it == a.end() ? "(absent)" : it->second;
        if (old != value) out.push_back(key + ": " + old + " -> " + value);
    }
    for (const auto& [key, value] : a)
        if (!b.count(key)) out.push_back(key + ": " + value + " -> (absent)");
    return out;
}

// What a restart may change without --force: how long the run goes, what it writes, and
// the guard on the particle count (it changes no particle).
bool free_to_change(const std::string& change) {
    for (const char* key : {"time.t_end:", "output.every:", "output.fields:", "domain.max_particles:"})
        if (change.rfind(key, 0) == 0) return true;
    return false;
}

// Keys whose default changed after files were written without them: the key, the text the
// stored case_toml must hold for the old behaviour to apply, and the setting it ran with.
struct LegacyDefault {
    const char* key;
    const char* only_if;
    const char* ran_with;
};
constexpr LegacyDefault legacy_defaults[] = {
    {"wall_pressure", "treatment = \"dummy\"", "boundary.wall_pressure=density"},   // dummy walls by their own density
    {"surface_pressure", "[wcsph]", "wcsph.surface_pressure=zero"},                   // P = 0 on WCSPH's free surface
};

}  // namespace

RestartPlan plan_restart(const RestartRequest& rq) {
    RestartPlan plan;
    plan.source = rq.file;
    plan.target = rq.out.empty() ? rq.file : rq.out;
    const OpenFile f(rq.file);
    const std::string origin = rq.file + " (its case_toml)";
    const std::string stored = h5::string_attr(f.id(), "case_toml");
    // A file written before a key existed ran as that key's old behaviour, which may no
    // longer be the default: it continues as it ran.
    std::vector<std::string> as_it_ran;
    for (const LegacyDefault& d : legacy_defaults)
        if (stored.find(d.key) == std::string::npos && stored.find(d.only_if) != std::string::npos)
            as_it_ran.push_back(d.ran_with);
    const Settings before = load_case_text(stored, origin, as_it_ran);
    std::vector<std::string> overrides = as_it_ran;
    overrides.insert(overrides.end(), rq.overrides.begin(), rq.overrides.end());
    plan.settings = rq.case_path.empty() ? load_case_text(stored, origin, overrides) : load_case(rq.case_path, rq.overrides);
    // The stored case lists every key, so its keys without effect were noted when the run
    // began; the restart notes only those its --set gives again.
    if (rq.case_path.empty()) {
        std::vector<std::string>& notes = plan.settings.notes;
        notes.erase(std::remove_if(notes.begin(), notes.end(),
                                   [&](const std::string& note) {
                                       return std::none_of(rq.overrides.begin(), rq.overrides.end(), [&](const std::string& o) {
                                           return note.find(": " + o.substr(0, o.find('=')) + " has no effect here") !=
                                                  std::string::npos;
                                       });
                                   }),
                    notes.end());
    }
    plan.settings.output.file = before.output.file;   // the target is the file or --out, never the case's
    plan.changes = differences(before, plan.settings);
    plan.settings.output.file = plan.target;

    const std::vector<int> frames = complete_frames(f.id(), rq.file);
    if (frames.empty()) throw InputError(rq.file + ": has no complete frame to continue from");
    plan.frame = rq.from_frame < 0 ? frames.back() : rq.from_frame;
    if (!std::binary_search(frames.begin(), frames.end(), plan.frame))
        throw InputError(rq.file + ": --from-frame " + std::to_string(plan.frame) + ": no such complete frame (there are " +
                         std::to_string(frames.size()) + ", " + std::to_string(frames.front()) + " to " +
                         std::to_string(frames.back()) + ")");
    const OpenGroup g(f.id(), "frames/" + frame_name(plan.frame));
    for (const char* field : state_fields)
        if (!h5::exists(g.id(), field))
            throw InputError(rq.file + ": frame " + std::to_string(plan.frame) + " has no '" + field +
                             "' (output.fields left it out), so no run can continue from it");
    plan.t = h5::number_attr(g.id(), "t");
    if (!(plan.settings.time.t_end > plan.t * (1 + 1e-12)))
        throw InputError(rq.file + ": time.t_end = " + std::to_string(plan.settings.time.t_end) + " s is not after frame " +
                         std::to_string(plan.frame) + "'s t = " + std::to_string(plan.t) +
                         " s: nothing to run (extend it with --set time.t_end=...)");

    std::string refused;
    for (const std::string& c : plan.changes)
        if (!free_to_change(c)) refused += (refused.empty() ? "" : "; ") + c;
    if (!refused.empty() && !rq.force)
        throw InputError(rq.file + ": a restart continues the same run; only time.t_end and [output] may change, but "
                         "these differ from the file's settings: " + refused + " (add --force to run anyway; the "
                         "change is then recorded in the file)");
    plan.forced = !refused.empty();
    const bool same_file = std::filesystem::weakly_canonical(plan.target) == std::filesystem::weakly_canonical(plan.source);
    plan.in_place = same_file;
    if (same_file && plan.frame != frames.back() && !rq.force)
        throw InputError(rq.file + ": continuing it from frame " + std::to_string(plan.frame) + " would discard frames " +
                         std::to_string(plan.frame + 1) + " to " + std::to_string(frames.back()) +
                         "; give --out NEW.h5 to keep them, or --force to discard them");
    if (!same_file && std::filesystem::path(plan.target).has_parent_path() &&
        !std::filesystem::is_directory(std::filesystem::path(plan.target).parent_path()))
        throw InputError(plan.target + ": the folder " + std::filesystem::path(plan.target).parent_path().string() +
                         " does not exist (create it first)");
    return plan;
}

void restore_frame(const std::string& path, int frame, World& w) {
    ParticleStore& ps = w.ps;
    const std::size_t n = w.persistent_count;
    if (ps.size() != n) throw InputError(path + ": a restart needs a freshly built world");
    const OpenFile f(path);
    const std::string where = path + ", frame " + std::to_string(frame);
    const OpenGroup g(f.id(), "frames/" + frame_name(frame));
    if (g.id() < 0) throw InputError(where + ": no such frame");
    const auto order = h5::read<std::uint32_t>(g.id(), "sort_order", where);
    const auto x = h5::read<double>(g.id(), "x", where), z = h5::read<double>(g.id(), "z", where);
    const auto ux = h5::read<double>(g.id(), "ux", where), uz = h5::read<double>(g.id(), "uz", where);
    const auto rho = h5::read<double>(g.id(), "rho", where), p = h5::read<double>(g.id(), "p", where);
    const auto kind = h5::read<std::uint8_t>(g.id(), "kind", where);
    for (const std::size_t len : {order.size(), x.size(), z.size(), ux.size(), uz.size(), rho.size(), p.size(), kind.size()})
        if (len != n)
            throw InputError(where + ": holds " + std::to_string(len) + " particles where the case makes " +
                             std::to_string(n) + " (a change of domain, dr0 or walls cannot be continued)");
    std::vector<std::uint8_t> seen(n, 0);
    for (const std::uint32_t id : order) {
        if (id >= n || seen[id]) throw InputError(where + ": sort_order is not a permutation of the particles");
        seen[id] = 1;
    }
    // A freshly built world holds particle id k at index k: the frame's order is the permutation.
    reorder(ps, order, w.reorder_bytes);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t id = ps.id[i];
        const bool was_fluid = ps.kind[i] == fluid, now = kind[id] == fluid || kind[id] == spilled;
        if (was_fluid != now) throw InputError(where + ": particle " + std::to_string(id) + " is of another kind than the case makes");
        ps.x[i] = x[id], ps.z[i] = z[id], ps.ux[i] = ux[id], ps.uz[i] = uz[id], ps.rho[i] = rho[id], ps.p[i] = p[id];
        ps.kind[i] = kind[id];
        if (kind[id] == spilled) ps.mass[i] = 0.0;
    }
    if (ps.carries_rates) {   // WCSPH's Verlet step
        for (auto [name, field] : {std::pair{"ax", &ps.ax}, std::pair{"az", &ps.az}, std::pair{"drho", &ps.drho}}) {
            if (H5Lexists(g.id(), name, H5P_DEFAULT) <= 0)
                throw InputError(where + ": holds no " + name + ", which time.integrator = \"verlet\" carries from step to "
                                         "step (the run was made with the predictor-corrector: continue it with that)");
            const auto values = h5::read<double>(g.id(), name, where);
            if (values.size() != n) throw InputError(where + ": " + name + " holds " + std::to_string(values.size()) + " particles");
            for (std::size_t i = 0; i < n; ++i) (*field)[i] = values[ps.id[i]];
        }
    }
    w.rates_carried = true;   // WCSPH's Verlet step: the acceleration's largest, read below
    w.t = h5::number_attr(g.id(), "t");
    w.step = h5::integer_attr(g.id(), "step");
    w.last_dt = h5::number_attr(g.id(), "last_dt");
    // Files before 2026-12-22 lack it: their restarts' first ISPH step bounds f_a by its own
    // acceleration alone, as they always did.
    if (H5Aexists(g.id(), "last_max_accel") > 0) w.last_max_accel = h5::number_attr(g.id(), "last_max_accel");
    w.spilled_count = h5::integer_attr(g.id(), "spilled");
    w.mirror_bounces = h5::integer_attr(g.id(), "mirror_bounces");
    // Files before 2026-12-22 lack it, and never ran time.stepping = "dual".
    if (H5Aexists(g.id(), "advection_steps") > 0) w.advection_steps = h5::integer_attr(g.id(), "advection_steps");
    w.ppe_iterations = h5::integer_attr(g.id(), "ppe_iterations");
    w.ppe_unconverged = h5::integer_attr(g.id(), "ppe_unconverged");
}

}  // namespace wisp
