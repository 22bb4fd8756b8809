#pragma once
// Probes (docs/design.md [[probes]]), evaluated on the particles at every step:
// - pressure: kernel-weighted, Shepard-normalised pressure of the fluid particles
//   around a point, sum_j P_j W_j V_j / sum_j W_j V_j, where the fluid fills at least
//   min_fill of what it could fill there (sum_j W_j V_j against the kernel sum of the
//   lattice sites inside the tank: about 1 in the open, 1/2 on a wall, 1/4 in a corner),
//   and 0 Pa (air) where it fills less: a reading made of one or two passing drops is
//   not a pressure (DualSPHysics' MeasureTool has the same rule, at 0.5, for points in the
//   fluid);
// - front: the largest x of fluid particles within 2 dr0 of the floor (m);
// - height: the largest z of fluid particles within dr0 of the probe's x (m; 0 if none).
#include <vector>

#include "world.hpp"

namespace wisp {

double probe_pressure(const World& w, double x, double z, double min_fill);
double probe_front(const World& w);
double probe_height(const World& w, double x);

// Every probe of the case, in the order of the case file.
void evaluate_probes(const World& w, std::vector<double>& values);

}  // namespace wisp
