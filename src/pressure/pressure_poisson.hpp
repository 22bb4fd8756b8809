#pragma once
// Pressure Poisson equation of ISPH (docs/method.md section 5, Eq. 9, Shao & Lo 2003):
// div(grad P / rho0) = div(u*) / dt, the left side by Eq. 18 and the right by Eq. 16,
// assembled in CSR with one row per fluid and wall particle.
//
// Rows, written as A P = b with A = -(Eq. 18) so that A has a positive diagonal:
// - free-surface particle (Eq. 24): A_ii = 1, b_i = 0 (Dirichlet P = 0); so too every row
//   of a set that reaches no free-surface particle through the matrix (pin_islands: a
//   blob the surface test missed, whose Neumann rows alone are singular);
// - other fluid and wall particles: A_ii = sum_j a_ij, A_ij = -a_ij, with
//   a_ij = 8 m_j / (2 rho0)^2 (-r_ij . grad W) / (r^2 + eta^2) > 0, and b_i = -div(u*)_i / dt
//   (DV), minus e_i / dt^2 with the DI variant's density error e_i = (rho0 - rho_i) / rho0.
//   A dummy neighbour j stands for its wall particle (its pressure is copied from it),
//   so its term goes to that particle's column; a wall particle's own dummies cancel
//   out of its row (P_j = P_i), which is the homogeneous Neumann condition. A
//   free-surface neighbour's column is dropped (P_j = 0 is known).
// Near the free surface the support is cut off, and this operator (Brookshaw's) is not zero
// on a linear pressure: a hydrostatic field does not solve it there. On the still tank the
// top row then stood on a gradient 10-15 % too steep and rose until the second row's
// summation density fell to the flag's threshold, where it flickered (docs/accuracy.md);
// isph.surface_laplacian = "consistent" corrects those rows (pressure_poisson.cpp).
// Wall rows carry the divergence of the fluid's u* moving into the resting wall, so they
// already impose the projection's dP/dn = rho0 (u* - u_wall) . n / dt, gravity's part
// included. A hydrostatic offset on the dummies (boundary.dummy_pressure = "hydrostatic",
// Adami et al. 2012) would count the fluid's weight twice: measured on the still tank from
// P = 0 (dr0 = 0.005, 2 s), 2.9 times the hydrostatic pressure at the floor against 0.98
// with the copy. ISPH therefore keeps the copy (case_file.cpp says so).
// Wall particles have u* = 0 (a moving wall's: its velocity); their rows carry the divergence the fluid brings them.
// With mirror walls there are no wall rows: the images are dummies anchored to fluid
// particles, and fold into those particles' columns.
#include <cstdint>
#include <utility>
#include <vector>

#include "csr_matrix.hpp"
#include "world.hpp"

namespace wisp {

class PressurePoisson {
public:
    // Fills `system` (rows, CSR, rhs; solution = the particles' current pressure as the
    // warm start). pair_F holds (1/r) dW/dr per neighbour-list entry at these positions;
    // density_source (DI variant, per particle, or null for DV) holds e_i. With
    // kernel_corrected the divergence (Eq. 16) takes L_i grad W (ps.L_* up to date). With
    // consistent (isph.surface_laplacian = "consistent"), rows whose support holds a fluid
    // free-surface particle take their operator's first-order error on a linear field away.
    template <bool kernel_corrected = false, bool consistent = false>
    void assemble(const World& w, const PairFactors& pair_F, double rho0, double eta2, double dt,
                  const std::vector<double>* density_source, LinearSystem& system);

    // Writes the solution back to the particles: rows to their particles (a fluid or wall
    // particle's negative value as 0 where zero_negative_fluid or zero_negative_walls says),
    // P = 0 on the free surface, dummies from their wall particle.
    void scatter(World& w, const LinearSystem& system, bool zero_negative_fluid, bool zero_negative_walls) const;

    // Rows set to P = 0 because their set of rows reached no free-surface particle
    // (pin_islands), over the run so far.
    long pinned_rows() const { return pinned_rows_; }

private:
    void pin_islands(LinearSystem& system);
    template <typename Root>
    void anchor_across_ranks(const LinearSystem& system, const std::vector<std::pair<int, int>>& across, Root& root);
    void number_rows_by_id(const ParticleStore& ps, int rows, std::vector<int>& stable_row);

    std::vector<int> row_of_;      // particle index -> row (-1: dummy or spilled)
    std::vector<char> anchored_;   // per local row: a Dirichlet row, or one with a Dirichlet neighbour
    std::vector<int> island_parent_;   // pin_islands' union-find
    std::vector<std::vector<std::pair<int, int>>> island_between_;   // its entries between the threads' ranges
    long pinned_rows_ = 0;
    std::vector<int> row_of_id_;   // particle id -> its row in the numbering by id (-1: none)
    std::vector<std::size_t> block_offset_, block_count_;   // each block's place in the CSR arrays, and its entries
    std::vector<std::vector<std::pair<int, double>>> block_entries_;   // one row's entries, per block
};

}  // namespace wisp
