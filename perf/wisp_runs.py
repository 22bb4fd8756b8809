"""What the study scripts of perf/ share: their common options, their output folder, and
one `wisp run` of a case with --set overrides."""
import argparse
import os
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def add_common_arguments(ap):
    """--wisp, --threads and --keep, the same in every study."""
    ap.add_argument("--wisp", default=os.path.join(ROOT, "build", "wisp"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--keep", help="keep the result files in this directory")


def key_value(text):
    """An argparse type for --set-like options: KEY=VALUE, kept as written."""
    if "=" not in text:
        raise argparse.ArgumentTypeError(f"{text!r}: expected KEY=VALUE")
    return text


def add_set_argument(ap):
    """--set KEY=VALUE, repeatable: a case-file key for every run."""
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", type=key_value,
                    help="a case-file key for every run (as wisp run --set); repeat for more")


def chosen_schemes(ap, text, known):
    """The comma-separated --schemes, each one of `known` (else a usage error)."""
    schemes = text.split(",")
    for s in schemes:
        if s not in known:
            ap.error(f"unknown scheme {s!r}; expected some of {', '.join(known)}")
    return schemes


def output_dir(args, prefix):
    """The --keep folder, or a fresh temporary one."""
    outdir = args.keep or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(outdir, exist_ok=True)
    return outdir


def run_case(wisp, case, out, sets, threads):
    """Runs cases/CASE with each of `sets` as --set, writing OUT; returns (command, finished process)."""
    cmd = [wisp, "run", os.path.join(ROOT, "cases", case), "--out", out, "--threads", str(threads), "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    return cmd, subprocess.run(cmd, capture_output=True, text=True)
