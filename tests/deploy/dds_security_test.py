"""DDS-Security on the bus (deploy/dds-security, ARAS_DDS_SECURITY): the chain simulator -> CAN
-> gateway -> fusion -> road -> cw -> hmi with each node on its own identity works end to end;
- a participant without an identity of the project's CA (no security at all, or another CA's
  certificate and its own permissive permissions) reads nothing of the chain's topics, and a
  gateway of that kind publishes sensors nobody takes: the curve warning goes UNAVAILABLE;
- a participant with another component's identity (the curve warning's) may neither publish
  aras/sensor/imu or its own component's health, nor read aras/hmi/command: its endpoints are
  refused, the process says so and exits non-zero;
- the frontal collision warning's identity may not fake the curve warning's instance of
  aras/warning: a writer owning that instance is refused, and what it writes from its own
  instance's partition, or from the default one, the HMI refuses (counted in its health) and
  never shows;
- the chain's own gateway back, the curve warning is available again (within 60 s: a restarted
  participant's authentication handshake is retried with backoff; usually under 2 s, up to
  20 s seen here with a CPU hog beside the chain).

usage: dds_security_test.py DDS_SECURITY_SCRIPT BUILD_DIR CONFIG_DIR
"""

import json
import os
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from aras_chain import CW, Chain  # noqa: E402
from process_harness import (Process, check, next_json, print_last_words,  # noqa: E402
                             wait_for_json)

SCRIPT, BUILD, CONFIG = sys.argv[1:4]
CAN = "udp-multicast://239.74.163.34:43218"
SILENT_FOR = 3.0  # [s] an unauthorised reader listens this long
CURVE, FCW = "ARAS_FUNCTION_CURVE_WARNING", "ARAS_FUNCTION_FRONTAL_COLLISION_WARNING"
PROBE = os.path.join(BUILD, "tests", "runtime", "bus_probe")


def secured(process_args, security, identity=None, name=None):
    env = {"ARAS_DDS_SECURITY": security}
    if identity:
        env["ARAS_DDS_IDENTITY"] = identity
    return Process(process_args, env=env, name=name)


def echoed(chain, topic, env, within):
    """The JSON samples of `topic` an aras-topic echo with `env` receives in `within` s, and its
    exit code."""
    echo = Process([chain.binary("topic"), "echo", topic, "--json", "--timeout", str(within)],
                   env=env, name="echo " + topic)
    code = echo.wait(within + 20)
    samples = []
    while True:
        line = echo.next_line(0.2)
        if line is None:
            return samples, code
        if line.startswith("{"):
            samples.append(json.loads(line))


def heard(chain, topic, env, within):
    """How many samples of `topic` an aras-topic echo with `env` receives in `within` s."""
    samples, code = echoed(chain, topic, env, within)
    return len(samples), code


def last_samples(chain, security, topic, key, seconds=3):
    """The last sample of each `key` value a granted reader of `topic` hears in `seconds`."""
    granted = {"ARAS_DDS_SECURITY": security, "ARAS_DDS_IDENTITY": "topic-tool"}
    return {sample[key]: sample for sample in echoed(chain, topic, granted, seconds)[0]}


def diagnosis(chain, security, shown):
    """What a chain that does not come back leaves to go on: the health of fusion, road and cw,
    with their inputs (which matched a writer and still hear nothing, which have none), the
    curve warning's own last word, and what the HMI last showed (`shown`)."""
    health = last_samples(chain, security, "aras/health", "component_name")
    warning = last_samples(chain, security, "aras/warning", "function").get(CURVE)
    out = ["%s %s %r, inputs: %s" % (name, health[name]["state"], health[name]["reason"], ", ".join(
        "%s writers %d samples %d age %.1f s" % (i["topic"], i["writers"], i["samples"], i["age"])
        for i in health[name]["inputs"])) if name in health else name + " no health"
        for name in ("fusion", "road", "cw")]
    out.append("cw said: %s" % ("%s %r" % (warning["level"], warning["reason"]) if warning
                                else "nothing"))
    out.append("the HMI last showed: %s" % ("unavailable %s, %r" % (
        shown["unavailable"], shown["reason"]) if shown else "nothing"))
    return "; ".join(out)


