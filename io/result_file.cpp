#include "result_file.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "errors.hpp"
#include "hdf5_util.hpp"
#include "version.hpp"

namespace wisp {

namespace {

std::string now_iso8601() {
    const std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return buf;
}

// A field in particle-id order, so that frames line up without a lookup, a piece at a
// time (h5::dataset). Only the particles that live through the run (ids below `count`):
// mirror walls' images are made anew each step.
template <class T>
void write_by_id(hid_t group, const char* name, const std::vector<T>& field, const ParticleStore& ps, std::size_t count) {
    h5::dataset<T>(group, name, count, [&](hsize_t first, hsize_t n, T* out) {
        for (hsize_t k = 0; k < n; ++k) out[k] = field[ps.index_of_id[first + k]];
    });
}

// /probes/NAME: its growing t and value, and what it measures, where.
void create_probe_group(hid_t probes, const ProbeSpec& spec) {
    const hid_t g = H5Gcreate2(probes, spec.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    h5::create_growing<double>(g, "t");
    h5::create_growing<double>(g, "value");
    const char* kind = spec.kind == ProbeKind::pressure ? "pressure" : spec.kind == ProbeKind::front ? "front" : "height";
    h5::attr(g, "kind", std::string(kind));
    h5::attr(g, "unit", std::string(spec.kind == ProbeKind::pressure ? "Pa" : "m"));
    if (spec.kind == ProbeKind::pressure) {
        h5::attr(g, "position", std::to_string(spec.x) + " " + std::to_string(spec.z));
        h5::attr(g, "min_fill", spec.min_fill);
    }
    if (spec.kind == ProbeKind::height) h5::attr(g, "position", std::to_string(spec.x));
    H5Gclose(g);
}

const char* series_names[] = {"t", "dt", "mean_density_error", "max_speed", "kinetic_energy",
                              "ppe_iterations", "ppe_residual", "step_wall_s",
                              "dt_velocity", "dt_force", "dt_viscous", "dt_limit"};
bool integer_series(const std::string& name) { return name == "ppe_iterations" || name == "dt_limit"; }

// A column a file written before it existed lacks: made, its earlier rows filled with
// "not recorded" (NaN, or -1 for dt_limit), so that a restart appends to every column.
void add_missing_column(hid_t series, const char* name, hsize_t rows) {
    if (h5::exists(series, name)) return;
    if (integer_series(name)) {
        h5::create_growing<int>(series, name);
        h5::append(series, name, std::vector<int>(rows, -1));
    } else {
        h5::create_growing<double>(series, name);
        h5::append(series, name, std::vector<double>(rows, std::numeric_limits<double>::quiet_NaN()));
    }
}

}  // namespace

ResultFile::ResultFile(const std::string& path, const World& w, const std::string& scheme, const std::string& case_toml)
    : path_(path), fields_(w.settings.output.fields), particles_(w.persistent_count) {
    const std::filesystem::path p(path);
    xdmf_path_ = std::filesystem::path(p).replace_extension(".xdmf").string();
    // A folder that is not there is a typo more often than a wish: say so, create nothing.
    if (p.has_parent_path() && !std::filesystem::is_directory(p.parent_path()))
        throw InputError(path + ": the folder " + p.parent_path().string() + " does not exist (create it first)");
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw InputError(path + ": cannot create the result file");
    h5::attr(file_, "wisp_version", std::string(wisp_version));
    h5::attr(file_, "scheme", scheme);
    h5::attr(file_, "case_toml", case_toml);
    h5::attr(file_, "created", now_iso8601());
    H5Gclose(H5Gcreate2(file_, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    // The XDMF's point-set topology: vertex k is particle id k in every frame.
    h5::dataset<std::uint32_t>(file_, "vertices", particles_, [](hsize_t first, hsize_t n, std::uint32_t* out) {
        for (hsize_t k = 0; k < n; ++k) out[k] = static_cast<std::uint32_t>(first + k);
    });

    const hid_t series = H5Gcreate2(file_, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const char* name : series_names) {
        if (integer_series(name)) h5::create_growing<int>(series, name);
        else h5::create_growing<double>(series, name);
    }
    H5Gclose(series);

    const hid_t probes = H5Gcreate2(file_, "probes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const ProbeSpec& spec : w.settings.probes) {
        create_probe_group(probes, spec);
        probe_names_.push_back(spec.name);
    }
    H5Gclose(probes);
    probe_values_.resize(probe_names_.size());
    flush();
}

ResultFile::ResultFile(const std::string& path, const World& w, const Continuation& c)
    : path_(path), fields_(w.settings.output.fields), particles_(w.persistent_count) {
    xdmf_path_ = std::filesystem::path(path).replace_extension(".xdmf").string();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file_ < 0) throw InputError(path + ": cannot open the result file for writing");
    const hid_t frames = H5Gopen2(file_, "frames", H5P_DEFAULT);
    double t_frame = 0.0;
    for (const std::string& name : h5::children(frames)) {
        if (std::stoi(name) > c.frame) {   // later frames, complete or not, are replaced by the continued run
            H5Ldelete(frames, name.c_str(), H5P_DEFAULT);
            continue;
        }
        const hid_t g = H5Gopen2(frames, name.c_str(), H5P_DEFAULT);
        frame_times_.push_back(h5::number_attr(g, "t"));
        std::vector<std::string> present;
        for (const std::string& f : all_frame_fields())
            if (h5::exists(g, f)) present.push_back(f);
        frame_fields_.push_back(present);
        H5Gclose(g);
    }
    H5Gclose(frames);
    t_frame = frame_times_.back();
    const double after = t_frame + 1e-12 * std::max(1.0, std::fabs(t_frame));   // rows up to the frame's time stay
    auto keep_until_frame = [&](hid_t g, const std::vector<const char*>& columns) {
        const std::vector<double> t = h5::read<double>(g, "t", path);
        const hsize_t keep = std::upper_bound(t.begin(), t.end(), after) - t.begin();
        for (const char* column : columns) h5::truncate(g, column, keep);
    };
    const hid_t series = H5Gopen2(file_, "series", H5P_DEFAULT);
    const hsize_t rows = h5::read<double>(series, "t", path).size();
    for (const char* name : series_names) add_missing_column(series, name, rows);
    keep_until_frame(series, std::vector<const char*>(std::begin(series_names), std::end(series_names)));
    H5Gclose(series);
    const hid_t probes = H5Gopen2(file_, "probes", H5P_DEFAULT);
    for (const ProbeSpec& spec : w.settings.probes) {
        if (!h5::exists(probes, spec.name)) create_probe_group(probes, spec);   // added with --force: rows start here
        const hid_t g = H5Gopen2(probes, spec.name.c_str(), H5P_DEFAULT);
        keep_until_frame(g, {"t", "value"});
        H5Gclose(g);
        probe_names_.push_back(spec.name);
    }
    H5Gclose(probes);
    probe_values_.resize(probe_names_.size());
    if (h5::exists(file_, "summary")) H5Ldelete(file_, "summary", H5P_DEFAULT);

    if (!h5::exists(file_, "restarts")) H5Gclose(H5Gcreate2(file_, "restarts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    const hid_t restarts = H5Gopen2(file_, "restarts", H5P_DEFAULT);
    const hid_t r = H5Gcreate2(restarts, frame_name(static_cast<int>(h5::children(restarts).size())).c_str(), H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
    h5::attr(r, "from_file", c.from_file);
    h5::attr(r, "from_frame", static_cast<std::int64_t>(c.frame));
    h5::attr(r, "t", t_frame);
    h5::attr(r, "created", now_iso8601());
    h5::attr(r, "wisp_version", std::string(wisp_version));
    h5::attr(r, "changes", c.changes);
    h5::attr(r, "forced", static_cast<std::int64_t>(c.forced));
    h5::attr(r, "previous_case_toml", h5::string_attr(file_, "case_toml"));
    H5Gclose(r);
    H5Gclose(restarts);
    h5::attr(file_, "case_toml", c.case_toml);
    flush();
    write_xdmf();
}

ResultFile::~ResultFile() {
    if (file_ < 0) return;
    try {
        flush();
    } catch (const RunFailure& e) {
        std::fprintf(stderr, "wisp: %s\n", e.what());   // a destructor must not throw
    }
    H5Fclose(file_);
}

void ResultFile::write_frame(const World& w) {
    const ParticleStore& ps = w.ps;
    const std::string name = "frames/" + frame_name(frames());
    const hid_t g = H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) throw RunFailure(path_ + ": cannot write " + name);
    for (const std::string& f : fields_) {
        if (f == "x") write_by_id(g, "x", ps.x, ps, particles_);
        else if (f == "z") write_by_id(g, "z", ps.z, ps, particles_);
        else if (f == "ux") write_by_id(g, "ux", ps.ux, ps, particles_);
        else if (f == "uz") write_by_id(g, "uz", ps.uz, ps, particles_);
        else if (f == "rho") write_by_id(g, "rho", ps.rho, ps, particles_);
        else if (f == "p") write_by_id(g, "p", ps.p, ps, particles_);
        else if (f == "kind") write_by_id(g, "kind", ps.kind, ps, particles_);
        else if (f == "id") write_by_id(g, "id", ps.id, ps, particles_);
        else if (f == "surface") write_by_id(g, "surface", ps.surface, ps, particles_);
    }
    h5::joined_columns(g, "xz", name + "/x", name + "/z", particles_);
    // What a restart needs beyond the fields (io/restart.hpp): the arrays' order, on which
    // the order of every sum depends, the rates WCSPH's Verlet step carries, and the counters.
    if (ps.carries_rates) {
        write_by_id(g, "ax", ps.ax, ps, particles_);
        write_by_id(g, "az", ps.az, ps, particles_);
        write_by_id(g, "drho", ps.drho, ps, particles_);
    }
    std::size_t next = 0;   // the array index the next piece starts from
    h5::dataset<std::uint32_t>(g, "sort_order", particles_, [&](hsize_t, hsize_t n, std::uint32_t* out) {
        for (hsize_t k = 0; k < n; ++next)
            if (ps.id[next] < particles_) out[k++] = ps.id[next];
    });
    h5::attr(g, "last_dt", w.last_dt);
    h5::attr(g, "last_max_accel", w.last_max_accel);
    h5::attr(g, "spilled", static_cast<std::int64_t>(w.spilled_count));
    h5::attr(g, "mirror_bounces", static_cast<std::int64_t>(w.mirror_bounces));
    h5::attr(g, "advection_steps", static_cast<std::int64_t>(w.advection_steps));
    h5::attr(g, "ppe_iterations", static_cast<std::int64_t>(w.ppe_iterations));
    h5::attr(g, "ppe_unconverged", static_cast<std::int64_t>(w.ppe_unconverged));
    // Written last: a frame with its time and step is complete.
    h5::attr(g, "step", static_cast<std::int64_t>(w.step));
    h5::attr(g, "t", w.t);
    H5Gclose(g);
    frame_times_.push_back(w.t);
    frame_fields_.push_back(fields_);
    flush();
    write_xdmf();
}

void ResultFile::add_probes(double t, const std::vector<double>& values) {
    probe_t_.push_back(t);
    for (std::size_t k = 0; k < values.size(); ++k) probe_values_[k].push_back(values[k]);
}

void ResultFile::flush() {
    if (!series_.empty()) {
        const hid_t g = H5Gopen2(file_, "series", H5P_DEFAULT);
        auto column = [&](const char* name, auto member) {
            std::vector<std::decay_t<decltype(series_[0].*member)>> col;
            col.reserve(series_.size());
            for (const SeriesRow& r : series_) col.push_back(r.*member);
            h5::append(g, name, col);
        };
        column("t", &SeriesRow::t);
        column("dt", &SeriesRow::dt);
        column("mean_density_error", &SeriesRow::mean_density_error);
        column("max_speed", &SeriesRow::max_speed);
        column("kinetic_energy", &SeriesRow::kinetic_energy);
        column("ppe_iterations", &SeriesRow::ppe_iterations);
        column("ppe_residual", &SeriesRow::ppe_residual);
        column("step_wall_s", &SeriesRow::step_wall_s);
        column("dt_velocity", &SeriesRow::dt_velocity);
        column("dt_force", &SeriesRow::dt_force);
        column("dt_viscous", &SeriesRow::dt_viscous);
        column("dt_limit", &SeriesRow::dt_limit);
        H5Gclose(g);
        series_.clear();
    }
    if (!probe_t_.empty()) {
        for (std::size_t k = 0; k < probe_names_.size(); ++k) {
            const hid_t g = H5Gopen2(file_, ("probes/" + probe_names_[k]).c_str(), H5P_DEFAULT);
            h5::append(g, "t", probe_t_);
            h5::append(g, "value", probe_values_[k]);
            H5Gclose(g);
            probe_values_[k].clear();
        }
        probe_t_.clear();
    }
    if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw RunFailure(path_ + ": cannot flush the result file");
}

void ResultFile::write_summary(const RunSummary& s) {
    flush();
    const hid_t g = H5Gcreate2(file_, "summary", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    h5::attr(g, "status", s.status);
    h5::attr(g, "wall_s", s.wall_s);
    h5::attr(g, "t", s.t);
    h5::attr(g, "steps", static_cast<std::int64_t>(s.steps));
    h5::attr(g, "advection_steps", static_cast<std::int64_t>(s.advection_steps));
    h5::attr(g, "particles", static_cast<std::int64_t>(s.particles));
    h5::attr(g, "boundary_particles", static_cast<std::int64_t>(s.boundary_particles));
    h5::attr(g, "fluid_outside", static_cast<std::int64_t>(s.fluid_outside));
    h5::attr(g, "fluid_in_walls", static_cast<std::int64_t>(s.fluid_in_walls));
    h5::attr(g, "mirror_bounces", static_cast<std::int64_t>(s.mirror_bounces));
    h5::attr(g, "spilled", static_cast<std::int64_t>(s.spilled));
    h5::attr(g, "mean_dt", s.mean_dt);
    h5::attr(g, "ppe_iters_mean", s.ppe_iters_mean);
    h5::attr(g, "ppe_unconverged", static_cast<std::int64_t>(s.ppe_unconverged));
    h5::attr(g, "ranks", static_cast<std::int64_t>(s.ranks));
    h5::attr(g, "threads", static_cast<std::int64_t>(s.threads));
    if (!s.preconditioner.empty()) h5::attr(g, "preconditioner", s.preconditioner);
    h5::attr(g, "neighbours", s.times.neighbours);
    h5::attr(g, "density", s.times.density);
    h5::attr(g, "forces", s.times.forces);
    h5::attr(g, "integration", s.times.integration);
    h5::attr(g, "output", s.times.output);
    h5::attr(g, "ppe_assemble", s.times.ppe_assemble);
    h5::attr(g, "ppe_solve", s.times.ppe_solve);
    h5::attr(g, "exchange", s.times.exchange);
    h5::attr(g, "exchange_bytes", s.exchange_bytes);
    H5Gclose(g);
    flush();
}

// ParaView reads the frames through this file: one temporal collection of point sets.
void ResultFile::write_xdmf() const {
    const std::string h5_name = std::filesystem::path(path_).filename().string();
    const std::string tmp = xdmf_path_ + ".tmp";
    std::ofstream out(tmp);
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
        << "  <Grid Name=\"frames\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    auto item = [&](const std::string& frame, const std::string& field, const char* type, int precision) {
        out << "     <DataItem Dimensions=\"" << particles_ << "\" NumberType=\"" << type << "\" Precision=\""
            << precision << "\" Format=\"HDF\">" << h5_name << ":/frames/" << frame << "/" << field << "</DataItem>\n";
    };
    for (int k = 0; k < frames(); ++k) {
        const std::string frame = frame_name(k);
        out << "   <Grid Name=\"" << frame << "\" GridType=\"Uniform\">\n"
            << "    <Time Value=\"" << frame_times_[k] << "\"/>\n"
            << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << particles_ << "\" NodesPerElement=\"1\">\n"
            << "     <DataItem Dimensions=\"" << particles_ << "\" NumberType=\"UInt\" Precision=\"4\" Format=\"HDF\">"
            << h5_name << ":/vertices</DataItem>\n"
            << "    </Topology>\n"
            << "    <Geometry GeometryType=\"XY\">\n"
            << "     <DataItem Dimensions=\"" << particles_ << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
            << h5_name << ":/frames/" << frame << "/xz</DataItem>\n"
            << "    </Geometry>\n";
        for (const std::string& f : frame_fields_[k]) {
            if (f == "x" || f == "z") continue;
            const bool small = f == "kind" || f == "surface";
            out << "    <Attribute Name=\"" << f << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
            item(frame, f, small ? "UChar" : (f == "id" ? "UInt" : "Float"), small ? 1 : (f == "id" ? 4 : 8));
            out << "    </Attribute>\n";
        }
        out << "   </Grid>\n";
    }
    out << "  </Grid>\n </Domain>\n</Xdmf>\n";
    out.close();
    std::filesystem::rename(tmp, xdmf_path_);
}

}  // namespace wisp
