// ISPH against WCSPH (ISPH issue, item 8): the wet-bed dam break (paper case A) at several
// resolutions. For each: WCSPH and ISPH (hypre Jacobi; hypre BoomerAMG set up every solve,
// and reused as isph.amg_reuse_steps's default allows; Eigen Jacobi) run a
// fixed number of steps from rest with output as a run does it (probes every step, one
// frame at the end); the bench prints ms per step by phase, PPE iterations per step, and
// ms per simulated second.
//
//   build/perf/wisp_bench_isph [--dr0 0.005,0.0025,0.00125] [--tol 0.01] [--threads 2] [--steps N]
//                              [--dt-run T]
//
// Per simulated second: WCSPH's dt is C_t h / c_s, the same every step. ISPH's dt follows
// the flow (Eq. 23 with the largest particle speed), so the first steps from rest say
// little about it: the bench runs ISPH once over the first T seconds (--dt-run, default
// the case's t_end) at the coarsest dr0 and takes its mean dt, scaled by dr0 for the finer
// resolutions (dt is proportional to h at the same speeds).
//
// Phases: "list" is the cell sort and neighbour list; "predict" the summation density,
// free surface, viscous and gravity pass (WCSPH: density and forces); "asm" and "solve"
// the PPE; "correct" the pressure gradient, move and dt (WCSPH: integration). "setups" is
// the number of BoomerAMG set-ups among the steps, "setup ms" their time per step (part of
// "solve").
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench_measure.hpp"

#ifndef WISP_SOURCE_DIR
#define WISP_SOURCE_DIR "."
#endif

using namespace wisp;

namespace {

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
    return out;
}

int usage() {
    std::fprintf(stderr, "usage: wisp_bench_isph [--dr0 LIST] [--tol T] [--threads N] [--steps N] [--dt-run T]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> resolutions = {"0.005", "0.0025", "0.00125"};
    std::string tol = "0.01", dt_run;
    int threads = 2;
    long steps_arg = 0;
    for (int k = 1; k < argc; k += 2) {
        if (k + 1 >= argc) return usage();
        const std::string a = argv[k], v = argv[k + 1];
        if (a == "--dr0") resolutions = split(v);
        else if (a == "--tol") tol = v;
        else if (a == "--threads") threads = std::atoi(v.c_str());
        else if (a == "--steps") steps_arg = std::atol(v.c_str());
        else if (a == "--dt-run") dt_run = v;
        else return usage();
    }
    omp_set_num_threads(threads);
    const std::string case_file = std::string(WISP_SOURCE_DIR) + "/cases/dambreak_wet.toml";
    const std::string out_path = (std::filesystem::temp_directory_path() / "wisp_bench_isph.h5").string();
    auto steps_for = [&](double dr0) { return steps_arg ? steps_arg : std::max(10L, std::lround(40 * dr0 / 0.005)); };

    // ISPH's mean dt over a whole run at the coarsest resolution.
    std::vector<std::string> dt_overrides = {"domain.dr0=" + resolutions.front(), "method.scheme=isph", "isph.tol=" + tol,
                                             "output.file=" + out_path};
    if (!dt_run.empty()) dt_overrides.push_back("time.t_end=" + dt_run);
    Simulation dt_sim(load_case(case_file, dt_overrides));
    const RunSummary dt_summary = dt_sim.run(nullptr, false);
    const double dr0_ref = std::stod(resolutions.front());
    std::printf("# wisp ISPH vs WCSPH: %s, %d threads (hypre: 1 rank = 1 thread), PPE tol %s on ||r||/||b||\n",
                case_file.c_str(), threads, tol.c_str());
    std::printf("# ISPH mean dt over t = 0..%.3g s at dr0 = %g: %.4g s (%ld steps, %s); scaled by dr0 below\n", dt_summary.t,
                dr0_ref, dt_summary.mean_dt, dt_summary.steps, dt_summary.status.c_str());
    std::printf("%-8s %-23s %5s | %7s %7s %7s %7s %7s %7s %8s | %6s %6s %8s | %9s %10s %8s\n", "dr0", "scheme", "steps",
                "list", "predict", "asm", "solve", "correct", "output", "step ms", "iters", "setups", "setup ms", "dt s",
                "ms/sim-s", "vs WCSPH");

    struct Variant {
        const char* name;
        std::vector<std::string> overrides;
    };
    const std::vector<Variant> variants = {
        {"wcsph", {}},
        {"isph hypre jacobi", {"method.scheme=isph", "isph.preconditioner=jacobi"}},
        {"isph boomeramg set-up 1", {"method.scheme=isph", "isph.preconditioner=boomeramg", "isph.amg_reuse_steps=1"}},
        {"isph boomeramg reused", {"method.scheme=isph", "isph.preconditioner=boomeramg"}},
        {"isph eigen jacobi", {"method.scheme=isph", "isph.solver=eigen-bicgstab"}},
    };
    for (const std::string& dr0_text : resolutions) {
        const double dr0 = std::stod(dr0_text);
        double wcsph_per_sim_s = 0;
        for (const Variant& v : variants) {
            std::vector<std::string> overrides = {"domain.dr0=" + dr0_text, "isph.max_iter=20000"};
            if (v.overrides.empty()) overrides.pop_back();
            else overrides.push_back("isph.tol=" + tol);
            overrides.insert(overrides.end(), v.overrides.begin(), v.overrides.end());
            const Settings s = load_case(case_file, overrides);
            const bool isph = s.method.scheme == SchemeKind::isph;
            const bench::Measurement m = bench::measure(s, steps_for(dr0), out_path);
            const PhaseTimes& t = m.times;
            const double ms = 1e3 / m.steps, step_ms = m.seconds * ms;
            const double dt = isph ? dt_summary.mean_dt * dr0 / dr0_ref : s.time.courant * s.h() / s.sound_speed;
            const double per_sim_s = step_ms / dt;
            if (!isph) wcsph_per_sim_s = per_sim_s;
            std::printf("%-8s %-23s %5ld | %7.2f %7.2f %7.2f %7.2f %7.2f %7.2f %8.2f | %6.1f %6ld %8.2f | %9.3g %10.4g %8.2f\n",
                        dr0_text.c_str(), v.name, m.steps, t.neighbours * ms, (t.density + t.forces) * ms, t.ppe_assemble * ms,
                        t.ppe_solve * ms, t.integration * ms, t.output * ms, step_ms, m.ppe_iterations, m.ppe_setups,
                        m.ppe_setup_seconds * ms, dt, per_sim_s, wcsph_per_sim_s / per_sim_s);
            std::fflush(stdout);
        }
    }
    return 0;
}
