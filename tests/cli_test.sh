#!/usr/bin/env bash
# The command line as a user meets it: exit codes 0/1/2, one-line errors that name
# file and key, no result file on bad input, frames kept on a failed run.
source "$(dirname "$0")/shell_test_lib.sh" "$@"

expect 0 "usage:" -- --help
expect 0 "wisp 0" -- --version
expect 2 "no command" --
expect 2 "unknown command" -- frobnicate x
expect 2 "no such case file" -- run nowhere.toml
expect 2 "dambreak_wet.toml: key 'method.h_factr': unknown key" -- run "$src/cases/dambreak_wet.toml" --set method.h_factr=1 --out bad.h5
expect 2 "key 'domain.dr0'" -- run "$src/cases/dambreak_wet.toml" --set domain.dr0=0 --out bad.h5
expect 2 "key 'method.h_factor'" -- run "$src/cases/dambreak_wet.toml" --set method.h_factor=0.5 --out bad.h5
expect 2 "outside the tank" -- run "$src/cases/dambreak_wet.toml" --set "domain.fluid=[[0.0, 0.0, 2.0, 0.2]]" --out bad.h5
expect 2 "expected one of" -- run "$src/cases/dambreak_wet.toml" --set method.scheme=pcisph --out bad.h5
expect 2 "threads" -- run "$src/cases/dambreak_wet.toml" --threads zero --out bad.h5
expect 2 "unknown option" -- run "$src/cases/dambreak_wet.toml" --fast
[ -e bad.h5 ] && fail "a result file was written for bad input"

expect 0 "scheme = \"wcsph\"" -- check "$src/cases/dambreak_wet.toml" --set method.density=continuity
grep -q 'density = "continuity"' out.txt || fail "check does not print the resolved override"
# A key without effect in the case: a one-line note on stderr, and check lists every such key.
expect 0 "viscosity.cs has no effect here: viscosity.turbulence = \"none\"" -- check "$src/cases/hydrostatic.toml" --set viscosity.cs=0.2
grep -q '^#   wcsph.gamma: ISPH has no equation of state' out.txt && fail "check lists an ISPH-only inert key for WCSPH"
expect 0 "^#   wcsph.gamma: ISPH has no equation of state" -- check "$src/cases/hydrostatic.toml" --set method.scheme=isph

# Every key of a case file (docs/case-keys.md is checked against it by case_keys_doc).
expect 0 "^isph.preconditioner  *choice  *\"auto\", by the solve's size and tolerance" -- check --keys
[ "$(wc -l <out.txt)" -gt 60 ] || fail "check --keys lists fewer than 60 keys"
expect 2 "check --keys takes no case file" -- check --keys "$src/cases/dambreak_wet.toml"
expect 2 "run: --keys belongs to 'wisp check'" -- run "$src/cases/dambreak_wet.toml" --keys --out bad.h5

# On a terminal (util-linux's script gives the run one), the summary is followed by where the
# result is and the command that shows it; not with --quiet, and not into a pipe or file.
if command -v script >/dev/null; then
    script -qec "'$wisp' run '$src/cases/dambreak.toml' --set time.t_end=0.002 --out tty.h5" /dev/null > tty.txt ||
        fail "the run on a terminal failed: $(cat tty.txt)"
    grep -q "the result is in tty.h5 (open tty.xdmf in ParaView); its last frame as a picture: .*wisp-plot tty.h5 --frame -1 tty.png" tty.txt ||
        fail "no line saying where the result is: $(cat tty.txt)"
    script -qec "'$wisp' run '$src/cases/dambreak.toml' --set time.t_end=0.002 --out tty.h5 --quiet" /dev/null > tty.txt
    grep -q "the result is in" tty.txt && fail "--quiet still says where the result is"
fi
"$wisp" run "$src/cases/dambreak.toml" --set time.t_end=0.002 --out tty.h5 > out.txt 2>&1
grep -q "the result is in" out.txt && fail "a run into a file says where the result is: that line is for a terminal"

# Verlet's continuity pass runs half a step from the correction's matrices and antuono's gradients.
expect 2 "key 'corrections.kernel_gradient': not with time.integrator = \"verlet\"" -- \
    check "$src/cases/dambreak.toml" --set time.integrator=verlet --set corrections.kernel_gradient=true
expect 2 "key 'wcsph.density_diffusion': \"antuono\" not with time.integrator = \"verlet\"" -- \
    check "$src/cases/dambreak.toml" --set time.integrator=verlet --set wcsph.density_diffusion=antuono
# The Riemann formulation is a pair of the continuity density's terms; artificial viscosity
# beside its own dissipation is said.
expect 2 "key 'wcsph.formulation': \"riemann\" needs method.density = \"continuity\"" -- \
    check "$src/cases/dambreak.toml" --set wcsph.formulation=riemann --set method.density=summation
