"""Three nodes in lockstep under a clock owner running as fast as possible: a rider holding 25 m/s
towards the curve of config/maps/approach_curve.xodr (lockstep_rider, which also records what it
receives), the road node and the cw node. Two runs, the second with a CPU hog on one core, must
give bit-identical warnings and preview manoeuvres at the same simulated instants; and a
participant that dies mid-run is named by the owner, which fails instead of hanging. The owner
that dies mid-run: every participant says so and exits 1 within 8 s (4 s measured)
instead of waiting for a step that never comes; an owner that ends its
run, or is stopped, leaves them running.

usage: lockstep_test.py ARAS_CLOCK LOCKSTEP_RIDER ARAS_ROAD_NODE ARAS_CW
"""

import json
import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, die_with_parent  # noqa: E402

LOCKSTEP = {"ARAS_CLOCK": "lockstep"}
DURATION = "13"  # simulated seconds: the rider reaches the curve at about 12 s


def start_chain(rider, road_node, cw):
    return [Process([rider, "--x", "100", "--y", "-1.75", "--yaw", "0", "--speed", "25"],
                    env=LOCKSTEP, name="rider"),
            Process([road_node], env=LOCKSTEP, name="aras-road-node"),
            Process([cw], env=LOCKSTEP, name="aras-cw")]


def run_once(clock, rider, road_node, cw, hog=False):
    hog_process = None
    if hog:
        # One core busy for the whole run, as a fuzzer or any other load would keep it.
        hog_process = subprocess.Popen(["taskset", "-c", "0", "sh", "-c", "while :; do :; done"],
                                       preexec_fn=die_with_parent)
    nodes = start_chain(rider, road_node, cw)
    try:
        owner = Process([clock, "--step", "0.01", "--duration", DURATION,
                         "--participants", "rider,road,cw"], name="aras-clock")
        code = owner.wait(600)
        check(code == 0, "aras-clock exit %d: %s" % (code, " | ".join(owner.stderr_lines[-3:])))
        end = owner.wait_json(lambda e: e.get("event") == "end", 5, "end summary")
        time.sleep(0.5)  # the last step's output reaches the recorder
        check_still_running(nodes, "the owner ended its run")
        lines = []
        while True:
            line = nodes[0].next_line(0.2)
            if line is None:
                break
            lines.append(line)
        return lines, end
    finally:
        for process in reversed(nodes):
            process.stop()
        if hog_process is not None:
            hog_process.kill()
            hog_process.wait()


def check_still_running(nodes, after):
    time.sleep(4.0)  # longer than a follower waits for a lost owner (3 s) after its lease
    ended = [f"{n.name} (exit {n.proc.poll()}: {' | '.join(n.stderr_lines[-2:])})"
             for n in nodes if n.proc.poll() is not None]
    check(not ended, f"{after}, and participants ended: {ended}")


def check_owner_lost(clock, rider, road_node, cw):
    """The owner killed mid-run, then stopped with SIGTERM mid-run."""
    for how in (signal.SIGKILL, signal.SIGTERM):
        nodes = start_chain(rider, road_node, cw)
        try:
            owner = Process([clock, "--step", "0.01", "--duration", "60", "--real-time-factor",
                             "1", "--participants", "rider,road,cw"], name="aras-clock")
            time.sleep(3)
            killed = time.monotonic()
            owner.proc.send_signal(how)
            owner.wait(10)
            if how == signal.SIGTERM:
                check_still_running(nodes, "the owner was stopped")
                continue
            for node in nodes:
                code = node.wait(10)
                took = time.monotonic() - killed
                time.sleep(0.2)  # its last stderr line read
                message = " | ".join(node.stderr_lines[-2:])
                check(code == 1 and "its owner is gone after step" in message,
                      f"{node.name}: exit {code} after the owner was killed: {message}")
                check(took < 8.0, f"{node.name} ended {took:.1f} s after the owner was killed")
            print(f"owner killed: every participant ended within {took:.1f} s: {message}")
        finally:
            for process in reversed(nodes):
                process.stop()


def check_chain_warned(lines):
    samples = [json.loads(line) for line in lines]
    warnings = [s for s in samples if s["topic"] == "aras/warning"]
    previews = [s for s in samples if s["topic"] == "aras/cw/preview"]
    check(len(previews) > 100, "%d preview manoeuvres in %s s at 10 Hz" % (len(previews), DURATION))
    check([w["seq"] for w in warnings] == list(range(1, len(warnings) + 1)),
          "every warning received once, in order")
    check(len(warnings) >= len(previews), "a warning for every plan")
    levels = [w["level"] for w in warnings]
    check(1 in levels, "no CAUTIONARY along the approach: %r" % sorted(set(levels)))
    first = next(w for w in warnings if w["level"] == 1)
    seconds = float.fromhex(first["time_to_event"])
    check(1.5 <= seconds <= 3.5, "first warning %.2f s before the curve" % seconds)
    return first


def main(clock, rider, road_node, cw):
    quiet, end = run_once(clock, rider, road_node, cw)
    first = check_chain_warned(quiet)
    loaded, _ = run_once(clock, rider, road_node, cw, hog=True)
    for i, (a, b) in enumerate(zip(quiet, loaded)):
        check(a == b, "runs differ at line %d:\n  %s\n  %s" % (i, a, b))
    check(len(quiet) == len(loaded), "runs differ in length: %d and %d lines"
          % (len(quiet), len(loaded)))
    print("%d samples bit-identical in two runs (one with a CPU hog); %d steps in %.1f s wall; "
          "first CAUTIONARY at t = %.2f s, %.2f s before the curve"
          % (len(quiet), end["steps"], end["wall_time"], first["t"],
             float.fromhex(first["time_to_event"])))

    # A participant that dies: the owner names it and fails.
    nodes = start_chain(rider, road_node, cw)
    try:
        owner = Process([clock, "--step", "0.01", "--duration", "60",
                         "--participants", "rider,road,cw"],
                        env={"ARAS_CLOCK": "wall"}, name="aras-clock")
        time.sleep(3)
        nodes[2].proc.send_signal(signal.SIGKILL)
        code = owner.wait(60)
        check(code == 1, "aras-clock exit %d after cw was killed" % code)
        message = " | ".join(owner.stderr_lines)
        # Under load another participant's ack may be late at the same moment (seen with the
        # shared-memory transport, which the profiles no longer use): it may be named beside cw.
        silent = re.search(r"no ack of step \d+ \(t = [\d.]+ s\) from ([\w, ]+?) within", message)
        check(silent and "cw" in re.split(r", | and ", silent.group(1)),
              "the owner names the silent participant: %s" % message)
    finally:
        for process in reversed(nodes):
            process.stop()


if __name__ == "__main__":
    main(*sys.argv[1:5])
    check_owner_lost(*sys.argv[1:5])
    print("lockstep: passed")
