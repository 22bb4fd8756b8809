#pragma once
// Restarts (docs/design.md "Restart"): continuing a run from a frame of its result file.
// A frame holds everything a step needs: every particle's fields, the order of the arrays
// (on which the order of every sum depends), the clock and the counters. So N steps, a
// restart and N more give the same particles bit for bit as 2N steps in one run.
#include <string>
#include <vector>

#include "settings.hpp"
#include "world.hpp"

namespace wisp {

struct RestartRequest {
    std::string file;                    // the result file to continue
    int from_frame = -1;                 // -1: its last complete frame
    std::string case_path;               // optional: take the settings from this case file instead
    std::vector<std::string> overrides;  // --set
    std::string out;                     // optional: continue into a copy of the file, here
    bool force = false;                  // accept changes beyond time.t_end and [output], and lost frames
};

struct RestartPlan {
    Settings settings;                 // the continued run's settings (output.file = target)
    std::string source, target;        // the file read, and the file written (the same, or a copy)
    bool in_place = true;              // target is source (also when --out names it another way)
    int frame = 0;                     // the frame continued from
    double t = 0;                      // its time
    std::vector<std::string> changes;  // "key: old -> new" against the file's settings
    bool forced = false;               // some change needed --force
};

// Checks the request against the file and says what the restart will do; writes nothing.
// Throws InputError naming the file, the frame or the key.
RestartPlan plan_restart(const RestartRequest& request);

// Sets the world (freshly built from the same settings) to frame `frame` of the file.
void restore_frame(const std::string& path, int frame, World& w);

}  // namespace wisp
