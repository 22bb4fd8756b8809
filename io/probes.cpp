#include "probes.hpp"

#include <algorithm>
#include <cmath>

#include "kernel_cubic.hpp"
#include "kernel_wendland.hpp"

namespace wisp {

namespace {
// sum W(r - r_s) dr0^2 over the lattice sites r_s = ((i + 1/2) dr0, (k + 1/2) dr0) that fluid
// can take: inside the tank's walls (above the floor, between the side walls), anywhere in
// an open domain; outside the [[walls]].
template <class Kernel>
double reachable_fill(const World& w, const Kernel& kernel, double x, double z) {
    const Settings& s = w.settings;
    const double dr0 = s.domain.dr0, reach = kernel.support();
    double sum = 0.0;
    for (long i = static_cast<long>(std::floor((x - reach) / dr0)); (i + 0.5) * dr0 <= x + reach; ++i)
        for (long k = static_cast<long>(std::floor((z - reach) / dr0)); (k + 0.5) * dr0 <= z + reach; ++k) {
            const double xs = (i + 0.5) * dr0, zs = (k + 0.5) * dr0;
            if (s.has_walls() && (xs < 0.0 || xs > s.domain.tank_length || zs < 0.0)) continue;
            if (!w.solids.empty() && w.solids.contains(xs, zs)) continue;
            sum += kernel.W(std::hypot(x - xs, z - zs));
        }
    return sum * dr0 * dr0;
}

template <class Kernel>
double shepard_pressure(const World& w, const Kernel& kernel, double x, double z, double min_fill) {
    const ParticleStore& ps = w.ps;
    double weighted = 0.0, weights = 0.0;
    w.grid.for_each_candidate(x, z, [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t j = begin; j < end; ++j) {
            if (ps.kind[j] != fluid) continue;
            const double wv = kernel.W(std::hypot(x - ps.x[j], z - ps.z[j])) * ps.mass[j] / ps.rho[j];
            weighted += ps.p[j] * wv;
            weights += wv;
        }
    });
    const bool filled = weights > 0.0 && weights >= min_fill * reachable_fill(w, kernel, x, z);
    return filled ? weighted / weights : 0.0;
}
}  // namespace

double probe_pressure(const World& w, double x, double z, double min_fill) {
    const double h = w.settings.h();
    if (w.settings.method.kernel == KernelKind::cubic) return shepard_pressure(w, CubicSpline(h), x, z, min_fill);
    return shepard_pressure(w, WendlandC2(h), x, z, min_fill);
}

double probe_front(const World& w) {
    const ParticleStore& ps = w.ps;
    const double z_max = 2.0 * w.settings.domain.dr0;
    double front = 0.0;
    const std::size_t n = ps.size();
#pragma omp parallel for reduction(max : front) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (ps.kind[i] == fluid && ps.z[i] < z_max) front = std::max(front, ps.x[i]);
    return front;
}

double probe_height(const World& w, double x) {
    const ParticleStore& ps = w.ps;
    const double dr0 = w.settings.domain.dr0;
    double height = 0.0;
    const std::size_t n = ps.size();
#pragma omp parallel for reduction(max : height) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (ps.kind[i] == fluid && std::fabs(ps.x[i] - x) < dr0) height = std::max(height, ps.z[i]);
    return height;
}

void evaluate_probes(const World& w, std::vector<double>& values) {
    const auto& probes = w.settings.probes;
    values.resize(probes.size());
    for (std::size_t k = 0; k < probes.size(); ++k) {
        const ProbeSpec& p = probes[k];
        switch (p.kind) {
            case ProbeKind::pressure: values[k] = probe_pressure(w, p.x, p.z, p.min_fill); break;
            case ProbeKind::front: values[k] = probe_front(w); break;
            case ProbeKind::height: values[k] = probe_height(w, p.x); break;
        }
    }
}

}  // namespace wisp
