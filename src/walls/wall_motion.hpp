#pragma once
// A [[walls]] entry's prescribed motion (docs/guide.md, "Obstacles, slopes and plates"): its
// displacement, velocity and acceleration at time t, the same for every particle of the
// shape (a rigid body, not rotating).
//  - translate: at `velocity` from `start` on (a gate lifted at a constant speed);
//  - sinusoid: amplitude sin(2 pi (t - start) / period) from `start` on (a paddle).
#include <cmath>

namespace wisp {

struct WallMotion {
    enum class Law { none, translate, sinusoid };
    Law law = Law::none;
    double start = 0.0;                  // s
    double vx = 0.0, vz = 0.0;           // translate: m/s
    double amp_x = 0.0, amp_z = 0.0;     // sinusoid: m
    double period = 0.0;                 // sinusoid: s

    bool moves() const { return law != Law::none; }
    bool accelerates() const { return law == Law::sinusoid; }

    struct Vec {
        double x = 0.0, z = 0.0;
    };
    Vec displacement(double t) const {
        const double s = std::fmax(t - start, 0.0);
        if (law == Law::translate) return {vx * s, vz * s};
        if (law == Law::sinusoid) return {amp_x * std::sin(omega() * s), amp_z * std::sin(omega() * s)};
        return {};
    }
    Vec velocity(double t) const {
        if (t < start) return {};
        if (law == Law::translate) return {vx, vz};
        if (law == Law::sinusoid) return {amp_x * omega() * std::cos(omega() * (t - start)), amp_z * omega() * std::cos(omega() * (t - start))};
        return {};
    }
    Vec acceleration(double t) const {
        if (law != Law::sinusoid || t < start) return {};
        const double w2 = omega() * omega(), s = std::sin(omega() * (t - start));
        return {-amp_x * w2 * s, -amp_z * w2 * s};
    }
    // The largest speed the motion reaches.
    double top_speed() const {
        if (law == Law::translate) return std::hypot(vx, vz);
        if (law == Law::sinusoid) return std::hypot(amp_x, amp_z) * omega();
        return 0.0;
    }

private:
    double omega() const { return 2.0 * 3.141592653589793 / period; }
};

}  // namespace wisp
