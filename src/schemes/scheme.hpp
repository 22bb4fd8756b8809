#pragma once
// A scheme advances the world by one time step. A step is split in two so that the
// driver can read consistent fields in between: prepare() sorts the particles and
// brings density, pressure and the free-surface flags up to date with the positions
// at time t; advance() completes the step and moves the clock.
#include <memory>

#include "csr_matrix.hpp"
#include "world.hpp"

namespace wisp {

class Scheme {
public:
    virtual ~Scheme() = default;
    virtual void prepare(World& w) = 0;
    // Advances by one dt no longer than dt_cap (so that output times are hit); returns dt.
    virtual double advance(World& w, double dt_cap) = 0;
    // The rates at the current state, without stepping (after prepare()): WCSPH's force
    // pass (ps.ax, ps.az and, with the continuity density, ps.drho); ISPH's predicted
    // acceleration (gravity and the viscous terms). For tests and diagnostics.
    virtual void compute_rates(World& w) = 0;
    // The pressure solve of the last step (ISPH); zeros for a scheme without one.
    virtual SolveReport last_solve() const { return {}; }
};

// The one dispatch point: case-file names become template parameters here.
std::unique_ptr<Scheme> make_scheme(const Settings& s);
// Its WCSPH half per kernel (wcsph_dispatch.hpp, instantiated in dispatch_wcsph_*.cpp).
template <class Kernel>
std::unique_ptr<Scheme> make_wcsph(const Settings& s);

}  // namespace wisp
