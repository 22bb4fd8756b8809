#pragma once
// Weakly compressible SPH (docs/method.md section 4): Tait equation of state (Eq. 4),
// predictor-corrector in time (Monaghan 1989) or position Verlet (Zhang, Rezavand & Hu
// 2020; time.integrator, chosen once a run, outside the pair loops) with a neighbour list
// every step or, by their dual criteria, one an advection step (time.stepping), density by summation
// (Eq. 13) or continuity (Eq. 14), laminar (Eq. 17) or artificial (Eq. 21) viscosity, P = 0 on
// the free surface (Eq. 24) or Tait's pressure there too, with or without its tension
// (wcsph.surface_pressure),
// fixed dummy-particle walls (section 9).
// The kernel, density mode, viscosity model, kernel gradient correction (Eq. 19),
// the turbulent / surface viscosity (section 1, Eq. 22), the tensile correction
// (Monaghan 2000), repulsive walls (Eq. 25) and density diffusion (continuity only;
// density_diffusion.hpp) are template parameters, chosen once in wcsph_dispatch.hpp, so a
// term that is off costs nothing per pair. They shape the force pass; the density pass and
// the integrator depend on none of them and live in wcsph_fields.hpp and
// wcsph_integrator.hpp, made once per kernel (the axes multiply to 160 variants).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "errors.hpp"
#include "density_diffusion.hpp"
#include "density_pass.hpp"
#include "effective_viscosity.hpp"
#include "kernel_correction.hpp"
#include "pair_terms.hpp"
#include "scheme.hpp"
#include "wcsph_fields.hpp"
#include "time_step.hpp"
#include "wcsph_integrator.hpp"

namespace wisp {

template <class Kernel, DensityMode density_mode, ViscosityModel viscosity_model, bool kernel_corrected,
          bool variable_viscosity, bool tensile, bool repulsive_walls,
          DensityDiffusionKind diffusion = DensityDiffusionKind::none, bool riemann = false>
class Wcsph final : public Scheme {
    static_assert(diffusion == DensityDiffusionKind::none || density_mode == DensityMode::continuity,
                  "density diffusion is a term of the continuity equation");
    static_assert(!riemann || (density_mode == DensityMode::continuity && !kernel_corrected && !tensile && !repulsive_walls),
                  "the Riemann formulation: the continuity density, dummy or mirror walls, no corrections");
    static constexpr bool diffusive = diffusion != DensityDiffusionKind::none;

public:
    explicit Wcsph(const Settings& s)
        : fields_(s), inv_W_dr0_(1.0 / fields_.kernel.W(s.domain.dr0)),
          dummy_walls_(s.boundary.treatment == BoundaryTreatment::dummy), rho0_(s.physics.rho0),
          impedance_(s.physics.rho0 * s.sound_speed), inv_cs_(1.0 / s.sound_speed), r_floor_(1e-9 * s.h()),
          repulsive_D_(s.boundary.D), repulsive_rb2_(s.boundary.r_b * s.boundary.r_b), c_s_(s.sound_speed), nu_(s.physics.nu),
          eta2_(0.01 * s.h() * s.h()), alpha_cs_h_(s.viscosity.alpha * s.sound_speed * s.h()),
          wall_av_ratio_(s.viscosity.alpha > 0 ? s.viscosity.alpha_wall / s.viscosity.alpha : 0.0),
          no_slip_images_(s.boundary.treatment == BoundaryTreatment::mirror && s.boundary.no_slip),
          gx_(s.physics.gx), gz_(s.physics.gz),
          courant_(s.time.courant), courant_force_(s.time.courant_force), courant_viscous_(s.time.courant_viscous),
          dt_max_(s.time.dt_max), verlet_(s.time.verlet), dual_(s.time.dual),
          density_reinit_(density_mode == DensityMode::continuity && s.time.density_reinit),
          courant_advection_(s.time.courant_advection), u_ref_(s.wcsph.u_ref), diffusion_(s) {}

