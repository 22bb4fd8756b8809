#pragma once
// HDF5 result file, laid out as docs/design.md "Result files" says, with an XDMF file
// beside it. Every frame is flushed to disk with the series and probe rows before it,
// so a run that fails keeps everything it wrote.
#include <hdf5.h>

#include <cstdio>
#include <string>
#include <vector>

#include "world.hpp"

namespace wisp {

// The name of frame `index` under /frames (and of restart `index` under /restarts): 000000, ...
inline std::string frame_name(int index) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%06d", index);
    return buf;
}

// One row of /series: the step that ended at t.
struct SeriesRow {
    double t, dt, mean_density_error, max_speed, kinetic_energy;
    int ppe_iterations;
    double ppe_residual, step_wall_s;
    double dt_velocity, dt_force, dt_viscous;   // Eq. 23's bounds with their coefficients (inf: none)
    int dt_limit;                               // what set dt (DtLimit, src/time_step.hpp)
};

struct RunSummary {
    std::string status;   // "completed", "stopped at max_steps" or "failed: ..."
    double wall_s = 0, t = 0, mean_dt = 0;
    long steps = 0;
    long advection_steps = 0;        // steps that began with a fresh neighbour list (time.stepping = "dual"; else every step)
    std::size_t particles = 0, boundary_particles = 0;
    std::size_t fluid_outside = 0;   // fluid particles through the walls at the end (repulsive walls can leak)
    std::size_t fluid_in_walls = 0;  // fluid particles in a wall at the end, being pushed back (World::wall_side)
    long mirror_bounces = 0;         // mirror walls: fluid particles reflected back into the tank
    long spilled = 0;                // fluid particles that went over a side wall's top
    double ppe_iters_mean = 0;
    long ppe_unconverged = 0;        // ISPH solves that hit isph.max_iter (on_no_converge = "warn")
    int ranks = 1, threads = 1;      // the MPI ranks and each one's OpenMP threads
    double exchange_bytes = 0;       // several ranks: bytes the first rank received in shares
    std::string preconditioner;      // ISPH: the PPE's, as resolved ("jacobi", "boomeramg"); WCSPH: ""
    PhaseTimes times;
};

// Where a restart continues a file (io/restart.hpp), and what /restarts records of it.
struct Continuation {
    int frame = 0;               // the frame continued from: everything after it is dropped
    std::string from_file;       // the file the frame was read from (this one, or its original)
    std::string case_toml;       // the continued run's resolved settings (the new root case_toml)
    std::string changes;         // "key: old -> new; ..." against the file's settings, "" if none
    bool forced = false;         // some change needed --force
};

class ResultFile {
public:
    // Creates (or replaces) the file and writes the root attributes.
    ResultFile(const std::string& path, const World& w, const std::string& scheme, const std::string& case_toml);
    // Opens an existing result file to continue it after frame c.frame: drops the frames,
    // series and probe rows after it and the summary, and records the restart in /restarts.
    ResultFile(const std::string& path, const World& w, const Continuation& c);
    ~ResultFile();
    ResultFile(const ResultFile&) = delete;
    ResultFile& operator=(const ResultFile&) = delete;

    void write_frame(const World& w);
    void add_series(const SeriesRow& row) { series_.push_back(row); }
    void add_probes(double t, const std::vector<double>& values);
    void write_summary(const RunSummary& s);
    // Writes the buffered series and probe rows and flushes the file to disk.
    void flush();

    int frames() const { return static_cast<int>(frame_times_.size()); }
    const std::string& path() const { return path_; }

private:
    void write_xdmf() const;

    std::string path_, xdmf_path_;
    hid_t file_ = -1;
    std::vector<std::string> fields_;
    std::vector<std::string> probe_names_;
    std::vector<SeriesRow> series_;
    std::vector<double> probe_t_;
    std::vector<std::vector<double>> probe_values_;   // [probe][row]
    std::vector<double> frame_times_;
    std::vector<std::vector<std::string>> frame_fields_;   // per frame: a restart may change output.fields
    std::size_t particles_ = 0;
};

}  // namespace wisp
