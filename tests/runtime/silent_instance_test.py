"""A lost writer of one instance is visible on the bus: when the node publishing
ARAS_FUNCTION_CURVE_WARNING on aras/warning is SIGKILLed while speed alert still publishes its
own instance, the topic stays fresh (no stale flapping from the dead instance's DDS deadline),
but every reader names the silent instance, in its input status and in its aras/health (so the
HMI can tell which function is gone).

usage: silent_instance_test.py BUS_PROBE ARAS_TOPIC
"""

import json
import os
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402

CURVE, SPEED = "ARAS_FUNCTION_CURVE_WARNING", "ARAS_FUNCTION_SPEED_ALERT"


def main(probe, topic_tool):
    sub = Process([probe, "sub", "--warnings"], name="reader")
    curve = Process([probe, "warn", "--function", CURVE], name="curve warning")
    speed = Process([probe, "warn", "--function", SPEED], name="speed alert")
    health = Process([topic_tool, "echo", "aras/health", "--json"], name="health echo")
    try:
        sub.wait_json(lambda e: e.get("event") == "input" and e["writers"] == 2
                      and not e["stale"], 10, "both writers")
        time.sleep(1.0)  # both instances published (matched is not yet received)
        curve.signal(signal.SIGKILL)
        curve.wait(5)
        silent = sub.wait_json(lambda e: e.get("event") == "input" and e["silent_instances"],
                               5, "a silent instance")
        check(silent["silent_instances"] == [CURVE], "silent: %r" % silent["silent_instances"])
        check(not silent["stale"], "the topic itself is fresh: speed alert still publishes")
        # DDS deadlines are per instance: the dead one must not flag the whole topic stale
        # every period (it flapped stale/fresh at 3 Hz).
        flaps = []
        deadline = time.monotonic() + 1.5
        while time.monotonic() < deadline:
            line = sub.next_line(deadline - time.monotonic())
            if line and json.loads(line).get("stale"):
                flaps.append(line)
        check(not flaps, "aras/warning reported stale while speed alert publishes: %r" % flaps[:2])
        reader = health.wait_json(
            lambda h: h["component_name"] == "probe_sub" and any(
                i["topic"] == "aras/warning" and i["silent_instances"] for i in h["inputs"]),
            10, "the reader's health naming the silent instance")
        inputs = [i for i in reader["inputs"] if i["topic"] == "aras/warning"]
        check(inputs[0]["silent_instances"] == [CURVE], "health: %r" % inputs)
        print("killed %s: readers name it silent; %s still fresh" % (CURVE, SPEED))
    finally:
        for process in (health, speed, curve, sub):
            process.stop()


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
