"""The chain across two ECUs: two network namespaces joined by a veth pair, the same binaries on
each, DDS over UDPv4 on the veth only, with the shipped multi-ECU participant profile
(config/dds/vehicle_participant.xml: its documentation addresses given to the veth ends). ECU A runs the simulator, the gateway
and fusion; ECU B the digital road, the curve warning and the HMI. Cutting the link (ip link set
down) makes the HMI show the curve warning UNAVAILABLE within 300 ms; restoring it brings the
curve warning back within 2 s, after the participants had lost each other.

Each ECU's network namespace is held by a process of the test's, and goes with it.
usage: multi_ecu_test.py ARAS_RIDESIM ARAS_GATEWAY ARAS_FUSION ARAS_ROAD_NODE ARAS_CW ARAS_HMI
                         ARAS_TOPIC CONFIG_DIR
"""

import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import (Process, check, die_with_parent, print_last_words,  # noqa: E402
                             wait_for_json)

RIDESIM, GATEWAY, FUSION, ROAD, CW, HMI, TOPIC, CONFIG = sys.argv[1:9]
CAN = "udp-multicast://239.74.163.31:43212"  # on ECU A's loopback only
ADDRESS = {"a": "192.0.2.10", "b": "192.0.2.11"}  # the template's, inside these namespaces
VETH = {host: "veth-%s-%s" % (host, str(os.getpid())[-6:]) for host in ADDRESS}
HOLDERS = {}  # host -> the process holding its network namespace


def inside(host):
    """The command prefix that runs in ECU `host`'s network namespace (nsenter: nothing but the
    network namespace changes, so it works in a chroot too, where `ip netns` cannot remount)."""
    return ["nsenter", "--net=/proc/%d/ns/net" % HOLDERS[host].pid]


def ip(host, *args):
    subprocess.run((inside(host) if host else []) + ["ip"] + list(args), check=True)


def make_hosts():
    own = os.readlink("/proc/self/ns/net")
    for host in ADDRESS:
        HOLDERS[host] = subprocess.Popen(["unshare", "--net", "sleep", "infinity"],
                                         preexec_fn=die_with_parent)
    deadline = time.monotonic() + 5.0
    while any(os.readlink("/proc/%d/ns/net" % h.pid) == own for h in HOLDERS.values()):
        check(time.monotonic() < deadline, "the ECUs' network namespaces within 5 s")
        time.sleep(0.01)
    ip(None, "link", "add", VETH["a"], "type", "veth", "peer", "name", VETH["b"])
    for host in ADDRESS:
        ip(None, "link", "set", VETH[host], "netns", str(HOLDERS[host].pid))
        ip(host, "link", "set", "lo", "up")
        ip(host, "addr", "add", ADDRESS[host] + "/24", "dev", VETH[host])
        ip(host, "link", "set", VETH[host], "up")
    wait_carrier()
    # The simulated CAN bus between simulator and gateway: multicast on A's loopback.
    ip("a", "link", "set", "lo", "multicast", "on")
    ip("a", "route", "add", "224.0.0.0/4", "dev", "lo")


def wait_carrier():
    """Until both veth ends are up: a participant whose whitelisted interface is not running
    yet has no transport at all."""
    deadline = time.monotonic() + 5.0
    while time.monotonic() < deadline:
        states = [subprocess.run(inside(h) + ["ip", "-o", "link", "show", VETH[h]],
                                 capture_output=True, text=True).stdout for h in ADDRESS]
        if all("state UP" in state for state in states):
            return
        time.sleep(0.05)
    check(False, "the veth pair up within 5 s")


def remove_hosts():
    """The namespaces go with their last process (the veth pair with them)."""
    for holder in HOLDERS.values():
        holder.kill()
        holder.wait()


def host_profile(host, directory):
    """The shipped template for ECU `host`: its address in the whitelist, UDPv4 only."""
    text = open(os.path.join(CONFIG, "dds", "vehicle_participant.xml")).read()
    check("<type>SHM</type>" not in text, "the template's transports are UDPv4 only")
    whitelist = re.search(r"<interfaceWhiteList>\s*<address>([\d.]+)</address>", text)
    check(whitelist and whitelist.group(1) == ADDRESS["a"], "the template's whitelist address")
    text = re.sub(r"(<interfaceWhiteList>\s*<address>)[\d.]+", r"\g<1>" + ADDRESS[host], text)
    text = re.sub(r"(<metatrafficUnicastLocatorList>\s*<locator><udpv4><address>)[\d.]+",
                  r"\g<1>" + ADDRESS[host], text)
    check(ADDRESS[host] in text and ADDRESS["b"] in text, "both ECUs among the initial peers")
    path = os.path.join(directory, "ecu_%s.xml" % host)
    open(path, "w").write(text)
    return path


def on(host, args, profile):
    return Process(inside(host) + args,
                   env={"ARAS_DDS_PARTICIPANT_PROFILES": profile,
                        "ARAS_DDS_PARTICIPANT_PROFILE": "aras_vehicle_participant"},
                   name=os.path.basename(args[0]) + "@" + host)


def cw_unavailable(c):
    return "ARAS_FUNCTION_CURVE_WARNING" in c["unavailable"]


def main():
    processes = []
    try:
        make_hosts()
        with tempfile.TemporaryDirectory() as tmp:
            profile = {host: host_profile(host, tmp) for host in ADDRESS}
            echo = on("b", [TOPIC, "echo", "aras/hmi/command", "--json", "--count", "100000"],
                      profile["b"])
            processes.append(echo)
            for host, args in [("a", [GATEWAY, "--config",
                                      os.path.join(CONFIG, "can", "gateway.yaml"), "--can", CAN]),
                               ("a", [FUSION]), ("b", [ROAD]), ("b", [CW]), ("b", [HMI])]:
                processes.append(on(host, args, profile[host]))
            sim = on("a", [RIDESIM, "--scenario",
                           os.path.join(CONFIG, "scenarios", "fig7_constant_speed.yaml"),
                           "--clock", "real", "--can", CAN, "--duration", "16"], profile["a"])
            processes.append(sim)
            wait_for_json(echo, lambda c: not cw_unavailable(c) and c["icon"] == "HMI_ICON_OFF",
                          12.0, "the curve warning on B fed from A, nothing shown on the straight")
            time.sleep(0.5)
            cut = time.monotonic()
            ip("a", "link", "set", VETH["a"], "down")
            shown, arrived = wait_for_json(echo, cw_unavailable, 2.0, "curve_warning unavailable")
            lost = arrived - cut
            check(lost <= 0.3, "UNAVAILABLE shown %.0f ms after the cut" % (lost * 1e3))
            time.sleep(1.0)  # past the participants' 0.5 s lease: they lose each other
            restored = time.monotonic()
            ip("a", "link", "set", VETH["a"], "up")
            _, arrived = wait_for_json(echo, lambda c: not cw_unavailable(c), 5.0,
                                       "the curve warning back")
            back = arrived - restored
            check(back <= 2.0, "the curve warning back %.2f s after the link" % back)
            code = sim.proc.wait(30)
            check(code == 0, "aras-ridesim exit %d: %s" % (code, sim.stderr_lines[-3:]))
            print("link cut: curve warning UNAVAILABLE after %.0f ms (\"%s\"); restored after "
                  "1.0 s: back after %.2f s" % (lost * 1e3, shown["reason"], back))
    except AssertionError:
        print_last_words(processes, 4)
        raise
    finally:
        for process in processes[::-1]:
            process.stop()
        remove_hosts()
    print("PASS")


if __name__ == "__main__":
    main()
