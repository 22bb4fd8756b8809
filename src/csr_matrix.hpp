#pragma once
// A sparse matrix in compressed sparse row form, with its right-hand side and
// solution: what the PPE assembly fills and the solvers read.
#include <vector>

namespace wisp {

struct LinearSystem {
    std::vector<int> row_start;   // rows + 1 offsets into col and value
    std::vector<int> col;
    std::vector<double> value;
    std::vector<double> rhs;
    std::vector<double> solution;   // in: the initial guess (warm start); out: the result
    int rows() const { return static_cast<int>(rhs.size()); }
};

struct SolveReport {
    int iterations = 0;
    double residual = 0.0;    // final ||r|| / ||b||
    bool converged = false;
};

}  // namespace wisp
