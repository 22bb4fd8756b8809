// WCSPH throughput benchmark (issue: engine core, item 11): the wet-bed dam break
// (paper case A) for a fixed number of steps at several resolutions and thread
// counts. Prints ms per step for each phase, particle-steps per second, and pair
// interactions per second in the force pass.
//
//   build/perf/wisp_bench [--case FILE] [--dr0 0.005,0.0025,0.00125] [--threads 1,2] [--steps N]
//                         [--options | --isph-options | --memory]
//
// With --options it measures instead what each case option costs: the step time with
// each option switched on alone, as a ratio to the case as it is, at the first dr0 and
// the last thread count of the lists, the baseline twice (first and last: the pair's ratio
// is the measurement's noise). The variants take turns, ten stretches each, so that the
// machine's drift falls on all of them alike. With
// --isph-options the same for ISPH (every variant with method.scheme = "isph", the
// solver at the case's settings; its mean BiCGSTAB iterations are printed beside).
//
// With --memory it measures instead the peak resident set per particle of each scheme at
// each dr0 (each in a process of its own: WCSPH, ISPH with the case's solver, and ISPH with
// BoomerAMG; --steps steps, 5 by default, with the last thread count of the list), and the
// step time beside it.
//
// Particle-steps count every particle in the arrays (fluid, wall and dummy), since
// every one of them is sorted and reordered each step; the fluid-only figure is
// printed beside it. An interaction is a pair closer than 2h in the force pass.
#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench_measure.hpp"
#include "errors.hpp"

#ifndef WISP_SOURCE_DIR
#define WISP_SOURCE_DIR "."
#endif

using namespace wisp;

namespace {

std::vector<double> parse_list(const std::string& text) {
    std::vector<double> out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stod(item));
    return out;
}

// Pairs within 2h of fluid particles: what one force pass evaluates.
std::size_t force_interactions(const World& w) {
    const ParticleStore& ps = w.ps;
    const double support2 = 4.0 * w.settings.h() * w.settings.h();
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        if (ps.kind[i] != fluid) continue;
        for (std::uint32_t k = w.neighbours.begin(i); k < w.neighbours.end(i); ++k) {
            const std::uint32_t j = w.neighbours.data()[k];
            const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
            pairs += dx * dx + dz * dz < support2;
        }
    }
    return pairs;
}

// The resident-set figures of this process from /proc/self/status, in bytes: "VmRSS:"
// (now) or "VmHWM:" (the peak so far).
std::size_t status_bytes(const char* key) {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind(key, 0) == 0) return std::stoull(line.substr(std::strlen(key))) * 1024;   // the file says kB
    return 0;
}

std::string set_dr0(double dr0) {
    std::ostringstream os;
    os << "domain.dr0=" << dr0;
    return os.str();
}

// --memory-child SCHEME DR0 STEPS: one measurement in a process of its own, so that its
// peak resident set is its own. Prints "all fluid baseline_bytes peak_bytes step_s".
// SCHEME "isph-amg" is ISPH with BoomerAMG.
int memory_child(const std::string& case_file, const std::string& scheme, double dr0, long steps, const std::string& out_path) {
    const std::size_t baseline = status_bytes("VmRSS:");
    std::vector<std::string> overrides = {set_dr0(dr0), "method.scheme=" + scheme.substr(0, scheme.find('-'))};
    if (scheme == "isph-amg") overrides.push_back("isph.preconditioner=boomeramg");
    const bench::Measurement m = bench::measure(load_case(case_file, overrides), steps, out_path);
    std::printf("%zu %zu %zu %zu %.6g\n", m.all, m.fluid, baseline, status_bytes("VmHWM:"), m.seconds / m.steps);
    return 0;
}

