#pragma once
// Eq. 23's three bounds on the step, each with a coefficient of its own (time.courant,
// time.courant_force, time.courant_viscous), and which of them, or of the caps after them,
// set the step: the result file's /series records both a step (dt_velocity, dt_force,
// dt_viscous, dt_limit), so a user sees what limits a run.
#include <algorithm>
#include <limits>

namespace wisp {

// What set a step's dt (/series/dt_limit holds the number).
enum class DtLimit : int {
    velocity = 0,   // C_t h / U: WCSPH's sound speed, ISPH's largest particle speed
    force = 1,      // C_f sqrt(h / f_a)
    viscous = 2,    // C_nu h^2 / nu_max
    dt_max = 3,     // time.dt_max
    skin = 4,       // WCSPH: the neighbour list's skin
    output = 5,     // shortened to land on an output time or t_end
};

struct TimeStepBounds {
    static constexpr double none = std::numeric_limits<double>::infinity();
    double velocity = none, force = none, viscous = none;   // s, each with its coefficient; inf: no bound
};

struct TimeStep {
    double dt = 0;
    DtLimit limit = DtLimit::velocity;
    TimeStepBounds bounds;
};

// The smallest bound, then time.dt_max (0: none), the skin's dt, and the landing on the
// next output time dt_cap (the last two steps before one share what is left, so no sliver).
inline TimeStep choose_time_step(const TimeStepBounds& b, double dt_max, double dt_skin, double dt_cap) {
    TimeStep s;
    s.bounds = b;
    s.dt = b.velocity, s.limit = DtLimit::velocity;
    if (b.force < s.dt) s.dt = b.force, s.limit = DtLimit::force;
    if (b.viscous < s.dt) s.dt = b.viscous, s.limit = DtLimit::viscous;
    if (dt_max > 0 && dt_max < s.dt) s.dt = dt_max, s.limit = DtLimit::dt_max;
    if (dt_skin < s.dt) s.dt = dt_skin, s.limit = DtLimit::skin;
    if (dt_cap <= s.dt) s.dt = dt_cap, s.limit = DtLimit::output;
    else if (dt_cap < 2.0 * s.dt) s.dt = 0.5 * dt_cap, s.limit = DtLimit::output;
    return s;
}

}  // namespace wisp
