#pragma once
// The PPE solver: BiCGSTAB of hypre through its IJ interface (ParCSR), on one MPI
// rank, preconditioned by Jacobi (diagonal scaling, the paper's) or BoomerAMG.
// Convergence is ||r|| / ||b|| <= tol.
#include "csr_matrix.hpp"
#include "settings.hpp"

namespace wisp {

class HypreBicgstab {
public:
    HypreBicgstab(Preconditioner preconditioner, double tol, long max_iter);
    // Solves system in place (system.solution holds the start and then the result).
    SolveReport solve(LinearSystem& system);

private:
    Preconditioner preconditioner_;
    double tol_;
    long max_iter_;
    std::vector<int> rows_, row_sizes_;
};

}  // namespace wisp
