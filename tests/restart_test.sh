#!/usr/bin/env bash
# Restarts (wisp run --restart, docs/design.md "Restart"):
#  - 2N steps in one run and N + N with a restart give the same particles bit for bit, and
#    the same series and probes, for WCSPH and ISPH with dummy and mirror walls, and for
#    ISPH with BoomerAMG set up every solve, and for a lifted gate;
#  - from an earlier frame into a copy (--out), the same again, the original untouched;
#  - every refusal is exit 2 with one line naming the file, frame or key, and writes nothing.
source "$(dirname "$0")/shell_test_lib.sh" "$@"

case=$src/cases/dambreak_dry.toml
for scheme in wcsph isph; do
    for walls in dummy mirror; do
        set_=(--set method.scheme=$scheme --set boundary.treatment=$walls --set domain.dr0=0.01 --set output.every=0.05 --quiet)
        "$wisp" run "$case" "${set_[@]}" --set time.t_end=0.2 --out full_${scheme}_${walls}.h5 >/dev/null || fail "full run $scheme $walls"
        "$wisp" run "$case" "${set_[@]}" --set time.t_end=0.1 --out half_${scheme}_${walls}.h5 >/dev/null || fail "half run $scheme $walls"
        cp half_${scheme}_${walls}.h5 early_${scheme}_${walls}.h5
        "$wisp" run --restart half_${scheme}_${walls}.h5 --set time.t_end=0.2 --quiet >/dev/null || fail "restart $scheme $walls"
        same_results full_${scheme}_${walls}.h5 half_${scheme}_${walls}.h5
        # From frame 1 (t = 0.05) into a copy: the same run again; the source keeps its frames.
        "$wisp" run --restart early_${scheme}_${walls}.h5 --from-frame 1 --set time.t_end=0.2 --out copy_${scheme}_${walls}.h5 \
            --quiet >/dev/null || fail "restart from frame 1 $scheme $walls"
        same_results full_${scheme}_${walls}.h5 copy_${scheme}_${walls}.h5
        $py -c "import h5py,sys; f=h5py.File(sys.argv[1]); assert len(f['frames'])==3 and 'summary' in f" \
            early_${scheme}_${walls}.h5 || fail "the source of a restart with --out was changed"
    done
done

# WCSPH's Verlet step carries the last step's dt and largest acceleration into the next (its
# density lives at half steps): with the continuity density and with summation, with dummy
# and mirror walls, bit for bit too.
for density in continuity summation; do
    for walls in dummy mirror; do
        v=(--set time.integrator=verlet --set method.density=$density --set boundary.treatment=$walls --set domain.dr0=0.01
           --set domain.initial_pressure=zero --set output.every=0.05 --quiet)
        "$wisp" run "$case" "${v[@]}" --set time.t_end=0.2 --out full_v.h5 >/dev/null || fail "full Verlet run $density $walls"
        "$wisp" run "$case" "${v[@]}" --set time.t_end=0.1 --out half_v.h5 >/dev/null || fail "half Verlet run $density $walls"
        "$wisp" run --restart half_v.h5 --set time.t_end=0.2 --quiet >/dev/null || fail "Verlet restart $density $walls"
        same_results full_v.h5 half_v.h5
    done
done

# Dual stepping's advection steps end at every output time, so that a restart from a frame
# starts its list where the uninterrupted run did: bit for bit too, re-initialised density and
# mirror walls' images included, and the count of advection steps carried.
for walls in dummy mirror; do
    d=(--set time.integrator=verlet --set time.stepping=dual --set time.courant=0.6 --set boundary.treatment=$walls
       --set domain.dr0=0.01 --set output.every=0.05 --quiet)
    "$wisp" run "$case" "${d[@]}" --set time.t_end=0.2 --out full_d.h5 >/dev/null || fail "full dual run $walls"
    "$wisp" run "$case" "${d[@]}" --set time.t_end=0.1 --out half_d.h5 >/dev/null || fail "half dual run $walls"
    "$wisp" run --restart half_d.h5 --set time.t_end=0.2 --quiet >/dev/null || fail "dual restart $walls"
    same_results full_d.h5 half_d.h5
    $py -c "import h5py,sys; a,b=(h5py.File(p)['summary'].attrs['advection_steps'] for p in sys.argv[1:]); assert a==b and a>0, (a,b)" \
        full_d.h5 half_d.h5 || fail "a dual restart's count of advection steps differs ($walls)"
done

