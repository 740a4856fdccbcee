"""The gateway's decoder against independent implementations, as separate processes:
- canmatrix (Debian python3-canmatrix) encodes random raw values of every message of the
  vehicle DBC; `aras-gateway --decode` reads them from a candump log and must give canmatrix's
  own physical values;
- python-can (Debian python3-can) sends frames over its udp_multicast interface; the gateway's
  udp-multicast:// backend receives and decodes them.
E2E counters and CRCs are computed here, independently of the C++ code.

usage: cross_check_test.py ARAS_GATEWAY DBC
"""

import json
import logging
import os
import random
import subprocess
import sys
import tempfile
import time

logging.disable(logging.CRITICAL)  # canmatrix warns about optional formats it cannot load

import can  # noqa: E402
import canmatrix  # noqa: E402
import canmatrix.formats  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402
from e2e import frame_crc  # noqa: E402


def protect(frame_id, payload):
    """Sets byte 7 to the CRC over the id (low byte first) and bytes 0..6."""
    payload[7] = frame_crc(frame_id, payload)


def random_frames(db, rng, per_message):
    """(id, payload, {signal: physical}) with raw values inside each signal's DBC range."""
    frames = []
    for frame in db.frames:
        fid = frame.arbitration_id.id
        counter_signal = next((s for s in frame.signals if s.name.endswith("Counter")), None)
        for n in range(per_message):
            raw = {}
            for s in frame.signals:
                lo = -(1 << (s.size - 1)) if s.is_signed else 0
                hi = (1 << (s.size - 1)) - 1 if s.is_signed else (1 << s.size) - 1
                # Keep the physical value inside [min, max] so the frame is valid data.
                pmin, pmax = float(s.min), float(s.max)
                factor, offset = float(s.factor), float(s.offset)
                rlo = max(lo, int((pmin - offset) / factor + 0.999999))
                rhi = min(hi, int((pmax - offset) / factor))
                raw[s.name] = rng.randint(rlo, rhi) if rhi >= rlo else lo
            if counter_signal is not None:
                raw[counter_signal.name] = n % 16
            payload = bytearray(frame.encode(raw))
            if counter_signal is not None:
                protect(fid, payload)
            decoded = frame.decode(bytes(payload))
            physical = {name: float(d.phys_value) for name, d in decoded.items()}
            frames.append((fid, payload, physical))
    return frames


def compare(decoded_line, expected, where):
    record = json.loads(decoded_line)
    check(record["valid"], "%s: gateway rejected the frame: %r" % (where, record))
    for name, value in expected.items():
        if name.endswith("CRC"):
            continue
        got = record["signals"][name]
        check(abs(got - value) <= 1e-9 * max(1.0, abs(value)),
              "%s %s: gateway %r, canmatrix %r" % (where, name, got, value))


def canmatrix_cross_check(gateway, dbc):
    db = canmatrix.formats.loadp_flat(dbc)
    frames = random_frames(db, random.Random(4), 16)
    with tempfile.NamedTemporaryFile("w", suffix=".log", delete=False) as log:
        for i, (fid, payload, _) in enumerate(frames):
            log.write("(%.6f) can0 %03X#%s\n" % (1000.0 + 0.001 * i, fid, payload.hex().upper()))
    try:
        result = subprocess.run([gateway, "--decode", "--dbc", dbc, "--can", "candump:" + log.name,
                                 "--fast"], capture_output=True, text=True, timeout=60)
    finally:
        os.unlink(log.name)
    check(result.returncode == 0, "decode failed: " + result.stderr)
    lines = result.stdout.splitlines()
    check(len(lines) == len(frames), "%d frames decoded of %d" % (len(lines), len(frames)))
    for line, (fid, _, expected) in zip(lines, frames):
        compare(line, expected, "id 0x%X" % fid)
    print("canmatrix: %d frames of %d messages agree" % (len(frames), len(db.frames)))


def python_can_cross_check(gateway, dbc):
    db = canmatrix.formats.loadp_flat(dbc)
    frames = [f for f in random_frames(db, random.Random(9), 2)]
    # A port of its own (not the default 43113), so no other test's frames reach it.
    receiver = Process([gateway, "--decode", "--dbc", dbc, "--can", "udp-multicast://239.74.163.2:43121",
                        "--count", str(len(frames)), "--timeout", "30"], name="gateway")
    try:
        time.sleep(0.5)  # joined the group
        with can.Bus(interface="udp_multicast", channel="239.74.163.2", port=43121) as bus:
            for fid, payload, _ in frames:
                bus.send(can.Message(arbitration_id=fid, data=bytes(payload),
                                     is_extended_id=False))
                time.sleep(0.01)
        for fid, _, expected in frames:
            line = receiver.next_line(10.0)
            check(line is not None, "the gateway received nothing over udp_multicast; stderr: %r"
                  % receiver.stderr_lines)
            record = json.loads(line)
            check(record["id"] == fid, "frame order: %r" % record)
            compare(line, expected, "udp 0x%X" % fid)
        check(receiver.wait(10) == 0, "gateway exit")
    finally:
        receiver.stop()
    print("python-can udp_multicast: %d frames received and decoded" % len(frames))


def bad_input(gateway, dbc):
    """Every kind of bad frame is reported, never decoded as good data."""
    good = bytearray.fromhex("FDBC93238CB40093")  # IMU_Rates, counter 0 (e2e_vectors.txt)
    repeated = good
    bad_crc = bytearray(good)
    bad_crc[7] ^= 0x01
    out_of_range = bytearray(8)  # GNSS_Latitude raw 0x7FFFFFFF = 214.7 deg > 90
    out_of_range[0:4] = b"\x7f\xff\xff\xff"
    lines = ["(1.0) can0 100#" + good.hex(), "(1.01) can0 100#" + repeated.hex(),
             "(1.02) can0 101#" + bad_crc.hex(), "(1.03) can0 100#00112233",
             "(1.04) can0 555#0011", "(1.05) can0 110#" + out_of_range.hex(),
             "(1.06) can0 20000080#0000000000000000", "garbage"]
    with tempfile.NamedTemporaryFile("w", suffix=".log", delete=False) as log:
        log.write("\n".join(lines) + "\n")
    try:
        result = subprocess.run([gateway, "--decode", "--dbc", dbc, "--can", "candump:" + log.name,
                                 "--fast"], capture_output=True, text=True, timeout=60)
    finally:
        os.unlink(log.name)
    records = [json.loads(line) for line in result.stdout.splitlines()]
    expected = [None, "repeated counter", "wrong CRC", "DLC 4, DBC says 8", "unknown identifier",
                "GNSS_Latitude out of its DBC range", "error frame"]
    check(len(records) == len(expected), "one record per frame: %r" % records)
    for record, error in zip(records, expected):
        check(record["valid"] == (error is None) and record.get("error") == error,
              "expected %r: %r" % (error, record))
        check(error is None or "signals" not in record, "no values from a bad frame")
    check("1 malformed input" in result.stderr and ":8: " in result.stderr,
          "the malformed line is counted and located: %r" % result.stderr)
    print("bad input: every kind reported, none decoded")


if __name__ == "__main__":
    bad_input(sys.argv[1], sys.argv[2])
    canmatrix_cross_check(sys.argv[1], sys.argv[2])
    python_can_cross_check(sys.argv[1], sys.argv[2])
    print("gateway cross-check: passed")
