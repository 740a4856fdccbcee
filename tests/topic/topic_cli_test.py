"""aras-topic against a live bus: list, echo --json with the IDL's field names, hz, bad input.

usage: topic_cli_test.py ARAS_TOPIC BUS_PROBE IDL_DIR
"""

import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402


def idl_members(idl_dir, file_name, struct):
    """Member names of `struct` in declaration order, read from the IDL itself."""
    with open(os.path.join(idl_dir, file_name)) as f:
        text = re.sub(r"//[^\n]*", "", f.read())
    body = re.search(r"struct\s+%s\s*\{(.*?)\};" % struct, text, re.S).group(1)
    return [re.search(r"(\w+)\s*$", decl.strip()).group(1)
            for decl in body.split(";") if decl.strip()]


def run(args, timeout=30):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout,
                          stdin=subprocess.DEVNULL)


def main(topic_tool, probe, idl_dir):
    pub = Process([probe, "pub", "--rate", "100"], name="publisher")
    try:
        pub.wait_json(lambda e: e.get("event") == "ready", 10.0, "ready")

        listed = run([topic_tool, "list", "--json", "--wait", "1.5"])
        check(listed.returncode == 0, "list failed: " + listed.stderr)
        rows = {row["topic"]: row for row in map(json.loads, listed.stdout.splitlines())}
        check(len(rows) >= 10, "list shows every bus topic: %r" % sorted(rows))
        check(rows["aras/sensor/imu"]["writers"] == 1, "imu writer discovered: %r"
              % rows["aras/sensor/imu"])
        check(rows["aras/sensor/imu"]["type"] == "aras::msg::Imu", "imu type")
        check(rows["aras/health"]["writers"] == 1, "the probe's health writer is discovered")

        echoed = run([topic_tool, "echo", "aras/sensor/imu", "--count", "3", "--json",
                      "--timeout", "10"])
        check(echoed.returncode == 0, "echo failed: " + echoed.stderr)
        samples = [json.loads(line) for line in echoed.stdout.splitlines()]
        check(len(samples) == 3, "echo --count 3 printed %d lines" % len(samples))
        check(list(samples[0].keys()) == idl_members(idl_dir, "sensor.idl", "Imu"),
              "Imu fields differ from the IDL: %r" % list(samples[0].keys()))
        check(list(samples[0]["header"].keys()) ==
              idl_members(idl_dir, "common.idl", "Header"), "Header fields differ from the IDL")
        check(samples[0]["header"]["source"] == "probe_pub", "header source")
        sequence = [s["header"]["sequence_number"] for s in samples]
        check(sequence == sorted(sequence) and len(set(sequence)) == 3,
              "sequence numbers increase: %r" % sequence)
        check(samples[0]["accel_z"] == 9.81 and samples[0]["rates_valid"] is True, "values")

        health = run([topic_tool, "echo", "aras/health", "--count", "1", "--json",
                      "--timeout", "10"])
        check(health.returncode == 0, "echo health failed: " + health.stderr)
        record = json.loads(health.stdout.splitlines()[0])
        check(list(record.keys()) == idl_members(idl_dir, "health.idl", "Health"),
              "Health fields differ from the IDL: %r" % list(record.keys()))
        check(record["component_name"] == "probe_pub" and record["state"] == "HEALTH_STATE_OK",
              "health of the probe: %r" % record)

        hz = run([topic_tool, "hz", "aras/sensor/imu", "--duration", "2.5", "--json"])
        check(hz.returncode == 0, "hz failed: " + hz.stderr)
        reports = [json.loads(line) for line in hz.stdout.splitlines()]
        check(len(reports) >= 2, "hz reports once a second: %r" % reports)
        rate = reports[-1]["rate_hz"]
        check(50.0 < rate < 150.0, "hz measured %.1f Hz for a 100 Hz publisher" % rate)

        human = run([topic_tool, "echo", "aras/sensor/imu", "--count", "1", "--timeout", "10"])
        check(human.returncode == 0 and "\"yaw_rate\":" in human.stdout and "---" in human.stdout,
              "human echo: " + human.stdout)
    finally:
        pub.stop()

    nothing = run([topic_tool, "echo", "aras/sensor/radar", "--count", "1", "--timeout", "0.5"])
    check(nothing.returncode == 1 and "aras/sensor/radar" in nothing.stderr,
          "echo with no publisher times out with 1: %r" % nothing.stderr)
    for bad in (["echo", "aras/no/such"], ["hz"], ["frobnicate"], ["echo", "aras/health",
                                                                    "--count", "many"]):
        result = run([topic_tool] + bad)
        check(result.returncode == 2, "%r: exit %d, expected 2" % (bad, result.returncode))
        check(result.stderr.startswith("aras-topic: "), "%r: error line %r" % (bad, result.stderr))


if __name__ == "__main__":
    main(*sys.argv[1:4])
    print("topic cli: passed")
