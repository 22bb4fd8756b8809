// WCSPH with the cubic spline: see wcsph_dispatch.hpp.
#include "kernel_cubic.hpp"
#include "wcsph_dispatch.hpp"

namespace wisp {
template std::unique_ptr<Scheme> make_wcsph<CubicSpline>(const Settings&);
}
