"""The cw node on the bus: fed a rider at constant speed towards a curve too fast for it, it
warns CAUTIONARY then IMMINENT before the curve, publishes its previews, and turns UNAVAILABLE
when its inputs die.

usage: cw_node_test.py ARAS_CW CW_FEEDER ARAS_TOPIC
"""

import json
import os
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, monotonic_ns  # noqa: E402


def main(cw, feeder, topic):
    node = Process([cw], name="aras-cw")
    warnings = Process([topic, "echo", "aras/warning", "--json"], name="warning echo")
    previews = Process([topic, "echo", "aras/cw/preview", "--json", "--count", "3"],
                       name="preview echo")
    rider = None
    try:
        # Before any input: the node says it cannot judge.
        unavailable = warnings.wait_json(lambda w: w["level"] == "WARNING_LEVEL_UNAVAILABLE",
                                         15.0, "UNAVAILABLE before inputs")
        check("aras/" in unavailable["reason"], "reason names the input: %r" % unavailable)
        rider = Process([feeder, "--speed", "25", "--distance", "260", "--radius", "50"],
                        name="feeder")
        seen = []
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            line = warnings.next_line(deadline - time.monotonic())
            if line is None:
                continue
            w = json.loads(line)
            check(w["function"] == "ARAS_FUNCTION_CURVE_WARNING", "function: %r" % w)
            seen.append(w)
            if w["level"] == "WARNING_LEVEL_IMMINENT":
                break
        levels = [w["level"] for w in seen]
        check("WARNING_LEVEL_IMMINENT" in levels, "no IMMINENT warning: %r" % levels[-20:])
        first = next(w for w in seen if w["level"] in ("WARNING_LEVEL_CAUTIONARY",
                                                      "WARNING_LEVEL_IMMINENT"))
        check(first["level"] == "WARNING_LEVEL_CAUTIONARY", "CAUTIONARY first: %r" % first)
        check(1.5 <= first["time_to_event"] <= 3.5,
              "first warning %.2f s before the curve" % first["time_to_event"])
        check(first["recommended_accel"] < 0, "advice is to slow down: %r" % first)
        for w in seen:
            if w["level"] == "WARNING_LEVEL_NONE" and w["distance_to_event"] >= 0:
                pass
            if w["distance_to_event"] >= 180:
                check(w["level"] in ("WARNING_LEVEL_NONE", "WARNING_LEVEL_UNAVAILABLE"),
                      "warned %.0f m before the curve" % w["distance_to_event"])

        plan = previews.wait_json(lambda p: p["status"] == "PLAN_STATUS_OK", 5.0, "an OK preview")
        check(len(plan["s"]) >= 101 and len(plan["u"]) == len(plan["s"]),
              "preview arrays: %d nodes" % len(plan["s"]))

        killed = monotonic_ns()
        rider.signal(signal.SIGKILL)
        rider.wait(5)
        lost = warnings.wait_json(lambda w: w["level"] == "WARNING_LEVEL_UNAVAILABLE", 5.0,
                                  "UNAVAILABLE after the inputs died")
        delay = (lost["header"]["stamp_ns"] - killed) * 1e-9
        check(delay < 1.0, "UNAVAILABLE %.2f s after the inputs died" % delay)
        print("first warning %.2f s (%.0f m) before the curve; UNAVAILABLE %.0f ms after input loss"
              % (first["time_to_event"], first["distance_to_event"], delay * 1e3))
    finally:
        for process in (rider, previews, warnings, node):
            if process is not None:
                process.stop()


if __name__ == "__main__":
    main(*sys.argv[1:4])
    print("cw node: passed")
