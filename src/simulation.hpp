#pragma once
// The time loop: runs a case from t = 0 to t_end, recording probes and the series
// at every step, frames at every output time, and the summary at the end.
#include <memory>

#include "result_file.hpp"
#include "scheme.hpp"
#include "world.hpp"

namespace wisp {

class Simulation {
public:
    explicit Simulation(const Settings& s);

    World& world() { return world_; }
    Scheme& scheme() { return *scheme_; }

    // Runs to t_end (or time.max_steps). With `out`, writes frames, series, probes and
    // the summary; a failure writes the summary with its reason and rethrows RunFailure.
    RunSummary run(ResultFile* out, bool progress);

private:
    SeriesRow series_row(double step_wall_s) const;
    RunSummary summary(const std::string& status, double wall_s) const;

    World world_;
    std::unique_ptr<Scheme> scheme_;
    long ppe_iterations_ = 0;   // summed over the steps, for ppe_iters_mean
    long ppe_unconverged_ = 0;  // ISPH solves that stopped at isph.max_iter
};

}  // namespace wisp
