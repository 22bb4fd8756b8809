#pragma once
// Tait's equation of state (Eq. 4), P = B ((rho / rho0)^gamma - 1) with B = rho0 c_s^2 / gamma,
// and its inverse. The one place where B is formed: the pressure, the walls' density from
// their pressure, the hydrostatic start and fourtakas' hydrostatic part all read it here.
#include <algorithm>
#include <cmath>

#include "settings.hpp"

namespace wisp {

struct TaitEquation {
    double rho0, gamma, B;
    double inv_rho0 = 1.0 / rho0, inv_gamma = 1.0 / gamma;
    int gamma_whole = gamma == std::round(gamma) && gamma <= 16 ? static_cast<int>(gamma) : 0;   // else 0

    explicit TaitEquation(const Settings& s)
        : rho0(s.physics.rho0), gamma(s.wcsph.gamma), B(rho0 * s.sound_speed * s.sound_speed / gamma) {}

    // A whole gamma (the usual 7) by repeated squaring: for 7 a chain of three
    // multiplications where one after another made seven (a profile put 7 % of the density
    // pass on that chain, and as much on the division).
    double pressure(double rho) const {
        const double ratio = rho * inv_rho0;
        double power = 1.0;
        if (gamma_whole > 0) {
            double base = ratio;   // ratio^(2^k) at the k-th bit of gamma
            for (int n = gamma_whole; n > 0; n >>= 1, base *= base)
                if (n & 1) power *= base;
        } else {
            power = std::pow(ratio, gamma);
        }
        return B * (power - 1.0);
    }

    // The density that gives pressure p. A tension beyond -B (never met in a sound run) is
    // held at the smallest density the equation can give rather than made a NaN.
    double density(double p) const { return rho0 * std::pow(std::max(1.0 + p / B, 1e-12), inv_gamma); }
};

}  // namespace wisp
