"""Every component killed in turn (SIGKILL) during the demo ride on the wall clock and restarted
half a second later, as systemd's Restart=on-failure with RestartSec=500ms would: the functions that
depend on the killed one are shown UNAVAILABLE by the HMI within 300 ms (the recorder and the
HMI itself have no dependants on the bus: the HMI's commands stop and resume), and within 2 s of
the restart every function is available again. The recorder, killed last and restarted into a
second file, received the simulator's clock without a gap through all the other kills, and the
vehicle state with exactly the two gaps of its producers' outages (gateway, fusion), each shorter
than the outage and the recovery together.

usage: faults_test.py BUILD_DIR CONFIG_DIR CHECK_MJS NODE_MODULES
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from aras_chain import COMPONENTS, Chain, all_available  # noqa: E402
from process_harness import check, print_last_words, wait_for_json  # noqa: E402

BUILD, CONFIG, CHECK, NODE_MODULES = sys.argv[1:5]
UNAVAILABLE_WITHIN = 0.3  # [s]
RESTART_DELAY = 0.5       # [s] RestartSec= of the units
RECOVERY_WITHIN = 2.0     # [s]


def decoded(recording, topic, with_values=False):
    """Log times [s] of `topic`'s messages in `recording`, by Foxglove's reader (with
    `with_values`: (log time, decoded message) pairs)."""
    # Beside node_modules, where Node resolves its imports; a name of its own (other tests copy
    # the checker too).
    checker = os.path.join(os.path.dirname(NODE_MODULES), "faults_check.mjs")
    shutil.copyfile(CHECK, checker)
    result = subprocess.run(["node", checker, recording, "--decode", topic], capture_output=True,
                            text=True, timeout=120)
    check(result.returncode == 0, "reading %s: %s" % (recording, result.stderr.strip()))
    messages = [json.loads(line) for line in result.stdout.splitlines()]
    times = [int(m["logTime"]) * 1e-9 for m in messages]
    return list(zip(times, [m["value"] for m in messages])) if with_values else times


def gaps(times, longer_than):
    """(start, end) of each pause between consecutive samples longer than `longer_than` [s]."""
    return [(a, b) for a, b in zip(times, times[1:]) if b - a > longer_than]


def unexplained(pauses, outages):
    """The pauses that do not fall within an outage (killed, restarted + recovery) [s]."""
    return [(a, b) for a, b in pauses
            if not any(start - 0.05 <= a and b <= end for start, end in outages)]


def when(start, end, outages):
    """A pause, placed after the last kill before it."""
    before = [(o[0], n) for n, o in outages.items() if o[0] <= start]
    killed, name = max(before) if before else (start, "first")
    return "%.2f s, %.2f s after the %s kill" % (end - start, start - killed, name)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        first, second = os.path.join(tmp, "first.mcap"), os.path.join(tmp, "second.mcap")
        chain = Chain(BUILD, CONFIG, "udp-multicast://239.74.163.32:43214", first)
        echo = chain.hmi_echo()
        running = {name: chain.start(name) for name, _ in COMPONENTS}
        sim = chain.simulator(44)
        report = []
        outages = {}  # name -> (killed, restarted + recovery) [Unix s, the recorder's log time]
        try:
            wait_for_json(echo, all_available, 12.0, "every function available")
            for name, dependants in COMPONENTS:
                time.sleep(0.5)
                echo.drain()  # a load blip shown before the kill is not its effect
                killed, killed_unix = time.monotonic(), time.time()
                running[name].signal(signal.SIGKILL)
                code = running[name].wait(5)
                check(code == -signal.SIGKILL, "%s was running until its kill: exit %d, %s" % (
                    name, code, " | ".join(running[name].stderr_lines[-3:])))
                if dependants:
                    shown, arrived = wait_for_json(
                        echo, lambda c: all(f in c["unavailable"] for f in dependants),
                        2.0, "%s unavailable after %s died" % (dependants, name))
                    lost = arrived - killed
                    check(lost <= UNAVAILABLE_WITHIN, "%s killed: %s UNAVAILABLE after %.0f ms "
                          "(\"%s\")" % (name, dependants, lost * 1e3, shown["reason"]))
                time.sleep(max(0.0, killed + RESTART_DELAY - time.monotonic()))
                restarted = time.monotonic()
                outages[name] = (killed_unix, time.time() + RECOVERY_WITHIN)
                running[name] = chain.start(name, second if name == "record" else first)
                _, arrived = wait_for_json(echo, all_available, 5.0,
                                           "every function available after %s restarted" % name)
                back = arrived - restarted
                check(back <= RECOVERY_WITHIN,
                      "%s restarted: every function available after %.2f s" % (name, back))
                report.append("%s: %s, back %.2f s" % (
                    name, "unavailable %.0f ms" % (lost * 1e3) if dependants else "no dependant",
                    back))
            code = sim.proc.wait(60)
            check(code == 0, "aras-ridesim exit %d: %s" % (code, sim.stderr_lines[-3:]))
        except AssertionError:
            print_last_words([sim, echo] + list(running.values()))
            raise
        finally:
            for process in [sim] + list(running.values())[::-1] + [echo]:
                process.stop()
        print("; ".join(report))

        recovered = os.path.join(tmp, "first_recovered.mcap")
        result = subprocess.run([chain.binary("record"), "--recover", first, "--output",
                                 recovered], capture_output=True, text=True)
        check(result.returncode == 0, "recovering the killed recorder's file: %s" % result.stderr)
        # The simulator's clock and truth: the streams no kill interrupts. The truth, written on
        # the simulated clock, still offers its DDS deadline, so the wall-clock recorder matches
        # it. The clock is received without a gap: every tick the simulator published, none
        # missing. When each arrived is a timing (a loaded machine delays it), reported below,
        # bound by nothing.
        truth = decoded(recovered, "aras/sim/truth")
        check(len(truth) > 300, "the simulator's truth recorded: %d samples" % len(truth))
        clock = decoded(recovered, "aras/clock", with_values=True)
        ticks = [t for t, _ in clock]
        check(len(ticks) > 300, "the clock recorded: %d samples" % len(ticks))
        numbers = [int(v["header"]["sequence_number"]) for _, v in clock]
        missing = [(a, b) for a, b in zip(numbers, numbers[1:]) if b != a + 1]
        check(not missing, "the clock without a gap through the kills: after tick a, tick b: %r"
              % missing[:5])
        state_gaps = gaps(decoded(recovered, "aras/state/vehicle"), 0.1)
        stray = unexplained(state_gaps, [outages["gateway"], outages["fusion"]])
        check(not stray, "the vehicle state paused only while gateway or fusion were down: %s" %
              ", ".join(when(a, b, outages) for a, b in stray))
        state_gaps = [b - a for a, b in state_gaps]
        check(len(decoded(second, "aras/clock")) > 100, "the restarted recorder records")
        print("recording: %d clock ticks, longest gap %.0f ms; %d truth samples; vehicle state "
              "gaps %s s" % (len(ticks), 1e3 * max(b - a for a, b in zip(ticks, ticks[1:])),
                             len(truth), ", ".join("%.2f" % g for g in state_gaps)))
    print("PASS")


if __name__ == "__main__":
    main()