def cw_available(c):
    return CW not in c["unavailable"]


def main():
    with tempfile.TemporaryDirectory() as tmp:
        security, rogue = os.path.join(tmp, "vehicle"), os.path.join(tmp, "rogue")
        for directory in (security, rogue):
            subprocess.run([SCRIPT, directory], check=True, stderr=subprocess.DEVNULL)
        chain = Chain(BUILD, CONFIG, CAN)
        echo = secured([chain.binary("topic"), "echo", "aras/hmi/command", "--json", "--count",
                        "1000000"], security, "topic-tool", "hmi echo")
        nodes = {name: chain.start(name, env={"ARAS_DDS_SECURITY": security})
                 for name in ("gateway", "fusion", "road", "cw", "hmi")}
        sim = secured([chain.binary("ridesim"), "--scenario",
                       os.path.join(CONFIG, "scenarios", "demo.yaml"), "--clock", "real",
                       "--can", CAN, "--duration", "40"], security, "ridesim", "ridesim")
        report = []
        extra = []
        try:
            wait_for_json(echo, lambda c: cw_available(c), 15.0,
                          "the curve warning, end to end under DDS-Security")
            report.append("secured chain: curve warning available")
            plain, _ = heard(chain, "aras/state/vehicle", {}, SILENT_FOR)
            check(plain == 0, "an unauthenticated reader got %d vehicle states" % plain)
            other_ca, _ = heard(chain, "aras/state/vehicle",
                                {"ARAS_DDS_SECURITY": rogue, "ARAS_DDS_IDENTITY": "topic-tool"},
                                SILENT_FOR)
            check(other_ca == 0, "a reader of another CA got %d vehicle states" % other_ca)
            own, _ = heard(chain, "aras/state/vehicle",
                           {"ARAS_DDS_SECURITY": security, "ARAS_DDS_IDENTITY": "topic-tool"},
                           1.0)
            check(own > 0, "the project's own diagnostics identity reads the vehicle state")
            report.append("vehicle state read: unauthenticated %d, other CA %d, granted %d"
                          % (plain, other_ca, own))

            gateway_args = chain.args("gateway")
            echo.drain()  # judged from here on: what the HMI said before has no say
            nodes["gateway"].stop()
            for label, env in [("unauthenticated", {}),
                               ("other CA", {"ARAS_DDS_SECURITY": rogue,
                                             "ARAS_DDS_IDENTITY": "gateway"})]:
                impostor = Process(gateway_args, env=env, name="gateway, " + label)
                try:
                    wait_for_json(echo, lambda c: not cw_available(c), 3.0,
                                  "the curve warning unavailable with an %s gateway" % label)
                    deadline = time.monotonic() + SILENT_FOR
                    while time.monotonic() < deadline:
                        shown, _ = wait_for_json(echo, lambda c: True, 2.0, "an HMI command")
                        check(not cw_available(shown), "an %s gateway fed the curve warning: %r"
                              % (label, shown))
                    check(impostor.proc.poll() is None, "the %s gateway runs (its samples go "
                          "nowhere)" % label)
                finally:
                    impostor.stop()
                report.append("%s gateway: curve warning unavailable for %.0f s" %
                              (label, SILENT_FOR))

            # 3 s after a participant authenticated, a node makes again each reader no writer
            # matches (Node::repair_secure_pairings, against Fast DDS 2.9's token races).
            nodes["gateway"] = secured(gateway_args, security, name="gateway")
            back = time.monotonic()

            def remade():
                return ", ".join("%s %s" % (name, found.group(1))
                                 for name, node in nodes.items()
                                 for found in (re.search(r": (\S+): no writer matched since", line)
                                               for line in node.stderr_lines) if found) or "none"
            shown = [None]

            def back_available(command):
                shown[0] = command
                return cw_available(command)
            try:
                wait_for_json(echo, back_available, 15.0, "the curve warning with the gateway back")
            except AssertionError as failed:
                # Which readers were made again, and what fusion and the curve warning said
                # other than Fast DDS's key-material warning.
                said = ["%s: %s" % (name, line) for name in ("fusion", "cw")
                        for line in nodes[name].stderr_lines[-40:]
                        if "No key material" not in line]
                last = " | ".join(said[-8:]) or "none"
                try:
                    found = diagnosis(chain, security, shown[0])
                except Exception as error:  # the failure's own message must not be lost
                    found = "no diagnosis: %r" % error
                raise AssertionError("%s; readers made again: %s; last lines: %s; %s"
                                     % (failed, remade(), last, found)) from None
            report.append("own gateway back: curve warning available after %.2f s (readers made "
                          "again over the run: %s)" % (time.monotonic() - back, remade()))

            owning = secured([PROBE, "--component", "fcw", "forge", "--function", CURVE, "--as",
                              CURVE], security, "fcw", "fcw owning the curve warning's instance")
            code = owning.wait(20)
            check(code == 1 and "no writer of aras/warning" in " ".join(owning.stderr_lines),
                  "a writer of the curve warning's instance as fcw: exit %s, %r"
                  % (code, owning.stderr_lines[-2:]))
            report.append("fcw owning %s: writer refused" % CURVE)
            health = secured([chain.binary("topic"), "echo", "aras/health", "--json", "--count",
                              "1000000"], security, "topic-tool", "health echo")
            extra.append(health)

            def hmi_drops(at_least, within, what):
                return wait_for_json(health, lambda h: h["component_name"] == "hmi" and
                                     h["drops"] >= at_least, within, what)[0]["drops"]
            for owned in (FCW, ""):
                label = "fcw writing %s from %s" % (CURVE, owned or "the default partition")
                before = hmi_drops(0, 10.0, "the HMI's health")
                echo.drain()
                forger = secured([PROBE, "--component", "fcw", "forge", "--function", CURVE,
                                  "--as", owned], security, "fcw", label)
                try:
                    # Its samples reached the HMI (authentication may take seconds) ...
                    refused = hmi_drops(before + 10, 60.0, label + ": 10 samples refused") - before
                    check(forger.proc.poll() is None, "%s: its writer runs" % label)
                finally:
                    forger.stop()
                # ... and none was taken meanwhile.
                until = time.monotonic() + 0.5
                while True:
                    shown, _ = next_json(echo, until)
                    if shown is None:
                        break
                    # The forger's reason would be the HMI's (the curve warning itself may be
                    # UNAVAILABLE a moment on a loaded machine: its own reason says why).
                    check("forged" not in shown["reason"],
                          "%s: the HMI took it: %r" % (label, shown))
                report.append("%s: %d samples refused by the HMI, none shown" % (label, refused))

            # Each names the first of its endpoints the grant lacks: a node's health is its
            # component's instance, which only that component's identity may write.
            for name, args, refused in [
                    ("gateway", chain.args("gateway"), ("aras/health",)),
                    ("hmi", chain.args("hmi"), ("aras/health",)),
                    ("imu publisher", [PROBE, "--component", "cw", "pub"], ("aras/sensor/imu",))]:
                borrowed = secured(args, security, "cw", name + " as cw")
                code = borrowed.wait(20)
                # The runtime's line, wherever Fast DDS's own (from its log thread) fall.
                reason = next((line for line in borrowed.stderr_lines if "cannot create a" in line),
                              " | ".join(borrowed.stderr_lines[-2:]))
                topic = re.search(r"cannot create a (?:reader|writer) of (\S+):", reason)
                check(code != 0 and "does not grant it to 'cw'" in reason and topic and
                      topic.group(1).startswith(refused),
                      "%s with the cw identity: exit %s, %r" % (name, code, reason))
                report.append("%s as cw: exit %d, %s refused" % (name, code, topic.group(1)))
            as_cw = {"ARAS_DDS_SECURITY": security, "ARAS_DDS_IDENTITY": "cw"}
            read, code = heard(chain, "aras/hmi/command", as_cw, 1.0)
            check(read == 0 and code == 1,
                  "a reader of aras/hmi/command as cw: %d samples, exit %s" % (read, code))
            report.append("aras/hmi/command read as cw: reader refused, exit %d" % code)
        except AssertionError:
            print_last_words([sim] + list(nodes.values()))
            raise
        finally:
            for process in [sim] + list(nodes.values())[::-1] + [echo] + extra:
                process.stop()
        print("; ".join(report))
    print("PASS")


if __name__ == "__main__":
    main()