// --memory: peak resident set per particle of each scheme at each dr0, each measured in a
// child process (this program run again with --memory-child).
void memory_table(const std::string& case_file, const std::vector<double>& resolutions, long steps, int threads) {
    std::printf("# peak resident set (VmHWM) of one process running %ld steps of %s, %d threads\n", steps,
                case_file.c_str(), threads);
    std::printf("# B/particle = peak / particles of all kinds; growth = (peak - RSS before the case was loaded) / particles\n");
    std::printf("%-8s %-8s %9s %9s | %9s %9s | %11s %11s | %9s\n", "dr0", "scheme", "all", "fluid", "start MB", "peak MB",
                "B/particle", "growth B/p", "step ms");
    for (double dr0 : resolutions)
        for (const char* scheme : {"wcsph", "isph", "isph-amg"}) {
            std::ostringstream command;
            command << "OMP_NUM_THREADS=" << threads << " /proc/" << getpid() << "/exe --case '" << case_file
                    << "' --memory-child " << scheme << " " << dr0 << " " << steps;
            FILE* child = popen(command.str().c_str(), "r");
            std::size_t all = 0, fluid = 0, start = 0, peak = 0;
            double step_s = 0;
            const bool read = child && std::fscanf(child, "%zu %zu %zu %zu %lf", &all, &fluid, &start, &peak, &step_s) == 5;
            if (child) pclose(child);
            if (!read) {
                std::printf("%-8g %-8s (the measurement failed)\n", dr0, scheme);
                continue;
            }
            std::printf("%-8g %-8s %9zu %9zu | %9.1f %9.1f | %11.0f %11.0f | %9.2f\n", dr0, scheme, all, fluid, start / 1e6,
                        peak / 1e6, static_cast<double>(peak) / all, static_cast<double>(peak - start) / all, step_s * 1e3);
            std::fflush(stdout);
        }
}

