"""Another supplier's Fast DDS 2.9 process on our domain, registering none of our types, survives
discovering our writers and readers (Fast DDS issue #3296: a TypeObject with a sequence of a
struct it does not know crashed it every time, 30 of 30 start-ups), and still sees them.

usage: foreign_participant_test.py FOREIGN_PARTICIPANT BUS_PROBE ARAS_TOPIC PROFILES_XML
"""

import os
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402


def main(foreign, probe, topic_tool, profiles):
    publisher = Process([probe, "pub", "--rate", "50"], name="bus_probe pub")
    subscriber = Process([probe, "sub"], name="bus_probe sub")
    echo = Process([topic_tool, "echo", "aras/health", "--json"], name="aras-topic echo")
    try:
        time.sleep(1.0)
        for mode in ("bare", "plain", "own", "discover", "typelookup"):
            for topic in ("aras/health", "aras/sensor/imu"):
                run = Process([foreign, "--dds-profiles", profiles, "--mode", mode, "--topic", topic,
                               "--duration", "1.5", "--min-writers", "0" if mode == "bare" else "1"],
                              name="foreign %s %s" % (mode, topic))
                code = run.wait(30)
                check(code == 0, "%s: exit %d (%s); stderr: %s"
                      % (run.name, code, "killed by signal %s" % signal.Signals(-code).name
                         if code < 0 else "writers not seen", " | ".join(run.stderr_lines[-3:])))
        check(publisher.proc.poll() is None and echo.proc.poll() is None,
              "our own processes died beside the foreign participant")
        echo.wait_json(lambda e: str(e.get("component_name", "")).startswith("probe_"), 10,
                       "aras/health sample decoded by aras-topic")
    finally:
        for process in (echo, subscriber, publisher):
            process.stop()


if __name__ == "__main__":
    main(*sys.argv[1:5])
    print("foreign participant: passed")
