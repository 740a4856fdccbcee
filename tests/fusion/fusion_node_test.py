"""aras-fusion as a process, between the ride simulator's gateway and the planner:
- lockstep, the paper's Fig. 7 ride: simulator frames -> gateway -> fusion -> road -> cw, and the
  same ride with the simulator's truth published straight as aras/state/vehicle. The first curve
  warning with fusion in the loop comes within 5 m of where it comes on the truth, and the
  states fusion published on the way match the truth. The CAN frames are in the lockstep marks:
  the fused ride again with a CPU hog gives the same warnings bit for bit;
- lockstep, IMU frames gone for 2 s: fusion says UNAVAILABLE (IMU
  lost) and publishes no state, then recovers once they return;
- wall clock: the state at the IMU's rate, valid, and how long after its IMU sample it went out.

usage: fusion_node_test.py ARAS_RIDESIM ARAS_GATEWAY ARAS_FUSION ARAS_ROAD_NODE ARAS_CW ARAS_TOPIC
                           CONFIG_DIR
"""

import bisect
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, die_with_parent  # noqa: E402

RIDESIM, GATEWAY, FUSION, ROAD, CW, TOPIC, CONFIG = sys.argv[1:8]
SCENARIOS = os.path.join(CONFIG, "scenarios")
FIG7 = os.path.join(SCENARIOS, "fig7_constant_speed.yaml")
CAN = "udp-multicast://239.74.163.4:43179"
GATEWAY_ARGS = [GATEWAY, "--config", os.path.join(CONFIG, "can", "gateway.yaml"), "--can", CAN]
CURVE_START = 400.0  # the Fig. 7 road's straight [m]
DURATION = "19"      # simulated: the curve is reached at about 18 s [s]
DEGREE = math.pi / 180.0


class Truth:
    """The simulator's truth CSV, looked up by simulated time."""

    def __init__(self, path):
        self.rows = [{k: (float(v) if k not in ("road_id", "intent") else v)
                      for k, v in row.items()} for row in csv.DictReader(open(path))]
        self.times = [r["time"] for r in self.rows]

    def at(self, time):
        i = bisect.bisect_left(self.times, time - 1e-6)
        check(i < len(self.rows) and abs(self.times[i] - time) < 1e-6,
              "no truth at t = %.3f s" % time)
        return self.rows[i]


def echo(topic, env, count=100000):
    return Process([TOPIC, "echo", topic, "--json", "--count", str(count)], env=env,
                   name="echo " + topic)


def samples(process):
    process.stop()
    out = []
    while True:
        line = process.next_line(0.1)
        if line is None:
            return out
        if line.startswith("{"):
            out.append(json.loads(line))


def stamp(sample):
    return sample["header"]["stamp_ns"] * 1e-9


def lockstep_ride(workdir, with_fusion, hog=False):
    """The Fig. 7 ride in lockstep; returns (warnings, states, truth)."""
    tag = "fusion" if with_fusion else "truth"
    lockstep = {"ARAS_CLOCK": "lockstep"}
    # One core busy for the whole run, as any other load would keep it.
    hog_process = subprocess.Popen(["taskset", "-c", "0", "sh", "-c", "while :; do :; done"],
                                   preexec_fn=die_with_parent) if hog else None
    recorders = [echo("aras/warning", {}), echo("aras/state/vehicle", {})]
    nodes = []
    if with_fusion:
        nodes += [Process(GATEWAY_ARGS, env=lockstep), Process([FUSION], env=lockstep)]
    nodes += [Process([ROAD], env=lockstep), Process([CW], env=lockstep)]
    truth_file = os.path.join(workdir, tag + ".csv")
    participants = "gateway,fusion,road,cw" if with_fusion else "road,cw"
    args = [RIDESIM, "--scenario", FIG7, "--clock", "lockstep", "--duration", DURATION,
            "--participants", participants, "--truth", truth_file]
    args += ["--can", CAN] if with_fusion else ["--can", "candump:/dev/null", "--truth-state"]
    try:
        sim = Process(args, name="aras-ridesim")
        code = sim.proc.wait(600)
        check(code == 0, "%s ride: exit %d: %s" % (tag, code, " | ".join(sim.stderr_lines[-3:])))
    finally:
        for node in reversed(nodes):
            node.stop()
        if hog_process is not None:
            hog_process.kill()
            hog_process.wait()
    warnings, states = (samples(r) for r in recorders)
    warnings = [w for w in warnings if w["function"] == "ARAS_FUNCTION_CURVE_WARNING"]
    return warnings, states, Truth(truth_file)


