"""aras-record on the bus, its files judged by Foxglove's reader (npm @mcap/core) and decoded by
Foxglove's IDL parser and CDR reader:
- the demo's chain in lockstep for a few seconds with the recorder in it: every topic has its
  channel and its schema (the gateway's CAN frames on aras/can/frames among them), the message counts of the statistics, the indexes and the stream equal
  the count the recorder reports, and every aras/sim/truth sample decoded from the file with its
  schema's IDL gives the values the simulator wrote into its truth CSV at that step, its header
  stamp as the publish time;
- in wall time (log times in Unix time) the recorder killed with SIGKILL leaves a file that
  streams up to its last chunk,
  and `aras-record --recover` rewrites it with a summary the indexed reader takes, every message
  streamed before still in it.

usage: record_node_test.py BUILD_DIR CONFIG_DIR CHECK_MJS NODE_MODULES
"""

import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, die_with_parent, launch_bins  # noqa: E402

BUILD, CONFIG, CHECK, NODE_MODULES = sys.argv[1:5]
RECORD = os.path.join(BUILD, "components", "record", "aras-record")


def node(checker, *args):
    result = subprocess.run(["node", checker] + list(args), capture_output=True, text=True,
                            timeout=120)
    return result.returncode, result.stdout


def lockstep_ride(workdir, checker):
    logs = os.path.join(workdir, "logs")
    recording = os.path.join(workdir, "ride.mcap")
    truth = os.path.join(workdir, "truth.csv")
    result = subprocess.run(
        [os.path.join(BUILD, "components", "launch", "aras-launch"),
         os.path.join(CONFIG, "launch", "demo.yaml"), "--log-dir", logs,
         "--set", "duration=6", "--set", "recording=" + recording, "--set", "truth=" + truth,
         "--set", "can=udp-multicast://239.74.163.23:43203"] + launch_bins(BUILD),
        capture_output=True, text=True, timeout=600, preexec_fn=die_with_parent)
    check(result.returncode == 0, "aras-launch exit %d: %s" % (result.returncode,
                                                             result.stderr[-1500:]))
    said = open(os.path.join(logs, "record.log")).read()
    m = re.search(r"(\d+) samples of (\d+) topics in 1 file\(s\), \d+ bytes, (\d+) dropped", said)
    check(m, "the recorder's summary line: %s" % said[-500:])
    samples, topics, dropped = (int(g) for g in m.groups())
    check(dropped == 0, "dropped %d" % dropped)

    code, out = node(checker, recording)
    report = json.loads(out)
    check(code == 0, "the reader refused the recording: %s" % report.get("error"))
    stats = report["statistics"]
    check(stats["messageCount"] == samples, "statistics %d, recorder %d" % (stats["messageCount"],
                                                                          samples))
    check(stats["channelCount"] == topics == 14, "channels %d of %d topics"
          % (stats["channelCount"], topics))
    check(sum(report["indexed"]["messages"].values()) == samples
          and report["stream"]["messages"] == report["indexed"]["messages"],
          "indexed %r, streamed %r" % (report["indexed"]["messages"], report["stream"]["messages"]))
    check(all(c["messageEncoding"] == "cdr" for c in report["channels"])
          and all(s["encoding"] == "omgidl" and s["name"].startswith("aras::msg::")
                  for s in report["schemas"]), "encodings %r" % report["schemas"][:1])
    meta = report["metadata"][0]["metadata"]
    check(meta["scenario"].endswith("demo.yaml") and meta["hmi_setup"] == "effective"
          and meta["clock"] == "lockstep" and "build" in meta, "metadata %r" % meta)

    code, out = node(checker, recording, "--decode", "aras/sim/truth")
    check(code == 0, "decoding aras/sim/truth failed: %s" % out[-300:])
    decoded = {int(d["value"]["header"]["stamp_ns"]): d for d in map(json.loads, out.splitlines())}
    rows = list(csv.DictReader(open(truth)))
    compared = 0
    for row in rows:
        stamp = round(float(row["time"]) * 1e9)
        d = decoded.get(stamp)
        if d is None:
            continue
        for field in ("x", "y", "speed", "roll", "yaw_rate"):
            want, got = float(row[field]), d["value"][field]
            check(abs(want - got) <= 1e-6 * max(1.0, abs(want)),
                  "%s at %.2f s: %r in the file, %r in the truth CSV" % (field, stamp * 1e-9,
                                                                        got, want))
        check(d["publishTime"] == str(stamp), "publish time %s, stamp %d" % (d["publishTime"],
                                                                          stamp))
        compared += 1
    check(compared >= len(rows) - 2 and compared > 500, "only %d of %d truth rows in the file"
          % (compared, len(rows)))

    # The CAN frames on their own channel: every frame the simulator sent, bar the last batch.
    code, out = node(checker, recording, "--decode", "aras/can/frames")
    check(code == 0, "decoding aras/can/frames failed: %s" % out[-300:])
    batches = [json.loads(line)["value"] for line in out.splitlines()]
    received = sum(1 for b in batches for f in b["frames"] if not f["sent"])
    sent = sum(1 for b in batches for f in b["frames"] if f["sent"])
    simulated = next(json.loads(line) for line in open(os.path.join(logs, "ridesim.log"))
                     if '"event":"summary"' in line)["frames"]
    check(simulated - 60 <= received <= simulated and sent > 0
          and all(b["dropped"] == 0 for b in batches),
          "frames: %d received, %d sent by the gateway, %d by the simulator" % (received, sent,
                                                                             simulated))
    print("lockstep ride: %d samples of %d topics, %d chunks; %d truth samples decoded with "
          "their IDL equal the simulator's CSV; CAN frames: %d of the simulator's %d received, "
          "%d sent" % (samples, topics, stats["chunkCount"], compared, received, simulated, sent))


