"""aras-eval on the demo's logs: the demo ridden twice, HMI off (the unwarned baseline) and HMI
"effective", each recorded by aras-record and evaluated by the demo itself; then both logs
together. The figures are drawn (PNG, SVG), the tables agree with what the monitor counted on
the bus, and Fig. 10 shows what the paper's shows: with the HMI on, the rider's mean throttle
and longitudinal acceleration after the warning onset are lower than without it. Bad input is
refused in one line; a log cut short is evaluated up to where it ends.

usage: eval_demo_test.py DEMO_SH BUILD_DIR
"""

import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check, die_with_parent  # noqa: E402

DEMO, BUILD = sys.argv[1:3]
EVAL = os.path.join(BUILD, "components", "eval", "aras-eval")
FIGURES = ("fig6_preview_manoeuvre", "fig6_gg_diagram", "fig7_speed_plans",
           "fig10_rider_response")


def ride(hmi, logs, can):
    result = subprocess.run([DEMO, "--hmi", hmi, "--log-dir", logs, "--can", can],
                            capture_output=True, text=True, timeout=900,
                            preexec_fn=die_with_parent, env=dict(os.environ, ARAS_BUILD_DIR=BUILD))
    check(result.returncode == 0, "demo --hmi %s: exit %d: %s" % (hmi, result.returncode,
                                                                  result.stderr[-2000:]))
    out = result.stdout
    # The demo evaluates its own ride and names the report and the figures.
    check(("report: %s/eval/report.md" % logs) in out, "the demo names its report: " + out[-1500:])
    for name in FIGURES:
        check(("figure: %s/eval/%s.png" % (logs, name)) in out, "the demo names " + name)
    monitor = {f: int(n) for f, n in re.findall(r"^warnings, (\w+): (\d+)$", out, re.M)}
    plans = re.search(r"^planner: (\d+) preview manoeuvres", out, re.M)
    check(plans is not None, "the monitor's planner line")
    return os.path.join(logs, "ride.mcap"), monitor, int(plans.group(1))


def table(directory, name):
    with open(os.path.join(directory, name), newline="") as f:
        return list(csv.DictReader(f))


def evaluate(logs, out):
    result = subprocess.run([EVAL] + logs + ["--output", out], capture_output=True, text=True,
                            timeout=300)
    check(result.returncode == 0, "aras-eval: exit %d: %s" % (result.returncode, result.stderr))
    return result


