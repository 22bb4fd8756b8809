#pragma once
// Shared helpers of the tests: lattices, and cases loaded from the project's cases/.
#include <string>
#include <vector>

#include "case_file.hpp"

namespace wisp::test {

inline std::string case_path(const std::string& name) { return std::string(WISP_SOURCE_DIR) + "/cases/" + name; }

inline Settings load(const std::string& name, const std::vector<std::string>& overrides = {}) {
    return load_case(case_path(name), overrides);
}

// Points of a square lattice of spacing dr0 around the origin, (2n+1)^2 of them;
// the origin is index 0.
struct Lattice {
    std::vector<double> x, z;
};

inline Lattice square_lattice(double dr0, int n) {
    Lattice l;
    l.x.push_back(0.0);
    l.z.push_back(0.0);
    for (int i = -n; i <= n; ++i)
        for (int k = -n; k <= n; ++k)
            if (i || k) l.x.push_back(i * dr0), l.z.push_back(k * dr0);
    return l;
}

}  // namespace wisp::test