def killed_recording(workdir, checker):
    recording = os.path.join(workdir, "killed.mcap")
    can = "udp-multicast://239.74.163.24:43204"
    gateway = Process([os.path.join(BUILD, "gateway", "aras-gateway"), "--can", can])
    record = Process([RECORD, "--output", recording, "--topics", "aras/sensor/*"])
    sim = Process([os.path.join(BUILD, "components", "ridesim", "aras-ridesim"), "--scenario",
                   os.path.join(CONFIG, "scenarios", "fig7_constant_speed.yaml"), "--clock",
                   "real", "--can", can, "--duration", "20"])
    try:
        time.sleep(4.0)
        record.proc.send_signal(signal.SIGKILL)
        record.proc.wait(10)
    finally:
        for p in (sim, gateway, record):
            p.stop()
    code, out = node(checker, recording, "--stream-only")
    report = json.loads(out)
    check(code == 0 and not report["stream"]["done"], "the killed file: %r" % report)
    streamed = sum(report["stream"]["messages"].values())
    check(streamed > 100, "only %d messages before the kill" % streamed)
    code, out = node(checker, recording)
    check(code == 1, "the indexed reader took a file without a summary")

    recovered = os.path.join(workdir, "recovered.mcap")
    result = subprocess.run([RECORD, "--recover", recording, "--output", recovered],
                            capture_output=True, text=True, timeout=60)
    check(result.returncode == 0, "--recover: %s" % result.stderr)
    code, out = node(checker, recovered)
    report = json.loads(out)
    check(code == 0, "the recovered file: %s" % report.get("error"))
    # Wall clock: log times are Unix time (a viewer shows the ride's date), within this run.
    start = int(report["statistics"]["messageStartTime"])
    check(abs(start - time.time_ns()) < 600e9, "log time %d is not Unix time now" % start)
    check(report["statistics"]["messageCount"] == streamed
          and report["indexed"]["messages"] == json.loads(node(checker, recording,
                                                               "--stream-only")[1])["stream"]
          ["messages"], "recovered %r of %d streamed" % (report["statistics"], streamed))
    print("killed: %d messages streamed up to the last chunk; %s" % (
        streamed, result.stderr.strip().splitlines()[-1]))


def main():
    with tempfile.TemporaryDirectory() as workdir:
        checker = os.path.join(os.path.dirname(NODE_MODULES), "check.mjs")
        shutil.copyfile(CHECK, checker)
        lockstep_ride(workdir, checker)
        killed_recording(workdir, checker)
    print("PASS")


if __name__ == "__main__":
    main()