def check_figures(directory):
    for name in FIGURES:
        png = os.path.join(directory, name + ".png")
        check(open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", png + " is a PNG")
        svg = ElementTree.parse(os.path.join(directory, name + ".svg")).getroot()
        check(svg.tag.endswith("svg") and len(list(svg.iter())) > 50, name + ".svg draws")


def main():
    with tempfile.TemporaryDirectory() as tmp:
        # Buses of their own: the other demo tests may ride at the same time.
        off, monitor_off, plans_off = ride("off", os.path.join(tmp, "off"),
                                           "udp-multicast://239.74.163.26:43206")
        on, monitor_on, plans_on = ride("effective", os.path.join(tmp, "on"),
                                        "udp-multicast://239.74.163.27:43207")
        out = os.path.join(tmp, "eval")
        result = evaluate([off, on], out)
        check_figures(out)

        # The tables agree with what the monitor counted on the bus.
        warnings = table(out, "warnings.csv")
        for log, monitor in ((off, monitor_off), (on, monitor_on)):
            for function, count in monitor.items():
                rows = [w for w in warnings if w["log"] == log and w["function"] == function]
                check(len(rows) == count, "%s %s: %d warnings, the monitor saw %d"
                      % (log, function, len(rows), count))
        solver = {r["log"]: r for r in table(out, "solver.csv")}
        for log, plans in ((off, plans_off), (on, plans_on)):
            check(abs(int(solver[log]["plans"]) - plans) <= 2,
                  "%s: %s plans, the monitor saw %d" % (log, solver[log]["plans"], plans))
            check(int(solver[log]["ok"]) > 0.8 * plans, "most plans solved: %s" % solver[log])

        # Against the truth: every curve warning judged; without the HMI the rider takes a
        # curve beyond the envelope, and with it takes that curve slower.
        cw = [w for w in warnings if w["function"] == "curve_warning"]
        check(cw and all(w["need"] in ("needed", "not needed", "not judged") for w in cw),
              "curve warnings judged: %s" % [w["need"] for w in cw])
        # One warning per curve: a warning that goes on inside its curve is no new onset.
        for log in (off, on):
            judged = [w for w in cw if w["log"] == log and w["need"] != "not judged"]
            check(len(judged) >= 1, "%s: %d curve warnings judged" % (log, len(judged)))
        check(any(w["need"] == "needed" and w["verdict"] == "in time" and
                  float(w["braking_point_lead"]) >= 1.0 for w in cw if w["log"] == off),
              "a needed warning of the unwarned ride, in time before the braking point: %s"
              % [(w["verdict"], w["braking_point_lead"]) for w in cw if w["log"] == off])
        check(result.stdout.count("Curve warnings: ") == 2,
              "the tool says each log's verdicts: " + result.stdout)
        curves = table(out, "curves.csv")
        by_log = {log: [c for c in curves if c["log"] == log] for log in (off, on)}
        check(len(by_log[off]) >= 3 and len(by_log[on]) >= 3, "the S-bends' curves")
        check(any(c["beyond_envelope"] == "1" for c in by_log[off]),
              "the unwarned rider beyond the envelope: %s" % by_log[off])
        worst = max(range(3), key=lambda i: float(by_log[off][i]["max_lateral_use"]))
        check(float(by_log[on][worst]["max_lateral_use"]) <
              float(by_log[off][worst]["max_lateral_use"]) - 0.2,
              "warned, the rider takes curve %d slower" % (worst + 1))
        deadlines = table(out, "deadlines.csv")
        check(any(d["component"] == "cw" and d["topic"] == "aras/state/vehicle" and
                  int(d["samples"]) > 1000 for d in deadlines), "cw's subscriptions")

        # Fig. 10: the rider's response per setup.
        response = table(out, "fig10_rider_response.csv")
        after = {}
        for setup in ("off", "effective"):
            rows = [r for r in response if r["setup"] == setup]
            check(rows and int(rows[0]["events"]) >= 1, "Fig. 10 onsets of '%s'" % setup)
            window = [r for r in rows if float(r["time"]) >= 0.5]
            after[setup] = (sum(float(r["accel_mean"]) for r in window) / len(window),
                            sum(float(r["throttle_mean"]) for r in window) / len(window))
        check(after["effective"][0] < after["off"][0] - 0.3,
              "mean acceleration after onset lower with the HMI on: %s" % after)
        check(after["effective"][1] < after["off"][1],
              "mean throttle after onset lower with the HMI on: %s" % after)
        check(re.search(r"Fig. 10, effective: \d+ onsets, .* acceleration -\d", result.stdout),
              "the tool prints Fig. 10's means: " + result.stdout)
        report = open(os.path.join(out, "report.md")).read()
        for text in ("## Fig. 10", "| off |", "| effective |", "### Curves (truth)",
                     "### Preview planner", "### Deadline misses", "- fig10_rider_response.svg"):
            check(text in report, "report.md has '%s'" % text)

        # Bad input: one line, exit 2.
        not_mcap = os.path.join(tmp, "not.mcap")
        open(not_mcap, "w").write("hello\n")
        for args, words in (([not_mcap], "not.mcap: not an MCAP file"),
                            ([os.path.join(tmp, "none.mcap")], "none.mcap: cannot open"),
                            ([off, "--set", "figures.onset=0"], "figures.onset")):
            r = subprocess.run([EVAL] + args + ["--output", os.path.join(tmp, "bad")],
                               capture_output=True, text=True, timeout=60)
            check(r.returncode == 2 and words in r.stderr and r.stderr.count("\n") == 1,
                  "%s: exit %d, %r" % (args, r.returncode, r.stderr))
        # A log cut short (the recorder killed): evaluated up to where it ends, and said so.
        cut = os.path.join(tmp, "cut.mcap")
        shutil.copyfile(off, cut)
        os.truncate(cut, os.path.getsize(off) * 6 // 10)
        r = subprocess.run([EVAL, cut, "--output", os.path.join(tmp, "cut"), "--no-plots"],
                           capture_output=True, text=True, timeout=60)
        check(r.returncode == 0 and "ends early" in r.stderr, "cut log: %d %r"
              % (r.returncode, r.stderr))
        check("the log ends early" in open(os.path.join(tmp, "cut", "report.md")).read(),
              "the report says the log was cut")
        print(result.stdout)
    print("PASS")


if __name__ == "__main__":
    main()