    void prepare(World& w) override {
        if (dual_) return prepare_advection(w);
        // The list must hold every pair that can come within 2h by the corrector stage:
        // in half a step no particle moves more than dt/2 u_max, and dt <= C_t h / c_s.
        // A particle faster than about c_s / 2 (a run going wrong) would need more skin than
        // the grid allows: dt is then shortened so that it cannot close the skin it has.
        const double dt_bound = courant_ * fields_.kernel.h / c_s_;
        w.sort();
        use_fields(w);
        const double u_max = w.max_speed();
        const double skin = std::min(1.05 * dt_bound * u_max + 1e-9 * fields_.kernel.h, w.max_skin());
        dt_skin_ = u_max > 0 ? skin / (1.05 * u_max) : std::numeric_limits<double>::infinity();
        if (verlet_) {
            // Verlet's continuity pass makes its own kernel factors here and its density and
            // force passes come after the first drift, so the list keeps no distances.
            w.find_neighbours(skin, nullptr);
            first_rates(w);
            return;
        }
        // The distances for the density pass below (which gathers positions with div r).
        w.find_neighbours(skin, fields_.surface_test.by_divergence ? nullptr : &fields_.pair_F);
        update_fields(w);
    }

    double advance(World& w, double dt_cap) override { return verlet_ ? advance_verlet(w, dt_cap) : advance_pc(w, dt_cap); }

    void compute_rates(World& w) override { compute_forces(w); }

private:
    // The continuity density's scratch fields, as many as the particles the sort left (with
    // mirror walls it makes the images).
    static void use_fields(World& w) {
        if constexpr (density_mode == DensityMode::continuity) w.ps.use(w.ps.drho), w.ps.use(w.ps.rho_n), w.ps.use(w.ps.rho_sum);
    }

    // A fresh run's first Verlet step finds here the rates it then carries.
    void first_rates(World& w) {
        if (w.rates_carried) return;
        update_fields(w);
        compute_forces(w);
        carry_rates(w);
        w.rates_carried = true;
    }

    // time.stepping = "dual" (Zhang, Rezavand & Hu 2020): the cell sort and the list of
    // radius 2h + time.skin h once an advection step, which ends after courant_advection
    // min(h / max(|u|, u_ref), h^2 / nu) (nu the viscosity model's), at an output time (so that a restart from a
    // frame continues the same steps), or once the particles may have moved far enough
    // to close the skin: each acoustic step moves a particle by at most
    // dt (|u^n| + |u^(n+1)|) / 2, so a pair approaches by at most twice their sum, drift_bound_.
    // The next acoustic step that would need more skin than is left starts a new list.
    void prepare_advection(World& w) {
        const double h = fields_.kernel.h, half_skin = 0.5 * w.max_skin();
        // The largest speed, an exact maximum the sort does not change: taken before it, except
        // where the list is due already (a run's first sort: the grid has no blocks to reduce over).
        const bool due_already = list_due_;
        double u_max = due_already ? 0.0 : w.max_speed();
        if (!due_already) {
            drift_bound_ += 0.5 * w.last_dt * (u_max_last_ + u_max);
            const double next_drift = 1.05 * u_max * courant_ * (h / c_s_);   // at the velocity bound
            list_due_ = w.t >= advection_end_ || drift_bound_ + next_drift > half_skin;
        }
        if (list_due_) {
            w.sort();
            use_fields(w);
            if (due_already) u_max = w.max_speed();
            w.find_neighbours(w.max_skin(), nullptr);
            list_due_ = false;
            fresh_list_ = true;
            drift_bound_ = 0.0;
            double advection = h / std::max(u_max, u_ref_);
            // The viscosity of the model (not the turbulent part, which the acoustic steps' own
            // bound follows; its field is not made before the first).
            if (const double nu = model_viscosity(); nu > 0) advection = std::min(advection, h * h / nu);
            advection_end_ = w.t + courant_advection_ * advection;
        }
        u_max_last_ = u_max;
        dt_skin_ = u_max > 0 ? (half_skin - drift_bound_) / (1.05 * u_max) : std::numeric_limits<double>::infinity();
        first_rates(w);
    }

    // Monaghan's predictor-corrector: forces at r^n, a half step, fields and forces at
    // r^(n+1/2), the whole step (wcsph_integrator.hpp).
    double advance_pc(World& w, double dt_cap) {
        compute_forces(w);
        const double t0 = omp_get_wtime();
        const TimeStep step = time_step(w, dt_cap, w.max_fluid_norm(w.ps.ax, w.ps.az));
        const double dt = step.dt;
        w.last_step = step;
        wcsph_integrator::predict<density_mode>(w, dt, fixed_walls());
        w.place_walls(w.t + 0.5 * dt);
        w.refresh_images();
        w.times.integration += omp_get_wtime() - t0;

        update_fields(w);
        compute_forces(w);

        const double t1 = omp_get_wtime();
        wcsph_integrator::correct<density_mode>(w, dt, fixed_walls());
        w.place_walls(w.t + dt);
        w.end_step(dt, repulsive_walls);
        w.times.integration += omp_get_wtime() - t1;
        return dt;
    }

