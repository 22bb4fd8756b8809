#pragma once
#include <cmath>

namespace wisp {
// A kernel's value W(r) and gradient factor F(r) = (1/r) dW/dr at one distance.
struct KernelValues {
    double W, F;
};

// max(v, 0), exactly, without a branch or a select: v + |v| is 2v or 0. Plain SSE2 has
// no blend, so a select would keep GCC from vectorising the loops over neighbours.
inline double positive_part(double v) { return 0.5 * (v + std::fabs(v)); }
}  // namespace wisp
