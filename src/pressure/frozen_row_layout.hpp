#pragma once
// The PPE's rows across ranks in the layout of the last BoomerAMG set-up, so that one
// hierarchy serves the next steps' matrices there as it does on one rank
// (isph.amg_reuse_steps; ppe_solver_hypre.hpp).
//
// Each rank assembles the rows of its share of the particles, numbered in the cell sort's
// order (pressure_poisson.hpp), and both the shares and the sort move every step. A
// hierarchy fits only the rows' numbering and the ranks' ranges it was set up on. So at a
// set-up each row's number (by its particle's id) and each rank's range are frozen; at the
// steps after it every row goes, renumbered with its columns, to the rank whose frozen
// range holds it (MPI_Alltoallv), the solve runs there, and each row's pressure comes back
// to the rank that assembled it. The rows that move are those whose particles crossed a
// share's edge since the set-up; the rest are renumbered in a copy on their own rank.
#include <mpi.h>

#include <utility>
#include <vector>

#include "csr_matrix.hpp"

namespace wisp {

class FrozenRowLayout {
public:
    // Freezes `system`'s layout (its rows' particle ids, LinearSystem::global_row_id, and
    // every rank's first row). Collective.
    void freeze(const LinearSystem& system, MPI_Comm comm);
    // Whether `system`'s rows are those frozen (the same count, each id known). Every rank
    // holds every row's id, so every rank gives the same answer.
    bool fits(const LinearSystem& system) const;
    // `frozen`: this rank's rows of the frozen layout, with their columns, right-hand side
    // and initial guess, from `system` (this step's rows, each row's diagonal first as hypre
    // takes it). Collective.
    void gather(const LinearSystem& system, LinearSystem& frozen, MPI_Comm comm);
    // Sends each row's solution in `frozen` back to the rank whose `system` has the row.
    // Collective; after gather.
    void return_solution(const LinearSystem& frozen, LinearSystem& system, MPI_Comm comm);

private:
    int owner(int frozen_row) const;

    std::vector<int> row_of_id_;   // particle id -> its row at the set-up (-1: none)
    std::vector<int> first_row_;   // each rank's first row then; global_rows last
    int global_rows_ = -1;
    // gather's bookkeeping, for return_solution: the local rows that stay and their frozen
    // local row, the local rows in the order sent, and the counts and offsets of rows sent
    // to and received from each other rank (none to itself).
    std::vector<std::pair<int, int>> staying_;
    std::vector<int> sent_order_, send_rows_, send_at_, recv_rows_, recv_at_, received_row_;
    std::vector<int> to_frozen_;   // this step's global row -> its frozen row
};

}  // namespace wisp
