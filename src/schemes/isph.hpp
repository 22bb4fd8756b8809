#pragma once
// Truly incompressible SPH by projection (docs/method.md section 5; Shao & Lo 2003): predict
// u* with gravity and viscosity (Eqs. 6, 8), solve the pressure Poisson equation (Eq. 9
// with Eqs. 18 and 16) with BiCGSTAB (hypre or Eigen), correct with the symmetric pressure
// gradient (Eqs. 10, 15), move with the averaged velocity (Eq. 11). The density in the
// equations is rho0; the summation density (Eq. 13) finds the free surface (Eq. 24), feeds
// the DI source term, and is what the result files hold as rho.
//
// Two measured departures from the bare scheme, both case-file options (docs/case-keys.md):
// - isph.surface_correction = true (default) applies the kernel gradient correction (Eq. 19)
//   to the pressure gradient of free-surface particles (P_i = 0 there, so it is exact for a
//   linear pressure). Without it their one-sided support holds them up with too little of
//   the gradient: on the still tank (dr0 = 0.005) the top row sinks onto the next, its
//   summation density climbs from 786 to 899 kg/m^3 in 0.1 s, the surface flags vanish,
//   and at 0.12 s 62 particles are thrown off the top. With it the flags hold for 1 s.
// - isph.negative_pressure = "zero" (default) sets negative solved pressures to 0 after each
//   solve, as MPS does (Koshizuka & Oka 1996). Without it the dry dam break diverges at
//   t = 0.12 s: wall particles at the contact line, which the fluid slides away from,
//   solve to about -600 Pa and pull fluid into the wall corner until it clumps.
// And a measured caution: the paper's cases use artificial viscosity (Eq. 21, the same c_s
// as WCSPH); with the laminar term alone the toe of the dry dam break goes through the
// floor at t = 0.045 s.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "density_error_source.hpp"
#include "density_pass.hpp"
#include "effective_viscosity.hpp"
#include "errors.hpp"
#include "kernel_correction.hpp"
#include "particle_shifting.hpp"
#include "pair_terms.hpp"
#include "ppe_solver.hpp"
#include "pressure_poisson.hpp"
#include "scheme.hpp"
#include "time_step.hpp"

namespace wisp {

// Template axes, chosen once per run in scheme_dispatch.cpp: the kernel; the viscosity
// model; variable_viscosity (Smagorinsky and / or surface viscosity: added to the laminar
// nu, or with artificial viscosity a laminar term of their own beside it, as the paper's
// Fig. 2b has); kernel_corrected (Eq. 19 in the pressure gradient, the divergence of the
// PPE and the viscous term); tensile (Monaghan 2000 in the pressure gradient); repulsive_walls
// (Eq. 25 as a body force in the prediction; the wall particles are massless, so they
// have no density, take no part in the PPE (identity rows, P = 0) and add nothing to the
// fluid's sums).
template <class Kernel, ViscosityModel viscosity_model, bool variable_viscosity = false, bool kernel_corrected = false,
          bool tensile = false, bool repulsive_walls = false>
class Isph final : public Scheme {
public:
    explicit Isph(const Settings& s)
        : kernel_(s.h()), rho0_(s.physics.rho0), surface_test_(s), nu_(s.physics.nu),
          eta2_(0.01 * s.h() * s.h()), alpha_cs_h_(s.viscosity.alpha * s.sound_speed * s.h()),
          wall_av_ratio_(s.viscosity.alpha > 0 ? s.viscosity.alpha_wall / s.viscosity.alpha : 0.0),
          no_slip_images_(s.boundary.treatment == BoundaryTreatment::mirror && s.boundary.no_slip), gx_(s.physics.gx),
          gz_(s.physics.gz), courant_(s.time.courant), courant_force_(s.time.courant_force),
          courant_viscous_(s.time.courant_viscous), dt_max_(s.time.dt_max),
          density_error_(s, s.physics.rho0 * lattice_density_ratio(kernel_, s.domain.dr0)),
          density_invariant_(s.isph.variant == IsphVariant::di),
          clamp_negative_(s.isph.zero_negative_pressure), clamp_negative_walls_(s.isph.zero_negative_wall_pressure),
          surface_correction_(s.isph.surface_correction),
          consistent_laplacian_(s.isph.consistent_laplacian),
          fail_on_no_converge_(s.isph.fail_on_no_converge), difference_gradient_(s.isph.difference_gradient),
          solver_(make_ppe_solver(s.isph.solver, s.isph.preconditioner, s.isph.tol, s.isph.max_iter,
                                          s.isph.amg_reuse_steps)),
          inv_W_dr0_(1.0 / kernel_.W(s.domain.dr0)), repulsive_D_(s.boundary.D),
          repulsive_rb2_(s.boundary.r_b * s.boundary.r_b) {
        if (s.isph.shifting) shifting_ = std::make_unique<ParticleShifting<Kernel>>(s, kernel_);
        system_.number_rows_by_id = solver_->wants_rows_by_id();
    }

