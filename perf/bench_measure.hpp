#pragma once
// The timed loop the benchmarks share: `steps` steps of a case after one warm-up step,
// with output as a run does it (probes every step, one frame at the end).
#include <omp.h>

#include <string>
#include <vector>

#include "case_file.hpp"
#include "probes.hpp"
#include "result_file.hpp"
#include "simulation.hpp"

namespace wisp::bench {

struct Measurement {
    PhaseTimes times;
    double seconds = 0;
    long steps = 0;
    std::size_t fluid = 0, all = 0;   // fluid particles, and particles of every kind
    std::size_t pairs = 0;            // filled by the caller's after_warmup, if it wants them
    double ppe_iterations = 0;        // mean BiCGSTAB iterations per step (ISPH; 0 for WCSPH)
    long ppe_setups = 0;              // solves that redid the preconditioner's set-up
    double ppe_setup_seconds = 0;     // their set-up time (part of times.ppe_solve)
};

// after_warmup(world, measurement) runs once, after the warm-up step and before the clock starts.
template <class AfterWarmup>
Measurement measure(const Settings& s, long steps, const std::string& out_path, AfterWarmup&& after_warmup) {
    Simulation sim(s);
    World& w = sim.world();
    std::vector<double> probe_values;
    sim.scheme().prepare(w);
    sim.scheme().advance(w, 1.0);   // warm: buffers sized, particles sorted
    sim.scheme().prepare(w);
    Measurement m;
    after_warmup(static_cast<const World&>(w), m);
    w.times = PhaseTimes{};
    ResultFile out(out_path, w, s.method.scheme == SchemeKind::isph ? "isph" : "wcsph", settings_to_toml(s));
    long iterations = 0;
    const double start = omp_get_wtime();
    for (long n = 0; n < steps; ++n) {
        sim.scheme().advance(w, 1.0);
        const SolveReport solve = sim.scheme().last_solve();
        iterations += solve.iterations;
        m.ppe_setups += solve.set_up;
        m.ppe_setup_seconds += solve.setup_seconds;
        sim.scheme().prepare(w);
        const double t0 = omp_get_wtime();
        evaluate_probes(w, probe_values);
        out.add_probes(w.t, probe_values);
        if (n == steps - 1) out.write_frame(w);
        w.times.output += omp_get_wtime() - t0;
    }
    m.seconds = omp_get_wtime() - start;
    m.times = w.times;
    m.steps = steps;
    m.fluid = w.fluid_count;
    m.all = w.ps.size();
    m.ppe_iterations = static_cast<double>(iterations) / steps;
    return m;
}

inline Measurement measure(const Settings& s, long steps, const std::string& out_path) {
    return measure(s, steps, out_path, [](const World&, Measurement&) {});
}

}  // namespace wisp::bench
