#pragma once
// A sparse matrix in compressed sparse row form, with its right-hand side and
// solution: what the PPE assembly fills and the solvers read.
#include <vector>

namespace wisp {

class RankTeam;

struct LinearSystem {
    std::vector<int> row_start;   // rows + 1 offsets into col and value
    std::vector<int> col;
    std::vector<double> value;
    std::vector<double> rhs;
    std::vector<double> solution;   // in: the initial guess (warm start); out: the result
    // Per row: its number when rows are ordered by particle id. The rows above follow the
    // cell sort, which moves them every step; this numbering stays put while the set of
    // rows does, so a preconditioner set up at one step still fits the rows of the next
    // (isph.amg_reuse_steps). PressurePoisson::assemble fills it where number_rows_by_id is
    // set (PpeSolver::wants_rows_by_id: hypre with BoomerAMG reads the matrix in it), and
    // leaves it empty otherwise.
    std::vector<int> stable_row;
    bool number_rows_by_id = true;
    // Several ranks (rank_team.hpp): these are this rank's rows, first_row .. first_row +
    // rows() - 1 of global_rows, their columns in the global numbering. One rank: 0, rows().
    int first_row = 0, global_rows = 0;
    // Several ranks: the particle id of every global row (every rank holds every particle),
    // by which a layout frozen at a BoomerAMG set-up finds each row again (frozen_row_layout.hpp).
    std::vector<int> global_row_id;
    const RankTeam* team = nullptr;   // who solves it (null: one process alone)
    int rows() const { return static_cast<int>(rhs.size()); }
};

struct SolveReport {
    int iterations = 0;
    double residual = 0.0;    // final ||r|| / ||b||
    bool converged = false;
    bool set_up = false;          // this solve redid the preconditioner's set-up (BoomerAMG)
    double setup_seconds = 0.0;   // wall time of that set-up
};

}  // namespace wisp