# The Riemann formulation: its Verlet continuity pass reads the pressures the last momentum
# pass left, which the frames keep. Bit for bit too, by either integrator.
for integrator in predictor_corrector verlet; do
    r=(--set wcsph.formulation=riemann --set time.integrator=$integrator --set domain.dr0=0.01 --set output.every=0.05 --quiet)
    "$wisp" run "$case" "${r[@]}" --set time.t_end=0.2 --out full_r.h5 >/dev/null || fail "full Riemann run $integrator"
    "$wisp" run "$case" "${r[@]}" --set time.t_end=0.1 --out half_r.h5 >/dev/null || fail "half Riemann run $integrator"
    "$wisp" run --restart half_r.h5 --set time.t_end=0.2 --quiet >/dev/null || fail "Riemann restart $integrator"
    same_results full_r.h5 half_r.h5
done

# A moving wall: the restart places the gate where its law has it at the frame's time, at its
# velocity then. Bit for bit too, by both schemes.
for scheme in wcsph isph; do
    g=(--set method.scheme=$scheme --set domain.dr0=0.01 --set output.every=0.05 --quiet)
    "$wisp" run "$src/cases/dambreak_gate.toml" "${g[@]}" --set time.t_end=0.2 --out full_g.h5 >/dev/null || fail "full gate run $scheme"
    "$wisp" run "$src/cases/dambreak_gate.toml" "${g[@]}" --set time.t_end=0.1 --out half_g.h5 >/dev/null || fail "half gate run $scheme"
    "$wisp" run --restart half_g.h5 --set time.t_end=0.2 --quiet >/dev/null || fail "gate restart $scheme"
    same_results full_g.h5 half_g.h5
done

# BoomerAMG set up every solve restarts bit for bit as well (with reuse, to the solver's
# tolerance only: the restart sets the hierarchy up afresh; docs/design.md).
amg=(--set method.scheme=isph --set isph.preconditioner=boomeramg --set isph.amg_reuse_steps=1 --set domain.dr0=0.01
     --set output.every=0.05 --quiet)
"$wisp" run "$case" "${amg[@]}" --set time.t_end=0.2 --out full_amg.h5 >/dev/null || fail "full run with BoomerAMG"
"$wisp" run "$case" "${amg[@]}" --set time.t_end=0.1 --out half_amg.h5 >/dev/null || fail "half run with BoomerAMG"
"$wisp" run --restart half_amg.h5 --set time.t_end=0.2 --quiet >/dev/null || fail "restart with BoomerAMG"
same_results full_amg.h5 half_amg.h5

# A file written before /series held the time step's bounds (2026-12-22) restarts too: the
# columns are made, their earlier rows "not recorded" (NaN; dt_limit -1).
"$wisp" run "$case" --set domain.dr0=0.01 --set output.every=0.05 --set time.t_end=0.1 --out old.h5 --quiet >/dev/null
$py -c "import h5py,sys; f=h5py.File(sys.argv[1],'a'); [f['series'].pop(c) for c in ('dt_velocity','dt_force','dt_viscous','dt_limit')]" old.h5
"$wisp" run --restart old.h5 --set time.t_end=0.2 --quiet >/dev/null 2>restart_err.txt || fail "restart of a file without the step's bounds"
# The stored case lists every key: its keys without effect were noted at the start, not again.
grep -q "has no effect here" restart_err.txt && fail "a restart notes the stored case's keys again: $(cat restart_err.txt)"
$py - old.h5 <<'PY' || fail "a restarted older file's series lack the step's bounds, or mark the old rows wrongly"
import sys, h5py, numpy as np
s = h5py.File(sys.argv[1], "r")["series"]
t, limit, velocity = s["t"][()], s["dt_limit"][()], s["dt_velocity"][()]
old = t <= 0.1 + 1e-12
assert len(limit) == len(t) == len(velocity) and old.any() and (~old).any()
assert (limit[old] == -1).all() and np.isnan(velocity[old]).all(), "old rows"
assert (limit[~old] >= 0).all() and np.isfinite(velocity[~old]).all(), "new rows"
PY

