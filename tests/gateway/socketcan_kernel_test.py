"""The gateway on SocketCAN, in Debian's own kernel: this machine's has no CAN, so qemu (software
emulation) boots linux-image-amd64 (fetched by deploy/aras into the build tree) with an initramfs
that carries the gateway, the HMI and aras-topic with the libraries they link, the kernel's can,
can-raw and vcan modules, busybox, iproute2 and can-utils. In the guest (socketcan_guest.sh):
- frames put on vcan0 with cansend are decoded by `aras-gateway --decode --can socketcan:vcan0`,
  an error frame and the broken ones each reported with its reason;
- the node's kernel filters (/proc/net/can/rcvlist_sff) are exactly the identifiers its mapping
  reads, and of a log played onto vcan0 (canplayer) it receives only those and error frames;
- the frames it receives become samples of aras/sensor/imu, an error frame is named in its
  health, and the HMI commands it sends appear in candump and pass the E2E check.

usage: socketcan_kernel_test.py KERNEL_DIR GATEWAY HMI TOPIC SOURCE_CONFIG GENERATED_CONFIG
Exit 77 (skip) with one line when qemu, the kernel or a guest tool is missing.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from e2e import frame_crc  # noqa: E402
from initramfs import Initramfs  # noqa: E402
from process_harness import check  # noqa: E402

KERNEL_DIR, GATEWAY, HMI, TOPIC, SOURCE_CONFIG, GENERATED_CONFIG = map(os.path.abspath,
                                                                   sys.argv[1:7])
DBC = os.path.join(SOURCE_CONFIG, "can", "motorcycle.dbc")
GUEST_SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "socketcan_guest.sh")
BOOT_TIMEOUT = 600    # [s] the whole guest run: about 40 s idle under emulation, more when loaded
MODULES = ("can", "can-raw", "can-dev", "vcan")  # in the order insmod needs them
TOOLS = ("busybox", "ip", "cansend", "candump", "canplayer")

# The identifiers config/can/gateway.yaml reads: IMU_Rates, IMU_Accel, GNSS_Position,
# GNSS_Velocity, VIF_WheelSpeed, VIF_RiderInput, RADAR_Target.
MAPPED = {0x100, 0x101, 0x110, 0x111, 0x120, 0x121, 0x130}
ARAS_WARNING, HMI_COMMAND, UNKNOWN = 0x300, 0x310, 0x7AB

# Decode mode: one line per frame, in this order (vectors from the DBC's E2E test file).
DECODE_FRAMES = [
    ("100#FDBC93238CB40093", "IMU_Rates", None),                     # counter 0, good
    ("101#54A9B2B811130065", "IMU_Accel", None),
    ("100#52F25A57577B072C", "IMU_Rates", "CRC"),                    # last byte of the CRC off
    ("7AB#0102030405060708", None, "unknown identifier"),
    ("20000004#0004000000000000", None, "error frame"),              # controller: RX warning
    ("121#49A32E48", "VIF_RiderInput", "DLC 4, DBC says 8"),
]


def skip(why):
    print(f"SKIP: {why}")
    sys.exit(77)


def protected(frame_id, counter, payload6):
    """An E2E-protected frame: 6 data bytes, the counter in byte 6's low nibble, then the CRC."""
    data = list(payload6) + [counter & 0x0F]
    return frame_id, bytes(data + [frame_crc(frame_id, data)])


def played_log():
    """A candump log for canplayer: 2 s of IMU frames at 100 Hz, with an unknown identifier, an
    ARAS_Warning from another node and an error frame among them, none of which the gateway's
    filters let through but the error frame."""
    lines, stamp = [], 1000.0
    for i in range(200):
        for frame_id in (0x101, 0x100):  # IMU_Rates completes a sample
            fid, data = protected(frame_id, i, [0x10, 0x00, 0x20, 0x00, 0x30, 0x00])
            lines.append(f"({stamp:.6f}) can0 {fid:03X}#{data.hex().upper()}")
        if i % 50 == 25:
            lines.append(f"({stamp:.6f}) can0 {UNKNOWN:03X}#0102030405060708")
            fid, data = protected(ARAS_WARNING, i, [0x11, 0, 0, 0, 0, 0])
            lines.append(f"({stamp:.6f}) can0 {fid:03X}#{data.hex().upper()}")
        if i == 100:
            lines.append(f"({stamp:.6f}) can0 20000004#0004000000000000")
        stamp += 0.01
    return "\n".join(lines) + "\n"


