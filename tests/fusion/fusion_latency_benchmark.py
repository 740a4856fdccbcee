"""How long after its IMU sample the planner-facing state goes out, on the wall clock: the ride
simulator in real time on a udp-multicast bus, the gateway and fusion as on the vehicle, for
--seconds. The figure is fusion's own health metric (the worst, each second, of the time from an
IMU sample's stamp, set when the gateway published it, to the publication of its state): DDS
delivery, the node's queue and the estimator together. Run once quiet and once with a CPU hog on
each core, the gateway and fusion at normal priority, and (--realtime, root or CAP_SYS_NICE) with
both under SCHED_FIFO as a vehicle's units would run them. A measurement, not a test:
  deploy/netns-run /usr/bin/python3 tests/fusion/fusion_latency_benchmark.py build [--seconds S]
                   [--realtime PRIORITY]
"""

import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, die_with_parent  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
CONFIG = os.path.join(ROOT, "config")
CAN = "udp-multicast://239.74.163.5:43180"


def measure(build, seconds, hogs, realtime):
    chrt = ["chrt", "-f", str(realtime)] if realtime else []
    hog_processes = [subprocess.Popen(["taskset", "-c", str(core), "sh", "-c",
                                       "while :; do :; done"], preexec_fn=die_with_parent)
                     for core in range(hogs)]
    health = Process([os.path.join(build, "components/topic/aras-topic"), "echo", "aras/health",
                      "--json", "--count", "1000000"])
    nodes = [Process(chrt + [os.path.join(build, "gateway/aras-gateway"), "--config",
                             os.path.join(CONFIG, "can", "gateway.yaml"), "--can", CAN]),
             Process(chrt + [os.path.join(build, "components/fusion/aras-fusion")])]
    try:
        sim = Process([os.path.join(build, "components/ridesim/aras-ridesim"), "--scenario",
                       os.path.join(CONFIG, "scenarios", "curves_comfortable.yaml"),
                       "--clock", "real", "--can", CAN, "--duration", str(seconds)])
        check(sim.proc.wait(seconds + 60) == 0, "aras-ridesim: %s" % sim.stderr_lines[-3:])
    finally:
        for node in reversed(nodes):
            node.stop()
        health.stop()
        for hog in hog_processes:
            hog.kill()
            hog.wait()
    delays = []
    while True:
        line = health.next_line(0.1)
        if line is None:
            break
        if not line.startswith("{"):
            continue
        report = json.loads(line)
        if report["component_name"] != "fusion":
            continue
        delays += [m["value"] * 1e3 for m in report["metrics"]
                   if m["name"].startswith("IMU sample to state")]
    delays = sorted(delays[3:])  # the first seconds hold the start-up
    check(len(delays) > seconds / 2, "%d figures in %d s" % (len(delays), seconds))
    return delays


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--seconds", type=int, default=60)
    parser.add_argument("--realtime", type=int, default=0, metavar="PRIORITY")
    args = parser.parse_args()
    for hogs in (0, os.cpu_count()):
        d = measure(os.path.abspath(args.build), args.seconds, hogs, args.realtime)
        print("%s, %d CPU hogs: worst per second, over %d s: median %.2f ms, 90th %.2f ms, "
              "max %.2f ms; seconds over 2 ms: %d" % (
                  "SCHED_FIFO %d" % args.realtime if args.realtime else "normal priority",
                  hogs, len(d), d[len(d) // 2], d[int(len(d) * 0.9)], d[-1],
                  sum(1 for x in d if x > 2.0)))


if __name__ == "__main__":
    main()
