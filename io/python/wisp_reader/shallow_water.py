"""The shallow-water dam-break solutions a wisp run can be held against (docs/method.md,
section 10): Ritter (1892) on a dry bed, Stoker (1957) on a wet bed. 1D, frictionless, flat
bed, a reservoir of depth h0 released at t = 0 at x = x0; downstream depth h1 (0: dry)."""
import math
import tomllib

G = 9.81


def ritter_front(t, x0, h0, g=G):
    """Tip of the dry-bed wave: x0 + 2 sqrt(g h0) t."""
    return x0 + 2.0 * math.sqrt(g * h0) * t


def stoker(h0, h1, g=G):
    """The wet-bed constant state and bore: (h_m, u_m, c_m, S). h_m solves
    2 (sqrt(g h0) - sqrt(g h_m)) = S(h_m) (1 - h1/h_m), S(h) = sqrt(g h (h + h1) / (2 h1)),
    whose left side minus right side falls monotonically on (h1, h0): bisection."""
    if not 0.0 < h1 < h0:
        raise ValueError(f"Stoker's solution needs 0 < h1 < h0 (h0 = {h0}, h1 = {h1})")

    def bore_speed(h):
        return math.sqrt(g * h * (h + h1) / (2.0 * h1))

    def mismatch(h):
        return 2.0 * (math.sqrt(g * h0) - math.sqrt(g * h)) - bore_speed(h) * (1.0 - h1 / h)

    lo, hi = h1, h0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mismatch(mid) > 0 else (lo, mid)
    h_m = 0.5 * (lo + hi)
    c_m = math.sqrt(g * h_m)
    u_m = 2.0 * math.sqrt(g * h0) - 2.0 * c_m
    return h_m, u_m, c_m, bore_speed(h_m)


class DamBreak:
    """A case's dam-break geometry, read from its resolved TOML: the column against the left
    wall (width a, height h0), the bed beside it (depth h1, 0 when dry), the tank length and dr0.
    `None` from `of` when the case has no column at x = 0."""

    def __init__(self, a, h0, h1, tank_length, dr0):
        self.a, self.h0, self.h1, self.tank_length, self.dr0 = a, h0, h1, tank_length, dr0

    @property
    def dry(self):
        return self.h1 <= 0.0

    @staticmethod
    def of(case_toml):
        case = tomllib.loads(case_toml)
        domain = case.get("domain", {})
        rects = domain.get("fluid", [])
        at_wall = [r for r in rects if abs(r[0]) < 1e-12 and abs(r[1]) < 1e-12]
        if not at_wall or "tank" not in domain:
            return None
        column = max(at_wall, key=lambda r: r[3])
        a, h0 = column[2], column[3]
        beds = [r for r in rects if r is not column and abs(r[1]) < 1e-12 and r[0] >= a - 1e-9]
        h1 = min(r[3] for r in beds) if beds else 0.0
        return DamBreak(a, h0, h1, domain["tank"][0], domain["dr0"])


def bore_position(x, z, dam, threshold):
    """The largest x at which the fluid's surface stands above `threshold` (m): the surface is
    the highest particle in bins of 2 dr0, plus half a spacing."""
    width = 2.0 * dam.dr0
    bins = {}
    for xi, zi in zip(x, z):
        k = int(xi // width)
        bins[k] = max(bins.get(k, -math.inf), zi + 0.5 * dam.dr0)
    above = [k for k, top in bins.items() if top > threshold]
    return (max(above) + 0.5) * width if above else math.nan
