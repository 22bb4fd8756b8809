#pragma once
// The timed loop the benchmarks share: steps of a case after one warm-up step, with output
// as a run does it (probes every step, one frame at the end). A TimedRun can be advanced in
// several stretches, so that variants compared with each other can take turns (perf/history.md:
// this machine's speed drifts by tens of per cent within a minute; variants run in turns see
// the same drift, and their ratios keep only what differs between them).
#include <omp.h>

#include <memory>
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
    std::size_t pairs = 0;            // pair interactions of one force pass, where the caller counts them
    double ppe_iterations = 0;        // mean BiCGSTAB iterations per step (ISPH; 0 for WCSPH)
    long ppe_setups = 0;              // solves that redid the preconditioner's set-up
    double ppe_setup_seconds = 0;     // their set-up time (part of times.ppe_solve)
};

class TimedRun {
public:
    // Builds the case and takes the warm-up step (buffers sized, particles sorted); the
    // clock starts at the first advance().
    TimedRun(const Settings& s, const std::string& out_path) : sim_(std::make_unique<Simulation>(s)) {
        World& w = sim_->world();
        sim_->scheme().prepare(w);
        sim_->scheme().advance(w, 1.0);
        sim_->scheme().prepare(w);
        w.times = PhaseTimes{};
        out_ = std::make_unique<ResultFile>(out_path, w, s.method.scheme == SchemeKind::isph ? "isph" : "wcsph",
                                            settings_to_toml(s));
    }

    const World& world() const { return sim_->world(); }

    // `steps` more timed steps; with last_frame, the frame of the last one is written.
    void advance(long steps, bool last_frame) {
        World& w = sim_->world();
        const double start = omp_get_wtime();
        for (long n = 0; n < steps; ++n) {
            sim_->scheme().advance(w, 1.0);
            const SolveReport solve = sim_->scheme().last_solve();
            iterations_ += solve.iterations;
            m_.ppe_setups += solve.set_up;
            m_.ppe_setup_seconds += solve.setup_seconds;
            sim_->scheme().prepare(w);
            const double t0 = omp_get_wtime();
            evaluate_probes(w, probe_values_);
            out_->add_probes(w.t, probe_values_);
            if (last_frame && n == steps - 1) out_->write_frame(w);
            w.times.output += omp_get_wtime() - t0;
        }
        m_.seconds += omp_get_wtime() - start;
        m_.steps += steps;
    }

    // What the timed steps so far took.
    Measurement result() const {
        Measurement m = m_;
        const World& w = sim_->world();
        m.times = w.times;
        m.fluid = w.fluid_count;
        m.all = w.ps.size();
        m.ppe_iterations = m.steps > 0 ? static_cast<double>(iterations_) / m.steps : 0.0;
        return m;
    }

private:
    std::unique_ptr<Simulation> sim_;
    std::unique_ptr<ResultFile> out_;
    std::vector<double> probe_values_;
    Measurement m_;   // the counters; result() adds the phase times and the sizes
    long iterations_ = 0;
};

// count_pairs(world), if given, runs once after the warm-up step, before the clock starts,
// and fills Measurement::pairs.
template <class CountPairs>
Measurement measure(const Settings& s, long steps, const std::string& out_path, CountPairs&& count_pairs) {
    TimedRun run(s, out_path);
    const std::size_t pairs = count_pairs(run.world());
    run.advance(steps, true);
    Measurement m = run.result();
    m.pairs = pairs;
    return m;
}

inline Measurement measure(const Settings& s, long steps, const std::string& out_path) {
    return measure(s, steps, out_path, [](const World&) { return std::size_t{0}; });
}

}  // namespace wisp::bench
