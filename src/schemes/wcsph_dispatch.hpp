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

// R: the Riemann formulation (wcsph.formulation), which the case file allows with neither
// correction nor repulsive walls: those variants are not made for it.
template <class Kernel, DensityMode D, DensityDiffusionKind Diff, ViscosityModel V, bool variable, bool corrected, bool tensile,
          bool R>
std::unique_ptr<Scheme> with_walls(const Settings& s) {
    if constexpr (!R)
        if (s.boundary.treatment == BoundaryTreatment::repulsive)
            return std::make_unique<Wcsph<Kernel, D, V, corrected, variable, tensile, true, Diff>>(s);
    return std::make_unique<Wcsph<Kernel, D, V, corrected, variable, tensile, false, Diff, R>>(s);
}

template <class Kernel, DensityMode D, DensityDiffusionKind Diff, ViscosityModel V, bool variable, bool corrected, bool R>
std::unique_ptr<Scheme> with_tensile(const Settings& s) {
    if constexpr (!R)
        if (s.corrections.tensile) return with_walls<Kernel, D, Diff, V, variable, corrected, true, R>(s);
    return with_walls<Kernel, D, Diff, V, variable, corrected, false, R>(s);
}

template <class Kernel, DensityMode D, DensityDiffusionKind Diff, ViscosityModel V, bool variable, bool R>
std::unique_ptr<Scheme> with_correction(const Settings& s) {
    if constexpr (!R)
        if (s.corrections.kernel_gradient) return with_tensile<Kernel, D, Diff, V, variable, true, R>(s);
    return with_tensile<Kernel, D, Diff, V, variable, false, R>(s);
}

// Turbulent and surface viscosity add to the laminar nu, or with artificial viscosity
// form a laminar term of their own beside it.
template <class Kernel, DensityMode D, DensityDiffusionKind Diff, bool R = false>
std::unique_ptr<Scheme> with_viscosity(const Settings& s) {
    if (s.viscosity.model == ViscosityModel::artificial) {
        if (s.viscosity.variable()) return with_correction<Kernel, D, Diff, ViscosityModel::artificial, true, R>(s);
        return with_correction<Kernel, D, Diff, ViscosityModel::artificial, false, R>(s);
    }
    if (s.viscosity.variable()) return with_correction<Kernel, D, Diff, ViscosityModel::laminar, true, R>(s);
    return with_correction<Kernel, D, Diff, ViscosityModel::laminar, false, R>(s);
}

// The Riemann formulation: the continuity density with each density diffusion.
template <class Kernel>
std::unique_ptr<Scheme> riemann_variant(const Settings& s) {
    constexpr DensityMode C = DensityMode::continuity;
    switch (s.wcsph.density_diffusion) {
        case DensityDiffusionKind::molteni: return with_viscosity<Kernel, C, DensityDiffusionKind::molteni, true>(s);
        case DensityDiffusionKind::antuono: return with_viscosity<Kernel, C, DensityDiffusionKind::antuono, true>(s);
        case DensityDiffusionKind::fourtakas: return with_viscosity<Kernel, C, DensityDiffusionKind::fourtakas, true>(s);
        case DensityDiffusionKind::none: break;
    }
    return with_viscosity<Kernel, C, DensityDiffusionKind::none, true>(s);
}

}  // namespace wcsph_dispatch

template <class Kernel>
std::unique_ptr<Scheme> make_wcsph(const Settings& s) {
    using namespace wcsph_dispatch;
    constexpr DensityMode C = DensityMode::continuity;
    if (s.wcsph.riemann) return riemann_variant<Kernel>(s);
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