expect 0 "note: .*viscosity.alpha = 0.1 adds artificial viscosity to the Riemann formulation's own dissipation" -- \
    check "$src/cases/dambreak.toml" --set wcsph.formulation=riemann --set viscosity.alpha=0.1

# How P ranks would share the cells; 0 ranks refused.
expect 0 "^# Over 3 ranks: each computes a contiguous range of the" -- check "$src/cases/dambreak_wet.toml" --ranks 3
[ "$(grep -c '^#   rank [0-2]: cells' out.txt)" -eq 3 ] || fail "check --ranks 3 does not list 3 shares: $(cat out.txt)"
expect 2 "run: --ranks belongs to 'wisp check'" -- run "$src/cases/dambreak_wet.toml" --ranks 2 --out bad.h5
# Started by mpirun as 2 ranks: 'wisp run' runs once across them (one summary line, one file,
# the particles of a one-process run bit for bit); 'wisp check' is refused once, exit 2.
if command -v mpirun >/dev/null; then
    mpi() { OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe "$@"; }
    "$wisp" run "$src/cases/dambreak_wet.toml" --set time.t_end=0.01 --set domain.dr0=0.01 --out one.h5 --quiet >out.txt 2>err.txt ||
        fail "the one-process run failed: $(cat err.txt)"
    mpi -np 2 "$wisp" run "$src/cases/dambreak_wet.toml" --set time.t_end=0.01 --set domain.dr0=0.01 --out mpi.h5 --threads 1 \
        >out.txt 2>err.txt || fail "mpirun -np 2 wisp run failed: $(cat err.txt)"
    [ "$(grep -c '^wisp: scheme=wcsph .* ranks=2 threads=1 ' out.txt)" -eq 1 ] || fail "mpirun -np 2: not one summary line: $(cat out.txt)"
    /usr/bin/python3 - one.h5 mpi.h5 <<'PY' || fail "mpirun -np 2: not the one-process particles"
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
assert sorted(a["frames"]) == sorted(b["frames"])
for f in a["frames"]:
    for k in ("x", "z", "ux", "uz", "rho", "p", "id", "kind", "surface"):
        assert np.array_equal(a["frames"][f][k][...], b["frames"][f][k][...]), (f, k)
PY
    # Restart across rank counts: started on 2 ranks, continued on 3 and on 1, each the particles
    # of one uninterrupted run on one process, bit for bit.
    short=(--set time.t_end=0.01 --set output.every=0.005 --set domain.dr0=0.01)
    "$wisp" run "$src/cases/dambreak_wet.toml" "${short[@]}" --set time.t_end=0.02 --out whole.h5 --quiet >/dev/null 2>err.txt ||
        fail "the uninterrupted run failed: $(cat err.txt)"
    mpi -np 2 "$wisp" run "$src/cases/dambreak_wet.toml" "${short[@]}" --out part.h5 --threads 1 --quiet >/dev/null 2>err.txt ||
        fail "the first half on 2 ranks failed: $(cat err.txt)"
    for ranks in 3 1; do
        if [ "$ranks" -eq 1 ]; then launch=("$wisp"); else launch=(mpi -np "$ranks" "$wisp"); fi
        "${launch[@]}" run --restart part.h5 --set time.t_end=0.02 --out "cont$ranks.h5" --threads 1 --quiet >/dev/null 2>err.txt ||
            fail "the restart on $ranks ranks failed: $(cat err.txt)"
        /usr/bin/python3 - whole.h5 "cont$ranks.h5" <<'PY' || fail "a run started on 2 ranks and continued on $ranks is not the uninterrupted run"
import sys, h5py, numpy as np
a, b = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
last = sorted(a["frames"])[-1]
assert sorted(a["frames"]) == sorted(b["frames"]), (sorted(a["frames"]), sorted(b["frames"]))
for k in ("x", "z", "ux", "uz", "rho", "p"):
    assert np.array_equal(a["frames"][last][k][...], b["frames"][last][k][...]), k
PY
    done
    # A divergence on 2 ranks: exit 1, the one-rank message once, the frame before it kept.
    mpi -np 2 "$wisp" run "$src/cases/dambreak_wet.toml" --set domain.dr0=0.02 \
        --set "domain.initial_velocity_gradient=[[0.0, 0.0], [0.0, -400.0]]" --out div.h5 --threads 1 >out.txt 2>err.txt
    rc=$?; [ "$rc" -eq 1 ] || fail "a divergence on 2 ranks exited $rc, not 1: $(cat err.txt)"
    [ "$(grep -c '^wisp: error: run diverged at step 1, ' err.txt)" -eq 1 ] || fail "a divergence on 2 ranks: not one message: $(cat err.txt)"
    grep -q '^wisp: 1 frames written before it are kept in div.h5' err.txt || fail "a divergence on 2 ranks: the kept frame not said"
    "$wisp" info div.h5 >/dev/null 2>&1 || fail "the file of a divergence on 2 ranks is not readable"
    mpi -np 2 "$wisp" check "$src/cases/dambreak_wet.toml" >out.txt 2>err.txt
    rc=$?; [ "$rc" -eq 2 ] || fail "mpirun -np 2 wisp check exited $rc, not 2"
    [ "$(grep -c "^wisp: error: started as 2 MPI ranks (mpirun -np 2): only 'wisp run'" err.txt)" -eq 1 ] ||
        fail "mpirun -np 2 wisp check: not one refusal: $(cat err.txt)"
    mpi -np 2 "$wisp" run "$src/cases/dambreak_wet.toml" --set method.scheme=isph --set isph.solver=eigen-bicgstab \
        --set time.t_end=0.01 --out eigen.h5 >out.txt 2>err.txt
    rc=$?; [ "$rc" -eq 2 ] || fail "mpirun -np 2 with the Eigen solver exited $rc, not 2"
    [ "$(grep -c '^wisp: error: isph.solver = "eigen-bicgstab" solves on one process' err.txt)" -eq 1 ] ||
        fail "mpirun -np 2 with the Eigen solver: not one refusal: $(cat err.txt)"
    [ -e eigen.h5 ] && fail "a refused run across ranks wrote a result file"
