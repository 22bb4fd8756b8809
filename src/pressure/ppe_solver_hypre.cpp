#include "ppe_solver_hypre.hpp"

#include <HYPRE.h>
#include <_hypre_parcsr_mv.h>
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cstdlib>

#include "errors.hpp"
#include "frozen_row_layout.hpp"
#include "launch.hpp"
#include "rank_team.hpp"

namespace wisp {

namespace {
// Rows first_row .. first_row + n - 1 of a vector across comm; rows holds their numbers.
HYPRE_IJVector make_vector(MPI_Comm comm, int first_row, int n, const std::vector<int>& rows, const std::vector<double>& values) {
    HYPRE_IJVector v;
    HYPRE_IJVectorCreate(comm, first_row, first_row + n - 1, &v);
    HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(v);
    HYPRE_IJVectorSetValues(v, n, rows.data(), values.data());
    HYPRE_IJVectorAssemble(v);
    return v;
}

// A hypre vector over values it does not own (and so does not free).
hypre_ParVector* wrap_vector(MPI_Comm comm, int n, double* values) {
    HYPRE_BigInt starts[2] = {0, n};
    hypre_ParVector* v = hypre_ParVectorCreate(comm, n, starts);
    hypre_Vector* local = hypre_ParVectorLocalVector(v);
    hypre_VectorData(local) = values;
    hypre_VectorOwnsData(local) = 0;
    hypre_ParVectorInitialize(v);   // sets the strides; allocates nothing, the data being set
    return v;
}
}  // namespace

HypreBicgstab::HypreBicgstab(Preconditioner preconditioner, double tol, long max_iter, long amg_reuse_steps)
    : preconditioner_(preconditioner), tol_(tol), max_iter_(max_iter), amg_reuse_steps_(amg_reuse_steps) {
    static_assert(sizeof(HYPRE_Int) == sizeof(int), "Debian's hypre uses 32-bit HYPRE_Int");
    initialise_mpi();   // where main has not (one rank)
}

HypreBicgstab::~HypreBicgstab() { destroy_solver(); }

// BiCGSTAB sizes its work vectors at its first set-up, so a new row count needs new objects.
void HypreBicgstab::create_solver(int rows) {
    destroy_solver();
    HYPRE_ParCSRBiCGSTABCreate(comm_, &solver_);
    HYPRE_BiCGSTABSetTol(solver_, tol_);
    HYPRE_BiCGSTABSetMaxIter(solver_, static_cast<HYPRE_Int>(max_iter_));
    if (preconditioner_ == Preconditioner::jacobi) {
        HYPRE_BiCGSTABSetPrecond(solver_, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_ParCSRDiagScale),
                                 reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_ParCSRDiagScaleSetup), nullptr);
    } else {
        HYPRE_BoomerAMGCreate(&amg_);
        HYPRE_BoomerAMGSetMaxIter(amg_, 1);   // one V-cycle per preconditioner application
        HYPRE_BoomerAMGSetTol(amg_, 0.0);
        HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
        // Aggressive coarsening on the first level: measured on case A at dr0 = 0.0025 with a
        // set-up every solve, 10.0 against 17.3 ms a step at tol 0.01 (1.2 against 1.0
        // iterations); at 1e-6, 15.7 against 20.3 ms (5.3 against 2.9 iterations). PMIS
        // coarsening, a larger strong threshold (0.5), a cap on interpolation weights or
        // l1-Jacobi smoothing did not help.
        HYPRE_BoomerAMGSetAggNumLevels(amg_, 1);
        HYPRE_BiCGSTABSetPrecond(solver_, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                                 reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg_);
    }
    solver_rows_ = rows;
}

void HypreBicgstab::destroy_solver() {
    if (solver_) HYPRE_ParCSRBiCGSTABDestroy(solver_);
    if (amg_) HYPRE_BoomerAMGDestroy(amg_);
    solver_ = nullptr, amg_ = nullptr;
}

bool HypreBicgstab::needs_setup() const {
    if (preconditioner_ == Preconditioner::jacobi) return true;   // Jacobi's set-up costs nothing
    // Set up again once the last solve cost more than the average solve since the set-up,
    // the set-up counted in: past that point keeping the hierarchy raises the average.
    const double average = (amg_setup_iterations + iterations_since_setup_) / static_cast<double>(solves_since_setup_);
    return solves_since_setup_ >= amg_reuse_steps_ || last_iterations_ > average;
}

