"""The soak: the demo's whole chain (config/launch/demo.yaml: simulator, gateway, fusion, road,
the three warning functions, HMI, recorder, monitor) in lockstep, as fast as it runs, on a long
road of S-bends (written here: straights, clothoids and 150 m arcs, left and right in turn) for
DURATION simulated seconds, each process's resident memory (VmRSS) read every few seconds. Flat
RSS: after the warm-up (the first WARMUP of the run), no process may grow by more than
LIMIT_MB. Prints one line per process: RSS at the warm-up's end, at the end, its maximum and
its slope over the rest of the run.

The suite runs a short version (`deploy.soak_short_keeps_every_process_rss_flat`, 120 s
simulated); by hand, the hour:
    deploy/netns-run /usr/bin/python3 tests/deploy/soak.py build 3600

usage: soak.py BUILD_DIR DURATION [LIMIT_MB [CSV]]   (CSV: every reading, wall time, process, MB)
"""

import math
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check, die_with_parent, launch_bins  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
CONFIG = os.path.join(ROOT, "config")
BUILD = os.path.abspath(sys.argv[1])
DURATION = float(sys.argv[2])  # [s] simulated
LIMIT_MB = float(sys.argv[3]) if len(sys.argv) > 3 else 8.0  # growth after the warm-up [MB]
CSV = sys.argv[4] if len(sys.argv) > 4 else None
WARMUP = 0.3          # of the run's wall time: every code path taken, every pool at its size
PERIOD = 2.0          # [s] wall, between two readings
SPEED = 25.0          # [m/s] the rider's set speed
CURVATURE = 1.0 / 150.0  # [1/m]
# One S: straight, clothoid in, arc, clothoid out, then the same bending the other way [m].
STRAIGHT, CLOTHOID, ARC = 200.0, 50.0, 150.0


def clothoid_end(x, y, hdg, k0, k1, length, steps=2000):
    """Where a curvature ramp k0 -> k1 over `length` ends (midpoint rule, error ~1e-7 m)."""
    ds = length / steps
    for i in range(steps):
        s = (i + 0.5) * ds
        h = hdg + k0 * s + (k1 - k0) * s * s / (2 * length)
        x += math.cos(h) * ds
        y += math.sin(h) * ds
    return x, y, hdg + (k0 + k1) / 2 * length


def s_bends(length):
    """planView <geometry> elements of `length` metres of S-bends, and the road's length."""
    pieces, x, y, hdg, s = [], 0.0, 0.0, 0.0, 0.0
    sign = 1.0
    while s < length:
        k = sign * CURVATURE
        for kind, ramp, size in (("line", (0, 0), STRAIGHT), ("spiral", (0, k), CLOTHOID),
                                 ("arc", (k, k), ARC), ("spiral", (k, 0), CLOTHOID)):
            if kind == "line":
                body = "<line/>"
                end = (x + math.cos(hdg) * size, y + math.sin(hdg) * size, hdg)
            elif kind == "arc":
                body = f'<arc curvature="{k!r}"/>'
                end = (x + (math.sin(hdg + k * size) - math.sin(hdg)) / k,
                       y - (math.cos(hdg + k * size) - math.cos(hdg)) / k, hdg + k * size)
            else:
                body = f'<spiral curvStart="{ramp[0]!r}" curvEnd="{ramp[1]!r}"/>'
                end = clothoid_end(x, y, hdg, ramp[0], ramp[1], size)
            pieces.append(f'<geometry s="{s!r}" x="{x!r}" y="{y!r}" hdg="{hdg!r}" '
                          f'length="{size!r}">{body}</geometry>')
            x, y, hdg = end
            s += size
        sign = -sign
    return "\n        ".join(pieces), s


def write_ride(directory):
    """The road and the scenario riding it, into `directory`; the scenario's path."""
    geometry, length = s_bends(SPEED * DURATION * 1.2 + 1000.0)
    lane = ('<lane id="{id}" type="driving" level="false"><link/>'
            '<width sOffset="0" a="3.5" b="0" c="0" d="0"/></lane>')
    road = f"""<?xml version="1.0" standalone="yes"?>
<!-- Written by tests/deploy/soak.py: S-bends for the soak, as long as its ride. -->
<OpenDRIVE>
  <header revMajor="1" revMinor="4" name="soak">
    <geoReference><![CDATA[+proj=tmerc +lat_0=45.4064 +lon_0=11.8768 +ellps=WGS84 +units=m]]>
    </geoReference>
  </header>
  <road name="soak" length="{length!r}" id="1" junction="-1">
    <link/>
    <type s="0.0" type="rural"><speed max="90" unit="km/h"/></type>
    <planView>
        {geometry}
    </planView>
    <lanes>
      <laneSection s="0.0">
        <left>{lane.format(id=1)}</left>
        <center><lane id="0" type="driving" level="false"><link/></lane></center>
        <right>{lane.format(id=-1)}</right>
      </laneSection>
    </lanes>
  </road>
</OpenDRIVE>
"""
    with open(os.path.join(directory, "soak.xodr"), "w") as f:
        f.write(road)
    scenario = os.path.join(directory, "soak.yaml")
    with open(scenario, "w") as f:
        f.write(f"""# Written by tests/deploy/soak.py.
road: soak.xodr
start: {{road: "1", lane: -1, s: 0.0, speed: {SPEED}}}
rider: {os.path.join(CONFIG, "scenarios", "riders", "reactive.yaml")}
hmi: true
seed: 7
end: {{time: {DURATION}, distance: {SPEED * DURATION * 1.2 + 500.0}}}  # the route that long
""")
    return scenario