    // Position Verlet in its leapfrog form (wcsph_integrator.hpp): dt from the last step's
    // acceleration, the continuity pass at r^n (the density to its next half step), a half
    // drift and a half kick by the carried acceleration, the fields and the one momentum
    // pass at r^(n+1/2), the kick from u^n, the second half drift. A frame's density,
    // pressure and surface flags are then those of half a step before its time.
    double advance_verlet(World& w, double dt_cap) {
        double t0 = omp_get_wtime();
        const TimeStep step = time_step(w, dt_cap, w.last_max_accel);
        const double dt = step.dt;
        w.last_step = step;
        if constexpr (density_mode == DensityMode::continuity) {
            w.times.integration += omp_get_wtime() - t0;   // the continuity pass counts as forces
            if (!repulsive_walls && w.common_mass() > 0) continuity_pass<true>(w);
            else continuity_pass<false>(w);
            t0 = omp_get_wtime();
            wcsph_integrator::leap_density<density_mode>(w, rate_, 0.5 * (w.last_dt + dt), fixed_walls());
        }
        wcsph_integrator::drift(w, 0.5 * dt);
        w.place_walls(w.t + 0.5 * dt);
        wcsph_integrator::half_kick(w, dt);
        w.refresh_images();
        w.times.integration += omp_get_wtime() - t0;

        // Dual stepping: the first acoustic step of an advection step re-initialises the
        // continuity density from the positions (wcsph_fields.hpp); one landing on an output
        // time ends the advection step.
        const bool reinitialise = fresh_list_ && density_reinit_;
        if (fresh_list_) ++w.advection_steps, fresh_list_ = false;
        if (dual_ && dt >= dt_cap) list_due_ = true;
        update_fields(w, reinitialise);
        compute_forces(w);

        t0 = omp_get_wtime();
        carry_rates(w);
        wcsph_integrator::kick(w, dt);
        wcsph_integrator::drift(w, 0.5 * dt);
        w.place_walls(w.t + dt);
        w.end_step(dt, repulsive_walls);
        w.times.integration += omp_get_wtime() - t0;
        return dt;
    }

    // The fields at these positions (wcsph_fields.hpp), then what the force pass's options
    // need from them: the kernel correction, the turbulent / surface viscosity, antuono's
    // density gradient.
    void update_fields(World& w, bool reinitialise_density = false) {
        const double t0 = omp_get_wtime();
        fields_.update(w, reinitialise_density);
        if constexpr (kernel_corrected) compute_kernel_correction(w, fields_.pair_F);
        if constexpr (variable_viscosity) compute_extra_viscosity<kernel_corrected>(w, fields_.pair_F);
        if constexpr (diffusion == DensityDiffusionKind::antuono) renormalised_density_gradient(w, fields_.pair_F, grad_rho_x_, grad_rho_z_);
        w.times.density += omp_get_wtime() - t0;
    }

    // Acceleration of fluid particles (Eqs. 15, 17 or 21, gravity) and, with
    // continuity, D rho/Dt (Eq. 14) of fluid and wall particles (fluid alone where the
    // walls' pressure is extrapolated: their density follows from it).
    void compute_forces(World& w) {
        const double t0 = omp_get_wtime();
        constexpr bool artificial = viscosity_model == ViscosityModel::artificial;
        // The Riemann formulation without artificial viscosity (its default): a loop without it
        // (if constexpr: the other variants make no second loop).
        if constexpr (riemann && artificial) {
            if (alpha_cs_h_ == 0.0) force_pass_by_mass<false>(w);
            else force_pass_by_mass<true>(w);
        } else {
            force_pass_by_mass<artificial>(w);
        }
        w.times.forces += omp_get_wtime() - t0;
    }

    template <bool artificial_viscosity>
    void force_pass_by_mass(World& w) {
        if constexpr (repulsive_walls) force_pass<false, artificial_viscosity>(w);   // massless walls: never one mass for all
        else if (w.common_mass() > 0) force_pass<true, artificial_viscosity>(w);
        else force_pass<false, artificial_viscosity>(w);
    }

