"""The whole chain on the bus in lockstep (config/launch/demo.yaml through aras-launch: simulator
-> CAN -> gateway -> fusion -> road -> cw, speed alert, fcw -> hmi -> CAN -> simulator), on the
shipped scenarios:
- the comfortable rider gets no curve warning over the whole curvy road;
- the reactive rider with the HMI on is slower 2 s after each curve warning than the same rider
  with the HMI off at the same place (the paper's Fig. 10 effect), and stays in its lane;
- the speed alert fires before the 50 km/h village and not on the open road before it;
- the frontal collision warning fires for the braking car ahead, and the rider, warned, does not
  reach it; it never fires for the slow car in the next lane of the S-bends.

usage: chain_test.py ARAS_LAUNCH BUILD_DIR CONFIG_DIR
"""

import bisect
import csv
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check, die_with_parent  # noqa: E402

LAUNCH, BUILD, CONFIG = sys.argv[1:4]
SCENARIOS = os.path.join(CONFIG, "scenarios")
LINE = re.compile(r"^\s*(\d+\.\d+)\s+(\d+\.\d)\s+(\d+\.\d)\s+(\w+)\s+([A-Z]*)")


class Ride:
    def __init__(self, name, events, truth, summary, out):
        self.name, self.events, self.summary, self.out = name, events, summary, out
        self.times = [row["time"] for row in truth]
        self.distance = [row["distance"] for row in truth]
        self.speed = [row["speed"] for row in truth]

    def rises(self, function):
        """(time, s) of each rise of `function` to a warning, from the monitor's timeline."""
        out, warned = [], False
        for t, s, _, f, level in self.events:
            if f != function:
                continue
            now = level in ("CAUTIONARY", "IMMINENT")
            if now and not warned:
                out.append((t, s))
            warned = now
        return out

    def speed_at_time(self, t):
        return self.speed[min(bisect.bisect_left(self.times, t), len(self.times) - 1)]

    def speed_at_distance(self, s):
        return self.speed[min(bisect.bisect_left(self.distance, s), len(self.distance) - 1)]


def ride(scenario, workdir, duration=0):
    path = os.path.join(SCENARIOS, scenario + ".yaml")
    road = re.search(r"^road:\s*(\S+)", open(path).read(), re.M).group(1)
    truth = os.path.join(workdir, scenario + ".csv")
    logs = os.path.join(workdir, scenario)
    bins = []
    for directory in glob.glob(os.path.join(BUILD, "components", "*")) + [
            os.path.join(BUILD, "gateway")]:
        bins += ["--bin", directory]
    result = subprocess.run(
        [LAUNCH, os.path.join(CONFIG, "launch", "demo.yaml"), "--log-dir", logs,
         "--set", "scenario=" + path, "--set", "map=" + os.path.join(SCENARIOS, road),
         "--set", "truth=" + truth, "--set", "duration=%d" % duration,
         # A CAN bus of its own: the demo test may ride at the same time.
         "--set", "can=udp-multicast://239.74.163.21:43201"] + bins,
        capture_output=True, text=True, timeout=900, preexec_fn=die_with_parent)
    check(result.returncode == 0, "%s: aras-launch exit %d: %s" % (scenario, result.returncode,
                                                                 result.stderr[-1500:]))
    events = [(float(m.group(1)), float(m.group(2)), float(m.group(3)), m.group(4), m.group(5))
              for m in map(LINE.match, result.stdout.splitlines()) if m]
    rows = [{k: float(v) for k, v in row.items() if k in ("time", "distance", "speed")}
            for row in csv.DictReader(open(truth))]
    summary = next(json.loads(line) for line in open(os.path.join(logs, "ridesim.log"))
                   if '"event":"summary"' in line)
    return Ride(scenario, events, rows, summary, result.stdout)


def test_comfortable(workdir):
    r = ride("curves_comfortable", workdir)
    check(r.summary["ended"].startswith("end of the road"), r.summary["ended"])
    check(not r.rises("curve_warning"), "the comfortable rider warned: %r" % r.rises("curve_warning"))
    print("comfortable rider: no curve warning over %.0f m" % r.summary["distance"])


def test_reactive_against_baseline(workdir):
    on = ride("curves_reactive", workdir)
    off = ride("curves_reactive_baseline", workdir)
    warnings = on.rises("curve_warning")
    check(warnings, "the reactive rider got no curve warning")
    check(on.summary["warnings_seen"] >= len(warnings), "the rider saw them: %r" % on.summary)
    compared = []
    for t, _ in warnings:
        later = t + 2.0
        if later > on.times[-1]:
            continue
        s = on.distance[min(bisect.bisect_left(on.times, later), len(on.times) - 1)]
        v_on, v_off = on.speed_at_time(later), off.speed_at_distance(s)
        check(v_on < v_off - 0.3, "2 s after the warning at %.1f s: %.1f m/s with the HMI, %.1f "
              "without, at %.0f m" % (t, v_on, v_off, s))
        compared.append("%.0f m: %.1f vs %.1f m/s" % (s, v_on, v_off))
    for r in (on, off):
        check(r.summary["max_offset"] < 1.0, "%s left its lane: %r" % (r.name, r.summary))
    print("reactive rider, HMI on against off, 2 s after each curve warning: " + "; ".join(compared))


def test_speed_alert(workdir):
    r = ride("speed_limit_drop", workdir)
    rises = r.rises("speed_alert")
    check(rises, "no speed alert before the village")
    check(rises[0][1] < 800.0, "the first speed alert at %.0f m, not before the 800 m limit"
          % rises[0][1])
    check(rises[0][1] > 500.0, "a speed alert on the open road at %.0f m" % rises[0][1])
    check(not r.rises("curve_warning"), "a curve warning on a straight road")
    print("speed alert: first at %.0f m (limit 50 km/h from 800 m)" % rises[0][1])


def test_collision_warning(workdir):
    r = ride("lead_vehicle_braking", workdir)
    rises = r.rises("frontal_collision_warning")
    check(rises and rises[0][0] > 8.0, "the warning for the car braking at 8 s: %r" % rises)
    check(not r.summary["ended"].startswith("collided"), "warned, it still collided: %r"
          % r.summary["ended"])
    beside = ride("curves_next_lane_vehicle", workdir)
    check(not beside.rises("frontal_collision_warning"),
          "warned for the car in the next lane: %r" % beside.rises("frontal_collision_warning"))
    print("frontal collision warning: at %.1f s for the car braking at 8 s, no collision; none "
          "for the car in the next lane over %.0f m" % (rises[0][0], beside.summary["distance"]))


def main():
    with tempfile.TemporaryDirectory() as workdir:
        test_comfortable(workdir)
        test_reactive_against_baseline(workdir)
        test_speed_alert(workdir)
        test_collision_warning(workdir)
    print("PASS")


if __name__ == "__main__":
    main()