def children(pid):
    """{pid: program name} of a process's children."""
    out = {}
    for entry in os.listdir("/proc"):
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            if entry.isdigit() and int(fields[1]) == pid:
                out[int(entry)] = open(f"/proc/{entry}/comm").read().strip()
        except (OSError, IndexError):
            continue
    return out


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def slope_mb_per_hour(samples):
    """Least-squares slope of (wall time [s], RSS [MB]) samples [MB/h]."""
    n = len(samples)
    if n < 2:
        return 0.0
    mt = sum(t for t, _ in samples) / n
    mr = sum(r for _, r in samples) / n
    var = sum((t - mt) ** 2 for t, _ in samples)
    return 3600.0 * sum((t - mt) * (r - mr) for t, r in samples) / var if var > 0 else 0.0


def main():
    with tempfile.TemporaryDirectory(prefix="aras-soak-") as tmp:
        scenario = write_ride(tmp)
        launcher = subprocess.Popen(
            [os.path.join(BUILD, "components", "launch", "aras-launch"),
             os.path.join(CONFIG, "launch", "demo.yaml"), "--log-dir", os.path.join(tmp, "logs"),
             "--set", "scenario=" + scenario, "--set", "map=" + os.path.join(tmp, "soak.xodr"),
             "--set", "recording=" + os.path.join(tmp, "soak.mcap"),
             "--set", "can=udp-multicast://239.74.163.35:43217"] + launch_bins(BUILD),
            stdout=subprocess.DEVNULL, stderr=open(os.path.join(tmp, "launch.err"), "w"),
            preexec_fn=die_with_parent)
        start = time.monotonic()
        readings = {}  # program -> [(wall [s], RSS [MB])]
        while launcher.poll() is None:
            now = time.monotonic() - start
            for pid, name in children(launcher.pid).items():
                rss = rss_mb(pid)
                if rss is not None:
                    readings.setdefault(name, []).append((now, rss))
            time.sleep(PERIOD)
        wall = time.monotonic() - start
        if launcher.returncode != 0:
            logs = os.path.join(tmp, "logs")
            for name in sorted(os.listdir(logs)):
                text = open(os.path.join(logs, name)).read()
                waits = [line for line in text.splitlines() if "lockstep" in line]
                print(f"--- {name}:\n" + "\n".join(waits[-5:] + [text[-800:]]))
        check(launcher.returncode == 0, f"aras-launch exit {launcher.returncode}: "
              + open(os.path.join(tmp, "launch.err")).read()[-1500:])
        summary = open(os.path.join(tmp, "logs", "ridesim.log")).read()
        check('"ended":"time reached' in summary,
              "the ride did not last its time: " + summary[-600:])
        mcap_mb = os.path.getsize(os.path.join(tmp, "soak.mcap")) / 1e6
    print(f"soak: {DURATION:.0f} s simulated in {wall:.0f} s wall ({DURATION / wall:.1f}x real "
          f"time), {len(readings)} processes, RSS every {PERIOD:.0f} s; recording {mcap_mb:.0f} MB")
    print(f"{'process':<18}{'warm [MB]':>10}{'end [MB]':>10}{'max [MB]':>10}"
          f"{'growth [MB]':>13}{'slope [MB/h]':>14}")
    if CSV:
        with open(CSV, "w") as f:
            f.write("wall_s,process,rss_mb\n")
            for name, samples in sorted(readings.items()):
                f.writelines(f"{t:.1f},{name},{r:.2f}\n" for t, r in samples)
    grew = []
    for name, samples in sorted(readings.items()):
        after = [(t, r) for t, r in samples if t >= WARMUP * wall]
        if len(after) < 2:
            continue
        warm, end = after[0][1], after[-1][1]
        peak = max(r for _, r in after)
        growth = peak - warm
        print(f"{name:<18}{warm:>10.1f}{end:>10.1f}{peak:>10.1f}{growth:>13.1f}"
              f"{slope_mb_per_hour(after):>14.1f}")
        if growth > LIMIT_MB:
            grew.append(f"{name} {warm:.1f} -> {peak:.1f} MB")
    check(not grew, f"RSS grew by more than {LIMIT_MB} MB after the warm-up: {grew}")
    print("soak: passed")


if __name__ == "__main__":
    main()
