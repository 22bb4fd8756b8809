#include "result_info.hpp"

#include <hdf5.h>

#include <filesystem>
#include <ostream>
#include <vector>

#include "errors.hpp"
#include "hdf5_util.hpp"

namespace wisp {

using h5::children;
using h5::dataset_length;
using h5::has_attr;
using h5::number_attr;
using h5::string_attr;

void print_result_info(const std::string& path, std::ostream& os) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": not an HDF5 file");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0 || !has_attr(f, "wisp_version")) {
        if (f >= 0) H5Fclose(f);
        throw InputError(path + ": not a wisp result file (no wisp_version attribute)");
    }
    os << "file:        " << path << "\n"
       << "wisp:        " << string_attr(f, "wisp_version") << ", created " << string_attr(f, "created") << "\n"
       << "scheme:      " << string_attr(f, "scheme") << "\n";
    const std::string toml = string_attr(f, "case_toml");
    const std::size_t name_at = toml.find("name = ");
    if (name_at != std::string::npos) os << "case:        " << toml.substr(name_at + 7, toml.find('\n', name_at) - name_at - 7) << "\n";

    const hid_t frames = H5Gopen2(f, "frames", H5P_DEFAULT);
    std::vector<std::string> names;   // complete frames: t and step are written last
    for (const auto& name : children(frames)) {
        const hid_t g = H5Gopen2(frames, name.c_str(), H5P_DEFAULT);
        if (g >= 0 && has_attr(g, "t") && has_attr(g, "step")) names.push_back(name);
        if (g >= 0) H5Gclose(g);
    }
    const std::size_t cut_short = children(frames).size() - names.size();
    os << "frames:      " << names.size();
    if (cut_short) os << " complete (and " << cut_short << " cut short by a kill, which readers skip)";
    if (!names.empty()) {
        const hid_t first = H5Gopen2(frames, names.front().c_str(), H5P_DEFAULT);
        const hid_t last = H5Gopen2(frames, names.back().c_str(), H5P_DEFAULT);
        os << " (t = " << number_attr(first, "t") << " .. " << number_attr(last, "t") << " s, "
           << dataset_length(first, "id") << " particles each; fields:";
        for (const auto& field : children(first)) os << " " << field;
        os << ")";
        H5Gclose(first);
        H5Gclose(last);
    }
    os << "\n";
    H5Gclose(frames);

    const hid_t series = H5Gopen2(f, "series", H5P_DEFAULT);
    os << "series:      " << dataset_length(series, "t") << " steps\n";
    H5Gclose(series);

    const hid_t probes = H5Gopen2(f, "probes", H5P_DEFAULT);
    for (const auto& name : children(probes)) {
        const hid_t g = H5Gopen2(probes, name.c_str(), H5P_DEFAULT);
        os << "probe:       " << name << " (" << string_attr(g, "kind") << ", " << string_attr(g, "unit");
        const std::string pos = string_attr(g, "position");
        if (!pos.empty()) os << ", at " << pos;
        os << "): " << dataset_length(g, "value") << " values\n";
        H5Gclose(g);
    }
    H5Gclose(probes);

    if (h5::exists(f, "restarts")) {
        const hid_t restarts = H5Gopen2(f, "restarts", H5P_DEFAULT);
        const auto names = children(restarts);
        os << "restarts:    " << names.size();
        for (const auto& name : names) {
            const hid_t r = H5Gopen2(restarts, name.c_str(), H5P_DEFAULT);
            os << "; from frame " << number_attr(r, "from_frame") << " (t = " << number_attr(r, "t") << " s) on "
               << string_attr(r, "created");
            const std::string changes = string_attr(r, "changes");
            if (!changes.empty()) os << (number_attr(r, "forced") > 0 ? ", forced: " : ", changed: ") << changes;
            H5Gclose(r);
        }
        os << "\n";
        H5Gclose(restarts);
    }
    if (H5Lexists(f, "summary", H5P_DEFAULT) > 0) {
        const hid_t g = H5Gopen2(f, "summary", H5P_DEFAULT);
        os << "summary:     " << string_attr(g, "status") << "; t = " << number_attr(g, "t") << " s, steps = "
           << number_attr(g, "steps");
        if (H5Aexists(g, "advection_steps") > 0) os << " (" << number_attr(g, "advection_steps") << " advection steps)";
        os << ", particles = " << number_attr(g, "particles") << " fluid + "
           << number_attr(g, "boundary_particles") << " boundary, wall_s = " << number_attr(g, "wall_s")
           << ", mean_dt = " << number_attr(g, "mean_dt");
        if (H5Aexists(g, "ranks") > 0)   // files before 2026-12-22 do not say
            os << ", ranks = " << number_attr(g, "ranks") << ", threads = " << number_attr(g, "threads");
        os << "\n"
           << "phases (s):  neighbours " << number_attr(g, "neighbours") << ", density " << number_attr(g, "density")
           << ", forces " << number_attr(g, "forces") << ", integration " << number_attr(g, "integration")
           << ", output " << number_attr(g, "output") << ", ppe_assemble " << number_attr(g, "ppe_assemble")
           << ", ppe_solve " << number_attr(g, "ppe_solve");
        if (H5Aexists(g, "exchange") > 0)   // files before 2026-12-22 do not say
            os << ", exchange " << number_attr(g, "exchange") << " (" << number_attr(g, "exchange_bytes") << " B)";
        os << "\n"
           << "walls:       fluid_outside " << number_attr(g, "fluid_outside") << ", fluid_in_walls "
           << number_attr(g, "fluid_in_walls") << ", mirror_bounces "
           << number_attr(g, "mirror_bounces") << ", spilled " << number_attr(g, "spilled") << "\n";
        if (number_attr(g, "ppe_iters_mean") > 0)
            os << "PPE:         " << number_attr(g, "ppe_iters_mean") << " BiCGSTAB iterations a step"
               << (H5Aexists(g, "preconditioner") > 0 ? " (preconditioner " + string_attr(g, "preconditioner") + ")" : std::string())
               << ", "
               << number_attr(g, "ppe_unconverged") << " solves stopped at isph.max_iter\n";
        H5Gclose(g);
    } else {
        os << "summary:     none (the run is still going, or it was killed before it ended)\n";
    }
    H5Fclose(f);
}

}  // namespace wisp