    // With uniform_mass, every particle has w.common_mass(): a constant, not gathered. Without
    // artificial_viscosity, artificial viscosity's terms are left out (alpha = 0).
    template <bool uniform_mass, bool artificial_viscosity = viscosity_model == ViscosityModel::artificial>
    void force_pass(World& w) {
        ParticleStore& ps = w.ps;
        const double common_mass = w.common_mass();
        const std::uint32_t* nbr = w.neighbours.data();
        const double h2 = fields_.kernel.h * fields_.kernel.h;
        const float* pair_F = fields_.pair_F.data();
        const double gravity_scale = w.gravity_scale();
        const double gravity_x = gravity_scale * gx_, gravity_z = gravity_scale * gz_;
        if constexpr (diffusion == DensityDiffusionKind::fourtakas) diffusion_.set_gravity_scale(gravity_scale);
        const Kind last = density_mode == DensityMode::continuity && !repulsive_walls && !fields_.extrapolated_walls ? wall : fluid;
        for_each_particle(w.grid, fluid, last, [&](std::uint32_t i) {
            const double xi = ps.x[i], zi = ps.z[i], uxi = ps.ux[i], uzi = ps.uz[i];
            const double rhoi = ps.rho[i], pr2i = ps.p_rho2[i];
            const double mui = rhoi * (variable_viscosity ? nu_ + ps.nu_extra[i] : nu_);
            const double mui_extra = variable_viscosity ? rhoi * ps.nu_extra[i] : 0.0;   // beside artificial viscosity
            // Density diffusion: into fluid particles only, from fluid neighbours only.
            const double diffusion_i = diffusive && ps.kind[i] == fluid ? diffusion_.coefficient : 0.0;
            const double grad_rho_xi = diffusion == DensityDiffusionKind::antuono ? grad_rho_x_[i] : 0.0;
            const double grad_rho_zi = diffusion == DensityDiffusionKind::antuono ? grad_rho_z_[i] : 0.0;
            // With the correction, grad W = F L_i r_ij: the direction (cx, cz) = L_i r_ij.
            const double l_xx = kernel_corrected ? ps.L_xx[i] : 1.0, l_xz = kernel_corrected ? ps.L_xz[i] : 0.0;
            const double l_zx = kernel_corrected ? ps.L_zx[i] : 0.0, l_zz = kernel_corrected ? ps.L_zz[i] : 1.0;
            double ax = 0.0, az = 0.0, drho = 0.0;
            // As in the density pass: gather the neighbours into contiguous buffers, compute
            // every pair's terms in a loop that vectorises, then sum them in order.
            constexpr std::uint32_t chunk = neighbour_chunk;
            double dx[chunk], dz[chunk], dux[chunk], duz[chunk], rhoj[chunk], pr2j[chunk], mj[chunk], nuj[chunk], nuj_extra[chunk];
            double tx[chunk], tz[chunk], tr[chunk], is_wall[chunk], is_fluid[chunk], gjx[chunk], gjz[chunk], av_scale[chunk];
            double ox[chunk], oz[chunk];   // no-slip mirror images: the viscous terms' extra velocity
            double pj[chunk], dummy_wall[chunk];   // the Riemann formulation
            const double tank_length = w.extent.tank_length, impedance = impedance_, inv_impedance = 1.0 / impedance_;
            const double inv_cs = inv_cs_, r_floor = r_floor_;
            const double pi = riemann ? ps.p[i] : 0.0;
            // Its dissipation's hydrostatic part (pair::riemann_dynamic_dissipation).
            const double hydro_x = rho0_ * gravity_x, hydro_z = rho0_ * gravity_z;
            for (std::uint32_t k0 = w.neighbours.begin(i), e = w.neighbours.end(i); k0 < e; k0 += chunk) {
                const std::uint32_t count = std::min<std::uint32_t>(chunk, e - k0);
                for (std::uint32_t c = 0; c < count; ++c) {
                    const std::uint32_t j = nbr[k0 + c];
                    dx[c] = xi - ps.x[j], dz[c] = zi - ps.z[j];
                    dux[c] = uxi - ps.ux[j], duz[c] = uzi - ps.uz[j];
                    rhoj[c] = ps.rho[j], pr2j[c] = ps.p_rho2[j];
                    if constexpr (!uniform_mass) mj[c] = ps.mass[j];
                    if constexpr (variable_viscosity) nuj_extra[c] = ps.nu_extra[j], nuj[c] = nu_ + nuj_extra[c];
                    if constexpr (repulsive_walls) is_wall[c] = ps.kind[j] == wall ? 1.0 : 0.0;
                    if constexpr (diffusive) is_fluid[c] = ps.kind[j] == fluid ? 1.0 : 0.0;
                    if constexpr (riemann) pj[c] = ps.p[j], dummy_wall[c] = dummy_walls_ && ps.kind[j] != fluid ? 1.0 : 0.0;
                    if (no_slip_images_) ox[c] = ps.noslip_ux[j], oz[c] = ps.noslip_uz[j];
                    if constexpr (artificial_viscosity)   // viscosity.alpha_wall against walls
                        av_scale[c] = ps.kind[j] == fluid ? 1.0 : wall_av_ratio_;
                    if constexpr (diffusion == DensityDiffusionKind::antuono) gjx[c] = grad_rho_x_[j], gjz[c] = grad_rho_z_[j];
                }
                const std::uint32_t padded = padded_count(count);
                pad_lanes(count, padded, dx, dz, dux, duz, rhoj, pr2j);
                if constexpr (!uniform_mass) pad_lanes(count, padded, mj);
                if constexpr (variable_viscosity) pad_lanes(count, padded, nuj, nuj_extra);
                if constexpr (repulsive_walls) pad_lanes(count, padded, is_wall);
                if constexpr (diffusive) pad_lanes(count, padded, is_fluid);
                if constexpr (riemann) pad_lanes(count, padded, pj, dummy_wall);
                if (no_slip_images_) pad_lanes(count, padded, ox, oz);
                if constexpr (artificial_viscosity) pad_lanes(count, padded, av_scale);
                if constexpr (diffusion == DensityDiffusionKind::antuono) pad_lanes(count, padded, gjx, gjz);
                const float* F = pair_F + k0;   // read to padded: the list ends in pair_lanes spare entries
                for (std::uint32_t c = 0; c < padded; ++c) {
                    const double r2 = dx[c] * dx[c] + dz[c] * dz[c];
                    const double m_j = uniform_mass ? common_mass : mj[c];
                    double cx = dx[c], cz = dz[c];
                    if constexpr (kernel_corrected) cx = l_xx * dx[c] + l_xz * dz[c], cz = l_zx * dx[c] + l_zz * dz[c];
                    const double u_dot_c = dux[c] * cx + duz[c] * cz;   // u_ij . grad W / F
                    double s;
                    double dissipation = 0.0;   // the Riemann formulation's, in D rho_i/Dt
                    if constexpr (riemann) {
                        // Both closing speeds, then the one that applies: a division in one arm
                        // of a branch would keep the loop from vectorising.
                        const double r = std::sqrt(r2) + r_floor;
                        const double along_line = -(dux[c] * dx[c] + duz[c] * dz[c]) / r;
                        const double against_wall = wall_closing_speed(uxi, uzi, xi - dx[c], zi - dz[c], tank_length);
                        const double closes = dummy_wall[c] > 0.0 ? against_wall : along_line;
                        s = pair::riemann_pressure_gradient(m_j, pi, pj[c], rhoi, rhoj[c], F[c], closes, impedance, inv_cs);
                        dissipation = pair::riemann_dynamic_dissipation(m_j, rhoi, rhoj[c], F[c], r, pi, pj[c], hydro_x, hydro_z,
                                                                        dx[c], dz[c], inv_impedance);
                    } else {
                        s = pair::pressure_gradient(m_j, pr2i, pr2j[c], F[c]);
                    }
                    if constexpr (tensile)
                        s += m_j * F[c] * pair::tensile_term(pr2i, pr2j[c], fields_.pair_W[k0 + c] * inv_W_dr0_);
                    double fx = -s * cx, fz = -s * cz;
                    if constexpr (viscosity_model == ViscosityModel::laminar) {
                        const double r_dot_grad = F[c] * (dx[c] * cx + dz[c] * cz);
                        const double muj = rhoj[c] * (variable_viscosity ? nuj[c] : nu_);
                        const double v = pair::laminar_viscosity(m_j, mui, muj, rhoi, rhoj[c], r_dot_grad, r2, eta2_);
                        fx += v * (dux[c] - (no_slip_images_ ? ox[c] : 0.0));
                        fz += v * (duz[c] - (no_slip_images_ ? oz[c] : 0.0));
                    } else {
                        if constexpr (artificial_viscosity) {
                            // mu_ij keeps u_ij . r_ij (Eq. 21); only grad W is corrected.
                            const double u_dot_r = dux[c] * dx[c] + duz[c] * dz[c];
                            const double v =
                                av_scale[c] * pair::artificial_viscosity(m_j, alpha_cs_h_, rhoi, rhoj[c], F[c], u_dot_r, r2, h2);
                            fx -= v * cx;
                            fz -= v * cz;
                        }
                        if constexpr (variable_viscosity) {   // turbulent / surface viscosity beside it
                            const double r_dot_grad = F[c] * (dx[c] * cx + dz[c] * cz);
                            const double l = pair::laminar_viscosity(m_j, mui_extra, rhoj[c] * nuj_extra[c], rhoi, rhoj[c],
                                                                     r_dot_grad, r2, eta2_);
                            fx += l * (dux[c] - (no_slip_images_ ? ox[c] : 0.0));
                            fz += l * (duz[c] - (no_slip_images_ ? oz[c] : 0.0));
                        }
                    }
                    if constexpr (repulsive_walls) {
                        const double rep = is_wall[c] * pair::repulsive_wall(repulsive_D_, repulsive_rb2_, r2);
                        fx += rep * dx[c];
                        fz += rep * dz[c];
                    }
                    tx[c] = fx, tz[c] = fz;
                    if constexpr (density_mode == DensityMode::continuity) {
                        constexpr bool antuono = diffusion == DensityDiffusionKind::antuono;
                        tr[c] = density_rate(m_j, F[c], u_dot_c, diffusive ? diffusion_i * is_fluid[c] : 0.0, dx[c], dz[c], rhoi,
                                             rhoj[c], antuono ? grad_rho_xi + gjx[c] : 0.0, antuono ? grad_rho_zi + gjz[c] : 0.0);
                        if constexpr (riemann) tr[c] += dissipation;
                    }
                }
                for (std::uint32_t c = 0; c < count; ++c) {
                    ax += tx[c], az += tz[c];
                    if constexpr (density_mode == DensityMode::continuity) drho += tr[c];
                }
            }
            if (ps.kind[i] == fluid) {
                ps.ax[i] = ax + gravity_x;
                ps.az[i] = az + gravity_z;
            }
            if constexpr (density_mode == DensityMode::continuity) ps.drho[i] = drho;
        });
    }

