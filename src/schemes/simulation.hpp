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
    explicit Simulation(const Settings& s, RankTeam ranks = RankTeam::single());

    World& world() { return world_; }
    Scheme& scheme() { return *scheme_; }

    // Continues from frame `frame` of a result file instead of the start (io/restart.hpp):
    // every particle's state, their order, the clock and the counters, as the run that
    // wrote it had them.
    void resume_from(const std::string& path, int frame);

    // Runs to t_end (or time.max_steps). With `out`, writes frames, series, probes and
    // the summary; a failure writes the summary with its reason and rethrows RunFailure.
    RunSummary run(ResultFile* out, bool progress);

private:
    SeriesRow series_row(double step_wall_s) const;
    RunSummary summary(const std::string& status, double wall_s) const;

    World world_;
    std::unique_ptr<Scheme> scheme_;
    bool resumed_ = false;
};

}  // namespace wisp
