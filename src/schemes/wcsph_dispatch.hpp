#pragma once
// WCSPH's half of the one dispatch point: the density mode (and with continuity
// the density diffusion), viscosity model (and whether a turbulent or surface viscosity adds
// to it), kernel correction, tensile correction and wall treatment named in the case file
// become template parameters of Wcsph here, once per run. Instantiated once per kernel, each
// in a file of its own (dispatch_wcsph_*.cpp), so that the build compiles them in parallel.
#include <memory>

#include "scheme.hpp"
#include "wcsph.hpp"

namespace wisp {

namespace wcsph_dispatch {

template <class Kernel, DensityMode D, DensityDiffusionKind Diff, ViscosityModel V, bool variable, bool corrected, bool tensile>
std::unique_ptr<Scheme> with_walls(const Settings& s) {
    if (s.boundary.treatment == BoundaryTreatment::repulsive)
        return std::make_unique<Wcsph<Kernel, D, V, corrected, variable, tensile, true, Diff>>(s);
    return std::make_unique<Wcsph<Kernel, D, V, corrected, variable, tensile, false, Diff>>(s);
}

template <class Kernel, DensityMode D, DensityDiffusionKind Diff, ViscosityModel V, bool variable, bool corrected>
std::unique_ptr<Scheme> with_tensile(const Settings& s) {
    if (s.corrections.tensile) return with_walls<Kernel, D, Diff, V, variable, corrected, true>(s);
    return with_walls<Kernel, D, Diff, V, variable, corrected, false>(s);
}

template <class Kernel, DensityMode D, DensityDiffusionKind Diff, ViscosityModel V, bool variable>
std::unique_ptr<Scheme> with_correction(const Settings& s) {
    if (s.corrections.kernel_gradient) return with_tensile<Kernel, D, Diff, V, variable, true>(s);
    return with_tensile<Kernel, D, Diff, V, variable, false>(s);
}

// Turbulent and surface viscosity add to the laminar nu, or with artificial viscosity
// form a laminar term of their own beside it.
template <class Kernel, DensityMode D, DensityDiffusionKind Diff>
std::unique_ptr<Scheme> with_viscosity(const Settings& s) {
    if (s.viscosity.model == ViscosityModel::artificial) {
        if (s.viscosity.variable()) return with_correction<Kernel, D, Diff, ViscosityModel::artificial, true>(s);
        return with_correction<Kernel, D, Diff, ViscosityModel::artificial, false>(s);
    }
    if (s.viscosity.variable()) return with_correction<Kernel, D, Diff, ViscosityModel::laminar, true>(s);
    return with_correction<Kernel, D, Diff, ViscosityModel::laminar, false>(s);
}

}  // namespace wcsph_dispatch

template <class Kernel>
std::unique_ptr<Scheme> make_wcsph(const Settings& s) {
    using namespace wcsph_dispatch;
    constexpr DensityMode C = DensityMode::continuity;
    if (s.method.density == DensityMode::summation) return with_viscosity<Kernel, DensityMode::summation, DensityDiffusionKind::none>(s);
    switch (s.wcsph.density_diffusion) {
        case DensityDiffusionKind::molteni: return with_viscosity<Kernel, C, DensityDiffusionKind::molteni>(s);
        case DensityDiffusionKind::antuono: return with_viscosity<Kernel, C, DensityDiffusionKind::antuono>(s);
        case DensityDiffusionKind::fourtakas: return with_viscosity<Kernel, C, DensityDiffusionKind::fourtakas>(s);
        case DensityDiffusionKind::none: break;
    }
    return with_viscosity<Kernel, C, DensityDiffusionKind::none>(s);
}

}  // namespace wisp