    // Walls whose density the continuity equation does not carry: extrapolated walls (their
    // density follows from their pressure) and massless repulsive walls (no rate is made for
    // them; integrating one read another particle's stale rate after a sort).
    bool fixed_walls() const { return fields_.extrapolated_walls || repulsive_walls; }

    // Against a dummy wall's particle at (xj, zj) the Riemann problem's right state is the
    // fluid's mirror image across the wall, at rest: the pair closes at -2 u_i . n, n the
    // inward normal of the tank's wall it belongs to (floor z < 0, sides x < 0 and x > L, their
    // corners along the diagonal). Mirror walls' images carry their mirrored velocity already.
    static double wall_closing_speed(double uxi, double uzi, double xj, double zj, double tank_length) {
        const double nx = (xj < 0.0 ? 1.0 : 0.0) - (xj > tank_length ? 1.0 : 0.0), nz = zj < 0.0 ? 1.0 : 0.0;
        const double norm = nx != 0.0 && nz != 0.0 ? 0.7071067811865476 : 1.0;
        return -2.0 * norm * (uxi * nx + uzi * nz);
    }

    // Verlet: the momentum pass's rates, carried into the next step (its half kick, its
    // continuity pass's density, its dt). Several ranks: shared, since the next sort may give
    // a particle to another rank.
    void carry_rates(World& w) const {
        w.share(w.ps.ax, w.ps.az);
        if constexpr (density_mode == DensityMode::continuity) w.share(w.ps.drho);
        w.last_max_accel = w.max_fluid_norm(w.ps.ax, w.ps.az);
    }