def build_initramfs(path, env):
    image = Initramfs()
    for program in TOOLS:
        found = shutil.which(program)
        if found is None:
            skip(f"no {program} on this machine for the guest (packages busybox-static, iproute2, "
                 "can-utils)")
        image.add_program(found, as_path="/bin/" + program if program == "busybox" else None)
    for applet in ("sh", "mount", "mkdir", "insmod", "sleep", "grep", "cat", "kill", "poweroff",
                   "uname"):
        image.add_symlink("/bin/" + applet, "busybox")
    for program in (GATEWAY, HMI, TOPIC):
        image.add_program(program)
    for directory in (SOURCE_CONFIG, GENERATED_CONFIG):
        image.add_tree(directory)
    for module in MODULES:
        image.add_file(os.path.join(KERNEL_DIR, "modules", module + ".ko"), f"/modules/{module}.ko")
    image.add_file(GUEST_SCRIPT, "/init", mode=0o755)
    image.add_bytes("/played.log", played_log().encode())
    image.add_bytes("/guest.env", "".join(f"{k}='{v}'\n" for k, v in env.items()).encode())
    image.write(path)
    return image.size()


def boot(kernel, initramfs, console):
    """The guest's console as text, once it powers off."""
    args = ["qemu-system-x86_64", "-machine", "q35", "-accel", "tcg", "-cpu", "max", "-smp", "2",
            "-m", "1024", "-kernel", kernel, "-initrd", initramfs, "-nographic", "-no-reboot",
            "-monitor", "none", "-serial", f"file:{console}", "-nic", "none",
            "-append", "console=ttyS0 panic=-1 quiet loglevel=3 rdinit=/init"]
    started = time.monotonic()
    try:
        subprocess.run(args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, check=True,
                       timeout=BOOT_TIMEOUT)
    except subprocess.TimeoutExpired:
        print(open(console, errors="replace").read()[-4000:])
        check(False, f"the guest did not power off within {BOOT_TIMEOUT} s")
    with open(console, errors="replace") as f:
        return f.read().replace("\r", ""), time.monotonic() - started


def sections(console):
    out, current = {}, None
    for line in console.split("\n"):
        if line.startswith("@@ begin "):
            current = line[len("@@ begin "):]
            out[current] = []
        elif line.startswith("@@ end "):
            current = None
        elif current is not None:
            out[current].append(line)
    return out


def check_decoded(lines):
    decoded = [json.loads(line) for line in lines if line.startswith("{")]
    check(len(decoded) == len(DECODE_FRAMES),
          f"{len(decoded)} decoded lines, {len(DECODE_FRAMES)} frames sent: {lines}")
    for (frame, message, error), d in zip(DECODE_FRAMES, decoded):
        check(d["message"] == message, f"{frame}: decoded as {d['message']}, not {message}")
        if error is None:
            check(d["valid"] and d["signals"], f"{frame}: not decoded: {d}")
        else:
            check(not d["valid"] and error in d["error"], f"{frame}: not '{error}': {d}")
    rates = decoded[0]["signals"]
    print(f"decoded from vcan0: IMU_Rates {rates}; refused: "
          + "; ".join(d["error"] for d in decoded if not d["valid"]))


def frame_ids(lines):
    """The identifiers (error frames as 'error') of candump -L lines."""
    ids = []
    for line in lines:
        match = re.match(r"\(\d+\.\d+\) \S+ ([0-9A-F]+)#", line)
        if match:
            value = int(match.group(1), 16)
            ids.append("error" if value & 0x20000000 else value)
    return ids


def check_filters(rcvlist):
    # "  device   can_id   can_mask  function  userdata   matches  ident"
    rows = [line.split() for line in rcvlist if " vcan0 " in f" {line} "]
    ids = {int(row[1], 16) for row in rows}
    check(ids == MAPPED, f"kernel filters on vcan0 for {sorted(map(hex, ids))}, mapped "
          f"{sorted(map(hex, MAPPED))}:\n" + "\n".join(rcvlist))
    print(f"kernel filters on vcan0: {' '.join(sorted(f'{i:03X}' for i in ids))}")


def metric(health, name):
    return next(m["value"] for m in health["metrics"] if m["name"] == name)