# Settings: the file's, and only time.t_end and [output] may change without --force.
"$wisp" run "$case" --set domain.dr0=0.01 --set output.every=0.05 --set time.t_end=0.1 --out base.h5 --quiet >/dev/null
expect 2 "viscosity.alpha: 0.1 -> 0.2" -- run --restart base.h5 --set time.t_end=0.2 --set viscosity.alpha=0.2
expect 2 "add --force" -- run --restart base.h5 --set time.t_end=0.2 --set viscosity.alpha=0.2
expect 2 "not after frame 2" -- run --restart base.h5
expect 2 "would discard frames 2 to 2" -- run --restart base.h5 --from-frame 1 --set time.t_end=0.2
expect 2 "no such complete frame" -- run --restart base.h5 --from-frame 7 --set time.t_end=0.2
expect 2 "a change of domain, dr0 or walls" -- run --restart base.h5 --set time.t_end=0.2 --set domain.dr0=0.02 --force
expect 2 "belong to a restart" -- run "$case" --from-frame 1
"$wisp" run "$case" --set domain.dr0=0.01 --set time.t_end=0.05 --set 'output.fields=["x", "z", "id"]' --out thin.h5 --quiet >/dev/null
expect 2 "has no 'ux'" -- run --restart thin.h5 --set time.t_end=0.1
echo "not hdf5" > text.h5
expect 2 "not a readable HDF5 file" -- run --restart text.h5
head -c 4000 base.h5 > cut.h5
expect 2 "cut.h5" -- run --restart cut.h5 --set time.t_end=0.2
expect 2 "no such result file" -- run --restart nowhere.h5
$py -c "import h5py; f=h5py.File('other.h5','w'); f['x']=[1.0]"
expect 2 "not a wisp result file" -- run --restart other.h5
same_results base.h5 base.h5   # every refusal left it readable
$py -c "import h5py; f=h5py.File('base.h5'); assert 'restarts' not in f and 'summary' in f" || fail "a refused restart wrote to the file"

# A forced change runs, and is recorded with the settings it replaced.
expect 0 "forced, and recorded" -- run --restart base.h5 --set time.t_end=0.15 --set viscosity.alpha=0.2 --force
$py - <<'EOF' || fail "the forced change is not recorded"
import h5py
f = h5py.File("base.h5", "r")
text = lambda v: v.decode() if isinstance(v, bytes) else v
r = {k: text(v) for k, v in f["restarts/000000"].attrs.items()}
assert r["forced"] == 1 and "viscosity.alpha: 0.1 -> 0.2" in r["changes"], r
assert "alpha = 0.1" in r["previous_case_toml"] and "alpha = 0.2" in text(f.attrs["case_toml"])
assert len(f["frames"]) == 4 and text(f["summary"].attrs["status"]) == "completed"
EOF
# --out naming the file itself another way continues it in place (no copy onto itself).
expect 0 "into ./base.h5" -- run --restart base.h5 --out ./base.h5 --set time.t_end=0.2 --set viscosity.alpha=0.2
$py -c "import h5py; f=h5py.File('base.h5'); assert len(f['frames']) == 5 and len(f['restarts']) == 2" \
    || fail "a restart with --out naming the same file"
# A file from before boundary.wall_pressure and wcsph.surface_pressure existed (its
# case_toml without the keys) ran its dummy walls by their own density and set P = 0 on
# the free surface: it continues so, not with today's defaults.
"$wisp" run "$src/cases/hydrostatic.toml" --set time.t_end=0.05 --set output.every=0.025 \
    --set boundary.wall_pressure=density --set wcsph.surface_pressure=zero --out legacy.h5 --quiet >/dev/null || fail "legacy run"
$py - <<'EOF' || fail "could not strip the new keys from legacy.h5"
import h5py, numpy as np
f = h5py.File("legacy.h5", "r+")
text = f.attrs["case_toml"]
text = text.decode() if isinstance(text, bytes) else text
del f.attrs["case_toml"]
kept = [l for l in text.splitlines() if "wall_pressure" not in l and "surface_pressure" not in l]
f.attrs["case_toml"] = np.bytes_("\n".join(kept).encode())
EOF
expect 0 "continuing legacy.h5 from frame 2" -- run --restart legacy.h5 --set time.t_end=0.1
$py - <<'EOF' || fail "an old file's restart changed its walls"
import h5py
f = h5py.File("legacy.h5", "r")
text = lambda v: v.decode() if isinstance(v, bytes) else v
assert text(f["restarts/000000"].attrs["changes"]) == "time.t_end: 0.05 -> 0.1", dict(f["restarts/000000"].attrs)
assert 'wall_pressure = "density"' in text(f.attrs["case_toml"])
assert 'surface_pressure = "zero"' in text(f.attrs["case_toml"])
EOF
# wisp info and the reader see the restart.
"$wisp" info base.h5 | grep -q "restarts:    2" || fail "wisp info does not list the restart: $("$wisp" info base.h5)"

finish restart
