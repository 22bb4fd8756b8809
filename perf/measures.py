"""The measures the study commands and perf/measure.py take from wisp result files, as
numbers. Each reads only what the result file holds (frames, probes, series)."""
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "io", "python"))
from wisp_reader import FLUID  # noqa: E402

G, RHO0 = 9.81, 1000.0


def dr0_of(result):
    line = next(l for l in result.case_toml.splitlines() if l.startswith("dr0"))
    return float(line.split("=")[1])


def still_water(result, H=0.3, frame=-1):
    """Still water H deep (cases/hydrostatic.toml), at a frame (the last by default): RMS of
    P - rho0 g (H - z) more than 3 dr0 below the surface over rho0 g H, and the largest speed
    over sqrt(g H)."""
    f = result.frame(frame)
    fluid = f["kind"] == FLUID
    deep = fluid & (f["z"] < H - 3 * dr0_of(result))
    err = f["p"][deep] - RHO0 * G * (H - f["z"][deep])
    speed = np.hypot(f["ux"][fluid], f["uz"][fluid]).max()
    return np.sqrt(np.mean(err ** 2)) / (RHO0 * G * H), speed / np.sqrt(G * H)


def still_envelope(result, span=0.25, H=0.3):
    """The largest of still_water's RMS error over the frames of the run's last `span` s: the
    envelope of the column's ringing, which one frame samples at a random phase (write
    frames more often than its period, 4H/c = 0.05 s here, and out of step with it)."""
    times = np.asarray(result.times)
    last = [k for k, t in enumerate(times) if t >= times[-1] - span - 1e-9]
    return max(still_water(result, H, k)[0] for k in last), len(last)


def drop_exact_axes(t_end, a0=-100.0, steps=20000):
    """Monaghan's elliptical drop (docs/method.md section 10): (X, Z) at t_end by RK4."""
    def rates(a, x):
        z = 1.0 / x
        return a * a * (z * z - x * x) / (x * x + z * z), a * x
    dt, a, x = t_end / steps, a0, 1.0
    for _ in range(steps):
        k1 = rates(a, x)
        k2 = rates(a + 0.5 * dt * k1[0], x + 0.5 * dt * k1[1])
        k3 = rates(a + 0.5 * dt * k2[0], x + 0.5 * dt * k2[1])
        k4 = rates(a + dt * k3[0], x + dt * k3[1])
        a += dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        x += dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return x, 1.0 / x


def drop_axes_error(result):
    """Relative errors of the semi-axes X, Z at the last frame, from the fluid's second moments
    (for an affine map sqrt(<x^2> / <x0^2>) is X exactly), and the RMS distance of the particles
    from their exact positions over R = 1 m."""
    first, last = result.frame(0), result.frame(-1)
    X, Z = drop_exact_axes(last["t"])
    fx = sqrt_ratio(last["x"], first["x"]) / X - 1.0
    fz = sqrt_ratio(last["z"], first["z"]) / Z - 1.0
    position = np.sqrt(np.mean((last["x"] - X * first["x"]) ** 2 + (last["z"] - Z * first["z"]) ** 2))
    return fx, fz, position


def sqrt_ratio(now, then):
    return np.sqrt(np.sum(now ** 2) / np.sum(then ** 2))


def martin_moyce(T_min=0.8, T_max=2.5):
    path = os.path.join(ROOT, "cases", "reference", "martin_moyce_1952_n2_2_a2.25in_table2_front.csv")
    rows = [line.strip().split(",") for line in open(path) if line[:1].isdigit()]
    T, Z = np.array([[float(r[0]), float(r[1])] for r in rows]).T
    keep = (T >= T_min) & (T <= T_max)
    return T[keep], Z[keep]


def front_at(result, T, a=0.146):
    """The front probe's x / a at the times T = t sqrt(2 g / a)."""
    t, x = result.probes["front"]
    return np.interp(T, t * np.sqrt(2 * G / a), x / a)


def rms_relative(values, reference):
    return float(np.sqrt(np.mean(((values - reference) / reference) ** 2)))


def running_mean(t, v, window):
    """Mean of v over the window (s) ending at each sample; t ascending."""
    c = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    start = np.searchsorted(t, t - window)
    span = t - t[start]
    out = v.copy()
    ok = span > 0
    out[ok] = (c[ok] - c[start[ok]]) / span[ok]
    return out


def probe_noise(result, probe="floor_x0.4", t_from=0.3, t_to=1.0):
    """The paper's Fig. 3 contrast: RMS of the probe minus its 5 ms running mean, and its mean,
    over t_from < t <= t_to."""
    t, p = result.probes[probe]
    sel = (t > t_from) & (t <= t_to)
    smooth = running_mean(t, p, 0.005)
    return float(np.sqrt(np.mean((p[sel] - smooth[sel]) ** 2))), float(p[sel].mean())


def worst_mean_density_error(result):
    """The paper's Fig. 4 measure: the largest |mean density error| over the run, with its sign."""
    e = result.series["mean_density_error"]
    k = int(np.argmax(np.abs(e)))
    return float(e[k])