def check_node(parts, plays, host_dir):
    received, on_bus = frame_ids(parts["received"]), frame_ids(parts["bus"])
    played = frame_ids(played_log().splitlines())
    unexpected = sorted({i for i in received if i not in MAPPED and i != "error"}, key=str)
    check(not unexpected, f"the gateway received {unexpected}, which its filters do not pass")
    for frame_id in (UNKNOWN, ARAS_WARNING):  # candump has no error-frame mask: it sees no error
        check(on_bus.count(frame_id) == plays * played.count(frame_id),
              f"candump saw {on_bus.count(frame_id)} {frame_id:03X} frames of "
              f"{plays * played.count(frame_id)} played: the bus itself lost some")
    # Every frame its filters pass was received or counted as lost by the kernel (SO_RXQ_OVFL):
    # under emulation the receive thread can stall for most of a second while the DDS nodes start.
    health = [json.loads(line) for line in parts["health"] if line.startswith("{")]
    gateway = [h for h in health if h.get("component_name") == "gateway"]
    check(gateway, "no health sample from the gateway")
    overflowed = metric(gateway[-1], "frames lost, receive queue full [-]")
    passed = plays * sum(1 for i in played if i in MAPPED or i == "error")
    check(metric(gateway[-1], "frames received [-]") == len(received),
          f"the gateway's health counts {metric(gateway[-1], 'frames received [-]')} frames "
          f"received, its record {len(received)}")
    check(len(received) + overflowed == passed,
          f"{len(received)} frames received and {overflowed} lost of {passed} its filters pass")
    check(overflowed == 0 or any("receive queue full (kernel)" in h["reason"] for h in gateway),
          f"{overflowed} frames lost and no health says so")
    sent = [line for line, i in zip(parts["bus"], on_bus) if i == HMI_COMMAND]
    check(len(sent) >= 5, f"candump saw {len(sent)} HMI_Command frames from the gateway")
    print(f"{plays} play(s) of {len(played)} frames: the gateway received {len(received)} "
          f"({received.count(0x100)} IMU_Rates, {received.count(0x101)} IMU_Accel, "
          f"{received.count('error')} error frames) and the kernel dropped {overflowed:.0f} "
          f"(queue full) of the {passed} its filters pass; none of the {on_bus.count(UNKNOWN)} "
          f"{UNKNOWN:03X} and {on_bus.count(ARAS_WARNING)} ARAS_Warning candump saw; candump "
          f"saw {len(sent)} HMI_Command it sent")
    # Its transmissions, as the kernel carried them, through the host's gateway: E2E and DBC.
    log = os.path.join(host_dir, "sent.log")
    with open(log, "w") as f:
        f.write("\n".join(sent) + "\n")
    out = subprocess.run([GATEWAY, "--decode", "--dbc", DBC, "--can", f"candump:{log}",
                          "--fast"], capture_output=True, text=True, check=True).stdout
    decoded = [json.loads(line) for line in out.splitlines()]
    bad = [d for d in decoded if not d["valid"] or d["message"] != "HMI_Command"]
    check(len(decoded) == len(sent) and not bad, f"HMI_Command frames off the bus: {bad[:3]}")
    print(f"HMI_Command as sent: {decoded[-1]['signals']}")

    imu = [json.loads(line) for line in parts["imu"] if line.startswith("{")]
    check(len(imu) == 3, f"{len(imu)} of 3 aras/sensor/imu samples from vcan0's frames")
    named = [h for h in gateway if "error frame" in h.get("reason", "")]
    check(named, "no gateway health names the error frame: "
          + str([h.get("reason") for h in gateway][-3:]))
    print(f"gateway health: {named[0]['state']}: {named[0]['reason']}")


def main():
    kernel = os.path.join(KERNEL_DIR, "vmlinuz")
    if shutil.which("qemu-system-x86_64") is None:
        skip("no qemu-system-x86_64 (package qemu-system-x86)")
    if not os.path.exists(kernel):
        skip(f"no Debian kernel in {KERNEL_DIR} (deploy/aras build fetches linux-image-amd64)")
    env = {"GATEWAY": GATEWAY, "HMI": HMI, "TOPIC": TOPIC, "DBC": DBC,
           "DECODE_COUNT": str(len(DECODE_FRAMES)),
           "DECODE_FRAMES": " ".join(frame for frame, _, _ in DECODE_FRAMES)}
    with tempfile.TemporaryDirectory(prefix="aras-socketcan-") as tmp:
        initramfs = os.path.join(tmp, "initramfs.cpio")
        size = build_initramfs(initramfs, env)
        console, took = boot(kernel, initramfs, os.path.join(tmp, "console"))
        release = open(os.path.join(KERNEL_DIR, "release")).read().strip()
        print(f"booted {release} under qemu (TCG), {size / 1e6:.0f} MB initramfs, {took:.0f} s")
        failed = re.search(r"^@@ fail (.*)$", console, re.M)
        parts = sections(console)
        if failed or "@@ done" not in console:
            print(console[-6000:])
            check(False, f"the guest failed: {failed.group(1) if failed else 'no @@ done'}")
        check("@@ decode exit 0" in console, "aras-gateway --decode did not exit 0: "
              + " ".join(parts.get("decode.err", [])))
        check_decoded(parts["decoded"])
        check_filters(parts["rcvlist_sff"])
        check("@@ imu exit 0" in console, "aras-topic echo aras/sensor/imu did not exit 0: "
              + " ".join(parts.get("imu.err", [])))
        plays = int(re.search(r"^@@ plays (\d+)$", console, re.M).group(1))
        check_node(parts, plays, tmp)
    print("PASS")


if __name__ == "__main__":
    main()