def first_warning(warnings, truth, tag):
    check(len(warnings) > 150, "%s: %d curve warnings in %s s" % (tag, len(warnings), DURATION))
    check([w["header"]["sequence_number"] for w in warnings]
          == list(range(warnings[0]["header"]["sequence_number"],
                        warnings[0]["header"]["sequence_number"] + len(warnings))),
          "%s: every warning recorded once, in order" % tag)
    unavailable = [w for w in warnings if w["level"] == "WARNING_LEVEL_UNAVAILABLE"
                   and stamp(w) > 3.0]
    check(not unavailable, "%s: UNAVAILABLE on the ride: %r" % (tag, unavailable[:1]))
    first = next((w for w in warnings if w["level"] == "WARNING_LEVEL_CAUTIONARY"), None)
    check(first is not None, "%s: no CAUTIONARY before the curve" % tag)
    distance = truth.at(stamp(first))["distance"]
    before = CURVE_START - distance
    check(1.5 * 22.0 <= before <= 3.5 * 22.0, "%s: first warning %.1f m before the curve"
          % (tag, before))
    return distance, stamp(first)


def check_states_match_truth(states, truth):
    roll, position, speed = [], [], []
    for s in states:
        t = stamp(s)
        if t < 3.0:
            continue
        check(s["valid"], "an invalid state at t = %.2f s: %r" % (t, s))
        row = truth.at(t)
        roll.append(s["roll"] - row["roll"])
        position.append(math.hypot(s["x"] - row["x"], s["y"] - row["y"]))
        speed.append(s["speed"] - row["speed"])
    check(len(roll) > 500, "%d states recorded" % len(roll))

    def rms(values):
        return math.sqrt(sum(v * v for v in values) / len(values))
    # The node's state against the truth at its IMU sample's stamp; the bounds are the issue's.
    check(rms(roll) <= 1.0 * DEGREE and max(map(abs, roll)) <= 3.0 * DEGREE,
          "roll RMS %.2f max %.2f deg" % (rms(roll) / DEGREE, max(map(abs, roll)) / DEGREE))
    check(rms(position) <= 1.0, "position RMS %.2f m" % rms(position))
    check(rms(speed) <= 0.15, "speed RMS %.3f m/s" % rms(speed))
    return "%d states: roll %.2f deg, position %.2f m, speed %.3f m/s RMS" % (
        len(roll), rms(roll) / DEGREE, rms(position), rms(speed))


def test_fig7_warning(workdir):
    warnings, states, truth = lockstep_ride(workdir, with_fusion=True)
    fused, fused_time = first_warning(warnings, truth, "fusion")
    accuracy = check_states_match_truth(states, truth)
    again, _, _ = lockstep_ride(workdir, with_fusion=True, hog=True)
    if again != warnings:
        differ = [(a, b) for a, b in zip(warnings, again) if a != b]
        raise AssertionError("the fused ride with a CPU hog warns otherwise: %d and %d warnings, "
                             "first difference %r" % (len(warnings), len(again), differ[:1]))
    fused_warnings = warnings
    warnings, _, truth = lockstep_ride(workdir, with_fusion=False)
    true, true_time = first_warning(warnings, truth, "truth")
    check(abs(fused - true) <= 5.0, "first CAUTIONARY at %.1f m with fusion, %.1f m on the truth"
          % (fused, true))
    print("Fig. 7: first CAUTIONARY at %.1f m (t %.2f s) with fusion, %.1f m (t %.2f s) on the "
          "truth: %.1f m apart; %s; %d warnings bit-identical with a CPU hog"
          % (fused, fused_time, true, true_time, fused - true, accuracy, len(fused_warnings)))


def scenario_without_imu(workdir):
    """Fig. 7 with the IMU's frames gone from 5 s to 7 s, its relative paths made absolute."""
    text = open(FIG7).read()
    text = text.replace("../maps/", os.path.join(CONFIG, "maps") + "/")
    text = text.replace("riders/", os.path.join(SCENARIOS, "riders") + "/")
    text += ("faults:\n"
             "  rates: {kind: stale, message: IMU_Rates, at: 5.0, duration: 2.0}\n"
             "  accel: {kind: stale, message: IMU_Accel, at: 5.0, duration: 2.0}\n")
    path = os.path.join(workdir, "imu_lost.yaml")
    open(path, "w").write(text)
    return path


