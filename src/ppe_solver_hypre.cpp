#include "ppe_solver_hypre.hpp"

#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <cstdlib>
#include <numeric>

#include "errors.hpp"

namespace wisp {

namespace {
// One MPI rank for the whole process: initialised on first use, finalised at exit.
void ensure_mpi() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit([] {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised) MPI_Finalize();
    });
}

HYPRE_IJVector make_vector(int n, const std::vector<int>& rows, const std::vector<double>& values) {
    HYPRE_IJVector v;
    HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, &v);
    HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(v);
    HYPRE_IJVectorSetValues(v, n, rows.data(), values.data());
    HYPRE_IJVectorAssemble(v);
    return v;
}
}  // namespace

HypreBicgstab::HypreBicgstab(Preconditioner preconditioner, double tol, long max_iter)
    : preconditioner_(preconditioner), tol_(tol), max_iter_(max_iter) {
    static_assert(sizeof(HYPRE_Int) == sizeof(int), "Debian's hypre uses 32-bit HYPRE_Int");
    ensure_mpi();
}

SolveReport HypreBicgstab::solve(LinearSystem& system) {
    const int n = system.rows();
    if (n == 0) return {0, 0.0, true};
    rows_.resize(n);
    std::iota(rows_.begin(), rows_.end(), 0);
    row_sizes_.resize(n);
    for (int i = 0; i < n; ++i) row_sizes_[i] = system.row_start[i + 1] - system.row_start[i];

    HYPRE_IJMatrix A;
    HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, n - 1, 0, n - 1, &A);
    HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(A, row_sizes_.data());
    HYPRE_IJMatrixInitialize(A);
    HYPRE_IJMatrixSetValues(A, n, row_sizes_.data(), rows_.data(), system.col.data(), system.value.data());
    HYPRE_IJMatrixAssemble(A);
    HYPRE_ParCSRMatrix parA;
    HYPRE_IJMatrixGetObject(A, reinterpret_cast<void**>(&parA));

    HYPRE_IJVector b = make_vector(n, rows_, system.rhs), x = make_vector(n, rows_, system.solution);
    HYPRE_ParVector parb, parx;
    HYPRE_IJVectorGetObject(b, reinterpret_cast<void**>(&parb));
    HYPRE_IJVectorGetObject(x, reinterpret_cast<void**>(&parx));

    HYPRE_Solver solver, amg = nullptr;
    HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_WORLD, &solver);
    HYPRE_BiCGSTABSetTol(solver, tol_);
    HYPRE_BiCGSTABSetMaxIter(solver, static_cast<HYPRE_Int>(max_iter_));
    if (preconditioner_ == Preconditioner::jacobi) {
        HYPRE_BiCGSTABSetPrecond(solver, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_ParCSRDiagScale),
                                 reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_ParCSRDiagScaleSetup), nullptr);
    } else {
        HYPRE_BoomerAMGCreate(&amg);
        HYPRE_BoomerAMGSetMaxIter(amg, 1);   // one V-cycle per preconditioner application
        HYPRE_BoomerAMGSetTol(amg, 0.0);
        HYPRE_BoomerAMGSetPrintLevel(amg, 0);
        // Aggressive coarsening on the first level: the set-up, redone every step since the
        // matrix changes, is most of the solve. Measured on case A at dr0 = 0.0025: 10.0
        // against 17.3 ms a step at tol 0.01 (1.2 against 1.0 iterations); at 1e-6, 15.7
        // against 20.3 ms (5.3 against 2.9 iterations). PMIS coarsening, a larger strong
        // threshold (0.5), a cap on interpolation weights or l1-Jacobi smoothing did not help.
        HYPRE_BoomerAMGSetAggNumLevels(amg, 1);
        HYPRE_BiCGSTABSetPrecond(solver, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                                 reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
    }
    HYPRE_ParCSRBiCGSTABSetup(solver, parA, parb, parx);
    HYPRE_ParCSRBiCGSTABSolve(solver, parA, parb, parx);
    HYPRE_Int iterations = 0;
    double residual = 0.0;
    HYPRE_BiCGSTABGetNumIterations(solver, &iterations);
    HYPRE_BiCGSTABGetFinalRelativeResidualNorm(solver, &residual);
    HYPRE_IJVectorGetValues(x, n, rows_.data(), system.solution.data());

    HYPRE_ParCSRBiCGSTABDestroy(solver);
    if (amg) HYPRE_BoomerAMGDestroy(amg);
    HYPRE_IJVectorDestroy(b);
    HYPRE_IJVectorDestroy(x);
    HYPRE_IJMatrixDestroy(A);
    HYPRE_ClearAllErrors();   // a non-converged solve sets hypre's error flag; it is reported below instead
    return {static_cast<int>(iterations), residual, residual <= tol_};
}

}  // namespace wisp
