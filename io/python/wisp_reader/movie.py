"""wisp-plot's pictures of the particles: one frame as a PNG (`--frame N OUT.png`), or every
frame as a movie (`--movie OUT.gif` with Pillow, `OUT.mp4` with ffmpeg). The fluid is
coloured by a field, the walls are grey, the title carries the time; a movie keeps one
colour scale for all its frames (the 1st to 99th percentile of the fluid's values pooled
over the frames, so that one spike does not wash the field out)."""
import os
import shutil
import sys

import numpy as np

from . import FLUID, ReadError

FIELDS = {"p": "p (Pa)", "rho": "rho (kg/m^3)", "ux": "ux (m/s)", "uz": "uz (m/s)", "speed": "|u| (m/s)"}


def field_values(f, field):
    if field == "speed":
        return np.hypot(f["ux"], f["uz"])
    if field not in f:
        raise ReadError(f"the frames hold no field {field!r} (output.fields of the case)")
    return f[field]


def fluid_values(f, field):
    return field_values(f, field)[f["kind"] == FLUID]


def colour_scale(values):
    """The 1st and 99th percentiles of the fluid's values, pooled over a list of arrays (at most 2e5 values)."""
    pooled = np.concatenate(values) if values else np.zeros(1)
    if pooled.size > 200000:
        pooled = pooled[:: pooled.size // 200000 + 1]
    lo, hi = np.percentile(pooled, [1, 99]) if pooled.size else (0.0, 1.0)
    return (lo, hi) if hi > lo else (lo - 1.0, hi + 1.0)


class ParticleView:
    """A figure of the tank whose fluid is redrawn frame by frame."""

    def __init__(self, first, field, lo, hi, title):
        import matplotlib.pyplot as plt
        self.field, self.title = field, title
        walls = first["kind"] != FLUID
        x, z = first["x"], first["z"]
        self.fig, self.ax = plt.subplots(figsize=(9, 4.6))
        self.ax.scatter(x[walls], z[walls], s=1, c="0.6", marker="s", linewidths=0)
        self.fluid = self.ax.scatter([], [], s=2, c=[], cmap="viridis", vmin=lo, vmax=hi, linewidths=0)
        self.fig.colorbar(self.fluid, ax=self.ax, label=FIELDS.get(field, field) + ", scale: 1st to 99th percentile",
                          extend="both")
        self.ax.set_aspect("equal")
        self.ax.set_xlim(x.min() - 0.02 * np.ptp(x), x.max() + 0.02 * np.ptp(x))
        self.ax.set_ylim(z.min() - 0.02 * np.ptp(z), z.max() + 0.02 * np.ptp(z))
        self.ax.set_xlabel("x (m)")
        self.ax.set_ylabel("z (m)")

    def show(self, f):
        fluid = f["kind"] == FLUID
        self.fluid.set_offsets(np.column_stack([f["x"][fluid], f["z"][fluid]]))
        self.fluid.set_array(field_values(f, self.field)[fluid])
        self.ax.set_title(f"{self.title}, t = {f['t']:.3f} s")


def write_frame(r, index, out, field, title):
    f = r.frame(index)
    lo, hi = colour_scale([fluid_values(f, field)])
    view = ParticleView(f, field, lo, hi, title)
    view.show(f)
    view.fig.savefig(out, dpi=120, bbox_inches="tight")
    return out


def write_movie(r, out, field, title, fps):
    import matplotlib.animation as animation
    ext = os.path.splitext(out)[1].lower()
    if ext == ".gif":
        writer = animation.PillowWriter(fps=fps)
    elif ext == ".mp4":
        if not shutil.which("ffmpeg"):
            raise ReadError("an .mp4 needs ffmpeg (apt-get install ffmpeg); a .gif needs only Pillow")
        # x264 needs an even width and height: padded by a pixel where the figure is odd.
        writer = animation.FFMpegWriter(fps=fps, codec="libx264",
                                        extra_args=["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"])
    else:
        raise ReadError(f"{out}: a movie is .gif or .mp4")
    count = len(r.times)
    if count == 0:
        raise ReadError(f"{r.path}: no complete frame")
    # Every frame read twice, for the scale and to draw it: only the one field of each is kept.
    lo, hi = colour_scale([fluid_values(r.frame(k), field) for k in range(count)])
    view = ParticleView(r.frame(0), field, lo, hi, title)
    tty = sys.stderr.isatty()
    with writer.saving(view.fig, out, dpi=100):
        for k in range(count):
            view.show(r.frame(k))
            writer.grab_frame()
            if tty or k + 1 == count or (k + 1) % max(1, count // 10) == 0:
                end = "\n" if k + 1 == count or not tty else "\r"
                print(f"wisp-plot: {out}: frame {k + 1} of {count}", end=end, file=sys.stderr, flush=True)
    return out
