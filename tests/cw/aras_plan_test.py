"""aras-plan as users' scripts drive it: one plan with --json, an --approach with its summary,
the human summary, and bad input.

usage: aras_plan_test.py ARAS_PLAN ROAD.xodr TUNNELS.xodr
(TUNNELS: esmini's tunnels road, whose outermost right lane has no width before s = 150 m)
"""

import json
import os
import resource
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check  # noqa: E402

ARRAYS = ["s", "t", "u", "ax", "jx", "omega_psi", "a_psi", "j_psi", "phi", "omega_phi", "n",
          "alpha", "kappa", "b_left", "b_right"]


def run(args):
    return subprocess.run(args, capture_output=True, text=True, timeout=120,
                          stdin=subprocess.DEVNULL)


def plan_untimed(args):
    """A behaviour run: solves to convergence whatever the machine's load (--untimed)."""
    return run(args + ["--untimed"])


def main(plan, road, tunnels):
    one = plan_untimed([plan, "--road", road, "--s0", "300", "--speed", "25", "--json"])
    check(one.returncode == 0, "plan failed: " + one.stderr)
    lines = one.stdout.splitlines()
    check(len(lines) == 1, "one JSON object on one line, got %d lines" % len(lines))
    p = json.loads(lines[0])
    check(p["status"] == "ok", "status %r" % p["status"])
    check(p["solve_ms"] > 0 and p["iterations"] > 0, "solver statistics")
    for key in ["ax_brake_max", "ax_accel_max", "ay_max", "ax_friction_max", "ay_friction_max"]:
        check(key in p["profile"], "profile." + key)
    check(p["profile"]["ay_max"] == 4.0 and p["profile"]["ax_friction_max"] == 8.0, "normal rider")
    check(p["vehicle"] == {"m": 270, "h": 0.64, "rho_x": 0.36, "R": 0.3, "r": 0.07, "I_W": 1.4,
                           "g": 9.81}, "vehicle: %r" % p["vehicle"])
    w = p["warning"]
    for key in ["level", "initial_jerk", "distance_to_curve", "time_to_curve",
                "recommended_accel", "risk_index", "reason"]:
        check(key in w, "warning." + key)
    check(w["level"] == "none", "100 m before the curve at 25 m/s: %r" % w)
    preview = p["preview"]
    sizes = {name: len(preview[name]) for name in ARRAYS}
    check(len(set(sizes.values())) == 1 and sizes["s"] >= 101, "equal arrays: %r" % sizes)
    check(abs(preview["s"][0] - 300.0) < 1e-9 and preview["t"][0] == 0.0, "s[0] = s0, t[0] = 0")
    check(abs(preview["u"][0] - 25.0) < 1e-9, "u[0] = speed")
    # The left curve ahead in ISO 8855: positive curvature and yaw rate, negative roll.
    k = max(range(sizes["s"]), key=lambda i: preview["kappa"][i])
    check(preview["kappa"][k] > 0.01 and preview["omega_psi"][k] > 0 and preview["phi"][k] < 0,
          "signs in the curve: kappa %g, omega_psi %g, phi %g"
          % (preview["kappa"][k], preview["omega_psi"][k], preview["phi"][k]))
    check(min(preview["u"]) < 17.0, "slows for the 60 m curve: %g" % min(preview["u"]))

    # Too fast, close to the curve: a warning.
    close = json.loads(plan_untimed([plan, "--road", road, "--s0", "350", "--speed", "25",
                                     "--json"]).stdout)
    check(close["warning"]["level"] in ("cautionary", "imminent"),
          "54 m before the curve at 25 m/s: %r" % close["warning"])
    check(close["warning"]["recommended_accel"] < 0, "advice to slow down")
    check(close["warning"]["reason"] != "",
          "every level carries its reason: %r" % close["warning"])

    # At the road's end there is no plan: unavailable, with the reason, and no arrays of zeros.
    end = run([plan, "--road", road, "--s0", "719", "--speed", "25", "--json"])
    check(end.returncode == 0, "road end: " + end.stderr)
    end = json.loads(end.stdout)
    check(end["status"] == "failed" and end["warning"]["level"] == "unavailable"
          and "road ahead" in end["warning"]["reason"], "road end: %r" % end["warning"])
    check(all(end["preview"][name] == [] for name in ARRAYS), "road end: empty preview arrays")
    table = run([plan, "--road", road, "--s0", "719", "--speed", "25"])
    check("unavailable" in table.stdout and "road ahead" in table.stdout,
          "road end, table: %r" % table.stdout)

    # The default lane is one a motorcycle fits in: on the tunnels road the outermost right lane
    # has no width before s = 150 m, so the next one is driven.
    tunnel = json.loads(plan_untimed([plan, "--road", tunnels, "--s0", "60", "--speed", "10",
                                      "--json"]).stdout)
    check(tunnel["status"] == "ok", "tunnels at s = 60: %r" % tunnel["warning"])
    lane = json.loads(plan_untimed([plan, "--road", tunnels, "--s0", "200", "--speed", "10",
                                    "--lane", "-1", "--json"]).stdout)
    check(lane["status"] == "ok", "--lane -1: %r" % lane["warning"])
    novice = json.loads(plan_untimed([plan, "--road", road, "--s0", "250", "--speed", "25",
                                      "--json", "--profile", "novice"]).stdout)
    check(novice["profile"]["ay_max"] == 3.0, "--profile novice")

    approach = plan_untimed([plan, "--road", road, "--s0", "300", "--speed", "25",
                             "--approach", "60", "--step", "5", "--json"])
    check(approach.returncode == 0, "approach failed: " + approach.stderr)
    lines = approach.stdout.splitlines()
    summary = json.loads(lines[-1])["summary"]
    check(summary["count"] == 13 and len(lines) == 14, "13 plans and a summary: %r" % summary)
    for block in ("solve_ms", "iterations"):
        check(set(summary[block]) == {"median", "p99", "max"}, "summary." + block)
    starts = [json.loads(line)["preview"]["s"][0] for line in lines[:-1]]
    check(all(abs(a - (300 + 5 * i)) < 1e-6 for i, a in enumerate(starts)), "starts %r" % starts)

    human = run([plan, "--road", road, "--s0", "300", "--speed", "25"])
    check(human.returncode == 0 and "warning" in human.stdout, "human summary: " + human.stdout)

    # A 64 KiB stack (ulimit -s 64) is enough: the planner's second-order AD variables live on
    # the heap (SIGSEGV in the PreviewPlanner constructor, before).
    def small_stack():
        resource.setrlimit(resource.RLIMIT_STACK, (64 << 10, 64 << 10))
    small = subprocess.run([plan, "--road", road, "--s0", "300", "--speed", "25", "--json",
                            "--untimed"],
                           capture_output=True, text=True, timeout=120, preexec_fn=small_stack)
    check(small.returncode == 0 and json.loads(small.stdout)["status"] == "ok",
          "ulimit -s 64: exit %d, %s" % (small.returncode, small.stderr[-200:]))

    # A map that parses but is no road (its lane section starts beyond the road's end): planned
    # "ok" and IMMINENT with lanes of zero width, exit 0, before.
    with open(road) as f:
        xodr = f.read()
    start = xodr.index("<laneSection")
    broken_map = tempfile.NamedTemporaryFile("w", suffix=".xodr", delete=False)
    broken_map.write(xodr[:start] + xodr[start:].replace('s="0', 's="99999', 1))
    broken_map.close()
    bad = {
        "a lane section beyond the road's end": ["--road", broken_map.name, "--s0", "0", "--speed",
                                                 "20"],
        "unknown road id": ["--road", road, "--road-id", "42", "--s0", "0", "--speed", "20"],
        "s0 off the road": ["--road", road, "--s0", "9999", "--speed", "20"],
        "negative speed": ["--road", road, "--s0", "0", "--speed", "-3"],
        "not a number": ["--road", road, "--s0", "abc", "--speed", "20"],
        "unreadable file": ["--road", "/nonexistent.xodr", "--s0", "0", "--speed", "20"],
        "missing speed": ["--road", road, "--s0", "0"],
        "unknown profile": ["--road", road, "--s0", "0", "--speed", "20", "--profile", "reckless"],
        "unknown solver": ["--road", road, "--s0", "0", "--speed", "20", "--solver", "osqp"],
        "unknown road": ["--road", road, "--road-id", "999", "--s0", "0", "--speed", "20"],
        # One argument must not ask for unbounded work (std::length_error, exit 134, before).
        "speed 1e300": ["--road", road, "--s0", "0", "--speed", "1e300"],
        "speed above the planner's range": ["--road", road, "--s0", "0", "--speed", "120"],
        "1e18 plans": ["--road", road, "--s0", "0", "--speed", "20", "--approach", "1e9",
                       "--step", "1e-9"],
        "1e6 plans": ["--road", road, "--s0", "0", "--speed", "20", "--approach", "1e5",
                      "--step", "0.1"],
        # An impossible initial state is refused, not a 1 s failing solve.
        "offset 50 m": ["--road", road, "--s0", "100", "--speed", "20", "--n", "50"],
        "heading 3 rad": ["--road", road, "--s0", "100", "--speed", "20", "--alpha", "3"],
        "roll 2 rad": ["--road", road, "--s0", "100", "--speed", "20", "--roll", "2"],
        "a_x 20 m/s^2": ["--road", road, "--s0", "100", "--speed", "20", "--ax", "20"],
        "yaw rate 3 rad/s": ["--road", road, "--s0", "100", "--speed", "20", "--yaw-rate", "3"],
        "no such lane": ["--road", road, "--s0", "100", "--speed", "20", "--lane", "7"],
        "a lane of no width": ["--road", tunnels, "--s0", "60", "--speed", "10", "--lane", "-2"],
    }
    for what, args in bad.items():
        result = run([plan] + args)
        check(result.returncode == 2, "%s: exit %d, expected 2" % (what, result.returncode))
        check(result.stderr.startswith("aras-plan: ") and result.stdout == ""
              and len(result.stderr.splitlines()) == 1,
              "%s: one line, no usage: %r" % (what, result.stderr))
    os.unlink(broken_map.name)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
    print("aras-plan: passed")
