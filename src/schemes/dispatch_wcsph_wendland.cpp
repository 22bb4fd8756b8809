// WCSPH with the Wendland C2 kernel: see wcsph_dispatch.hpp.
#include "kernel_wendland.hpp"
#include "wcsph_dispatch.hpp"

namespace wisp {
template std::unique_ptr<Scheme> make_wcsph<WendlandC2>(const Settings&);
}