// The cost of each option alone, as a ratio to the case as it is (measured first and last).
void option_costs(const std::string& case_file, double dr0, int threads, long steps, const std::string& out_path, bool isph) {
    omp_set_num_threads(threads);
    std::vector<std::pair<std::string, std::vector<std::string>>> variants = {
        {"case as it is", {}},
        {"corrections.kernel_gradient", {"corrections.kernel_gradient=true"}},
        {"corrections.tensile", {"corrections.tensile=true"}},
        {"viscosity.alpha_wall=0", {"viscosity.alpha_wall=0"}},
        {"viscosity.model=laminar", {"viscosity.model=laminar"}},
        {"laminar + smagorinsky", {"viscosity.model=laminar", "viscosity.turbulence=smagorinsky"}},
        {"laminar + surface viscosity", {"viscosity.model=laminar", "viscosity.surface=true"}},
        {"method.kernel=wendland", {"method.kernel=wendland"}},
    };
    if (isph) {
        variants.push_back({"isph.di_smoothing=0", {"isph.di_smoothing=0"}});
        variants.push_back({"isph.di_timescale=step", {"isph.di_timescale=step"}});
        variants.push_back({"isph.variant=dv", {"isph.variant=dv"}});
        variants.push_back({"isph.surface_laplacian=brookshaw", {"isph.surface_laplacian=brookshaw"}});
        variants.push_back({"dv + brookshaw (the paper's)", {"isph.variant=dv", "isph.surface_laplacian=brookshaw"}});
        variants.push_back({"isph.surface_correction=false", {"isph.surface_correction=false"}});
        variants.push_back({"isph.negative_pressure=keep", {"isph.negative_pressure=keep"}});
        variants.push_back({"isph.shifting=none", {"isph.shifting=none"}});
        variants.push_back({"viscosity.alpha_wall=0.1", {"viscosity.alpha_wall=0.1"}});
    } else {
        // Density diffusion is a term of the continuity equation: compare with that row.
        const std::string PC = "time.integrator=predictor_corrector";
        const std::vector<std::pair<std::string, std::vector<std::string>>> continuity = {
            // By the predictor-corrector, which the continuity density no longer gets by default.
            {"method.density=continuity", {"method.density=continuity", "wcsph.density_diffusion=none", PC}},
            {"continuity + molteni", {"method.density=continuity", "wcsph.density_diffusion=molteni", PC}},
            {"continuity + antuono", {"method.density=continuity", "wcsph.density_diffusion=antuono", PC}},
            {"continuity + fourtakas", {"method.density=continuity", "wcsph.density_diffusion=fourtakas", PC}},
            {"fourtakas + extrapolated walls",
             {"method.density=continuity", "wcsph.density_diffusion=fourtakas", "boundary.wall_pressure=extrapolated", PC}},
            // Position Verlet against the predictor-corrector: the row above (the engine's
            // defaults) and the case's summation density, each by the other integrator.
            {"the row above + verlet",
             {"method.density=continuity", "wcsph.density_diffusion=fourtakas", "boundary.wall_pressure=extrapolated",
              "time.integrator=verlet", "time.stepping=single"}},
            {"time.integrator=verlet", {"time.integrator=verlet"}},
            // The Riemann formulation in place of the engine's dissipation (artificial
            // viscosity and fourtakas' diffusion), by each integrator.
            {"extrapolated walls + riemann",
             {"method.density=continuity", "wcsph.density_diffusion=none", "boundary.wall_pressure=extrapolated",
              "viscosity.alpha=0", "wcsph.formulation=riemann", PC}},
            {"the row above + verlet",
             {"method.density=continuity", "wcsph.density_diffusion=none", "boundary.wall_pressure=extrapolated",
              "viscosity.alpha=0", "wcsph.formulation=riemann", "time.integrator=verlet", "time.stepping=single"}},
        };
        variants.insert(variants.begin() + 3, continuity.begin(), continuity.end());
    }
    variants.push_back({"case as it is (again)", {}});
    // Every variant is built first; then they take turns, `rounds` stretches of
    // steps / rounds steps each, so that the machine's drift within the minute falls on all
    // of them alike. Each keeps its own result file (removed at the end).
    constexpr long rounds = 10;
    const long stretch = std::max(1L, steps / rounds);
    struct Entry {
        std::string name, file;
        std::unique_ptr<bench::TimedRun> run;
        std::string failure;   // why a variant that diverged has no cost to report
    };
    std::vector<Entry> entries;
    for (const auto& [name, assignments] : variants) {
        std::vector<std::string> overrides = {set_dr0(dr0)};
        if (isph) overrides.push_back("method.scheme=isph");
        overrides.insert(overrides.end(), assignments.begin(), assignments.end());
        Entry e{name, std::filesystem::path(out_path).replace_extension("").string() + "_option_" +
                          std::to_string(entries.size()) + ".h5",
                nullptr, ""};
        try {
            e.run = std::make_unique<bench::TimedRun>(load_case(case_file, overrides), e.file);
        } catch (const RunFailure& f) {
            e.failure = f.what();
        }
        entries.push_back(std::move(e));
    }
    for (long r = 0; r < rounds; ++r)
        for (Entry& e : entries) {
            if (!e.run) continue;
            try {
                e.run->advance(stretch, r == rounds - 1);
            } catch (const RunFailure& f) {
                e.failure = f.what();
                e.run.reset();
            }
        }
    std::printf("# option costs (%s): %s, dr0 = %g, %d threads, %ld steps each in %ld turns of %ld\n", isph ? "ISPH" : "WCSPH",
                case_file.c_str(), dr0, threads, stretch * rounds, rounds, stretch);
    std::printf("%-30s %9s %9s %9s %9s %7s %7s\n", "variant", "density", "forces", "ppe ms", "step ms", "ratio", "iters");
    double base = 0;
    for (const Entry& e : entries) {
        if (!e.run) {
            std::printf("%-30s %s\n", e.name.c_str(), e.failure.c_str());
            continue;
        }
        const bench::Measurement m = e.run->result();
        const double ms = 1e3 / m.steps;
        const double step = m.seconds * ms;
        if (base == 0) base = step;
        std::printf("%-30s %9.3f %9.3f %9.3f %9.3f %7.3f %7.1f\n", e.name.c_str(), m.times.density * ms, m.times.forces * ms,
                    (m.times.ppe_assemble + m.times.ppe_solve) * ms, step, step / base, m.ppe_iterations);
    }
    std::fflush(stdout);
    for (Entry& e : entries) {
        e.run.reset();   // closes the file
        std::filesystem::remove(e.file);
        std::filesystem::remove(std::filesystem::path(e.file).replace_extension(".xdmf"));
    }
}

