"""aras-ridesim as a process:
- determinism: the same scenario and seed in lockstep give byte-identical candump logs and
  truth twice; another seed gives other frames;
- its frames decoded independently by canmatrix (Debian python3-canmatrix), CRCs and counters
  checked here, match the truth within the configured noise;
- the status lines and the summary; bad scenario files and flags are one line, exit 2;
- on a udp-multicast bus the gateway takes its frames as a real vehicle's and publishes the
  sensor topics, while the truth is on aras/sim/truth.

usage: ridesim_node_test.py ARAS_RIDESIM ARAS_GATEWAY ARAS_TOPIC CONFIG_DIR
"""

import csv
import json
import logging
import math
import os
import subprocess
import sys
import tempfile

logging.disable(logging.CRITICAL)  # canmatrix warns about optional formats it cannot load

import canmatrix  # noqa: E402
import canmatrix.formats  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, die_with_parent  # noqa: E402
from e2e import frame_crc  # noqa: E402

RIDESIM, GATEWAY, TOPIC, CONFIG = sys.argv[1:5]
SCENARIOS = os.path.join(CONFIG, "scenarios")
FIG7 = os.path.join(SCENARIOS, "fig7_constant_speed.yaml")


def run(args, timeout=120):
    return subprocess.run([RIDESIM] + args, capture_output=True, text=True, timeout=timeout,
                          preexec_fn=die_with_parent)


def ride(scenario, workdir, tag):
    log = os.path.join(workdir, tag + ".log")
    truth = os.path.join(workdir, tag + ".csv")
    result = run(["--scenario", scenario, "--clock", "lockstep", "--can", "candump:" + log,
                  "--truth", truth])
    check(result.returncode == 0, "%s: exit %d: %s" % (tag, result.returncode, result.stderr))
    return result, log, truth


def scenario_copy(workdir, seed):
    """fig7 with another seed, its relative paths made absolute."""
    text = open(FIG7).read()
    text = text.replace("../maps/", os.path.join(CONFIG, "maps") + "/")
    text = text.replace("riders/", os.path.join(SCENARIOS, "riders") + "/")
    text = text.replace("seed: 7", "seed: %d" % seed)
    path = os.path.join(workdir, "seed%d.yaml" % seed)
    open(path, "w").write(text)
    return path


def test_deterministic(workdir):
    first, log1, truth1 = ride(FIG7, workdir, "first")
    second, log2, truth2 = ride(FIG7, workdir, "second")
    check(open(log1, "rb").read() == open(log2, "rb").read(), "candump logs differ")
    check(open(truth1, "rb").read() == open(truth2, "rb").read(), "truth differs")
    _, log3, _ = ride(scenario_copy(workdir, 8), workdir, "seed8")
    check(open(log1, "rb").read() != open(log3, "rb").read(), "another seed, the same frames")
    print("determinism: %d frames identical twice, another seed differs"
          % sum(1 for _ in open(log1)))
    return first, log1, truth1


def test_status_and_summary(result, log):
    lines = result.stdout.strip().splitlines()
    summary = json.loads(lines[-1])
    check(summary["event"] == "summary", "last line: %r" % lines[-1])
    check(summary["ended"] == "distance reached at 650 m", "ended: %r" % summary["ended"])
    check(summary["distance"] >= 650.0, "distance %r" % summary["distance"])
    check(21.5 < summary["max_speed"] < 22.5, "max speed %r" % summary["max_speed"])
    check(38.0 < summary["max_lean_deg"] < 48.0, "a 60 m curve at 22 m/s: %r" % summary)
    check(0.0 < summary["min_curve_margin"] < 0.5, "margin %r" % summary["min_curve_margin"])
    check(summary["frames"] == sum(1 for _ in open(log)), "frames %r" % summary["frames"])
    status = [line for line in lines[:-1] if line.startswith("t ")]
    check(len(status) == int(summary["time"]) + 1, "%d status lines for %.1f s"
          % (len(status), summary["time"]))


