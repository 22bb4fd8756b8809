// The one dispatch point: the kernel, viscosity model (and whether a turbulent or
// surface viscosity adds to it), kernel correction, tensile correction and wall treatment
// named in the case file become template parameters of the scheme here, once per run.
// WCSPH's axes, which add the density mode and density diffusion, are in
// wcsph_dispatch.hpp. Mirror walls are no axis: to the loops their images are dummy
// particles like any other (World makes them).
#include "isph.hpp"
#include "kernel_cubic.hpp"
#include "kernel_wendland.hpp"
#include "scheme.hpp"

namespace wisp {

namespace {

template <class Kernel, ViscosityModel V, bool variable, bool corrected, bool tensile>
std::unique_ptr<Scheme> isph_with_walls(const Settings& s) {
    if (s.boundary.treatment == BoundaryTreatment::repulsive)
        return std::make_unique<Isph<Kernel, V, variable, corrected, tensile, true>>(s);
    return std::make_unique<Isph<Kernel, V, variable, corrected, tensile, false>>(s);
}

template <class Kernel, ViscosityModel V, bool variable, bool corrected>
std::unique_ptr<Scheme> isph_with_tensile(const Settings& s) {
    if (s.corrections.tensile) return isph_with_walls<Kernel, V, variable, corrected, true>(s);
    return isph_with_walls<Kernel, V, variable, corrected, false>(s);
}

template <class Kernel, ViscosityModel V, bool variable>
std::unique_ptr<Scheme> isph_with_correction(const Settings& s) {
    if (s.corrections.kernel_gradient) return isph_with_tensile<Kernel, V, variable, true>(s);
    return isph_with_tensile<Kernel, V, variable, false>(s);
}

template <class Kernel>
std::unique_ptr<Scheme> isph_with_viscosity(const Settings& s) {
    if (s.viscosity.model == ViscosityModel::artificial) {
        if (s.viscosity.variable()) return isph_with_correction<Kernel, ViscosityModel::artificial, true>(s);
        return isph_with_correction<Kernel, ViscosityModel::artificial, false>(s);
    }
    if (s.viscosity.variable()) return isph_with_correction<Kernel, ViscosityModel::laminar, true>(s);
    return isph_with_correction<Kernel, ViscosityModel::laminar, false>(s);
}

}  // namespace

std::unique_ptr<Scheme> make_scheme(const Settings& s) {
    if (s.method.scheme == SchemeKind::isph) {
        if (s.method.kernel == KernelKind::cubic) return isph_with_viscosity<CubicSpline>(s);
        return isph_with_viscosity<WendlandC2>(s);
    }
    if (s.method.kernel == KernelKind::cubic) return make_wcsph<CubicSpline>(s);
    return make_wcsph<WendlandC2>(s);
}

}  // namespace wisp
