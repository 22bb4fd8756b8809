#include "simulation.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "errors.hpp"
#include "probes.hpp"
#include "restart.hpp"

namespace wisp {

namespace {

// One line on stderr, rewritten in place, at most twice a second.
class ProgressLine {
public:
    // From time t0 and step step0 (0, or where a restart continues).
    ProgressLine(bool enabled, double t_end, double t0, long step0)
        : enabled_(enabled && isatty(STDERR_FILENO)), t_end_(t_end), t0_(t0), step0_(step0) {}

    void update(double t, long step) {
        if (!enabled_) return;
        const double now = omp_get_wtime();
        if (now - last_ < 0.5) return;
        const double elapsed = now - start_;
        const double rate = (step - step0_) / std::max(elapsed, 1e-9);
        const double eta = t > t0_ ? elapsed * (t_end_ - t) / (t - t0_) : 0.0;
        std::fprintf(stderr, "\rwisp: t = %.4f s (%5.1f%%)  %7.0f steps/s  ETA %6.0f s ", t, 100.0 * t / t_end_, rate, eta);
        std::fflush(stderr);
        last_ = now;
        shown_ = true;
    }

    ~ProgressLine() {
        if (shown_) std::fprintf(stderr, "\r%80s\r", "");
    }

private:
    bool enabled_;
    double t_end_, t0_;
    long step0_;
    double start_ = omp_get_wtime(), last_ = 0.0;
    bool shown_ = false;
};

}  // namespace

namespace {
// What only a run across ranks refuses, before anything is built.
const Settings& runnable_on(const Settings& s, const RankTeam& ranks) {
    if (ranks.many() && s.method.scheme == SchemeKind::isph && s.isph.solver == PpeBackendKind::eigen_bicgstab)
        throw InputError("isph.solver = \"eigen-bicgstab\" solves on one process: on " + std::to_string(ranks.size()) +
                         " MPI ranks use isph.solver = \"hypre\" (the default)");
    return s;
}
}  // namespace

Simulation::Simulation(const Settings& s, RankTeam ranks)
    : world_(runnable_on(s, ranks), std::move(ranks)), scheme_(make_scheme(s)) {}

void Simulation::resume_from(const std::string& path, int frame) {
    restore_frame(path, frame, world_);
    world_.place_walls(world_.t);
    resumed_ = true;
}

SeriesRow Simulation::series_row(double step_wall_s) const {
    const ParticleStore& ps = world_.ps;
    const Settings& settings = world_.settings;
    const double rho0 = settings.physics.rho0;
    // An integrated density (WCSPH with continuity) is not cut short at the free surface, so
    // every fluid particle counts, fluid that expands inside the tank included. A summation
    // density is, so the surface is left out; there a particle below beta rho0 is taken for
    // surface whether it is one or expanded fluid (docs/design.md).
    const bool all_fluid = settings.method.scheme == SchemeKind::wcsph && settings.method.density == DensityMode::continuity;
    // The sums are taken over fixed chunks of particles and the chunks' sums added in
    // order, so that the series, like the state, is the same for any thread count.
    constexpr std::size_t chunk = 1024;
    const std::size_t n = ps.size(), chunks = (n + chunk - 1) / chunk;
    std::vector<double> err_of(chunks, 0.0), ke_of(chunks, 0.0);
    std::vector<long> interior_of(chunks, 0);
    double u2max = 0.0;
#pragma omp parallel for reduction(max : u2max) schedule(static)
    for (std::size_t c = 0; c < chunks; ++c) {
        for (std::size_t i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i) {
            if (ps.kind[i] != fluid) continue;
            const double u2 = ps.ux[i] * ps.ux[i] + ps.uz[i] * ps.uz[i];
            u2max = std::max(u2max, u2);
            ke_of[c] += 0.5 * ps.mass[i] * u2;
            if (all_fluid || !ps.surface[i]) err_of[c] += (ps.rho[i] - rho0) / rho0, ++interior_of[c];
        }
    }
    double err = 0.0, ke = 0.0;
    long interior = 0;
    for (std::size_t c = 0; c < chunks; ++c) err += err_of[c], ke += ke_of[c], interior += interior_of[c];
    const SolveReport ppe = scheme_->last_solve();
    const TimeStep& step = world_.last_step;
    return {world_.t, world_.last_dt, interior ? err / interior : 0.0, std::sqrt(u2max), ke, ppe.iterations, ppe.residual,
            step_wall_s, step.bounds.velocity, step.bounds.force, step.bounds.viscous, static_cast<int>(step.limit)};
}

RunSummary Simulation::summary(const std::string& status, double wall_s) const {
    RunSummary s;
    s.status = status;
    s.wall_s = wall_s;
    s.t = world_.t;
    s.steps = world_.step;
    s.advection_steps = world_.settings.time.dual ? world_.advection_steps : world_.step;
    s.mean_dt = world_.step ? world_.t / world_.step : 0.0;
    s.particles = world_.fluid_count;
    s.boundary_particles = world_.ps.size() - world_.fluid_count;
    s.fluid_outside = world_.fluid_outside();
    s.fluid_in_walls = world_.fluid_in_walls();
    s.mirror_bounces = world_.mirror_bounces;
    s.spilled = world_.spilled_count;
    s.threads = omp_get_max_threads();
    s.ranks = world_.team.size();
    s.exchange_bytes = world_.team.bytes_received;
    const Settings& settings = world_.settings;
    if (settings.method.scheme == SchemeKind::isph)
        s.preconditioner = settings.isph.solver == PpeBackendKind::eigen_bicgstab ? "eigen-jacobi"
                           : settings.isph.preconditioner == Preconditioner::boomeramg ? "boomeramg" : "jacobi";
    s.times = world_.times;
    s.ppe_iters_mean = world_.step ? static_cast<double>(world_.ppe_iterations) / world_.step : 0.0;
    s.ppe_unconverged = world_.ppe_unconverged;
    return s;
}

RunSummary Simulation::run(ResultFile* out, bool progress) {
    World& w = world_;
    const Settings& s = w.settings;
    const double start = omp_get_wtime();
    const double t_end = s.time.t_end;
    const double every = s.output.every > 0 ? s.output.every : t_end;
    const double eps = 1e-9 * every;
    // The next output time's index: 1 from the start; after a restart, the first one past
    // the frame it continues from (which the file already holds, with its probe row).
    int next_frame = static_cast<int>(std::floor(w.t / every + 1e-9)) + 1;
    double last_frame_t = resumed_ ? w.t : -1.0;
    std::vector<double> probe_values;
    ProgressLine line(progress, t_end, w.t, w.step);

    auto record = [&](double step_wall_s, bool first) {
        const double t0 = omp_get_wtime();
        const bool frame_due = first || w.t >= std::min(next_frame * every, t_end) - eps;
        if (frame_due && !first) ++next_frame;
        if (out) {
            evaluate_probes(w, probe_values);
            out->add_probes(w.t, probe_values);
            if (!first) out->add_series(series_row(step_wall_s));
            if (frame_due) {
                out->write_frame(w);
                last_frame_t = w.t;
            }
        }
        w.times.output += omp_get_wtime() - t0;
    };

    std::string status = "completed";
    try {
        scheme_->prepare(w);
        if (!resumed_) record(0.0, true);
        while (w.t < t_end - eps) {
            if (s.time.max_steps && w.step >= s.time.max_steps) {
                status = "stopped at time.max_steps";
                if (out && w.t != last_frame_t) out->write_frame(w);
                break;
            }
            const double step_start = omp_get_wtime();
            const double target = std::min(next_frame * every, t_end);
            scheme_->advance(w, target - w.t);
            const SolveReport solve = scheme_->last_solve();
            w.ppe_iterations += solve.iterations;
            w.ppe_unconverged += solve.iterations > 0 && !solve.converged;
            if (w.t >= target - eps) w.t = target;   // output times are hit exactly
            scheme_->prepare(w);
            record(omp_get_wtime() - step_start, false);
            line.update(w.t, w.step);
        }
    } catch (const RunFailure& e) {
        const RunSummary failed = summary(std::string("failed: ") + e.what(), omp_get_wtime() - start);   // on every rank: it sums over them
        if (out) out->write_summary(failed);
        throw;
    }
    RunSummary result = summary(status, omp_get_wtime() - start);
    if (out) out->write_summary(result);
    return result;
}

}  // namespace wisp
