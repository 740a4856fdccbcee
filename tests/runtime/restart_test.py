"""A reader SIGKILLed and restarted half a second later, as systemd's Restart=on-failure with
RestartSec=500ms does, hears its writer at once. Fast DDS gives the restarted participant the
dead one's id and ports; over shared memory the writer went on pushing into the dead port until
a health check of up to 1 s found nobody read it, and every restart's first sample came 1.5-3.5 s
after its start. The profiles are therefore UDP only (aras_profiles.xml). Here a start is heard
within 1 s (0.04-0.22 s measured, a core busy included); one restart in five may be slower on a
loaded machine, but with the shared-memory transport none is heard in time.

usage: restart_test.py ARAS_CLOCK ARAS_TOPIC
"""

import os
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402

RESTARTS = 5
SLOW_ALLOWED = 1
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
        slow = [t for t in heard[1:] if t > HEARD_WITHIN]
        check(len(slow) <= SLOW_ALLOWED, "%d of %d restarts heard after more than %.1f s: %s"
              % (len(slow), RESTARTS, HEARD_WITHIN, ", ".join("%.2f s" % t for t in slow)))
    finally:
        clock.stop()
    print("PASS")


if __name__ == "__main__":
    main(*sys.argv[1:3])
