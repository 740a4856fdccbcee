"""What DDS-Security costs, on this machine, in one run: the same hop (a publisher of
aras/sensor/imu at 100 Hz, the gateway's identity, to a reader, the diagnostics identity) without
and with ARAS_DDS_SECURITY, its latency p50 / p99 / max (the sample's header stamp to the reader's
receipt, both on this machine's clocks), and the start-up of a subscribing node joining that
publisher: from its start to READY=1 (participant and endpoints made, certificates loaded) and
to its first sample (discovery and, with security, the authentication handshake). Measured on
this 2-core VM (Intel Xeon), over the default profile's UDP, 10 s of samples, 5 starts each:
  plain         hop p50 0.48 ms, p99 0.85 ms; READY=1 after 31 ms, first sample after 34 ms
  DDS-Security  hop p50 0.61 ms, p99 1.11 ms; READY=1 after 37 ms, first sample after 53 ms
A measurement, not a test:
  deploy/netns-run /usr/bin/python3 tests/deploy/dds_security_benchmark.py build [--seconds S]
"""

import argparse
import json
import os
import socket
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
STARTS = 5


def percentile(values, fraction):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(fraction * len(ordered)))]


def publisher(build, env):
    """The IMU at 100 Hz with the gateway's identity, and its health in the gateway's instance
    (the only one the permissions grant that identity)."""
    return Process([os.path.join(build, "tests/runtime/bus_probe"), "pub", "--rate", "100",
                    "--component", "gateway"],
                   env=dict(env, ARAS_DDS_IDENTITY="gateway") if env else {}, name="publisher")


def latencies(build, env, seconds):
    probe = publisher(build, env)
    echo = Process([os.path.join(build, "components/topic/aras-topic"), "echo", "aras/sensor/imu",
                    "--json", "--stamp", "--timeout", str(seconds + 5)],
                   env=dict(env, ARAS_DDS_IDENTITY="topic-tool") if env else {}, name="reader")
    # Wall minus monotonic: the header stamps are monotonic, the receipt wall time.
    offset = time.time() - time.monotonic()
    out, start = [], None
    try:
        while True:
            line = echo.next_line(seconds + 10)
            check(line is not None, "no IMU sample: %s" % echo.stderr_lines[-3:])
            if not line.startswith("{"):
                continue
            sample = json.loads(line)
            start = start or time.monotonic()
            out.append(sample["received_time"] - (sample["header"]["stamp_ns"] * 1e-9 + offset))
            if time.monotonic() - start > seconds:
                break
    finally:
        echo.stop()
        probe.stop()
    return [1e3 * latency for latency in out[10:]]  # [ms] after the first, warming samples


def start_up(build, env):
    """[s] from start to READY=1 and to the first sample, of a reader joining a publisher."""
    probe = publisher(build, env)
    ready, first = [], []
    try:
        time.sleep(1.0)
        for _ in range(STARTS):
            with tempfile.TemporaryDirectory() as tmp:
                path = os.path.join(tmp, "notify")
                notify = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
                notify.bind(path)
                notify.settimeout(20.0)
                started = time.monotonic()
                reader = Process([os.path.join(build, "tests/runtime/bus_probe"), "sub",
                                  "--component", "topic-tool"],
                                 env=dict(env, ARAS_DDS_IDENTITY="topic-tool",
                                          NOTIFY_SOCKET=path), name="joining reader")
                try:
                    messages = ""
                    while "READY=1" not in messages:
                        messages += notify.recv(4096).decode()
                    ready.append(time.monotonic() - started)
                    reader.wait_json(lambda e: e.get("event") == "input" and e.get("received"),
                                     20.0, "its first sample")
                    first.append(time.monotonic() - started)
                finally:
                    reader.stop()
                notify.close()
    finally:
        probe.stop()
    return ready, first


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--seconds", type=float, default=20.0)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        security = os.path.join(tmp, "security")
        subprocess.run([os.path.join(ROOT, "deploy", "dds-security"), security], check=True,
                       stderr=subprocess.DEVNULL)
        for label, env in [("plain", {}), ("DDS-Security", {"ARAS_DDS_SECURITY": security})]:
            hop = latencies(args.build, env, args.seconds)
            ready, first = start_up(args.build, env)
            print("%-13s hop latency p50 %.3f ms, p99 %.3f ms, max %.3f ms (%d samples); start-up: "
                  "READY=1 after %.0f ms, first sample after %.0f ms (median of %d)" % (
                      label, percentile(hop, 0.5), percentile(hop, 0.99), max(hop), len(hop),
                      1e3 * percentile(ready, 0.5), 1e3 * percentile(first, 0.5), STARTS))


if __name__ == "__main__":
    main()
