// The one dispatch point (STYLE.md): the kernel, density mode, viscosity model (and whether a
// turbulent or surface viscosity adds to it), kernel correction, tensile correction and
// wall treatment
// named in the case file become template parameters of the scheme here, once per run.
#include "errors.hpp"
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

// Turbulent and surface viscosity add to the laminar term only (the case reader refuses
// them with artificial viscosity).
template <class Kernel, DensityMode D>
std::unique_ptr<Scheme> with_viscosity(const Settings& s) {
    if (s.viscosity.model == ViscosityModel::artificial) return with_correction<Kernel, D, ViscosityModel::artificial, false>(s);
    if (s.viscosity.variable()) return with_correction<Kernel, D, ViscosityModel::laminar, true>(s);
    return with_correction<Kernel, D, ViscosityModel::laminar, false>(s);
}

template <class Kernel>
std::unique_ptr<Scheme> with_density(const Settings& s) {
    if (s.method.density == DensityMode::summation) return with_viscosity<Kernel, DensityMode::summation>(s);
    return with_viscosity<Kernel, DensityMode::continuity>(s);
}

}  // namespace

std::unique_ptr<Scheme> make_scheme(const Settings& s) {
    if (s.boundary.treatment == BoundaryTreatment::mirror)
        throw InputError(s.source_file + ": key 'boundary.treatment': \"mirror\" is not implemented yet");
    // ISPH's pressure Poisson assembly and hypre solver are built and tested
    // (tests/test_isph_ppe.cpp), but its time loop is not yet stable at the free surface.
    // Measured on the still-water tank: the P = 0 surface layer is held up by only about
    // 80 % of gravity (one-sided gradient), sinks while the layer below rises (truncated
    // support), and once their summation density passes beta rho0 the surface flags
    // vanish, the PPE loses its Dirichlet rows and the run blows up: after 11 steps at
    // dt = 3.5e-3 s, after 0.98 s at dt = 2e-4 s. The same happens with the difference
    // form of the gradient and with beta = 0.95 or 0.99. Until that is solved (candidates:
    // the DI source term, particle shifting, a surface test that does not rest on density
    // alone), runs refuse it.
    if (s.method.scheme == SchemeKind::isph)
        throw InputError(s.source_file + ": key 'method.scheme': \"isph\" is not implemented yet "
                                         "(its pressure solver is built, its time loop is not yet stable)");
    if (s.method.kernel == KernelKind::cubic) return with_density<CubicSpline>(s);
    return with_density<WendlandC2>(s);
}

}  // namespace wisp
