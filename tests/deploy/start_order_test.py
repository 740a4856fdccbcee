"""Start order, a component that never starts, and a silent CAN bus, on the wall clock with the
simulator riding the demo in real time (a ride of its own for each start):
- each component of the chain started last once: without it, the HMI shows exactly the
  functions that depend on it UNAVAILABLE once the others are up, and those all along for 3 s
  more (the chain runs without it, no process fails); within 5 s of its start every function
  is available;
- the CAN bus goes silent (the simulator killed): the gateway's health names the overdue
  messages and the HMI shows every function UNAVAILABLE within 1 s (about 30 ms).

usage: start_order_test.py BUILD_DIR CONFIG_DIR
"""

import os
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from aras_chain import COMPONENTS, FUNCTIONS, Chain, all_available  # noqa: E402
from process_harness import (Process, check, next_json, print_last_words,  # noqa: E402
                             wait_for_json)

BUILD, CONFIG = sys.argv[1:3]
MISSING_FOR = 3.0         # [s] how long the last component stays unstarted
UP_WITHIN = 5.0           # [s] after it starts (no bound asked; 0.1-1 s idle, 2 s seen under load)
# [s] after the CAN bus goes silent: no bound is asked (about 30 ms measured on an idle machine,
# 0.5 s with a second suite running beside this one)
UNAVAILABLE_WITHIN = 1.0


def commands_for(echo, within):
    """The HMI commands of the next `within` seconds."""
    out, deadline = [], time.monotonic() + within
    while True:
        command, _ = next_json(echo, deadline)
        if command is None:
            return out
        out.append(command)


def missing(command):
    return sorted(f for f in FUNCTIONS if f in command["unavailable"])


def main():
    chain = Chain(BUILD, CONFIG, "udp-multicast://239.74.163.33:43216")
    echo = chain.hmi_echo()
    health = Process([chain.binary("topic"), "echo", "aras/health", "--json", "--count",
                      "1000000"], name="health echo")
    sim = None
    running = {}
    report = []
    try:
        for last, dependants in COMPONENTS:
            sim = chain.simulator(30)  # a ride of its own for each start: the CAN bus live
            for name, _ in COMPONENTS:
                if name != last:
                    running[name] = chain.start(name)
            if last != "hmi":
                # The others up (however long their start takes under load), then its dependants
                # unavailable all along while it stays missing.
                wait_for_json(echo, lambda c: missing(c) == sorted(dependants), 15.0,
                              "exactly %s unavailable without %s" % (dependants, last))
                shown = commands_for(echo, MISSING_FOR)
                check(shown and all(set(dependants) <= set(missing(c)) for c in shown),
                      "without %s the HMI shows %s unavailable"
                      % (last, missing(shown[-1]) if shown else "nothing"))
            else:
                time.sleep(MISSING_FOR)
            for name, process in running.items():
                check(process.proc.poll() is None, "%s runs without %s" % (name, last))
            started = time.monotonic()
            running[last] = chain.start(last)
            _, arrived = wait_for_json(echo, all_available, 10.0,
                                       "every function available once %s started" % last)
            up = arrived - started
            check(up <= UP_WITHIN, "%s started last: every function available after %.2f s"
                  % (last, up))
            report.append("%s last: %s, up %.2f s" % (
                last, "without it " + (", ".join(d.replace("ARAS_FUNCTION_", "").lower()
                                                  for d in dependants) or "nothing") +
                " unavailable" if last != "hmi" else "no HMI to show it", up))
            for process in [sim] + list(running.values())[::-1]:
                process.stop()
            running.clear()

        sim = chain.simulator(30)
        for name, _ in COMPONENTS:
            running[name] = chain.start(name)
        wait_for_json(echo, all_available, 10.0, "every function available before the silence")
        echo.drain()  # what the HMI said before the silence has no say
        silenced = time.monotonic()
        sim.signal(signal.SIGKILL)
        shown, arrived = wait_for_json(
            echo, lambda c: all(f in c["unavailable"] for f in FUNCTIONS), 2.0,
            "every function unavailable with the CAN bus silent")
        lost = arrived - silenced
        check(lost <= UNAVAILABLE_WITHIN,
              "CAN silent: every function UNAVAILABLE after %.0f ms" % (lost * 1e3))
        gateway, _ = wait_for_json(
            health, lambda h: h.get("component_name") == "gateway"
            and h.get("state") == "HEALTH_STATE_DEGRADED", 3.0, "the gateway's health degraded")
        check("IMU" in gateway["reason"], "the gateway names the overdue messages: %r"
              % gateway["reason"])
        report.append("CAN silent: every function unavailable after %.0f ms, gateway: \"%s\""
                      % (lost * 1e3, gateway["reason"]))
    except AssertionError:
        print_last_words([p for p in [sim] if p] + list(running.values()))
        raise
    finally:
        for process in [p for p in [sim] if p] + list(running.values())[::-1] + [health, echo]:
            process.stop()
    print("; ".join(report))
    print("PASS")


if __name__ == "__main__":
    main()
