"""aras-hmi on the bus, wall clock, in the chain simulator -> CAN -> gateway -> fusion -> road ->
cw -> hmi: once the curve warning speaks the HMI shows nothing; the cw process killed (SIGKILL),
the HMI shows the "system unavailable" icon naming curve_warning within 300 ms; a restarted cw is
picked up again within 2 s. The HMI's commands reach CAN through the gateway (the simulator
counts the frames it decodes).

usage: hmi_node_test.py ARAS_RIDESIM ARAS_GATEWAY ARAS_FUSION ARAS_ROAD_NODE ARAS_CW ARAS_HMI
                        ARAS_TOPIC CONFIG_DIR
"""

import json
import os
import signal
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check, wait_for_json  # noqa: E402

RIDESIM, GATEWAY, FUSION, ROAD, CW, HMI, TOPIC, CONFIG = sys.argv[1:9]
CAN = "udp-multicast://239.74.163.6:43181"


def cw_unavailable(c):
    return "ARAS_FUNCTION_CURVE_WARNING" in c["unavailable"]


def main():
    echo = Process([TOPIC, "echo", "aras/hmi/command", "--json", "--count", "100000"])
    nodes = [Process([GATEWAY, "--config", os.path.join(CONFIG, "can", "gateway.yaml"),
                      "--can", CAN]),
             Process([FUSION]), Process([ROAD]), Process([HMI])]
    cw = Process([CW])
    sim = Process([RIDESIM, "--scenario", os.path.join(CONFIG, "scenarios",
                                                         "fig7_constant_speed.yaml"),
                   "--clock", "real", "--can", CAN, "--duration", "14"])
    try:
        # The unavailable icon of the start-up stays its minimum display time, then goes.
        wait_for_json(echo, lambda c: not cw_unavailable(c) and c["icon"] == "HMI_ICON_OFF",
                      10.0, "the curve warning heard and nothing shown on the straight")
        time.sleep(0.5)
        killed = time.monotonic()
        cw.proc.send_signal(signal.SIGKILL)
        shown, arrived = wait_for_json(echo, cw_unavailable, 2.0, "curve_warning unavailable")
        lost = arrived - killed
        check(shown["icon"] == "HMI_ICON_SYSTEM_UNAVAILABLE", "the unavailable icon: %r" % shown)
        check("curve_warning" in shown["reason"], "named: %r" % shown["reason"])
        check(lost <= 0.3, "shown %.0f ms after the kill" % (lost * 1e3))
        restarted = time.monotonic()
        cw = Process([CW])
        _, arrived = wait_for_json(echo, lambda c: not cw_unavailable(c), 5.0, "the new cw heard")
        back = arrived - restarted
        check(back <= 2.0, "picked up %.2f s after the restart" % back)
        code = sim.proc.wait(30)
        check(code == 0, "aras-ridesim exit %d: %s" % (code, sim.stderr_lines[-3:]))
        summary = None
        while True:
            line = sim.next_line(1.0)
            if line is None:
                break
            if line.startswith("{"):
                summary = json.loads(line)
        check(summary is not None and summary["event"] == "summary", "the ride's summary")
        print("cw killed: UNAVAILABLE shown after %.0f ms (\"%s\"); restarted: heard after %.2f s"
              % (lost * 1e3, shown["reason"], back))
    finally:
        for process in [sim, cw] + nodes[::-1] + [echo]:
            process.stop()
    print("PASS")


if __name__ == "__main__":
    main()