// One BiCGSTAB solve from system.solution, with a fresh set-up first if set_up; adds its
// iterations to report (and sets its residual and converged) and, if it converged or
// set up, writes the result into system.solution. Returns this try's iterations.
int HypreBicgstab::attempt(HYPRE_ParCSRMatrix A, HYPRE_ParVector b, const std::vector<int>& rows, LinearSystem& system,
                            long max_iter, bool set_up, SolveReport& report) {
    const int n = system.rows();
    HYPRE_IJVector x = make_vector(comm_, system.first_row, n, rows, system.solution);
    HYPRE_ParVector parx;
    HYPRE_IJVectorGetObject(x, reinterpret_cast<void**>(&parx));
    const int iterations = run_bicgstab(A, b, parx, max_iter, set_up, report);
    // The last try's result is kept whether or not it converged (the caller reports it).
    if (report.converged || set_up) HYPRE_IJVectorGetValues(x, n, rows.data(), system.solution.data());
    HYPRE_IJVectorDestroy(x);
    return iterations;
}

// BiCGSTAB from x (a fresh set-up first if set_up): adds its iterations and set-up time to
// report, sets its residual and converged, and returns this solve's iterations.
int HypreBicgstab::run_bicgstab(HYPRE_ParCSRMatrix A, HYPRE_ParVector b, HYPRE_ParVector x, long max_iter, bool set_up,
                                SolveReport& report) {
    if (set_up) {
        const double t0 = omp_get_wtime();
        HYPRE_ParCSRBiCGSTABSetup(solver_, A, b, x);
        report.setup_seconds += omp_get_wtime() - t0;
        report.set_up = true;
    }
    HYPRE_BiCGSTABSetMaxIter(solver_, static_cast<HYPRE_Int>(max_iter));
    HYPRE_ParCSRBiCGSTABSolve(solver_, A, b, x);
    HYPRE_Int iterations = 0;
    HYPRE_BiCGSTABGetNumIterations(solver_, &iterations);
    HYPRE_BiCGSTABGetFinalRelativeResidualNorm(solver_, &report.residual);
    report.iterations += static_cast<int>(iterations);
    report.converged = report.residual <= tol_;
    return static_cast<int>(iterations);
}

// hypre takes the rows as given (exact sizes, no copy of its own): each with its diagonal
// first, where its Jacobi scaling and BoomerAMG's smoothers read it, and (renumber) the
// columns in the numbering by particle id. The assembly writes rows in column order,
// numbered by the cell sort; they are put in hypre's form in place and back right after,
// so the matrix is not held a second time.
void HypreBicgstab::to_hypre_layout(LinearSystem& system, bool renumber) {
    const int n = system.rows();
    const std::vector<int>& rows = system.stable_row;
    if (renumber) row_of_stable_.resize(n);
    diagonal_at_.resize(n);
    int* col = system.col.data();
    double* value = system.value.data();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
        if (renumber) row_of_stable_[rows[i]] = i;
        const int begin = system.row_start[i], end = system.row_start[i + 1];
        const int d = static_cast<int>(std::find(col + begin, col + end, system.first_row + i) - col);   // the assembly writes every diagonal
        diagonal_at_[i] = d - begin;
        std::rotate(col + begin, col + d, col + d + 1);
        std::rotate(value + begin, value + d, value + d + 1);
        if (renumber)
            for (int k = begin; k < end; ++k) col[k] = rows[col[k]];
    }
}

void HypreBicgstab::from_hypre_layout(LinearSystem& system, bool renumber) const {
    const int n = system.rows();
    int* col = system.col.data();
    double* value = system.value.data();
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
        const int begin = system.row_start[i], end = system.row_start[i + 1];
        if (renumber)
            for (int k = begin; k < end; ++k) col[k] = row_of_stable_[col[k]];
        const int d = begin + diagonal_at_[i];
        std::rotate(col + begin, col + begin + 1, col + d + 1);
        std::rotate(value + begin, value + begin + 1, value + d + 1);
    }
}

