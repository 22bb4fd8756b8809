// PPE solver benchmark (ISPH issue, item 8): the first
// projection of the wet-bed dam break (case A) from rest, assembled by the production
// code, solved by each backend and preconditioner to a tolerance, at several
// resolutions. Prints iterations, assembly and solve time. (Whole ISPH steps against
// WCSPH: wisp_bench_isph.)
//
//   build/perf/wisp_bench_ppe [--dr0 0.005,0.0025,0.00125] [--tol 1e-6] [--threads 2]
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "case_file.hpp"
#include "isph.hpp"
#include "kernel_cubic.hpp"

#ifndef WISP_SOURCE_DIR
#define WISP_SOURCE_DIR "."
#endif

using namespace wisp;

int main(int argc, char** argv) {
    std::vector<std::string> resolutions = {"0.005", "0.0025", "0.00125"};
    std::string tol = "1e-6";
    int threads = 2;
    for (int k = 1; k + 1 < argc; k += 2) {
        const std::string a = argv[k], v = argv[k + 1];
        if (a == "--dr0") {
            resolutions.clear();
            std::stringstream ss(v);
            for (std::string item; std::getline(ss, item, ',');) resolutions.push_back(item);
        } else if (a == "--tol") {
            tol = v;
        } else if (a == "--threads") {
            threads = std::atoi(v.c_str());
        } else {
            std::fprintf(stderr, "usage: wisp_bench_ppe [--dr0 LIST] [--tol T] [--threads N]\n");
            return 2;
        }
    }
    omp_set_num_threads(threads);
    const std::string case_file = std::string(WISP_SOURCE_DIR) + "/cases/dambreak_wet.toml";
    std::printf("# PPE of case A's first ISPH projection, tol %s on ||r||/||b||, %d threads (hypre: 1)\n", tol.c_str(), threads);
    std::printf("%-8s %7s %-16s %-10s %6s %11s %9s %9s\n", "dr0", "rows", "solver", "precond", "iters", "residual",
                "asm ms", "solve ms");
    const std::vector<std::pair<std::string, std::string>> solvers = {
        {"hypre-bicgstab", "jacobi"}, {"hypre-bicgstab", "boomeramg"}, {"eigen-bicgstab", "jacobi"}};
    for (const std::string& dr0 : resolutions) {
        for (const auto& [solver, precond] : solvers) {
            const Settings s = load_case(case_file, {"domain.dr0=" + dr0, "method.scheme=isph",
                                                     "isph.solver=" + solver, "isph.preconditioner=" + precond,
                                                     "isph.tol=" + tol, "isph.max_iter=20000"});
            World w(s);
            Isph<CubicSpline, ViscosityModel::artificial> isph(s);
            isph.prepare(w);
            isph.advance(w, 1.0);
            const SolveReport r = isph.last_solve();
            std::size_t rows = 0;
            for (std::size_t i = 0; i < w.ps.size(); ++i) rows += w.ps.kind[i] != dummy;
            std::printf("%-8s %7zu %-16s %-10s %6d %11.3g %9.2f %9.2f\n", dr0.c_str(), rows, solver.c_str(), precond.c_str(),
                        r.iterations, r.residual, w.times.ppe_assemble * 1e3, w.times.ppe_solve * 1e3);
            std::fflush(stdout);
        }
    }
    return 0;
}