    void prepare(World& w) override {
        // Positions do not change inside an ISPH step (the shift at its end uses the list
        // as it stands): the list needs no skin.
        w.sort();
        // The distances for density_pass below (which gathers positions with div r).
        w.find_neighbours(1e-9 * kernel_.h, surface_test_.by_divergence ? nullptr : &pair_F_);
        const double t0 = omp_get_wtime();
        ParticleStore& ps = w.ps;
        density_pass(w);
        if constexpr (repulsive_walls)
            for_each_particle(w.grid, wall, wall, [&](std::uint32_t i) { ps.p[i] = 0.0, ps.surface[i] = 1; });
        w.share(ps.rho, ps.surface);   // several ranks: what the next passes read of the neighbours
        if constexpr (repulsive_walls) w.share(ps.p);
        copy_to_dummies(w);
        if constexpr (kernel_corrected) correction_matrices(w);
        if (density_invariant_) density_error_.compute(w, pair_W_, self_W(kernel_));
        w.times.density += omp_get_wtime() - t0;
    }

    double advance(World& w, double dt_cap) override {
        ParticleStore& ps = w.ps;
        double t0 = omp_get_wtime();
        compute_rates(w);
        w.times.forces += omp_get_wtime() - t0;

        t0 = omp_get_wtime();
        const TimeStep step = time_step(w, dt_cap);
        const double dt = step.dt;
        w.last_step = step;
        // Prediction (Eqs. 6, 8): u* = u^n + dt (g + viscous term); u^n kept for Eq. 11.
        for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
            for (std::uint32_t i = begin; i < end; ++i) {
                if (ps.kind[i] != fluid) continue;
                ps.ux_n[i] = ps.ux[i], ps.uz_n[i] = ps.uz[i];
                ps.ux[i] += dt * ps.ax[i];
                ps.uz[i] += dt * ps.az[i];
            }
        });
        w.share(ps.ux, ps.uz);   // the divergence reads the neighbours' u*
        w.refresh_images();   // mirror walls: the images carry u* into the divergence
        w.times.integration += omp_get_wtime() - t0;

        t0 = omp_get_wtime();
        const std::vector<double>* density_source = density_invariant_ ? &density_error_.for_step(w, dt) : nullptr;
        if (consistent_laplacian_) ppe_.assemble<kernel_corrected, true>(w, pair_F_, rho0_, eta2_, dt, density_source, system_);
        else ppe_.assemble<kernel_corrected, false>(w, pair_F_, rho0_, eta2_, dt, density_source, system_);
        w.times.ppe_assemble += omp_get_wtime() - t0;
        if (ppe_.pinned_rows() > 0 && !told_of_islands_ && w.team.leads()) {   // said once, by one rank
            told_of_islands_ = true;
            std::fprintf(stderr, "\nwisp: note: at step %ld, t = %.6g s, %ld PPE rows cut off from the free surface "
                                 "(a blob the surface test did not flag) were set to P = 0\n",
                         w.step + 1, w.t, ppe_.pinned_rows());
        }
        t0 = omp_get_wtime();
        report_ = solver_->solve(system_);
        w.times.ppe_solve += omp_get_wtime() - t0;
        ppe_.scatter(w, system_, clamp_negative_, clamp_negative_walls_);
        if (!report_.converged) on_no_converge(w);