// The solve with the hierarchy in use (reuse) or a fresh set-up. A reused hierarchy gets a
// bounded try; if it fails, the set-up is redone and the solve repeated from the same
// start, so a stale preconditioner costs time only.
SolveReport HypreBicgstab::solve_by_policy(HYPRE_ParCSRMatrix A, HYPRE_ParVector b, const std::vector<int>& rows,
                                           LinearSystem& system, bool reuse) {
    SolveReport report;
    const long cap = reuse ? std::min<long>(max_iter_, 4L * iterations_after_setup_ + 10) : max_iter_;
    int used = reuse ? attempt(A, b, rows, system, cap, false, report) : 0;
    if (!reuse || !report.converged) used = attempt(A, b, rows, system, max_iter_, true, report);
    // The policy's books: this solve's whole cost (a failed try included), and since the
    // set-up, the iterations with the hierarchy now in use.
    last_iterations_ = report.iterations;
    if (report.set_up) {
        solves_since_setup_ = 1;
        iterations_after_setup_ = used;
        iterations_since_setup_ = used;
    } else {
        ++solves_since_setup_;
        iterations_since_setup_ += used;
    }
    return report;
}

SolveReport HypreBicgstab::solve(LinearSystem& system) {
    comm_ = system.team ? system.team->comm() : MPI_COMM_SELF;
    if (system.team && system.team->many()) return solve_across_ranks(system);
    const int n = system.rows();
    if (n == 0) return {0, 0.0, true};
    if (hypre_reads_in_place(preconditioner_)) return solve_in_place(system);
    // Rows and columns in the numbering by particle id (the assembly fills it).
    const std::vector<int>& rows = system.stable_row;
    row_sizes_.resize(n), stable_row_sizes_.resize(n);
    for (int i = 0; i < n; ++i) {
        row_sizes_[i] = system.row_start[i + 1] - system.row_start[i];
        stable_row_sizes_[rows[i]] = row_sizes_[i];
    }
    to_hypre_layout(system, true);

    HYPRE_IJMatrix A;
    HYPRE_IJMatrixCreate(comm_, 0, n - 1, 0, n - 1, &A);
    HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR);
    // Exact row sizes (the assembly writes one entry per column) for the diagonal block, and
    // none off it (one rank): hypre then writes the values straight into its ParCSR matrix,
    // where with row sizes alone it kept an auxiliary copy of every row until the assembly.
    no_offd_sizes_.assign(n, 0);
    HYPRE_IJMatrixSetDiagOffdSizes(A, stable_row_sizes_.data(), no_offd_sizes_.data());   // indexed by row number
    HYPRE_IJMatrixInitialize(A);
    HYPRE_IJMatrixSetValues(A, n, row_sizes_.data(), rows.data(), system.col.data(), system.value.data());
    from_hypre_layout(system, true);
    HYPRE_IJMatrixAssemble(A);
    HYPRE_ParCSRMatrix parA;
    HYPRE_IJMatrixGetObject(A, reinterpret_cast<void**>(&parA));

    HYPRE_IJVector b = make_vector(comm_, 0, n, rows, system.rhs);
    HYPRE_ParVector parb;
    HYPRE_IJVectorGetObject(b, reinterpret_cast<void**>(&parb));

    const bool fresh = n != solver_rows_;
    if (fresh) create_solver(n);
    const SolveReport report = solve_by_policy(parA, parb, rows, system, !fresh && !needs_setup());

    HYPRE_IJVectorDestroy(b);
    // BoomerAMG's finest level points at the matrix until the next solve replaces it; no
    // hypre call reads it in between, so it goes now (one matrix at a time, not two).
    HYPRE_IJMatrixDestroy(A);
    HYPRE_ClearAllErrors();   // a non-converged solve sets hypre's error flag; it is reported instead
    return report;
}