def test_canmatrix_decodes_the_truth(log, truth_csv):
    db = canmatrix.formats.loadp_flat(os.path.join(CONFIG, "can", "motorcycle.dbc"))
    truth = {}
    for row in csv.DictReader(open(truth_csv)):
        truth[round(float(row["time"]) * 1000)] = row
    errors = {"yaw rate": [], "roll rate": [], "rear wheel speed": [], "throttle": []}
    counters = {}
    for line in open(log):
        stamp, _, frame = line.split()
        time_ms = round(float(stamp.strip("()")) * 1000)
        ident, data = frame.split("#")
        fid, payload = int(ident, 16), bytes.fromhex(data)
        message = db.frame_by_id(canmatrix.ArbitrationId(fid))
        if any(signal.name.endswith("CRC") for signal in message.signals):
            check(payload[7] == frame_crc(fid, payload),
                  "CRC of %s" % line.strip())
            counter = payload[6] & 0x0F
            if fid in counters:
                check(counter == (counters[fid] + 1) % 16, "counter of %s" % line.strip())
            counters[fid] = counter
        values = {name: float(d.phys_value) for name, d in message.decode(payload).items()}
        t = truth.get(time_ms)
        if t is None:
            continue
        roll = float(t["roll"])
        if message.name == "IMU_Rates":
            errors["yaw rate"].append(values["IMU_YawRate"] - float(t["yaw_rate"]) * math.cos(roll))
            errors["roll rate"].append(values["IMU_RollRate"] - float(t["roll_rate"]))
        elif message.name == "VIF_WheelSpeed":
            errors["rear wheel speed"].append(values["VIF_RearWheelSpeed"]
                                              - float(t["rear_wheel_speed"]))
        elif message.name == "VIF_RiderInput":
            errors["throttle"].append(values["VIF_Throttle"] - 100.0 * float(t["throttle"]))
    # The scenario's noise: the defaults (components/ridesim sensors.hpp).
    sigma = {"yaw rate": 0.003, "roll rate": 0.003, "rear wheel speed": 0.02}
    for what, values in errors.items():
        check(len(values) > 1000, "%s: %d samples" % (what, len(values)))
        rms = math.sqrt(sum(e * e for e in values) / len(values))
        if what in sigma:
            check(0.8 * sigma[what] < rms < 1.2 * sigma[what], "%s RMS %.5f" % (what, rms))
        else:
            check(rms <= 0.4 / math.sqrt(12) * 1.1, "%s: only quantisation, RMS %.3f" % (what, rms))
    print("canmatrix: %s" % ", ".join("%s %d" % (k, len(v)) for k, v in errors.items()))


def test_bad_input(workdir):
    bad = os.path.join(workdir, "bad.yaml")
    open(bad, "w").write(open(FIG7).read().replace("friction: 1.0", "friction: 1.0\nbogus: 3")
                         .replace("../maps/", os.path.join(CONFIG, "maps") + "/")
                         .replace("riders/", os.path.join(SCENARIOS, "riders") + "/"))
    for args, words in [(["--scenario", bad], bad + ": bogus: unknown key"),
                        (["--scenario", os.path.join(workdir, "none.yaml")], "cannot open"),
                        (["--scenario", FIG7, "--clock", "bogus"], "--clock"),
                        ([], "--scenario")]:
        result = run(args)
        check(result.returncode == 2, "%r: exit %d" % (args, result.returncode))
        err = result.stderr.strip().splitlines()
        check(len(err) == 1 and words in err[0], "%r: %r" % (args, result.stderr))


def test_gateway_takes_the_frames(workdir):
    url = "udp-multicast://239.74.163.2:43177"
    env = {"ARAS_DOMAIN_ID": os.environ.get("ARAS_DOMAIN_ID", "0")}
    gateway = Process([GATEWAY, "--config", os.path.join(CONFIG, "can", "gateway.yaml"),
                       "--can", url], env=env)
    sim = Process([RIDESIM, "--scenario", FIG7, "--can", url, "--duration", "12"], env=env)
    try:
        imu = subprocess.run([TOPIC, "echo", "aras/sensor/imu", "--count", "50", "--json",
                              "--timeout", "10"], capture_output=True, text=True, timeout=30,
                             env=dict(os.environ, **env))
        truth = subprocess.run([TOPIC, "echo", "aras/sim/truth", "--count", "5", "--json",
                                "--timeout", "10"], capture_output=True, text=True, timeout=30,
                               env=dict(os.environ, **env))
    finally:
        sim.stop()
        gateway.stop()
    samples = [json.loads(line) for line in imu.stdout.splitlines() if line.startswith("{")]
    check(len(samples) == 50, "imu samples: %d %s" % (len(samples), imu.stderr))
    for s in samples:
        check(s["rates_valid"] and s["accel_valid"], "invalid IMU sample %r" % s)
        check(abs(s["accel_z"] - 9.81) < 0.5, "upright on the straight: %r" % s)
        check(s["header"]["source"] == "gateway", "source %r" % s["header"])
    truths = [json.loads(line) for line in truth.stdout.splitlines() if line.startswith("{")]
    check(len(truths) == 5, "truth samples: %d %s" % (len(truths), truth.stderr))
    for t in truths:
        check(t["header"]["source"] == "ridesim" and abs(t["speed"] - 22.0) < 0.5, "truth %r" % t)
        check(t["header"]["stamp_ns"] % 10000000 == 0, "on the 10 ms step grid: %r" % t["header"])
    print("gateway: 50 IMU samples from the simulator's frames; truth on aras/sim/truth")


def main():
    with tempfile.TemporaryDirectory() as workdir:
        result, log, truth = test_deterministic(workdir)
        test_status_and_summary(result, log)
        test_canmatrix_decodes_the_truth(log, truth)
        test_bad_input(workdir)
        test_gateway_takes_the_frames(workdir)
    print("PASS")


if __name__ == "__main__":
    main()