        t0 = omp_get_wtime();
        correct(w, dt);
        if (shifting_) {   // with the step's list, kernel values and surface flags (particle_shifting.hpp)
            const double t_shift = omp_get_wtime();
            shifting_->apply(w, pair_F_, pair_W_, dt);
            w.times.density += omp_get_wtime() - t_shift;
            t0 += omp_get_wtime() - t_shift;
        }
        w.place_walls(w.t + dt);
        w.end_step(dt, repulsive_walls);
        w.times.integration += omp_get_wtime() - t0;
        return dt;
    }

    SolveReport last_solve() const override { return report_; }

    void compute_rates(World& w) override {
        if constexpr (variable_viscosity) compute_extra_viscosity<kernel_corrected>(w, pair_F_);
        predict_acceleration(w);
    }

    // (grad P / rho)_i of fluid particle i at the current pressures, by the form the case
    // chose (isph.pressure_gradient).
    std::pair<double, double> pressure_gradient(const World& w, std::uint32_t i) const {
        return difference_gradient_ ? difference_gradient(w, i) : symmetric_gradient(w, i);
    }

    // The difference form (Xu, Stansby & Laurence 2009; Lind et al. 2012), kernel-corrected:
    // (1 / rho0) L_i sum_j V_j (P_j - P_i) grad_i W_ij, V_j = m_j / rho0, L_i the inverse of
    // the moment matrix (Eq. 19), built in the same loop. Exact for a linear pressure wherever
    // the support allows the matrix (det >= 0.1: inside, at the surface, beside a wall), and a
    // uniform offset of P gives no force, so a negative pressure does not by itself pull a
    // pair together. It does not conserve momentum pair by pair (test_kernel_correction).
    std::pair<double, double> difference_gradient(const World& w, std::uint32_t i) const {
        const ParticleStore& ps = w.ps;
        const std::uint32_t* nbr = w.neighbours.data();
        const double inv_rho0 = 1.0 / rho0_, p_i = ps.p[i];
        double vx = 0.0, vz = 0.0;
        Moments a;
        for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
            const std::uint32_t j = nbr[k];
            const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j];
            const double vf = ps.mass[j] * inv_rho0 * pair_F_[k];   // V_j F; grad W = F r_ij
            const double dp = ps.p[j] - p_i;
            vx += vf * dp * dx, vz += vf * dp * dz;
            a.xx -= vf * dx * dx, a.xz -= vf * dx * dz, a.zx -= vf * dz * dx, a.zz -= vf * dz * dz;
        }
        const auto [gx, gz] = a.corrected(vx, vz);
        return {gx * inv_rho0, gz * inv_rho0};
    }

    // Eq. 15, with the tensile term and kernel correction where on, and Eq. 19 on the free
    // surface.
    std::pair<double, double> symmetric_gradient(const World& w, std::uint32_t i) const {
        const ParticleStore& ps = w.ps;
        const std::uint32_t* nbr = w.neighbours.data();
        const double inv_rho2 = 1.0 / (rho0_ * rho0_);
        double gx = 0.0, gz = 0.0;
        const double pr2_i = ps.p[i] * inv_rho2;
        for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
            const std::uint32_t j = nbr[k];
            const double pr2_j = ps.p[j] * inv_rho2;
            double s = pair::pressure_gradient(ps.mass[j], pr2_i, pr2_j, pair_F_[k]);
            if constexpr (tensile) s += ps.mass[j] * pair_F_[k] * pair::tensile_term(pr2_i, pr2_j, pair_W_[k] * inv_W_dr0_);
            gx += s * (ps.x[i] - ps.x[j]);
            gz += s * (ps.z[i] - ps.z[j]);
        }
        if constexpr (kernel_corrected) {
            return {ps.L_xx[i] * gx + ps.L_xz[i] * gz, ps.L_zx[i] * gx + ps.L_zz[i] * gz};
        } else if (surface_correction_ && ps.surface[i]) {
            // Eq. 19 on the free surface only: there P_i = 0 and the one-sided support
            // would hold the particle up with too little of the gradient.
            return moment_matrix(w, i, pair_F_, [&](std::uint32_t j) { return ps.mass[j] / rho0_; }).corrected(gx, gz);
        }
        return {gx, gz};
    }

