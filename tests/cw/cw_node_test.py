"""The cw node on the bus. In lockstep time under aras-clock (so that the machine's load cannot
change a decision), fed a rider at constant speed towards a curve too fast for it, it warns
CAUTIONARY then IMMINENT before the curve and publishes its previews; the feeder records every
sample. In wall time, with a CPU hog on one core and then on both, the same rider is never told
NONE in the last 1.5 s before the curve: the node may warn later or say UNAVAILABLE, but a solve
that has no time is never silence. At sensor rate (100 Hz, the real-time iterations) it warns
where the 10 Hz node does, and with a core busy it is never silent and never queues a cycle. In
wall time (a latency is judged there) it turns UNAVAILABLE within a second when its inputs die,
and says so before they ever came.

usage: cw_node_test.py ARAS_CW CW_FEEDER ARAS_TOPIC ARAS_CLOCK
"""

import json
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, lockstep_run, monotonic_ns  # noqa: E402

NONE, CAUTIONARY, IMMINENT, UNAVAILABLE = range(4)
FEEDER = ["--speed", "25", "--distance", "260", "--radius", "50"]


# At sensor rate: every 100 Hz state planned by the real-time iterations.
SENSOR_RATE = ["--set", "planner.rate=100", "--set", "planner.solver=rti"]


def lockstep_approach(cw, feeder, clock, cw_args=(), rate=10):
    # 260 m at 25 m/s: the curve starts at 10.4 s.
    samples = lockstep_run(clock, [("cw_feeder", [feeder] + FEEDER), ("cw", [cw] + list(cw_args))],
                           11)
    warnings = [s for s in samples if s["topic"] == "aras/warning"]
    previews = [s for s in samples if s["topic"] == "aras/cw/preview"]
    check(len(previews) >= 10 * rate, "%d previews in 11 s at %d Hz" % (len(previews), rate))
    check(all(p["nodes"] >= 101 for p in previews), "preview arrays of at least 101 nodes")
    check(all(w["function"] == 0 for w in warnings), "the CURVE_WARNING instance only")
    levels = [w["level"] for w in warnings]
    check(IMMINENT in levels, "no IMMINENT warning: %r" % levels[-20:])
    first = next(w for w in warnings if w["level"] in (CAUTIONARY, IMMINENT))
    check(first["level"] == CAUTIONARY, "CAUTIONARY first: %r" % first)
    # The paper's 2-3 s and the rider's 1 s response (planner.response_time) on top.
    check(2.5 <= first["time_to_event"] <= 4.5,
          "first warning %.2f s before the curve" % first["time_to_event"])
    check(first["recommended_accel"] < 0, "advice is to slow down: %r" % first)
    for w in warnings:
        if w["distance_to_event"] >= 180:
            check(w["level"] in (NONE, UNAVAILABLE), "warned %.0f m before the curve"
                  % w["distance_to_event"])
    return first


def wall_approach_under_load(cw, feeder, hogs, cw_args=()):
    """The lockstep approach on the wall clock beside `hogs` busy loops; returns the levels of the
    last 1.5 s before the curve and the warnings' header stamps."""
    hog_processes = [subprocess.Popen(["sh", "-c", "while :; do :; done"]) for _ in range(hogs)]
    node = Process([cw] + list(cw_args), name="aras-cw")
    rider = None
    try:
        time.sleep(1.0)  # the node is up before the ride starts, as on the vehicle
        rider = Process([feeder] + FEEDER, name="feeder")
        speed, distance = float(FEEDER[1]), float(FEEDER[3])
        deadline = time.monotonic() + distance / speed + 5.0
        warnings, previews = [], []
        while time.monotonic() < deadline:
            line = rider.next_line(deadline - time.monotonic())
            if line is None:
                continue
            sample = json.loads(line)
            if sample["topic"] == "aras/cw/preview":
                previews.append(sample)
            if sample["topic"] != "aras/warning":
                continue
            warnings.append(sample)
            if sample["rider_to_curve"] <= 0.0:
                break  # in the curve
        # Where the rider is, by the feeder's own ride: an UNAVAILABLE sample has no distance.
        last = [w for w in warnings if 0.0 < w["rider_to_curve"] <= 1.5 * speed]
        check(len(last) >= 5, "%d warnings in the last 1.5 s before the curve (%d hogs)"
              % (len(last), hogs))
        silent = [w for w in last if w["level"] == NONE]
        check(not silent, "NONE %.0f m before the curve with %d hogs: %r"
              % (silent[0]["rider_to_curve"], hogs, silent[0]) if silent else "")
        return [w["level"] for w in last], [w["stamp_ns"] for w in warnings], previews
    finally:
        for process in (rider, node):
            if process is not None:
                process.stop()
        for hog in hog_processes:
            hog.kill()
            hog.wait()


