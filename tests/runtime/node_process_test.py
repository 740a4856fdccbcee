"""Multi-process tests of the node runtime, driving tests/runtime/bus_probe.

usage: node_process_test.py BUS_PROBE SCENARIO
"""

import os
import signal
import socket
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, monotonic_ns  # noqa: E402

IMU_PERIOD = 0.010  # aras/sensor/imu nominal period [s]


def fresh_input(event):
    return event.get("event") == "input" and event["received"] and not event["stale"] \
        and event["writers"] >= 1


def publisher_killed(probe):
    sub = Process([probe, "sub"], name="subscriber")
    pub = Process([probe, "pub", "--rate", "100"], name="publisher")
    try:
        sub.wait_json(fresh_input, 10.0, "fresh aras/sensor/imu with a live writer")
        time.sleep(0.5)
        killed_ns = monotonic_ns()
        pub.signal(signal.SIGKILL)
        pub.wait(5)
        missed = sub.wait_json(lambda e: e.get("event") == "input" and e["stale"],
                               3.0, "stale input after SIGKILL")
        lost = missed if missed["reason"] == "writer lost" else sub.wait_json(
            lambda e: e.get("event") == "input" and e["reason"] == "writer lost",
            3.0, "writer lost after SIGKILL")
        # The deadline miss is judged from the last sample: at report time its age is the
        # reader's deadline (2.5 periods) plus at most two periods of slack for a busy machine.
        check(missed["reason"] == "deadline missed",
              "first stale reason should be the deadline miss, got %r" % missed["reason"])
        check(missed["age"] <= 4.5 * IMU_PERIOD,
              "deadline miss reported %.1f ms after the last sample (limit %.0f ms)"
              % (missed["age"] * 1e3, 4.5 * IMU_PERIOD * 1e3))
        loss_delay = (lost["stamp_ns"] - killed_ns) * 1e-9
        check(loss_delay < 1.0, "writer loss reported %.3f s after SIGKILL" % loss_delay)
        print("deadline miss %.1f ms after last sample; writer loss %.0f ms after SIGKILL"
              % (missed["age"] * 1e3, loss_delay * 1e3))
    finally:
        pub.stop()
        sub.stop()


def systemd_notify_and_sigterm(probe):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "notify")
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        sock.bind(path)
        sock.settimeout(5.0)
        node = Process([probe, "pub"], env={"NOTIFY_SOCKET": path, "WATCHDOG_USEC": "200000"},
                       name="publisher")
        try:
            messages = []
            deadline = time.monotonic() + 10.0
            while time.monotonic() < deadline and not (
                    "READY=1" in messages and messages.count("WATCHDOG=1") >= 3):
                messages.extend(sock.recv(4096).decode().split("\n"))
            check("READY=1" in messages, "no READY=1 from the node: %r" % messages)
            check(messages.count("WATCHDOG=1") >= 3,
                  "expected WATCHDOG=1 pings at half the watchdog period: %r" % messages)
            node.signal(signal.SIGTERM)
            code = node.wait(5)
            check(code == 0, "SIGTERM should stop the node cleanly with 0, got %d" % code)
            node.wait_json(lambda e: e.get("event") == "stopped", 1.0, "orderly stop")
            messages = sock.recv(4096).decode().split("\n")
            check("STOPPING=1" in messages, "no STOPPING=1 on shutdown: %r" % messages)
        finally:
            node.stop()
            sock.close()


def bad_config_exits_before_bus(probe):
    with tempfile.TemporaryDirectory() as tmp:
        cases = {
            "unknown.yaml": ("node:\n  health_perod: 1\n", "node.health_perod: unknown key"),
            "range.yaml": ("node:\n  startup_timeout: 0\n",
                           "node.startup_timeout: 0 is out of range"),
        }
        for name, (text, expected) in cases.items():
            path = os.path.join(tmp, name)
            with open(path, "w") as out:
                out.write(text)
            node = Process([probe, "sub", "--config", path], name=name)
            code = node.wait(10)
            time.sleep(0.1)
            check(code == 2, "%s: exit code %d, expected 2" % (name, code))
            check(node.next_line(0.1) is None, "%s: the node started anyway" % name)
            errors = [line for line in node.stderr_lines if line]
            check(len(errors) == 1 and path in errors[0] and expected in errors[0],
                  "%s: expected one line naming %s and '%s', got %r" % (name, path, expected, errors))
        missing = Process([probe, "sub", "--config", os.path.join(tmp, "absent.yaml")])
        check(missing.wait(10) == 2, "a missing config file must exit 2")
        # A file the user names that cannot be read is the user's mistake: exit 2, naming the
        # variable or key that named it (it was exit 1, naming neither).
        profiles = Process([probe, "sub"], env={"ARAS_DDS_PROFILES": "/nonexistent.xml"})
        check(profiles.wait(10) == 2, "a missing DDS profile file is exit 2")
        time.sleep(0.1)
        check(any("ARAS_DDS_PROFILES: /nonexistent.xml: cannot open" in line
                  for line in profiles.stderr_lines),
              "the profile error must name the variable and the file: %r" % profiles.stderr_lines)
        with open(path, "w") as out:
            out.write("node:\n  dds_profiles: /nonexistent.xml\n")
        keyed = Process([probe, "sub", "--config", path])
        check(keyed.wait(10) == 2, "a missing DDS profile file is exit 2")
        time.sleep(0.1)
        check(any(path + ": node.dds_profiles: /nonexistent.xml: cannot open" in line
                  for line in keyed.stderr_lines),
              "the error names the file and key: %r" % keyed.stderr_lines)


def startup_timeout(probe):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "probe.yaml")
        with open(path, "w") as out:
            out.write("node:\n  startup_timeout: 0.3\n")
        sub = Process([probe, "sub", "--config", path], name="subscriber")
        try:
            ready = sub.wait_json(lambda e: e.get("event") == "ready", 10.0, "ready")
            stale = sub.wait_json(lambda e: e.get("event") == "input" and e["stale"], 3.0,
                                  "stale input with no publisher")
            check(not stale["received"], "nothing was published")
            check("start-up timeout" in stale["reason"], "reason: %r" % stale["reason"])
            delay = (stale["stamp_ns"] - ready["stamp_ns"]) * 1e-9
            check(delay < 1.5, "start-up timeout of 0.3 s reported after %.2f s" % delay)
        finally:
            sub.stop()


if __name__ == "__main__":
    globals()[sys.argv[2]](sys.argv[1])
    print("%s: passed" % sys.argv[2])
