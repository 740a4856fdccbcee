"""A reader SIGKILLed and restarted half a second later, as systemd's Restart=on-failure with
RestartSec=500ms does, hears its writer at once, three times in a row. Fast DDS would give the
restarted participant the dead one's id and ports, and the writer's shared-memory sends to them
would wait on the dead port's health check: the first sample came 1.5-3.5 s after the start
(participant_ids.hpp). Each start here is allowed 1 s; it takes 0.04-0.2 s.

usage: restart_test.py ARAS_CLOCK ARAS_TOPIC
"""

import os
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402

RESTARTS = 3
RESTART_DELAY = 0.5  # [s]
HEARD_WITHIN = 1.0   # [s]


def main(clock_tool, topic_tool):
    clock = Process([clock_tool, "--step", "0.01", "--duration", "0", "--real-time-factor", "1",
                     "--no-lockstep"], name="aras-clock")
    heard = []
    try:
        for run in range(RESTARTS + 1):
            started = time.monotonic()
            reader = Process([topic_tool, "echo", "aras/clock", "--json", "--count", "1000000"],
                             name="reader")
            line = reader.next_line(10.0)
            first = time.monotonic() - started
            check(line is not None, "start %d: no clock sample within 10 s" % run)
            time.sleep(0.5)
            reader.signal(signal.SIGKILL)
            reader.wait(5)
            heard.append(first)
            time.sleep(RESTART_DELAY)
        print("first sample after each start: %s s" % ", ".join("%.2f" % t for t in heard))
        for run, first in enumerate(heard[1:], 1):
            check(first <= HEARD_WITHIN, "restart %d: first sample after %.2f s" % (run, first))
    finally:
        clock.stop()
    print("PASS")


if __name__ == "__main__":
    main(*sys.argv[1:3])
