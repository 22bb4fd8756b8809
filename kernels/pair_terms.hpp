#pragma once
// What one pair (i, j) contributes to each SPH operator: docs/method.md sections 3 and 6.
// Every function takes F = (1/r) dW/dr, so that grad_i W_ij = F r_ij, and returns a
// scalar; the caller multiplies by the vector it belongs to. Pure and inline, so
// that each can be tested on its own and the neighbour loop stays generic.
#include <algorithm>
#include <cmath>

#include "kernel_values.hpp"

namespace wisp::pair {

// Eq. 13, density summation: rho_i += m_j W_ij.
inline double density(double m_j, double W) { return m_j * W; }

// Eq. 14, continuity: D rho_i/Dt += m_j u_ij . grad_i W_ij.
inline double continuity(double m_j, double F, double u_dot_r) { return m_j * F * u_dot_r; }

// Eq. 15, symmetric pressure gradient: (grad P / rho)_i += s r_ij with
// s = m_j (P_i/rho_i^2 + P_j/rho_j^2) F; the acceleration is -s r_ij.
// p_rho2 is P / rho^2, computed once per particle.
inline double pressure_gradient(double m_j, double p_rho2_i, double p_rho2_j, double F) {
    return m_j * (p_rho2_i + p_rho2_j) * F;
}

// Tensile instability correction (Monaghan 2000; docs/method.md section 6): the term added to
// the (P_i/rho_i^2 + P_j/rho_j^2) factor of Eq. 15, R_ij f^n with f = W(r) / W(dr0), n = 4.
// R_i = 0.2 |P_i| / rho_i^2 where P_i < 0, else 0; R_ij = R_i + R_j, but 0.01 (P_i/rho_i^2 +
// P_j/rho_j^2) when both pressures are positive. p_rho2 is P / rho^2.
inline double tensile_term(double p_rho2_i, double p_rho2_j, double W_over_W_dr0) {
    const double R_i = 0.2 * positive_part(-p_rho2_i), R_j = 0.2 * positive_part(-p_rho2_j);
    const bool both_positive = p_rho2_i > 0.0 && p_rho2_j > 0.0;
    const double R = both_positive ? 0.01 * (p_rho2_i + p_rho2_j) : R_i + R_j;
    const double f2 = W_over_W_dr0 * W_over_W_dr0;
    return R * f2 * f2;
}

// Eq. 25, repulsive wall force (Monaghan 1994) per unit mass, between a fluid particle and
// a wall particle: acceleration += c r_ij with c = D [(r_b/r)^12 - (r_b/r)^4] / r^2 for
// r < r_b, else 0 (n1 = 12, n2 = 4).
inline double repulsive_wall(double D, double r_b2, double r2) {
    if (!(r2 < r_b2) || r2 == 0.0) return 0.0;
    const double s2 = r_b2 / r2, s4 = s2 * s2, s12 = s4 * s4 * s4;
    return D * (s12 - s4) / r2;
}

// Eq. 17, laminar viscous term (Shao & Lo 2003), mu = rho nu:
// acceleration += c u_ij with c = 4 m_j (mu_i + mu_j) (r_ij . grad W) / ((rho_i + rho_j)^2 (r^2 + eta^2)).
// r_dot_gradW is r_ij . grad_i W_ij (F r^2, or with the kernel gradient correction r_ij . L_i grad W).
inline double laminar_viscosity(double m_j, double mu_i, double mu_j, double rho_i, double rho_j,
                                double r_dot_gradW, double r2, double eta2) {
    const double rho_sum = rho_i + rho_j;
    return 4.0 * m_j * (mu_i + mu_j) * r_dot_gradW / (rho_sum * rho_sum * (r2 + eta2));
}

// Eq. 21, artificial viscosity (Monaghan 1992): acceleration -= m_j Pi_ij grad W = -(m_j Pi_ij F) r_ij,
// Pi_ij = -alpha c_s mu_ij / rho_bar for approaching pairs (u_ij . r_ij < 0), else 0,
// mu_ij = h u_ij . r_ij / (r^2 + 0.01 h^2). Returns m_j Pi_ij F.
inline double artificial_viscosity(double m_j, double alpha_cs_h, double rho_i, double rho_j,
                                   double F, double u_dot_r, double r2, double h2) {
    const double approaching = -positive_part(-u_dot_r);   // min(u.r, 0)
    // mu_ij / rho_bar in one division (divisions bound the force pass).
    const double pi_ij = -2.0 * alpha_cs_h * approaching / ((r2 + 0.01 * h2) * (rho_i + rho_j));
    return m_j * pi_ij * F;
}

// The Riemann formulation (Zhang, Hu & Adams 2017): along the line of pair (i, j) a linearised
// Riemann problem of impedance Z = rho0 c_s, left state i, right state j, whose interface
// pressure replaces the pair's pressures in the momentum equation,
//   acceleration -= 2 m_j P* / (rho_i rho_j) grad_i W_ij,
//   P* = (P_i + P_j) / 2 + beta Z du / 2,  beta = min(3 max(du, 0) / c_s, 1),
// du = -u_ij . r_ij / r the speed at which the pair closes (U_L - U_R); beta, their limiter,
// keeps the dissipation to pairs that close, and low. Returns m_j 2 P* F / (rho_i rho_j):
// the acceleration is -that times r_ij.
inline double riemann_pressure_gradient(double m_j, double p_i, double p_j, double rho_i, double rho_j, double F, double du,
                                        double Z, double inv_cs) {
    const double beta = std::min(3.0 * positive_part(du) * inv_cs, 1.0);   // not fmin: its NaN rule keeps loops scalar
    const double p_star = 0.5 * (p_i + p_j) + 0.5 * beta * Z * du;
    return m_j * 2.0 * p_star * F / (rho_i * rho_j);
}

// Its continuity term's dissipation, from the interface velocity's part (P_i - P_j) / (2 Z)
// along the line: D rho_i/Dt += rho_i (m_j / rho_j) F r (P_i - P_j) / Z, which spreads a
// pressure difference (F < 0: the higher pressure's density falls).
inline double riemann_density_dissipation(double m_j, double rho_i, double rho_j, double F, double r, double dp, double inv_Z) {
    return rho_i * m_j / rho_j * F * r * dp * inv_Z;
}

// The same on the pressure difference less its hydrostatic part, rho0 g . r_ij (hydro =
// rho0 g, r_ij = (dx, dz)), which would otherwise load the fluid at the surface and walls:
// what the force pass and Verlet's continuity pass both add.
inline double riemann_dynamic_dissipation(double m_j, double rho_i, double rho_j, double F, double r, double p_i, double p_j,
                                          double hydro_x, double hydro_z, double dx, double dz, double inv_Z) {
    return riemann_density_dissipation(m_j, rho_i, rho_j, F, r, p_i - p_j - hydro_x * dx - hydro_z * dz, inv_Z);
}

// Density diffusion (docs/accuracy.md): D rho_i/Dt += delta h c_s V_j psi_ij . grad_i W_ij.
// psi_over_F is psi_ij . grad_i W_ij / F: -2 (rho_j - rho_i) for Molteni & Colagrossi, with
// the hydrostatic part taken off the difference (Fourtakas) or (<grad rho>_i + <grad rho>_j)
// . r_ij subtracted (Antuono). Returns V_j psi . grad W.
inline double density_diffusion(double V_j, double F, double psi_over_F) { return V_j * psi_over_F * F; }

// Fourtakas et al.'s hydrostatic density difference rho0 [(1 + x)^(1/gamma) - 1], x = rho0 g .
// (r_j - r_i) / B, by its Taylor series to x^4 (no pow per pair). Within a kernel's reach
// |x| <= 2 |g| h gamma / c_s^2, 0.07 h / H with the usual c_s = 10 sqrt(2 g H): the series'
// relative error is below 1e-5 there.
inline double hydrostatic_density_difference(double rho0, double inv_gamma, double x) {
    const double a = inv_gamma;
    return rho0 * a * x * (1.0 + (a - 1.0) / 2.0 * x * (1.0 + (a - 2.0) / 3.0 * x * (1.0 + (a - 3.0) / 4.0 * x)));
}

}  // namespace wisp::pair
