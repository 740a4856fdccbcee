"""aras-road info / sample / ahead as scripts use them, and its bad-argument errors.

usage: aras_road_test.py ARAS_ROAD ROADS_DIR
"""

import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check  # noqa: E402


def run(args):
    return subprocess.run(args, capture_output=True, text=True, timeout=60,
                          stdin=subprocess.DEVNULL)


def rows(text):
    lines = [line for line in text.splitlines() if not line.startswith("#")]
    header = lines[0].split(",")
    return header, [dict(zip(header, line.split(","))) for line in lines[1:]]


def one_road(geometries, length, link=""):
    """OpenDRIVE text of road 1, `length` metres of the planView `geometries`, one lane."""
    return ('<?xml version="1.0"?><OpenDRIVE><header revMajor="1" revMinor="4"/>'
            '<road length="%s" id="1" junction="-1">%s<planView>%s</planView><lanes>'
            '<laneSection s="0"><right><lane id="-1" type="driving"><width sOffset="0" a="3.5" '
            'b="0" c="0" d="0"/></lane></right></laneSection></lanes></road></OpenDRIVE>'
            % (length, link, geometries))


def check_map_faults(tool, directory):
    """A planView gap is refused in one line naming road and s (exit 2); a link to a junction
    that is not in the file (as SUMO's netconvert writes them) is one warning and the map used."""
    gap = os.path.join(directory, "gap.xodr")
    with open(gap, "w") as out:
        # The 40 m clothoid from s = 120 shortened to length 0: the arc after it starts 40 m on.
        out.write(one_road(
            '<geometry s="0" x="0" y="0" hdg="0" length="120"><line/></geometry>'
            '<geometry s="120" x="120" y="0" hdg="0" length="0">'
            '<spiral curvStart="0" curvEnd="0.02"/></geometry>'
            '<geometry s="160" x="159.3647" y="5.2727" hdg="0.4" length="40">'
            '<arc curvature="0.02"/></geometry>', 200))
    result = run([tool, "info", "--xodr", gap])
    check(result.returncode == 2, "gap: exit %d" % result.returncode)
    check(result.stderr == "aras-road: %s: road 1: planView gap of 40 m at s = 120 m: the next "
          "geometry starts at s = 160 m\n" % gap, "gap: %r" % result.stderr)

    dangling = os.path.join(directory, "dangling.xodr")
    with open(dangling, "w") as out:
        out.write(one_road('<geometry s="0" x="0" y="0" hdg="0" length="100"><line/></geometry>',
                           100, '<link><predecessor elementType="junction" elementId="1"/></link>'))
    result = run([tool, "info", "--xodr", dangling])
    check(result.returncode == 0 and "roads: 1," in result.stdout, "dangling: %r" % result.stderr)
    check(result.stderr == "aras-road: warning: %s: road 1: predecessor junction '1' does not "
          "exist; the link is left out\n" % dangling, "dangling: %r" % result.stderr)


def main(tool, roads):
    curves = os.path.join(roads, "esmini_curves.xodr")
    town = os.path.join(roads, "carla_Town07.xodr")

    info = run([tool, "info", "--xodr", town])
    check(info.returncode == 0, info.stderr)
    check("roads: 234" in info.stdout and "junctions: 31" in info.stdout, info.stdout[:300])
    check("min radius:" in info.stdout and "speed limits:" in info.stdout, "info fields")

    sample = run([tool, "sample", "--xodr", curves, "--step", "100"])
    header, data = rows(sample.stdout)
    check(header == ["road_id", "s", "x", "y", "hdg", "kappa", "b_left", "b_right",
                     "speed_limit"], "sample header %r" % header)
    check([float(r["s"]) for r in data][-2:] == [1100.0, 1154.3994752564138] or
          abs(float(data[-1]["s"]) - 1154.399475) < 1e-5, "ends at the road's end: %r" % data[-1])
    check(float(data[0]["s"]) == 0.0 and float(data[1]["s"]) == 100.0, "s = 0, M, 2M, ...")
    check(all(-math.pi < float(r["hdg"]) <= math.pi for r in data), "hdg wrapped")
    check(data[0]["speed_limit"] == "nan", "no speed limit in the file: nan")
    check(abs(float(data[2]["kappa"]) - 0.007) < 1e-9, "kappa of the first arc")

    lane = run([tool, "sample", "--xodr", curves, "--step", "50", "--lane", "-1"])
    _, lane_rows = rows(lane.stdout)
    check(lane.returncode == 0 and float(lane_rows[0]["b_left"]) > 0 >
          float(lane_rows[0]["b_right"]), "lane borders around its centre")

    ahead = run([tool, "ahead", "--xodr", curves, "--road", "1", "--s", "0", "--length", "100",
                 "--step", "5"])
    check(ahead.returncode == 0, ahead.stderr)
    header, data = rows(ahead.stdout)
    check(header == ["distance", "road_id", "lane_id", "s", "kappa", "b_left", "b_right",
                     "speed_limit"], "ahead header %r" % header)
    check(len(data) == 21 and float(data[-1]["distance"]) == 100.0, "21 samples to 100 m")
    last = ahead.stdout.strip().splitlines()[-1]
    check(last.startswith("# next_curve_start="), "last line: %r" % last)
    check(abs(float(last.split("=")[1]) - 65.0) < 5.1, "curve starts near 65 m: %r" % last)

    junction = run([tool, "ahead", "--xodr", town, "--road", "0", "--s", "0", "--length", "300",
                    "--step", "2"])
    check(junction.returncode == 0, junction.stderr)
    _, data = rows(junction.stdout)
    check(len({r["road_id"] for r in data}) >= 2, "follows successor roads")

    for bad in (["info"], ["sample", "--xodr", curves], ["sample", "--xodr", curves, "--step", "x"],
                ["ahead", "--xodr", curves, "--road", "9", "--s", "0", "--length", "10",
                 "--step", "1"],
                ["ahead", "--xodr", curves, "--road", "1", "--s", "5000", "--length", "10",
                 "--step", "1"],
                ["frob"], ["info", "--xodr", "/nonexistent.xodr"],
                ["info", "--xodr", "/tmp"], ["info", "--xodr", "/dev/null"],
                # Unbounded work from one argument (std::length_error or ~300 MB/s before).
                ["ahead", "--xodr", curves, "--road", "1", "--s", "0", "--length", "1e12",
                 "--step", "1"],
                ["sample", "--xodr", curves, "--step", "1e-6"]):
        result = run([tool] + bad)
        check(result.returncode == 2, "%r: exit %d" % (bad, result.returncode))
        check(result.stderr.startswith("aras-road: ") and len(result.stderr.splitlines()) == 1,
              "%r: %r" % (bad, result.stderr))

    with tempfile.TemporaryDirectory() as directory:
        check_map_faults(tool, directory)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
    print("aras-road: passed")
