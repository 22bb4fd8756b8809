// Eigen's BiCGSTAB with a diagonal (Jacobi) preconditioner on the PPE's CSR matrix.
// Eigen's tolerance is ||r|| / ||b||, the same criterion as hypre's.
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include "errors.hpp"
#include "ppe_solver.hpp"
#include "ppe_solver_hypre.hpp"

namespace wisp {

namespace {
class EigenBicgstab final : public PpeSolver {
public:
    EigenBicgstab(double tol, long max_iter) : tol_(tol), max_iter_(max_iter) {}

    SolveReport solve(LinearSystem& system) override {
        const int n = system.rows();
        if (n == 0) return {0, 0.0, true};
        using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
        const Eigen::Map<const Matrix> A(n, n, static_cast<int>(system.value.size()), system.row_start.data(),
                                         system.col.data(), system.value.data());
        matrix_ = A;
        Eigen::BiCGSTAB<Matrix, Eigen::DiagonalPreconditioner<double>> solver;
        solver.setTolerance(tol_);
        solver.setMaxIterations(static_cast<Eigen::Index>(max_iter_));
        solver.compute(matrix_);
        const Eigen::Map<const Eigen::VectorXd> b(system.rhs.data(), n);
        Eigen::Map<Eigen::VectorXd> x(system.solution.data(), n);
        x = solver.solveWithGuess(b, Eigen::VectorXd(x));
        return {static_cast<int>(solver.iterations()), solver.error(), solver.info() == Eigen::Success};
    }

private:
    double tol_;
    long max_iter_;
    Eigen::SparseMatrix<double, Eigen::RowMajor, int> matrix_;   // reused between solves
};
}  // namespace

std::unique_ptr<PpeSolver> make_ppe_solver(PpeBackendKind backend, Preconditioner preconditioner, double tol, long max_iter,
                                           long amg_reuse_steps) {
    if (backend == PpeBackendKind::hypre_bicgstab)
        return std::make_unique<HypreBicgstab>(preconditioner, tol, max_iter, amg_reuse_steps);
    if (preconditioner != Preconditioner::jacobi)
        throw InputError("isph.preconditioner: \"boomeramg\" needs isph.solver = \"hypre-bicgstab\"");
    return std::make_unique<EigenBicgstab>(tol, max_iter);
}

}  // namespace wisp