    // Verlet's continuity pass: D rho/Dt (Eq. 14 with its density diffusion) of fluid and
    // wall particles at the step's start, as the force pass makes it, its kernel factors
    // made here from the positions (the list's last density pass was half a step away), into
    // rate_. Its diffusion term reads the density at the step's start, rho^(n-1/2) +
    // dt_(n-1)/2 times the rate carried from the last step's momentum pass, at its middle
    // (with rho^(n-1/2) alone, measured first order in time).
    template <bool uniform_mass>
    void continuity_pass(World& w) {
        const double t0 = omp_get_wtime();
        ParticleStore& ps = w.ps;
        const double common_mass = w.common_mass();
        const std::uint32_t* nbr = w.neighbours.data();
        const double gravity_scale = w.gravity_scale();
        if constexpr (diffusion == DensityDiffusionKind::fourtakas) diffusion_.set_gravity_scale(gravity_scale);
        const Kind last = !repulsive_walls && !fields_.extrapolated_walls ? wall : fluid;
        const double half_last_dt = 0.5 * w.last_dt;
        rate_.resize(ps.size());   // not ps.drho: the carried rate, which the diffusion term reads at every neighbour
        for_each_particle(w.grid, fluid, last, [&](std::uint32_t i) {
            const double xi = ps.x[i], zi = ps.z[i], uxi = ps.ux[i], uzi = ps.uz[i];
            const double rhoi = diffusive ? ps.rho[i] + half_last_dt * ps.drho[i] : ps.rho[i];
            const double diffusion_i = diffusive && ps.kind[i] == fluid ? diffusion_.coefficient : 0.0;
            double drho = 0.0;
            constexpr std::uint32_t chunk = neighbour_chunk;
            double dx[chunk], dz[chunk], dux[chunk], duz[chunk], rhoj[chunk], mj[chunk], is_fluid[chunk], tr[chunk];
            double pj[chunk];   // the Riemann formulation's dissipation: the pressures of the last momentum pass
            const double r_floor = r_floor_, inv_impedance = 1.0 / impedance_;
            const double pi = riemann ? ps.p[i] : 0.0;
            const double hydro_x = rho0_ * gravity_scale * gx_, hydro_z = rho0_ * gravity_scale * gz_;
            for (std::uint32_t k0 = w.neighbours.begin(i), e = w.neighbours.end(i); k0 < e; k0 += chunk) {
                const std::uint32_t count = std::min<std::uint32_t>(chunk, e - k0);
                for (std::uint32_t c = 0; c < count; ++c) {
                    const std::uint32_t j = nbr[k0 + c];
                    dx[c] = xi - ps.x[j], dz[c] = zi - ps.z[j];
                    dux[c] = uxi - ps.ux[j], duz[c] = uzi - ps.uz[j];
                    rhoj[c] = diffusive ? ps.rho[j] + half_last_dt * ps.drho[j] : ps.rho[j];
                    if constexpr (!uniform_mass) mj[c] = ps.mass[j];
                    if constexpr (diffusive) is_fluid[c] = ps.kind[j] == fluid ? 1.0 : 0.0;
                    if constexpr (riemann) pj[c] = ps.p[j];
                }
                for (std::uint32_t c = 0; c < count; ++c) {
                    // Beyond 2h (the list's skin) the kernel's factor is 0.
                    const float r = std::sqrt(static_cast<float>(dx[c] * dx[c] + dz[c] * dz[c]));
                    const double F = fields_.kernel.W_and_F(r).F;
                    tr[c] = density_rate(uniform_mass ? common_mass : mj[c], F, dux[c] * dx[c] + duz[c] * dz[c],
                                         diffusive ? diffusion_i * is_fluid[c] : 0.0, dx[c], dz[c], rhoi, rhoj[c], 0.0, 0.0);
                    if constexpr (riemann)
                        tr[c] += pair::riemann_dynamic_dissipation(uniform_mass ? common_mass : mj[c], rhoi, rhoj[c], F, r + r_floor,
                                                                   pi, pj[c], hydro_x, hydro_z, dx[c], dz[c], inv_impedance);
                }
                for (std::uint32_t c = 0; c < count; ++c) drho += tr[c];
            }
            rate_[i] = drho;
        });
        w.times.forces += omp_get_wtime() - t0;
    }

