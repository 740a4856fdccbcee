"""The vehicle's systemd units, as installed.

1. deploy/systemd/ (the units for a /usr prefix, committed for review) is exactly what
   `aras-launch config/launch/vehicle.yaml --systemd` makes: units and launch file never drift.
2. The build installed into a staging root (DESTDIR): every unit passes `systemd-analyze verify
   --root=STAGE` without one message (an unknown key, a missing binary, a bad value), and
   `systemd-analyze security --offline=yes` rates each service below 3.0 ("OK"); the exposure
   of each is printed.

usage: systemd_units_test.py ARAS_LAUNCH SOURCE_DIR BUILD_DIR
"""
import filecmp
import os
import re
import shutil
import subprocess
import sys
import tempfile

MAX_EXPOSURE = 3.0


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    launch, source, build = sys.argv[1:4]
    analyze = shutil.which("systemd-analyze")
    if analyze is None:
        fail("systemd-analyze not found: deploy/aras setup installs systemd")
    with tempfile.TemporaryDirectory() as tmp:
        generated = os.path.join(tmp, "generated")
        subprocess.run([launch, os.path.join(source, "config/launch/vehicle.yaml"),
                        "--systemd", generated], check=True)
        committed = os.path.join(source, "deploy/systemd")
        names = sorted(os.listdir(generated))
        match, mismatch, missing = filecmp.cmpfiles(generated, committed, names, shallow=False)
        extra = sorted(n for n in os.listdir(committed)
                       if re.match(r"aras.*\.(service|target|preset)$", n) and n not in names)
        if mismatch or missing or extra:
            fail("deploy/systemd differs from config/launch/vehicle.yaml (changed: %s, missing: "
                 "%s, stale: %s); regenerate: build/components/launch/aras-launch "
                 "config/launch/vehicle.yaml --systemd deploy/systemd" % (mismatch, missing, extra))
        print("deploy/systemd: %d files as generated" % len(match))

        stage = os.path.join(tmp, "stage")
        subprocess.run(["cmake", "--install", build], check=True, stdout=subprocess.DEVNULL,
                       env=dict(os.environ, DESTDIR=stage))
        units = []
        for root, _, files in os.walk(stage):
            if root.endswith("lib/systemd/system"):
                units += [os.path.join(root, f) for f in files
                          if re.match(r"aras.*\.(service|target)$", f)]
        services = [u for u in units if u.endswith(".service")]
        if len(services) != len([n for n in names if n.endswith(".service")]):
            fail("installed %d services, generated %d" % (len(services), len(names) - 2))
        presets = [os.path.join(r, f) for r, _, fs in os.walk(stage) for f in fs
                   if r.endswith("lib/systemd/system-preset")]
        if not presets:
            fail("no preset installed under lib/systemd/system-preset")
        bad = False
        for unit in sorted(units):
            inside = "/" + os.path.relpath(unit, stage)
            # systemd 252 with --root fails on dependencies it cannot load from the stage
            # (network-online.target): --recursive-errors=no judges the unit itself.
            run = subprocess.run([analyze, "verify", "--root=" + stage, "--recursive-errors=no",
                                  inside], capture_output=True, text=True)
            messages = (run.stdout + run.stderr).strip()
            if run.returncode != 0 or messages:
                print("verify %s (exit %d):\n%s" % (inside, run.returncode, messages))
                bad = True
        if bad:
            fail("systemd-analyze verify found errors")
        print("systemd-analyze verify: %d units, no message" % len(units))
        for unit in sorted(services):
            inside = "/" + os.path.relpath(unit, stage)
            run = subprocess.run([analyze, "security", "--offline=yes", "--root=" + stage,
                                  inside], capture_output=True, text=True)
            found = re.search(r"Overall exposure level for \S+: ([0-9.]+)", run.stdout)
            if not found:
                fail("security %s: no exposure level (exit %d): %s" %
                     (inside, run.returncode, run.stderr.strip()))
            exposure = float(found.group(1))
            print("exposure %-28s %.1f" % (os.path.basename(unit), exposure))
            if exposure >= MAX_EXPOSURE:
                fail("%s: exposure %.1f, at least %.1f" % (inside, exposure, MAX_EXPOSURE))
    print("PASS")


if __name__ == "__main__":
    main()
