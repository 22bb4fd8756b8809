// WCSPH throughput benchmark (issue: engine core, item 11): the wet-bed dam break
// (paper case A) for a fixed number of steps at several resolutions and thread
// counts. Prints ms per step for each phase, particle-steps per second, and pair
// interactions per second in the force pass.
//
//   build/wisp_bench [--case FILE] [--dr0 0.005,0.0025,0.00125] [--threads 1,2] [--steps N]
//
// Particle-steps count every particle in the arrays (fluid, wall and dummy), since
// every one of them is sorted and reordered each step; the fluid-only figure is
// printed beside it. An interaction is a pair closer than 2h in the force pass.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "probes.hpp"
#include "result_file.hpp"
#include "simulation.hpp"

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
            pairs += j != i && dx * dx + dz * dz < support2;
        }
    }
    return pairs;
}

}  // namespace

int main(int argc, char** argv) {
    std::string case_file = std::string(WISP_SOURCE_DIR) + "/cases/dambreak_wet.toml";
    std::vector<double> resolutions = {0.005, 0.0025, 0.00125};
    std::vector<double> thread_counts = {1, 2};
    long steps_arg = 0;
    for (int k = 1; k + 1 < argc; k += 2) {
        const std::string a = argv[k], v = argv[k + 1];
        if (a == "--case") case_file = v;
        else if (a == "--dr0") resolutions = parse_list(v);
        else if (a == "--threads") thread_counts = parse_list(v);
        else if (a == "--steps") steps_arg = std::atol(v.c_str());
        else {
            std::fprintf(stderr, "usage: wisp_bench [--case FILE] [--dr0 LIST] [--threads LIST] [--steps N]\n");
            return 2;
        }
    }
    const std::string out_path = (std::filesystem::temp_directory_path() / "wisp_bench.h5").string();
    std::printf("# wisp WCSPH benchmark: %s, %d cores visible\n", case_file.c_str(), omp_get_num_procs());
    std::printf("%-8s %3s %7s %7s %5s | %8s %8s %8s %8s %8s %8s %8s | %9s %9s %9s\n", "dr0", "thr", "fluid", "all", "steps",
                "sort", "list", "density", "forces", "integr", "output", "step", "us/p-step", "us/f-step", "Gpair/s");
    for (double dr0 : resolutions) {
        for (double threads : thread_counts) {
            omp_set_num_threads(static_cast<int>(threads));
            std::ostringstream set_dr0;
            set_dr0 << "domain.dr0=" << dr0;
            const Settings s = load_case(case_file, {set_dr0.str()});
            Simulation sim(s);
            World& w = sim.world();
            // 200 steps at dr0 = 0.005, fewer at finer resolution (each row about a second).
            const long steps = steps_arg ? steps_arg : std::max(20L, std::lround(200 * dr0 / 0.005));
            std::vector<double> probe_values;
            sim.scheme().prepare(w);
            sim.scheme().advance(w, 1.0);   // warm: buffers sized, particles sorted
            sim.scheme().prepare(w);
            const std::size_t pairs = force_interactions(w);
            w.times = PhaseTimes{};
            const double start = omp_get_wtime();
            // Output as a run does it: probes every step, and here one frame at the end.
            ResultFile out(out_path, w, "wcsph", settings_to_toml(s));
            for (long n = 0; n < steps; ++n) {
                sim.scheme().advance(w, 1.0);
                sim.scheme().prepare(w);
                const double t0 = omp_get_wtime();
                evaluate_probes(w, probe_values);
                out.add_probes(w.t, probe_values);
                if (n == steps - 1) out.write_frame(w);
                w.times.output += omp_get_wtime() - t0;
            }
            const double total = omp_get_wtime() - start;
            const PhaseTimes& t = w.times;
            const double ms = 1e3 / steps;
            const double per_step = total / steps;
            std::printf("%-8g %3d %7zu %7zu %5ld | %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f | %9.4f %9.4f %9.3f\n", dr0,
                        static_cast<int>(threads), w.fluid_count, w.ps.size(), steps, t.sort * ms,
                        (t.neighbours - t.sort) * ms, t.density * ms,
                        t.forces * ms, t.integration * ms, t.output * ms, per_step * 1e3, per_step / w.ps.size() * 1e6,
                        per_step / w.fluid_count * 1e6, 2.0 * pairs * steps / t.forces * 1e-9);
            std::fflush(stdout);
        }
    }
    std::printf("# phases in ms per step; a step is two force passes (predictor, corrector), two density passes,\n"
                "# one sort + reorder (sort) and one neighbour-list build (list); output = probes every step and\n"
                "# one frame per row; us/p-step per particle of all kinds, us/f-step per fluid particle;\n"
                "# Gpair/s = force-pass pair interactions (pairs closer than 2h) per second\n");
    std::filesystem::remove(out_path);
    std::filesystem::remove(std::filesystem::path(out_path).replace_extension(".xdmf"));
    return 0;
}