    // One pair's term of D rho_i/Dt: continuity (Eq. 14), u_dot_c = u_ij . grad W / F, and the
    // density diffusion with its coefficient for the pair (0 where it has none).
    double density_rate(double m_j, double F, double u_dot_c, double diffusion_ij, double dx, double dz, double rhoi,
                        double rhoj, double gx, double gz) const {
        double rate = pair::continuity(m_j, F, u_dot_c);
        if constexpr (diffusive) rate += diffusion_ij * diffusion_term(dx, dz, rhoi, rhoj, m_j, F, gx, gz);
        return rate;
    }

    // V_j psi_ij . grad_i W_ij of density diffusion (docs/accuracy.md); (dx, dz) = r_ij,
    // (gx, gz) = <grad rho>_i + <grad rho>_j (antuono only).
    double diffusion_term(double dx, double dz, double rhoi, double rhoj, double mj, double F, double gx, double gz) const {
        double difference = rhoj - rhoi;
        if constexpr (diffusion == DensityDiffusionKind::fourtakas)   // r_j - r_i = -r_ij
            difference -= pair::hydrostatic_density_difference(diffusion_.rho0, diffusion_.inv_gamma,
                                                               -(diffusion_.hydro_gx * dx + diffusion_.hydro_gz * dz));
        double psi_over_F = -2.0 * difference;
        if constexpr (diffusion == DensityDiffusionKind::antuono) psi_over_F -= gx * dx + gz * dz;
        return pair::density_diffusion(mj / rhoj, F, psi_over_F);
    }

