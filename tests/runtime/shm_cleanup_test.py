"""Shared memory of killed participants is reclaimed: a node SIGKILLed ten times would leave its
Fast DDS segment and port files in /dev/shm each time (about 0.5 MB, never reclaimed); every
node removes those of dead processes when it starts, so repeated kills do not fill /dev/shm.

usage: shm_cleanup_test.py BUS_PROBE
"""

import fcntl
import os
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402

SHM = "/dev/shm"


def stale_files():
    """Fast DDS files in /dev/shm whose owner is dead: its lock file can be locked."""
    stale = []
    for name in os.listdir(SHM):
        if not (name.startswith("fastrtps_") and name.endswith("_el")):
            continue
        try:
            fd = os.open(os.path.join(SHM, name), os.O_RDONLY)
        except FileNotFoundError:
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            stale.append(name[:-3])
            fcntl.flock(fd, fcntl.LOCK_UN)
        except BlockingIOError:
            pass
        finally:
            os.close(fd)
    return stale


def start_probe():
    probe = Process([PROBE, "pub", "--rate", "100"], name="publisher")
    probe.wait_json(lambda e: e.get("event") == "ready", 10.0, "ready")
    return probe


def start_and_kill():
    probe = start_probe()
    probe.signal(signal.SIGKILL)
    probe.wait(5)
    return probe


def main():
    start_and_kill()
    per_kill = len(stale_files())
    check(per_kill >= 1, "a SIGKILLed participant leaves its files behind")
    for _ in range(9):
        time.sleep(1.1)  # the cleanup leaves lock files younger than 1 s alone
        start_and_kill()
    left = stale_files()
    check(len(left) <= per_kill,
          "ten kills left %d stale files, one kill %d: they pile up" % (len(left), per_kill))
    time.sleep(1.1)
    probe = start_probe()
    try:
        check(not [name for name in stale_files() if name in left],
              "still in /dev/shm after a node started: %r" % left)
        # Segments are named by a random id; ports by number, which the new node may reuse.
        segments = [name for name in left if not name.startswith("fastrtps_port")]
        check(segments and all(not os.path.exists(os.path.join(SHM, name)) for name in segments),
              "segments of dead participants removed: %r" % segments)
        deadline = time.monotonic() + 5.0
        cleaned = []
        while not cleaned and time.monotonic() < deadline:
            cleaned = [line for line in probe.stderr_lines if "shared-memory files" in line]
            time.sleep(0.05)
        check(cleaned, "the node says what it removed: %r" % probe.stderr_lines[-3:])
        print("after ten kills %d stale files (one kill leaves %d); the next node: %s"
              % (len(left), per_kill, cleaned[0]))
    finally:
        probe.stop()


if __name__ == "__main__":
    PROBE = sys.argv[1]
    main()
