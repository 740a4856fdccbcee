"""Two live writers of one instance (the same node started twice by mistake): the reader reports
the input as a conflict and its node FAULT, and each writer's own health says FAULT too.

usage: duplicate_writer_test.py BUS_PROBE ARAS_TOPIC
"""

import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402


def main(probe, topic_tool):
    sub = Process([probe, "sub"], name="subscriber")
    first = Process([probe, "pub", "--rate", "100"], name="publisher 1")
    health = Process([topic_tool, "echo", "aras/health", "--json"], name="health echo")
    second = None
    try:
        sub.wait_json(lambda e: e.get("event") == "input" and not e["stale"], 10, "a fresh input")
        health.wait_json(lambda h: h["component_name"] == "probe_pub"
                         and h["state"] == "HEALTH_STATE_OK", 10, "the publisher OK alone")
        second = Process([probe, "pub", "--rate", "100"], name="publisher 2")
        conflict = sub.wait_json(lambda e: e.get("event") == "input" and "live writers" in e["reason"],
                                 10, "the reader seeing two writers")
        check(conflict["stale"], "a conflicting input is not to be used: %r" % conflict)
        check(conflict["reason"] == "2 live writers of the topic: probe_pub, probe_pub",
              "reason: %r" % conflict["reason"])
        reader = health.wait_json(lambda h: h["component_name"] == "probe_sub"
                                  and h["state"] == "HEALTH_STATE_FAULT", 10, "the reader FAULT")
        check("aras/sensor/imu: 2 live writers" in reader["reason"], "reader: %r" % reader["reason"])
        writer = health.wait_json(lambda h: h["component_name"] == "probe_pub"
                                  and h["state"] == "HEALTH_STATE_FAULT", 10, "a writer FAULT")
        check(writer["reason"] == "aras/sensor/imu: another live writer publishes it too",
              "writer: %r" % writer["reason"])
        second.stop()
        second = None
        sub.wait_json(lambda e: e.get("event") == "input" and not e["stale"], 10,
                      "the input fresh again with one writer")
        print("conflict seen by the reader and the writers; cleared when one stopped")
    finally:
        for process in (second, health, first, sub):
            if process is not None:
                process.stop()


if __name__ == "__main__":
    main(*sys.argv[1:3])
    print("duplicate writer: passed")
