"""Each writer of a keyed topic owns its instance (instance_owners.hpp), on an open bus:
- a rogue writer that owns the speed alert's instance (its DDS partition) and writes the curve
  warning's: every reader refuses its samples and counts them as drops in its aras/health; the
  curve warning's own writer stays the instance's only writer, no conflict;
- a writer in the default partition alone (a replayer, another supplier's tool) is still taken
  off a secured bus: writing the curve warning's instance beside its owner, it is a second live
  writer of it, the conflict the runtime reports.
(On a secured bus no grant allows either: tests/deploy/dds_security_test.py.)

usage: instance_owner_test.py BUS_PROBE ARAS_TOPIC
"""

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402

CURVE, SPEED = "ARAS_FUNCTION_CURVE_WARNING", "ARAS_FUNCTION_SPEED_ALERT"


def reader_health(health, predicate, what):
    return health.wait_json(lambda h: h["component_name"] == "probe_sub" and predicate(h), 10,
                            what)


def main(probe, topic_tool):
    sub = Process([probe, "sub", "--warnings"], name="reader")
    curve = Process([probe, "warn", "--function", CURVE], name="curve warning")
    health = Process([topic_tool, "echo", "aras/health", "--json"], name="health echo")
    rogue = None
    try:
        sub.wait_json(lambda e: e.get("event") == "input" and not e["stale"], 10,
                      "the curve warning's own samples")
        rogue = Process([probe, "--component", "rogue", "forge", "--function", CURVE, "--as",
                         SPEED], name="rogue owning the speed alert's instance")
        refusing = reader_health(health, lambda h: h["drops"] >= 10, "the reader refusing 10")
        check(refusing["state"] == "HEALTH_STATE_OK",
              "refused samples change no state: %r" % refusing["reason"])
        time.sleep(1.0)
        line = None
        while True:  # every freshness change the reader printed meanwhile
            line = sub.next_line(0.1)
            if line is None:
                break
            check("live writers" not in line, "the rogue counted as a writer: %s" % line)
        writer = health.wait_json(lambda h: h["component_name"] == "probe_warn_" + CURVE, 5,
                                  "the owner's health")
        check(writer["state"] == "HEALTH_STATE_OK", "the owner: %r" % writer["reason"])
        print("a writer owning %s writing %s: %d samples refused by the reader, no conflict"
              % (SPEED, CURVE, refusing["drops"]))
        rogue.stop()

        rogue = Process([probe, "--component", "legacy", "forge", "--function", CURVE, "--as",
                         ""], name="writer in the default partition")
        conflict = sub.wait_json(lambda e: e.get("event") == "input"
                                 and "live writers" in e["reason"], 10,
                                 "the default partition's writer taken")
        check("2 live writers of instance %s" % CURVE in conflict["reason"],
              "reason: %r" % conflict["reason"])
        print("a writer in the default partition alone: taken, %s" % conflict["reason"])
    finally:
        for process in (rogue, health, curve, sub):
            if process is not None:
                process.stop()


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
    print("instance owners: passed")