def test_lost_imu(workdir):
    lockstep = {"ARAS_CLOCK": "lockstep"}
    health = echo("aras/health", {})
    states = echo("aras/state/vehicle", {})
    nodes = [Process(GATEWAY_ARGS, env=lockstep), Process([FUSION], env=lockstep)]
    try:
        # Lockstep: the inputs' ages are judged on the simulated clock alone, so a loaded machine
        # cannot make a fresh input look stale.
        sim = Process([RIDESIM, "--scenario", scenario_without_imu(workdir), "--clock", "lockstep",
                       "--participants", "gateway,fusion", "--can", CAN, "--duration", "11"],
                      name="aras-ridesim")
        code = sim.proc.wait(120)
        check(code == 0, "exit %d: %s" % (code, " | ".join(sim.stderr_lines[-3:])))
    finally:
        for node in reversed(nodes):
            node.stop()
    reports = [h for h in samples(health) if h["component_name"] == "fusion"]
    states = samples(states)

    def state_at(h):
        return h["state"], h["reason"]

    during = [h for h in reports if 5.5 <= stamp(h) < 6.95]
    after = [h for h in reports if stamp(h) >= 9.0]
    check(during and all(h["state"] == "HEALTH_STATE_DEGRADED" and "UNAVAILABLE: IMU lost"
                         in h["reason"] for h in during),
          "while the IMU is gone: %r" % [state_at(h) for h in during])
    check(after and all(h["state"] == "HEALTH_STATE_OK" for h in after),
          "once it is back: %r" % [state_at(h) for h in after])
    gap = [s for s in states if 5.1 < stamp(s) < 7.0]
    check(not gap, "states published without an IMU sample: %r" % gap[:1])
    late = [s for s in states if stamp(s) >= 8.0]
    check(len(late) > 100 and all(s["valid"] for s in late),
          "after the IMU returns: %d states, valid %r" % (len(late), {s["valid"] for s in late}))
    lost = next(h for h in reports if "IMU lost" in h["reason"])
    back = next(h for h in reports if stamp(h) > stamp(lost) and "IMU lost" not in h["reason"])
    print("lost IMU (lockstep), its frames gone at 5.0 s and back at 7.0 s: \"%s\" at "
          "%.2f s, no state published, %s at %.2f s"
          % (lost["reason"], stamp(lost), back["state"], stamp(back)))


def test_wall_clock():
    health = echo("aras/health", {})
    states = echo("aras/state/vehicle", {})
    nodes = [Process(GATEWAY_ARGS), Process([FUSION])]
    try:
        sim = Process([RIDESIM, "--scenario", FIG7, "--clock", "real", "--can", CAN,
                       "--duration", "5"], name="aras-ridesim")
        code = sim.proc.wait(60)
        check(code == 0, "exit %d: %s" % (code, " | ".join(sim.stderr_lines[-3:])))
    finally:
        for node in reversed(nodes):
            node.stop()
    states = samples(states)
    reports = [h for h in samples(health) if h["component_name"] == "fusion"]
    check(len(states) > 300, "%d states in 5 s at 100 Hz" % len(states))
    times = [stamp(s) for s in states]
    span = times[-1] - times[0]
    check(abs(len(states) / span - 100.0) < 10.0, "%.1f Hz" % (len(states) / span))
    check(all(s["valid"] for s in states[-100:]), "the last second's states valid")
    delays = [m["value"] for h in reports for m in h["metrics"]
              if m["name"].startswith("IMU sample to state")]
    check(delays and max(delays) > 0.0, "the state delay metric: %r" % delays)
    # A timing, not a behaviour: reported here, held by no bound (the closing note measures it).
    print("wall clock: %d states at %.1f Hz; IMU sample to state, worst of each second: %s ms"
          % (len(states), len(states) / span, ", ".join("%.2f" % (d * 1e3) for d in delays)))


def main():
    with tempfile.TemporaryDirectory() as workdir:
        test_fig7_warning(workdir)
        test_lost_imu(workdir)
        test_wall_clock()
    print("PASS")


if __name__ == "__main__":
    main()