def wall_input_loss(cw, feeder, topic):
    node = Process([cw], name="aras-cw")
    warnings = Process([topic, "echo", "aras/warning", "--json"], name="warning echo")
    rider = None
    try:
        unavailable = warnings.wait_json(lambda w: w["level"] == "WARNING_LEVEL_UNAVAILABLE",
                                         15.0, "UNAVAILABLE before inputs")
        check("aras/" in unavailable["reason"], "reason names the input: %r" % unavailable)
        rider = Process([feeder] + FEEDER, name="feeder")
        warnings.wait_json(lambda w: w["level"] != "WARNING_LEVEL_UNAVAILABLE", 15.0,
                           "a judgement once the inputs came")
        killed = monotonic_ns()
        rider.signal(signal.SIGKILL)
        rider.wait(5)
        lost = warnings.wait_json(lambda w: w["level"] == "WARNING_LEVEL_UNAVAILABLE", 5.0,
                                  "UNAVAILABLE after the inputs died")
        delay = (lost["header"]["stamp_ns"] - killed) * 1e-9
        check(delay < 1.0, "UNAVAILABLE %.2f s after the inputs died" % delay)
        return delay
    finally:
        for process in (rider, warnings, node):
            if process is not None:
                process.stop()


def main(cw, feeder, topic, clock):
    first = lockstep_approach(cw, feeder, clock)
    for hogs in (1, 2):
        levels, _, _ = wall_approach_under_load(cw, feeder, hogs)
        print("%d hogs: last 1.5 s before the curve: %s" % (hogs, " ".join(
            ["none", "cautionary", "imminent", "unavailable"][level] for level in levels)))
    # At 100 Hz: the first warning where the 10 Hz node gives it, to a cycle of the slower node.
    fast = lockstep_approach(cw, feeder, clock, SENSOR_RATE, rate=100)
    check(abs(fast["time_to_event"] - first["time_to_event"]) <= 0.15,
          "first warning %.2f s before the curve at 100 Hz, %.2f s at 10 Hz"
          % (fast["time_to_event"], first["time_to_event"]))
    # On the wall clock with a core busy: never silence, judgements at sensor rate (at least half
    # the periods, whatever else the machine runs), and a period that finds the solve still
    # running is judged on the last plan, never queued: no plan comes out of a state older than
    # the preview topic's deadline (0.3 s), where a queue would grow without bound.
    levels, stamps, previews = wall_approach_under_load(cw, feeder, 1, SENSOR_RATE)
    span = (stamps[-1] - stamps[0]) * 1e-9
    check(len(stamps) >= 0.5 * 100 * span, "%d warnings over %.1f s at 100 Hz" % (len(stamps), span))
    ages = sorted((p["stamp_ns"] - p["state_stamp_ns"]) * 1e-9 for p in previews[10:])
    check(ages and ages[-1] <= 0.3, "a plan of a state %.0f ms old: a queued cycle" % (ages[-1] * 1e3))
    gaps = [(b - a) * 1e-9 for a, b in zip(stamps, stamps[1:])]
    print("100 Hz (rti): first warning %.2f s before the curve; with 1 hog, %d warnings over "
          "%.1f s, longest gap %.1f ms, plans' state age median %.1f ms, max %.1f ms; last 1.5 s: %s"
          % (fast["time_to_event"], len(stamps), span, max(gaps) * 1e3,
             ages[len(ages) // 2] * 1e3, ages[-1] * 1e3, " ".join(
                 ["none", "cautionary", "imminent", "unavailable"][level] for level in levels)))
    delay = wall_input_loss(cw, feeder, topic)
    print("first warning %.2f s (%.0f m) before the curve; UNAVAILABLE %.0f ms after input loss"
          % (first["time_to_event"], first["distance_to_event"], delay * 1e3))


if __name__ == "__main__":
    main(*sys.argv[1:5])
    print("cw node: passed")
