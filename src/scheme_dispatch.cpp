// The one dispatch point (STYLE.md): the kernel, density mode, viscosity model (and whether a
// turbulent or surface viscosity adds to it), kernel correction, tensile correction and
// wall treatment (WCSPH) named in the case file become template parameters of the scheme
// here, once per run; ISPH has the same axes but the density mode. Mirror walls are no
// axis: to the loops their images are dummy particles like any other (World makes them).
#include "isph.hpp"
#include "kernel_cubic.hpp"
#include "kernel_wendland.hpp"
#include "scheme.hpp"
#include "wcsph.hpp"

namespace wisp {

namespace {

template <class Kernel, DensityMode D, ViscosityModel V, bool variable, bool corrected, bool tensile>
std::unique_ptr<Scheme> with_walls(const Settings& s) {
    if (s.boundary.treatment == BoundaryTreatment::repulsive)
        return std::make_unique<Wcsph<Kernel, D, V, corrected, variable, tensile, true>>(s);
    return std::make_unique<Wcsph<Kernel, D, V, corrected, variable, tensile, false>>(s);
}

template <class Kernel, DensityMode D, ViscosityModel V, bool variable, bool corrected>
std::unique_ptr<Scheme> with_tensile(const Settings& s) {
    if (s.corrections.tensile) return with_walls<Kernel, D, V, variable, corrected, true>(s);
    return with_walls<Kernel, D, V, variable, corrected, false>(s);
}

template <class Kernel, DensityMode D, ViscosityModel V, bool variable>
std::unique_ptr<Scheme> with_correction(const Settings& s) {
    if (s.corrections.kernel_gradient) return with_tensile<Kernel, D, V, variable, true>(s);
    return with_tensile<Kernel, D, V, variable, false>(s);
}

// Turbulent and surface viscosity add to the laminar nu, or with artificial viscosity
// form a laminar term of their own beside it.
template <class Kernel, DensityMode D>
std::unique_ptr<Scheme> with_viscosity(const Settings& s) {
    if (s.viscosity.model == ViscosityModel::artificial) {
        if (s.viscosity.variable()) return with_correction<Kernel, D, ViscosityModel::artificial, true>(s);
        return with_correction<Kernel, D, ViscosityModel::artificial, false>(s);
    }
    if (s.viscosity.variable()) return with_correction<Kernel, D, ViscosityModel::laminar, true>(s);
    return with_correction<Kernel, D, ViscosityModel::laminar, false>(s);
}

template <class Kernel>
std::unique_ptr<Scheme> with_density(const Settings& s) {
    if (s.method.density == DensityMode::summation) return with_viscosity<Kernel, DensityMode::summation>(s);
    return with_viscosity<Kernel, DensityMode::continuity>(s);
}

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
    if (s.method.kernel == KernelKind::cubic) return with_density<CubicSpline>(s);
    return with_density<WendlandC2>(s);
}

}  // namespace wisp