else
    fail "mpirun is not installed (.ci/install-deps installs openmpi-bin)"
fi

# --out into a folder that is not there: an error naming it, and no folder made.
expect 2 "the folder missing/deeper does not exist" -- run "$src/cases/dambreak_wet.toml" --out missing/deeper/run.h5
# An unwritable place (even for root): exit 2, naming the file.
expect 2 "/proc/wisp-test.h5: cannot create the result file" -- run "$src/cases/dambreak_wet.toml" --out /proc/wisp-test.h5
# A dr0 that would make a billion particles: refused with the count, before any allocation.
expect 2 "makes about" -- run "$src/cases/dambreak_wet.toml" --set domain.dr0=0.00002 --out big.h5
[ -e big.h5 ] && fail "a result file was written for a refused particle count"
[ -e missing ] && fail "a folder was created for --out"
mkdir ok
expect 0 "wisp: scheme=wcsph particles=820 steps=.* ranks=1 threads=2 frames=2" -- run "$src/cases/dambreak_wet.toml" --set domain.dr0=0.01 --set time.t_end=0.01 --out ok/run.h5 --threads 2 --quiet
[ -s ok/run.h5 ] && [ -s ok/run.xdmf ] || fail "run did not write its HDF5 and XDMF"
expect 0 "frames:      2" -- info ok/run.h5
grep -q "ranks = 1, threads = 2" out.txt || fail "info does not say how many ranks and threads ran: $(cat out.txt)"
expect 0 "floor_x0.4" -- info ok/run.h5
expect 2 "not an HDF5 file" -- info "$src/cases/dambreak_wet.toml"

# A run that diverges: exit 1, the step, time and particle named, frames kept.
expect 1 "run diverged at step" -- run "$src/cases/hydrostatic.toml" --set wcsph.c_s=0.3 --set output.every=0.02 \
    --set method.density=summation --set domain.initial_pressure=zero --out failed.h5 --quiet
grep -q "frames written before it are kept" err.txt || fail "failed run does not say that its frames are kept"
expect 0 "summary:     failed: run diverged" -- info failed.h5

# An ISPH run whose pressure solve cannot converge in isph.max_iter, with
# on_no_converge = "fail": exit 1, the step named, the frame written before it kept.
expect 1 "PPE did not converge at step 1," -- run "$src/cases/hydrostatic.toml" --set method.scheme=isph \
    --set isph.tol=1e-12 --set isph.max_iter=2 --set isph.on_no_converge=fail --out ppe_failed.h5 --quiet
grep -q "1 frames written before it are kept" err.txt || fail "failed ISPH run does not keep its first frame"
expect 0 "summary:     failed: PPE did not converge" -- info ppe_failed.h5
# With on_no_converge = "warn" the run goes on, and the result file counts the solves.
expect 0 "warning: PPE did not converge" -- run "$src/cases/hydrostatic.toml" --set method.scheme=isph \
    --set isph.max_iter=3 --set time.t_end=0.05 --out ppe_warned.h5 --quiet
expect 0 "PPE: .* (preconditioner jacobi), [1-9][0-9]* solves stopped at isph.max_iter" -- info ppe_warned.h5
# isph.preconditioner = "auto" says what it chose, and why.
expect 0 '^# isph.preconditioner = "auto" chose "boomeramg": about' -- check "$src/cases/hydrostatic.toml" --set method.scheme=isph \
    --set isph.tol=1e-6

# Every case file is valid, with either scheme.
for case in "$src"/cases/*.toml; do
    "$wisp" check "$case" >/dev/null 2>err.txt || fail "wisp check $case: $(cat err.txt)"
    for scheme in wcsph isph; do
        "$wisp" check "$case" --set method.scheme=$scheme >/dev/null 2>err.txt ||
            fail "wisp check $case --set method.scheme=$scheme: $(cat err.txt)"
    done
done

finish cli
