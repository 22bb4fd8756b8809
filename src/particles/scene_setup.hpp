#pragma once
// Builds the initial particles of a case: fluid on a square lattice of spacing dr0,
// and the fixed-dummy-particle walls (docs/method.md section 9, Shao & Lo 2003).
#include "particle_store.hpp"
#include "settings.hpp"
#include "solid_walls.hpp"

#include <vector>

namespace wisp {

struct SceneExtent {
    double tank_length;   // m, the case's length rounded to a whole number of dr0 (0: no walls)
    double tank_height;   // m, likewise
    double xmin, zmin, xmax, zmax;   // m, the box that holds every particle at the start
};

// Fills `ps` (resized) and returns the extent. Fluid ids come first (0 .. fluid-1).
SceneExtent build_scene(const Settings& s, ParticleStore& ps);

// For each particle of a scene just built (in id order), the moving [[walls]] shape it
// belongs to, or -1 (fluid, the tank's walls, shapes at rest).
std::vector<int> moving_body(const Settings& s, const SolidWalls& solids, const ParticleStore& ps);

}  // namespace wisp
