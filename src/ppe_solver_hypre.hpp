#pragma once
// The PPE solver: BiCGSTAB of hypre through its IJ interface (ParCSR), on one MPI
// rank, preconditioned by Jacobi (diagonal scaling, the paper's) or BoomerAMG.
// Convergence is ||r|| / ||b|| <= tol.
#include <vector>

#include "ppe_solver.hpp"

namespace wisp {

class HypreBicgstab final : public PpeSolver {
public:
    HypreBicgstab(Preconditioner preconditioner, double tol, long max_iter);
    SolveReport solve(LinearSystem& system) override;

private:
    Preconditioner preconditioner_;
    double tol_;
    long max_iter_;
    std::vector<int> rows_, row_sizes_;
};

}  // namespace wisp
