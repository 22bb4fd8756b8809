#!/usr/bin/env bash
# Long-run health (CTest label "soak", not in CI's run; ctest -L soak runs it, about
# 3.5 minutes on 2 cores):
#  - still water for 10 s by each scheme stays still once settled (the largest speed after
#    t = 3 s below 1e-2 sqrt(g H); WCSPH's start-up waves die out by 2.3 s), keeps its mass
#    and loses no particle;
#  - case A (the wet-bed dam break) to 3.2 s by both schemes at dr0 = 0.005: completed,
#    nothing bounced, in or through a wall, at most 3 particles (0.1 % of the fluid) spilled
#    over a wall's top, and nothing on stderr but the notes this script expects. Whether a
#    splash throws one droplet over the 0.8 m walls is the flow's chaos, not its health: by
#    ISPH, 3 of 13 runs whose rho0 differed by 1e-9 to 1.2e-8 spilled one particle
#    (perf/history.md, "Memory"); a spilled particle leaves the run by design.
source "$(dirname "$0")/shell_test_lib.sh" "$@"

# check FILE MAX_SPEED_AFTER_3S(or -) MAX_SPILLED: the summary's counts, mass, and the settled speed.
check() {
    $py - "$@" <<'EOF' || fail "$1"
import sys
import numpy as np
import h5py
path, limit, max_spilled = sys.argv[1], sys.argv[2], int(sys.argv[3])
with h5py.File(path, "r") as f:
    s = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f["summary"].attrs.items()}
    assert s["status"] == "completed", s["status"]
    for key in ("mirror_bounces", "fluid_outside", "fluid_in_walls"):
        assert s[key] == 0, (key, s[key])
    assert s["spilled"] <= max_spilled, ("spilled", s["spilled"], "at most", max_spilled)
    names = sorted(f["frames"])
    first, last = f["frames"][names[0]], f["frames"][names[-1]]
    fluid0, fluid1 = first["kind"][()] == 0, last["kind"][()] == 0
    assert fluid0.sum() == fluid1.sum() + s["spilled"], ("fluid particles", fluid0.sum(), fluid1.sum(), s["spilled"])
    t, u = f["series/t"][()], f["series/max_speed"][()]
    line = f"{path}: {fluid1.sum()} fluid particles kept, {s['spilled']} spilled, {len(t)} steps"
    if limit != "-":
        settled = u[t > 3.0].max()
        line += (f", largest speed after 3 s {settled:.3g} m/s, median of the steps' largest "
                 f"{np.median(u[t > 3.0]):.3g} (limit {float(limit):.3g})")
        assert settled < float(limit), line
    print(line)
EOF
}

# Only the notes a case is known to give may reach stderr.
quiet_stderr() {
    grep -v -e "^wisp: note: .* has no effect here: " -e "^wisp: replacing" "$1" > unexplained.txt
    [ -s unexplained.txt ] && fail "unexplained output on stderr of $2: $(cat unexplained.txt)"
}

limit=$($py -c "print(1e-2 * (9.81 * 0.3) ** 0.5)")   # the still tank is 0.3 m deep
for scheme in wcsph isph; do
    "$wisp" run "$src/cases/hydrostatic.toml" --set method.scheme=$scheme --set time.t_end=10 --set output.every=1 \
        --out still_$scheme.h5 --quiet >/dev/null 2>err_still_$scheme.txt || fail "still water by $scheme"
    check still_$scheme.h5 "$limit" 0
    quiet_stderr err_still_$scheme.txt "still water by $scheme"
    "$wisp" run "$src/cases/dambreak_wet.toml" --set method.scheme=$scheme --set domain.dr0=0.005 --set output.every=0.4 \
        --out caseA_$scheme.h5 --quiet >/dev/null 2>err_caseA_$scheme.txt || fail "case A by $scheme"
    check caseA_$scheme.h5 - 3
    quiet_stderr err_caseA_$scheme.txt "case A by $scheme"
done
finish soak