private:
    // Summation density (Eq. 13, the result files' rho) and the free-surface flags.
    void density_pass(World& w) {
        PairFactors* pair_W = tensile || shifting_ || density_error_.needs_pair_W() ? &pair_W_ : nullptr;
        density_and_surface(w, kernel_, pair_F_, pair_W, repulsive_walls ? fluid : wall, surface_test_);
    }

    // g plus the viscous term at u^n into ax, az: laminar (Eq. 17 with rho = rho0, nu plus
    // the turbulent and surface viscosity where on) or artificial (Eq. 21 with the run's c_s).
    void predict_acceleration(World& w) {
        ParticleStore& ps = w.ps;
        const std::uint32_t* nbr = w.neighbours.data();
        const double h2 = kernel_.h * kernel_.h;
        const double gravity_scale = w.gravity_scale();
        const double gravity_x = gravity_scale * gx_, gravity_z = gravity_scale * gz_;
        for_each_particle(w.grid, fluid, fluid, [&](std::uint32_t i) {
            double ax = 0.0, az = 0.0;
            const double mu_i = rho0_ * (variable_viscosity ? nu_ + ps.nu_extra[i] : nu_);
            for (std::uint32_t k = w.neighbours.begin(i), e = w.neighbours.end(i); k < e; ++k) {
                const std::uint32_t j = nbr[k];
                const double dx = ps.x[i] - ps.x[j], dz = ps.z[i] - ps.z[j], r2 = dx * dx + dz * dz;
                const double dux = ps.ux[i] - ps.ux[j], duz = ps.uz[i] - ps.uz[j];
                // The viscous terms' velocity difference: with no-slip mirror images, their
                // tangential velocity reversed too (mirror_walls.cpp).
                const double vdux = no_slip_images_ ? dux - ps.noslip_ux[j] : dux;
                const double vduz = no_slip_images_ ? duz - ps.noslip_uz[j] : duz;
                // r_ij . grad W of the laminar terms (unused, and so not computed, without them).
                const double r_dot_gradW = kernel_corrected ? pair_F_[k] * corrected_dot(ps, i, dx, dz) : pair_F_[k] * r2;
                if constexpr (viscosity_model == ViscosityModel::laminar) {
                    const double mu_j = rho0_ * (variable_viscosity ? nu_ + ps.nu_extra[j] : nu_);
                    const double v = pair::laminar_viscosity(ps.mass[j], mu_i, mu_j, rho0_, rho0_, r_dot_gradW, r2, eta2_);
                    ax += v * vdux, az += v * vduz;
                } else {
                    const double scale = ps.kind[j] == fluid ? 1.0 : wall_av_ratio_;   // viscosity.alpha_wall
                    const double v = scale * pair::artificial_viscosity(ps.mass[j], alpha_cs_h_, rho0_, rho0_, pair_F_[k],
                                                                        dux * dx + duz * dz, r2, h2);
                    ax -= v * dx, az -= v * dz;
                    if constexpr (variable_viscosity) {
                        const double l = pair::laminar_viscosity(ps.mass[j], rho0_ * ps.nu_extra[i], rho0_ * ps.nu_extra[j],
                                                                 rho0_, rho0_, r_dot_gradW, r2, eta2_);
                        ax += l * vdux, az += l * vduz;
                    }
                }
                if constexpr (repulsive_walls) {
                    const double rep = ps.kind[j] == wall ? pair::repulsive_wall(repulsive_D_, repulsive_rb2_, r2) : 0.0;
                    ax += rep * dx, az += rep * dz;
                }
            }
            ps.ax[i] = ax + gravity_x;
            ps.az[i] = az + gravity_z;
        });
    }

    // r_ij . L_i r_ij: with grad W = F r_ij, r_ij . L_i grad W is F times this.
    static double corrected_dot(const ParticleStore& ps, std::uint32_t i, double dx, double dz) {
        return dx * (ps.L_xx[i] * dx + ps.L_xz[i] * dz) + dz * (ps.L_zx[i] * dx + ps.L_zz[i] * dz);
    }

    // L_i (Eq. 19) of fluid and wall particles with the volumes m_j / rho0 of ISPH's
    // equations, so that the corrected gradient of a linear pressure is exact.
    void correction_matrices(World& w) {
        const ParticleStore& ps = w.ps;
        compute_kernel_correction(w, pair_F_, [&](std::uint32_t j) { return ps.mass[j] / rho0_; });
    }

    // Correction (Eq. 10 with Eq. 15, or the difference form) and move (Eq. 11); the form
    // is chosen once a step, not per particle.
    void correct(World& w, double dt) {
        if (difference_gradient_) correct_with<true>(w, dt);
        else correct_with<false>(w, dt);
    }

    template <bool difference>
    void correct_with(World& w, double dt) {
        ParticleStore& ps = w.ps;
        for_each_particle(w.grid, fluid, fluid, [&](std::uint32_t i) {
            const auto [gx, gz] = difference ? difference_gradient(w, i) : symmetric_gradient(w, i);
            // ax, az now hold the whole acceleration of the step, for the next dt (Eq. 23).
            ps.ax[i] -= gx, ps.az[i] -= gz;
            ps.ux[i] -= dt * gx;
            ps.uz[i] -= dt * gz;
        });
        for_each_block(w.grid, [&](std::uint32_t begin, std::uint32_t end) {
            for (std::uint32_t i = begin; i < end; ++i) {
                if (ps.kind[i] != fluid) continue;
                ps.x[i] += 0.5 * dt * (ps.ux_n[i] + ps.ux[i]);
                ps.z[i] += 0.5 * dt * (ps.uz_n[i] + ps.uz[i]);
            }
        });
        w.share(ps.x, ps.z, ps.ux, ps.uz);
        w.last_max_accel = w.max_fluid_norm(ps.ax, ps.az);
    }

    // Eq. 23 with U the largest particle speed; nu_max the laminar nu (plus the largest
    // turbulent and surface viscosity), or for artificial viscosity its equivalent
    // alpha c_s h / 8; and the force bound in two parts: C_t sqrt(h / f) with f the largest
    // predicted acceleration (gravity and the viscous term), and C_f sqrt(h / a) with a the
    // largest whole acceleration of the last step (none at the first). With C_f = C_t (the
    // paper's files) that is Eq. 23's bound with f_a the larger of the two, as before.
    // The whole acceleration is what the pressure leaves: near 0 in still water, which
    // keeps the step gravity allows, and large at a dam break's impacts, where ISPH's
    // default C_f = 0.05 sets the step (docs/evidence.md, time.courant_force). A C_f of 0.025
    // on the predicted acceleration too made a still tank take 4 times the steps (2,304
    // against 578 over 2 s at dr0 = 0.01).
    // Each bound has its own coefficient (time.courant, courant_force, courant_viscous).
    TimeStep time_step(const World& w, double dt_cap) const {
        const ParticleStore& ps = w.ps;
        // The velocity bound: the fluid's speed, or a moving wall's where that is larger.
        const double u_max = w.max_speed(), a_max = w.max_fluid_norm(ps.ax, ps.az);
        const double h = kernel_.h;
        TimeStepBounds b;
        if (u_max > 0) b.velocity = courant_ * (h / u_max);   // the coefficient last, as Eq. 23 has it
        if (a_max > 0) b.force = courant_ * std::sqrt(h / a_max);
        if (w.last_max_accel > 0) b.force = std::min(b.force, courant_force_ * std::sqrt(h / w.last_max_accel));
        double nu_max = viscosity_model == ViscosityModel::laminar ? nu_ : alpha_cs_h_ / 8.0;
        if constexpr (variable_viscosity)
            nu_max += max_extra_viscosity(w);
        if (nu_max > 0) b.viscous = courant_viscous_ * (h * h / nu_max);
        return choose_time_step(b, dt_max_, TimeStepBounds::none, dt_cap);
    }

    void on_no_converge(const World& w) {
        char msg[256];
        std::snprintf(msg, sizeof msg, "PPE did not converge at step %ld, t = %.6g s: %d iterations, ||r||/||b|| = %.3g",
                      w.step + 1, w.t, report_.iterations, report_.residual);
        if (fail_on_no_converge_) throw RunFailure(std::string(msg) + " (isph.on_no_converge = \"fail\")");
        if (++warnings_ <= 5 && w.team.leads())   // every rank's solve is the same one: said once
            std::fprintf(stderr, "\nwisp: warning: %s%s\n", msg, warnings_ == 5 ? " (no more such warnings)" : "");
    }

    Kernel kernel_;
    double rho0_;
    FreeSurfaceTest surface_test_;
    double nu_, eta2_, alpha_cs_h_;
    double wall_av_ratio_;   // viscosity.alpha_wall / alpha
    bool no_slip_images_;    // mirror walls with no slip: the viscous terms add ps.noslip_u*
    double gx_, gz_, courant_, courant_force_, courant_viscous_, dt_max_;
    // DI's source (isph.variant = "di"). Its target is the summation density at rest
    // spacing dr0, not rho0 itself (Wendland's lattice sums to 1.8 % above rho0; aimed at
    // rho0, DI expanded case A's fluid until it diverged at step 5).
    DensityErrorSource density_error_;
    bool density_invariant_, clamp_negative_, clamp_negative_walls_, surface_correction_, consistent_laplacian_, fail_on_no_converge_;
    bool difference_gradient_;   // isph.pressure_gradient = "difference"
    std::unique_ptr<PpeSolver> solver_;
    PressurePoisson ppe_;
    LinearSystem system_;
    SolveReport report_;
    PairFactors pair_F_;
    PairFactors pair_W_;   // W per entry, kept only for the tensile correction, shifting and DI's smoothing
    double inv_W_dr0_;             // 1 / W(dr0), for the tensile correction
    double repulsive_D_, repulsive_rb2_;   // Eq. 25: D and r_b^2
    int warnings_ = 0;
    bool told_of_islands_ = false;   // the note on rows set to P = 0 by PressurePoisson's pin_islands
    std::unique_ptr<ParticleShifting<Kernel>> shifting_;   // isph.shifting = "lind", else null
};

}  // namespace wisp
