#pragma once
// The PPE solver: BiCGSTAB of hypre (ParCSR), on one process or across the run's MPI ranks
// (solve_across_ranks), preconditioned by Jacobi (diagonal scaling, the paper's) or
// BoomerAMG. Convergence is ||r|| / ||b|| <= tol. What follows is the one-process path;
// across ranks a hierarchy serves later steps in the layout frozen at its set-up
// (frozen_row_layout.hpp), by the same policy.
//
// With Jacobi, hypre reads the assembly's arrays in place (solve_in_place). With
// BoomerAMG the matrix goes in through hypre's IJ interface, as follows.
// The BiCGSTAB and BoomerAMG objects live as long as the solver. The matrix is new every
// step (the neighbours, and so the sparsity, change), entered in the rows' numbering by
// particle id (LinearSystem::stable_row), so that a BoomerAMG hierarchy set up at one
// step is still a preconditioner of the next steps' matrices: BiCGSTAB always iterates on
// the current matrix, and BoomerAMG's finest level smooths with it too, so a stale
// hierarchy costs iterations, never accuracy (a reused hierarchy that does not converge
// within 4 times the iterations of the solve after its set-up, plus 10, is set up afresh
// and the solve repeated). A set-up serves at most amg_reuse_steps
// solves; it is redone sooner once a solve's iterations exceed the average cost of the
// solves since the set-up, the set-up counted as amg_setup_iterations (so the policy
// keeps the average cost per solve near its least), and when the number of rows changes
// (a spill). The policy counts iterations, not seconds, so a run repeats bit for bit.
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <vector>

#include "frozen_row_layout.hpp"
#include "ppe_solver.hpp"

namespace wisp {

// A BoomerAMG set-up costs about as much as this many BiCGSTAB iterations with it
// (case A, tol 1e-6, wisp_bench_isph: 2.0 ms against 0.55 ms an iteration at dr0 = 0.005,
// 7.0 against 1.9 at 0.0025; perf/README.md).
inline constexpr double amg_setup_iterations = 3.5;

class HypreBicgstab final : public PpeSolver {
public:
    HypreBicgstab(Preconditioner preconditioner, double tol, long max_iter, long amg_reuse_steps = 1);
    ~HypreBicgstab() override;
    HypreBicgstab(const HypreBicgstab&) = delete;
    HypreBicgstab& operator=(const HypreBicgstab&) = delete;
    SolveReport solve(LinearSystem& system) override;
    bool wants_rows_by_id() const override { return !hypre_reads_in_place(preconditioner_); }

private:
    SolveReport solve_in_place(LinearSystem& system);   // Jacobi
    SolveReport solve_across_ranks(LinearSystem& system);
    void to_hypre_layout(LinearSystem& system, bool renumber);
    void from_hypre_layout(LinearSystem& system, bool renumber) const;
    void create_solver(int rows);
    void destroy_solver();
    bool needs_setup() const;   // a solver already made for this many rows
    int attempt(HYPRE_ParCSRMatrix A, HYPRE_ParVector b, const std::vector<int>& rows, LinearSystem& system,
                long max_iter, bool set_up, SolveReport& report);
    int run_bicgstab(HYPRE_ParCSRMatrix A, HYPRE_ParVector b, HYPRE_ParVector x, long max_iter, bool set_up,
                     SolveReport& report);
    SolveReport solve_by_policy(HYPRE_ParCSRMatrix A, HYPRE_ParVector b, const std::vector<int>& rows, LinearSystem& system,
                                bool reuse);

    Preconditioner preconditioner_;
    double tol_;
    long max_iter_, amg_reuse_steps_;
    std::vector<int> row_sizes_, stable_row_sizes_, no_offd_sizes_;
    std::vector<int> row_of_stable_, diagonal_at_;   // to_hypre_layout's, for from_hypre_layout
    HYPRE_Solver solver_ = nullptr, amg_ = nullptr;
    MPI_Comm comm_ = MPI_COMM_SELF;     // the system's ranks (rank_team.hpp)
    int solver_rows_ = -1;              // rows the BiCGSTAB work vectors were made for
    long solves_since_setup_ = 0;
    long iterations_since_setup_ = 0;
    int last_iterations_ = 0, iterations_after_setup_ = 0;
    FrozenRowLayout layout_;   // several ranks, BoomerAMG: the rows' layout at the last set-up
    LinearSystem frozen_;      // this step's rows in it (reused steps)
};

}  // namespace wisp
