#pragma once
// The PPE solvers behind one interface: hypre BiCGSTAB (ParCSR, one thread a rank:
// Debian's hypre has no OpenMP; across ranks in a run on several) and Eigen's BiCGSTAB with a diagonal
// preconditioner (its sparse products run threaded), for cross-checks and speed.
// Both stop at ||r|| / ||b|| <= tol.
#include <memory>

#include "csr_matrix.hpp"
#include "settings.hpp"

namespace wisp {

class PpeSolver {
public:
    virtual ~PpeSolver() = default;
    // Solves system in place (system.solution holds the start and then the result).
    virtual SolveReport solve(LinearSystem& system) = 0;
    // Whether solve reads LinearSystem::stable_row (a preconditioner kept over steps).
    virtual bool wants_rows_by_id() const { return false; }
};

// amg_reuse_steps: BoomerAMG only, the most solves one set-up serves (ppe_solver_hypre.hpp).
std::unique_ptr<PpeSolver> make_ppe_solver(PpeBackendKind backend, Preconditioner preconditioner, double tol, long max_iter,
                                           long amg_reuse_steps = 1);

}  // namespace wisp
