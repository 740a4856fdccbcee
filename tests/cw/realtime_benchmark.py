"""The planner on the wall clock: the demo's whole chain (config/launch/demo.yaml: simulator,
gateway, fusion, road, the three warning functions, HMI, recorder, monitor) with the ride
simulator paced in real time (`deploy/aras demo --clock real`), once per solver named, each
with config/cw/cw.yaml's planner.solver replaced. Every plan's wall solve time is in the
recording; aras-eval's solver.csv gives the solve-time p50/p99/max and the solves longer than
the planning period (overruns on the vehicle's clock, where a node would judge the rider on the
last plan). Prints one line per solver and the machine. Speed, not behaviour: run by hand,
inside the loopback-only namespace, the figures go in components/cw/README.md:

    deploy/netns-run /usr/bin/python3 tests/cw/realtime_benchmark.py build ipopt fast

usage: realtime_benchmark.py BUILD_DIR SOLVER... [--duration S]
"""

import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import launch_bins  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
CONFIG = os.path.join(ROOT, "config")
SOLVERS = ("ipopt", "fast", "rti")


def usage(message):
    print("realtime_benchmark.py: %s" % message, file=sys.stderr)
    print(__doc__.strip().splitlines()[-1], file=sys.stderr)
    sys.exit(2)


def machine():
    model = "unknown CPU"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    return "%s, %d cores" % (model, os.cpu_count() or 0)


def cw_config(directory, solver):
    """A copy of config/cw (its profiles beside it) whose planner.solver is `solver`."""
    shutil.copytree(os.path.join(CONFIG, "cw"), directory)
    path = os.path.join(directory, "cw.yaml")
    text = open(path).read()
    text, count = re.subn(r"(?m)^(  solver:\s*)\S+", r"\g<1>" + solver, text)
    if count != 1:
        usage("config/cw/cw.yaml has no one planner.solver line to replace")
    open(path, "w").write(text)
    return path


def ride(build, solver, duration, workdir):
    """The chain on the wall clock with `solver`; aras-eval's solver.csv row."""
    logs = os.path.join(workdir, solver)
    config = cw_config(os.path.join(workdir, "cw-" + solver), solver)
    recording = os.path.join(logs, "ride.mcap")
    os.makedirs(logs)
    command = [os.path.join(build, "components", "launch", "aras-launch"),
               os.path.join(CONFIG, "launch", "demo.yaml")] + launch_bins(build) + [
        "--log-dir", logs, "--set", "node_clock=sim", "--set", "sim_clock=real",
        "--set", "duration=%g" % duration, "--set", "recording=" + recording,
        "--set", "cw_config=" + config, "--set", "hmi_setup=effective"]
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        sys.exit("the chain with %s failed (exit %d): %s" % (solver, result.returncode,
                                                             result.stdout[-1500:]))
    out = os.path.join(workdir, "eval-" + solver)
    subprocess.run([os.path.join(build, "components", "eval", "aras-eval"), recording,
                    "--output", out, "--no-plots"], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "solver.csv")) as f:
        return next(csv.DictReader(f))


def main(argv):
    if len(argv) < 3:
        usage("name a build directory and at least one solver")
    build, solvers, duration = os.path.abspath(argv[1]), [], 60.0
    rest = argv[2:]
    while rest:
        if rest[0] == "--duration" and len(rest) > 1:
            duration = float(rest[1])
            rest = rest[2:]
        elif rest[0] in SOLVERS:
            solvers.append(rest.pop(0))
        else:
            usage("'%s' is no solver (%s) nor --duration S" % (rest[0], ", ".join(SOLVERS)))
    print("the demo chain on the wall clock, %.0f s, on %s" % (duration, machine()))
    with tempfile.TemporaryDirectory(prefix="aras-realtime-") as workdir:
        for solver in solvers:
            r = ride(build, solver, duration, workdir)
            print("%-6s %s plans at %.1f Hz (%s degraded, %s failed): solve p50 %.1f ms, p99 "
                  "%.1f ms, max %.1f ms; %s longer than the %.0f ms period" % (
                      solver, r["plans"], float(r["rate"]), r["degraded"], r["failed"],
                      1e3 * float(r["solve_p50"]), 1e3 * float(r["solve_p99"]),
                      1e3 * float(r["solve_max"]), r["over_period"], 1e3 * float(r["period"])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
