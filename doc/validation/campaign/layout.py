"""Where the campaign keeps each scale's regime scan and sweep, and which
points they hold (doc/validation.md), for the campaign scripts."""
import os
import subprocess

SCALES = {
    "10": dict(scan="scan", scan_first=os.path.join("superseded", "scan-90f630b-max60"), scan_nr=100,
               bonds=(20000, 40000, 80000), sweep="sweep", cohesive=(0, 20, 100, 300, 600), dry=(100, 300, 600)),
    "5": dict(scan="scanS5", scan_first=os.path.join("superseded", "scanS5-first"), scan_nr=25,
              bonds=(10000, 20000, 40000), sweep="sweepS5", cohesive=(0, 10, 25, 50, 100, 200), dry=(25, 100, 200)),
}

# Amendment E: the S = 10 sweep at the C that coats. Its N_r = 0 and dry points
# are the main sweep's (C enters neither), so it runs cohesive points only.
SECOND_SWEEPS = {
    "sweepC4e4": dict(S="10", cohesive=(20, 100, 300, 600), dry=()),
}


def run_name(S, nr, cohesion):
    """A run directory's name, as sweep.py gives it."""
    return "S{}_Nr{:g}_coh{}".format(S, float(nr), cohesion)


def scale(argv, remove=True):
    """The value of --S in argv ('10' without it; None if it names no scale),
    taken out of argv unless remove is False."""
    if "--S" not in argv:
        return "10"
    k = argv.index("--S")
    S = argv[k + 1] if k + 1 < len(argv) else None
    if remove:
        del argv[k:k + 2]
    return S if S in SCALES else None


def second_sweep(argv):
    """The name given with --sweep in argv, taken out of argv: None without
    --sweep, "" if it names none of SECOND_SWEEPS."""
    if "--sweep" not in argv:
        return None
    k = argv.index("--sweep")
    name = argv[k + 1] if k + 1 < len(argv) else ""
    del argv[k:k + 2]
    return name if name in SECOND_SWEEPS else ""


def run_sweep_point(tool, point, cmd, log_path):
    """Run one sweep.py command line at nice 10, appending its output to
    log_path; a killed caller takes the sweep (and so LAMMPS) with it. Returns
    its exit status, printing a line naming the point when it failed."""
    import chute_driver  # examples/chute, on the caller's sys.path
    with open(log_path, "a") as log:
        rc = subprocess.run(["nice", "-n", "10"] + cmd, stdout=log, stderr=subprocess.STDOUT,
                            preexec_fn=chute_driver.die_with_parent).returncode
    if rc != 0:
        print("{}: {} failed (exit {}), see {}".format(tool, point, rc, log_path))
    return rc