int usage() {
    std::fprintf(stderr, "usage: wisp_bench [--case FILE] [--dr0 LIST] [--threads LIST] [--steps N] [--options | --isph-options | --memory]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string case_file = std::string(WISP_SOURCE_DIR) + "/cases/dambreak_wet.toml";
    std::vector<double> resolutions = {0.005, 0.0025, 0.00125};
    std::vector<double> thread_counts = {1, 2};
    long steps_arg = 0;
    bool options = false, isph_options = false, memory = false;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--memory-child" && k + 3 < argc) {
            const std::string out = (std::filesystem::temp_directory_path() / ("wisp_bench_memory_" + std::to_string(getpid()) + ".h5")).string();
            const int rc = memory_child(case_file, argv[k + 1], std::stod(argv[k + 2]), std::atol(argv[k + 3]), out);
            std::filesystem::remove(out);
            std::filesystem::remove(std::filesystem::path(out).replace_extension(".xdmf"));
            return rc;
        }
        if (a == "--memory") {
            memory = true;
            continue;
        }
        if (a == "--options" || a == "--isph-options") {
            options = true;
            isph_options = a == "--isph-options";
            continue;
        }
        if (k + 1 >= argc) {
            return usage();
        }
        const std::string v = argv[++k];
        if (a == "--case") case_file = v;
        else if (a == "--dr0") resolutions = parse_list(v);
        else if (a == "--threads") thread_counts = parse_list(v);
        else if (a == "--steps") steps_arg = std::atol(v.c_str());
        else {
            return usage();
        }
    }
    // 200 steps at dr0 = 0.005, fewer at finer resolution (each row about a second).
    auto steps_for = [&](double dr0) { return steps_arg ? steps_arg : std::max(20L, std::lround(200 * dr0 / 0.005)); };
    const std::string out_path = (std::filesystem::temp_directory_path() / "wisp_bench.h5").string();
    if (memory) {
        memory_table(case_file, resolutions, steps_arg ? steps_arg : 5, static_cast<int>(thread_counts.back()));
    } else if (options) {
        const double dr0 = resolutions.size() == 3 ? 0.0025 : resolutions.front();
        option_costs(case_file, dr0, static_cast<int>(thread_counts.back()), 2 * steps_for(dr0), out_path, isph_options);
    } else {
        std::printf("# wisp WCSPH benchmark: %s, %d cores visible\n", case_file.c_str(), omp_get_num_procs());
        std::printf("%-8s %3s %7s %7s %5s | %8s %8s %8s %8s %8s %8s %8s | %9s %9s %9s\n", "dr0", "thr", "fluid", "all",
                    "steps", "sort", "list", "density", "forces", "integr", "output", "step", "us/p-step", "us/f-step", "Gpair/s");
        for (double dr0 : resolutions) {
            for (double threads : thread_counts) {
                omp_set_num_threads(static_cast<int>(threads));
                const bench::Measurement m = bench::measure(load_case(case_file, {set_dr0(dr0)}), steps_for(dr0), out_path,
                                                            force_interactions);
                const PhaseTimes& t = m.times;
                const double ms = 1e3 / m.steps;
                const double per_step = m.seconds / m.steps;
                std::printf("%-8g %3d %7zu %7zu %5ld | %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f | %9.4f %9.4f %9.3f\n", dr0,
                            static_cast<int>(threads), m.fluid, m.all, m.steps, t.sort * ms, (t.neighbours - t.sort) * ms,
                            t.density * ms, t.forces * ms, t.integration * ms, t.output * ms, per_step * 1e3,
                            per_step / m.all * 1e6, per_step / m.fluid * 1e6, 2.0 * m.pairs * m.steps / t.forces * 1e-9);
                std::fflush(stdout);
            }
        }
        std::printf("# phases in ms per step; a step is two force passes (predictor, corrector), two density passes,\n"
                    "# one sort + reorder (sort) and one neighbour-list build (list); output = probes every step and\n"
                    "# one frame per row; us/p-step per particle of all kinds, us/f-step per fluid particle;\n"
                    "# Gpair/s = force-pass pair interactions (pairs closer than 2h) per second\n");
    }
    std::filesystem::remove(out_path);
    std::filesystem::remove(std::filesystem::path(out_path).replace_extension(".xdmf"));
    return 0;
}
