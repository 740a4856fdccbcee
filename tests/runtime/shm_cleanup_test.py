"""Shared memory of killed participants is reclaimed: a node SIGKILLed ten times would leave its
Fast DDS segment and port files in /dev/shm each time (about 0.5 MB, never reclaimed); every
node removes those of dead processes when it starts, so repeated kills do not fill /dev/shm.
aras-shm-clean (each systemd unit's ExecStartPre=) removes them too, and leaves a live node's.
The shipped profiles use UDP only; the nodes here run a participant profile with Fast DDS's
shared-memory transport, as a site's own profile may.

usage: shm_cleanup_test.py BUS_PROBE ARAS_SHM_CLEAN
"""

import fcntl
import os
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402

SHM = "/dev/shm"
SHARED_MEMORY_PROFILE = """<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor><transport_id>shm</transport_id><type>SHM</type></transport_descriptor>
      <transport_descriptor>
        <transport_id>udp</transport_id><type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="shared_memory_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>shm</transport_id><transport_id>udp</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
"""


def live_files():
    """Fast DDS files in /dev/shm whose owner holds its lock."""
    return [name[:-3] for name in os.listdir(SHM)
            if name.startswith("fastrtps_") and name.endswith("_el") and name[:-3] not in
            stale_files()]


def stale_files():
    """Fast DDS files in /dev/shm whose owner is dead: its lock file can be locked."""
    stale = []
    for name in os.listdir(SHM):
        if not (name.startswith("fastrtps_") and name.endswith("_el")):
            continue
        try:
            fd = os.open(os.path.join(SHM, name), os.O_RDONLY)
        except FileNotFoundError:
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            stale.append(name[:-3])
            fcntl.flock(fd, fcntl.LOCK_UN)
        except BlockingIOError:
            pass
        finally:
            os.close(fd)
    return stale


def start_probe():
    probe = Process([PROBE, "pub", "--rate", "100"], name="publisher")
    probe.wait_json(lambda e: e.get("event") == "ready", 10.0, "ready")
    return probe


def start_and_kill():
    probe = start_probe()
    probe.signal(signal.SIGKILL)
    probe.wait(5)
    return probe


def main():
    start_and_kill()
    per_kill = len(stale_files())
    check(per_kill >= 1, "a SIGKILLed participant leaves its files behind")
    for _ in range(9):
        time.sleep(1.1)  # the cleanup leaves lock files younger than 1 s alone
        start_and_kill()
    left = stale_files()
    check(len(left) <= per_kill,
          "ten kills left %d stale files, one kill %d: they pile up" % (len(left), per_kill))
    time.sleep(1.1)
    probe = start_probe()
    try:
        check(not [name for name in stale_files() if name in left],
              "still in /dev/shm after a node started: %r" % left)
        # Segments are named by a random id; ports by number, which the new node may reuse.
        segments = [name for name in left if not name.startswith("fastrtps_port")]
        check(segments and all(not os.path.exists(os.path.join(SHM, name)) for name in segments),
              "segments of dead participants removed: %r" % segments)
        deadline = time.monotonic() + 5.0
        cleaned = []
        while not cleaned and time.monotonic() < deadline:
            cleaned = [line for line in probe.stderr_lines if "shared-memory files" in line]
            time.sleep(0.05)
        check(cleaned, "the node says what it removed: %r" % probe.stderr_lines[-3:])
        print("after ten kills %d stale files (one kill leaves %d); the next node: %s"
              % (len(left), per_kill, cleaned[0]))
        clean_beside(probe)
    finally:
        probe.stop()


def clean_beside(probe):
    """aras-shm-clean with a node alive: the dead one's files go, the live one's stay."""
    check(probe.proc.poll() is None, "the publisher runs")
    live = live_files()
    check(live, "a live node holds its files")
    start_and_kill()
    time.sleep(1.1)
    stale = stale_files()
    check(stale, "a killed node left files")
    run = subprocess.run([SHM_CLEAN], capture_output=True, text=True, timeout=10)
    check(run.returncode == 0, "aras-shm-clean exit %d: %s" % (run.returncode, run.stderr))
    check(not [name for name in stale if os.path.exists(os.path.join(SHM, name))],
          "aras-shm-clean removed the dead node's files %r" % stale)
    check(all(os.path.exists(os.path.join(SHM, name)) for name in live),
          "aras-shm-clean left the live node's files %r" % live)
    check(run.stdout.startswith("aras-shm-clean: removed ") and " 0 files" not in run.stdout,
          "aras-shm-clean says what it removed: %r" % run.stdout)
    bad = subprocess.run([SHM_CLEAN, "--min-age", "-1"], capture_output=True, text=True)
    check(bad.returncode == 2 and bad.stderr.count("\n") == 1,
          "a bad flag is one line and exit 2: %d %r" % (bad.returncode, bad.stderr))
    print(run.stdout.strip() + "; %d live files kept" % len(live))


if __name__ == "__main__":
    PROBE, SHM_CLEAN = sys.argv[1:3]
    with tempfile.TemporaryDirectory() as profiles:
        path = os.path.join(profiles, "shared_memory.xml")
        with open(path, "w") as f:
            f.write(SHARED_MEMORY_PROFILE)
        os.environ["ARAS_DDS_PARTICIPANT_PROFILES"] = path
        os.environ["ARAS_DDS_PARTICIPANT_PROFILE"] = "shared_memory_participant"
        main()
