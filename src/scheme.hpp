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
    // The pressure solve of the last step (ISPH); zeros for a scheme without one.
    virtual SolveReport last_solve() const { return {}; }
};

// The one dispatch point (STYLE.md): case-file names become template parameters here.
std::unique_ptr<Scheme> make_scheme(const Settings& s);

}  // namespace wisp