    // Eq. 23: dt = min(C_t h / c_s, C_f sqrt(h / f_a), C_nu h^2 / nu_max), capped by dt_max,
    // the skin and dt_cap; a_max is f_a.
    TimeStep time_step(const World& w, double dt_cap, double a_max) const {
        const double h = fields_.kernel.h;
        const double nu_max = viscosity_bound_nu(w);
        TimeStepBounds b;
        b.velocity = courant_ * (h / c_s_);   // the coefficient last, as Eq. 23 has it
        if (a_max > 0) b.force = courant_force_ * std::sqrt(h / a_max);
        if (nu_max > 0) b.viscous = courant_viscous_ * (h * h / nu_max);
        return choose_time_step(b, dt_max_, dt_skin_, dt_cap);
    }

    // The largest viscosity of Eq. 23's viscous bound. Artificial viscosity acts like
    // nu = alpha c_s h / 8 in 2D (Monaghan 1992).
    double viscosity_bound_nu(const World& w) const {
        double nu_max = model_viscosity();
        if constexpr (variable_viscosity) nu_max += max_extra_viscosity(w);
        return nu_max;
    }
    double model_viscosity() const { return viscosity_model == ViscosityModel::laminar ? nu_ : alpha_cs_h_ / 8.0; }

    WcsphFields<Kernel> fields_;   // density, flags and pressure: one pass for every variant
    double dt_skin_ = 0.0;         // the dt that keeps this step inside the list's skin
    double inv_W_dr0_;             // 1 / W(dr0), for the tensile correction
    bool dummy_walls_;             // boundary.treatment = "dummy" (the Riemann formulation's walls)
    double rho0_, impedance_, inv_cs_;   // the Riemann formulation: rho0, rho0 c_s, 1 / c_s
    double r_floor_;               // 1e-9 h: added to a pair's distance where it divides
    double repulsive_D_, repulsive_rb2_;   // Eq. 25: D and r_b^2
    double c_s_;
    double nu_, eta2_, alpha_cs_h_;
    double wall_av_ratio_;         // viscosity.alpha_wall / alpha: artificial viscosity against wall, dummy and image particles
    bool no_slip_images_;          // mirror walls with no slip: the viscous terms add ps.noslip_u* (mirror_walls.cpp)
    double gx_, gz_, courant_, courant_force_, courant_viscous_, dt_max_;
    bool verlet_;                  // time.integrator = "verlet"
    // time.stepping = "dual" (prepare_advection)
    bool dual_;
    bool density_reinit_;          // time.density_reinit = "free-surface" (the continuity density only)
    double courant_advection_, u_ref_;
    bool list_due_ = true;         // the next prepare sorts and builds the list (always at a run's or restart's start)
    bool fresh_list_ = false;      // the next step is the first on its list: an advection step
    double advection_end_ = 0.0;   // s: the advection step's end
    double drift_bound_ = 0.0;     // m: the farthest a particle may have moved since the list
    double u_max_last_ = 0.0;      // the largest fluid speed at the last prepare
    DensityDiffusionConstants diffusion_;
    std::vector<double> grad_rho_x_, grad_rho_z_;   // antuono's renormalised density gradient
    std::vector<double> rate_;                      // Verlet's continuity pass: D rho/Dt at the step's start
};

}  // namespace wisp