// Jacobi keeps nothing from one solve to the next, so its rows need no numbering that
// outlives the step: hypre reads the assembly's own arrays (the rows in the cell sort's
// numbering, each with its diagonal put first) and the right-hand side and solution in
// place, and the matrix is held once, not also as hypre's copy (12 B an entry).
SolveReport HypreBicgstab::solve_in_place(LinearSystem& system) {
    const int n = system.rows();
    to_hypre_layout(system, false);
    HYPRE_BigInt starts[2] = {0, n};
    hypre_ParCSRMatrix* A = hypre_ParCSRMatrixCreate(comm_, n, n, starts, starts, 0, system.row_start[n], 0);
    hypre_CSRMatrix* diag = hypre_ParCSRMatrixDiag(A);
    hypre_CSRMatrixI(diag) = system.row_start.data();
    hypre_CSRMatrixJ(diag) = system.col.data();
    hypre_CSRMatrixData(diag) = system.value.data();
    hypre_CSRMatrixOwnsData(diag) = 0;
    hypre_ParCSRMatrixInitialize(A);   // allocates only the empty off-diagonal block
    hypre_ParVector* b = wrap_vector(comm_, n, system.rhs.data());
    hypre_ParVector* x = wrap_vector(comm_, n, system.solution.data());   // the warm start, then the result

    if (n != solver_rows_) create_solver(n);
    SolveReport report;
    run_bicgstab(reinterpret_cast<HYPRE_ParCSRMatrix>(A), reinterpret_cast<HYPRE_ParVector>(b),
                 reinterpret_cast<HYPRE_ParVector>(x), max_iter_, true, report);

    hypre_ParVectorDestroy(x);
    hypre_ParVectorDestroy(b);
    hypre_CSRMatrixI(diag) = nullptr;   // hypre frees a matrix's row offsets whoever owns its data
    hypre_ParCSRMatrixDestroy(A);
    from_hypre_layout(system, false);
    HYPRE_ClearAllErrors();   // a non-converged solve sets hypre's error flag; it is reported instead
    return report;
}

// Several ranks: each enters its rows (first_row ..) with their global columns through the
// IJ interface, which splits them into hypre's diagonal and off-diagonal blocks. With
// Jacobi, and at each BoomerAMG set-up, these are the rows as assembled (the cell sort's
// numbering, each rank its share), with new solver objects for the ranks' new ranges; the
// set-up freezes that layout, and until the next set-up the rows are solved in it
// (frozen_row_layout.hpp), so that the hierarchy serves them as on one rank.
SolveReport HypreBicgstab::solve_across_ranks(LinearSystem& system) {
    if (system.global_rows == 0) return {0, 0.0, true};
    const bool keeps_hierarchy = preconditioner_ == Preconditioner::boomeramg;
    const bool reuse = keeps_hierarchy && layout_.fits(system) && !needs_setup();   // fits: the rows frozen with the solver
    to_hypre_layout(system, false);   // each row's diagonal first, restored below
    if (reuse) {
        layout_.gather(system, frozen_, comm_);
        from_hypre_layout(system, false);
    } else {
        create_solver(system.global_rows);
        if (keeps_hierarchy) layout_.freeze(system, comm_);
    }
    LinearSystem& solved = reuse ? frozen_ : system;

    const int n = solved.rows(), first = solved.first_row, last = first + n - 1;
    std::vector<int> rows(n), diag_sizes(n), offd_sizes(n);
    row_sizes_.resize(n);
    for (int i = 0; i < n; ++i) {
        rows[i] = first + i;
        row_sizes_[i] = solved.row_start[i + 1] - solved.row_start[i];
        int inside = 0;
        for (int k = solved.row_start[i]; k < solved.row_start[i + 1]; ++k) inside += solved.col[k] >= first && solved.col[k] <= last;
        diag_sizes[i] = inside, offd_sizes[i] = row_sizes_[i] - inside;
    }
    HYPRE_IJMatrix A;
    HYPRE_IJMatrixCreate(comm_, first, last, first, last, &A);
    HYPRE_IJMatrixSetObjectType(A, HYPRE_PARCSR);
    HYPRE_IJMatrixSetDiagOffdSizes(A, diag_sizes.data(), offd_sizes.data());
    HYPRE_IJMatrixInitialize(A);
    if (n > 0) HYPRE_IJMatrixSetValues(A, n, row_sizes_.data(), rows.data(), solved.col.data(), solved.value.data());
    if (!reuse) from_hypre_layout(system, false);
    HYPRE_IJMatrixAssemble(A);
    HYPRE_ParCSRMatrix parA;
    HYPRE_IJMatrixGetObject(A, reinterpret_cast<void**>(&parA));
    HYPRE_IJVector b = make_vector(comm_, first, n, rows, solved.rhs);
    HYPRE_ParVector parb;
    HYPRE_IJVectorGetObject(b, reinterpret_cast<void**>(&parb));

    const SolveReport report = solve_by_policy(parA, parb, rows, solved, reuse);
    if (reuse) layout_.return_solution(frozen_, system, comm_);

    HYPRE_IJVectorDestroy(b);
    HYPRE_IJMatrixDestroy(A);
    HYPRE_ClearAllErrors();   // a non-converged solve sets hypre's error flag; it is reported instead
    return report;
}

}  // namespace wisp
