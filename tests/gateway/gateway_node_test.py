"""The gateway node between python-can (udp_multicast, a separate process's view of the CAN bus)
and DDS: sensor frames become aras/sensor/* samples in SI units, a frame with a wrong CRC is
dropped and counted (so are datagrams that are not one frame), and the cw node's warnings come
back as ARAS_Warning frames with a valid counter and CRC that decode to the published values.

usage: gateway_node_test.py ARAS_GATEWAY ARAS_TOPIC ARAS_CW DBC
"""

import json
import logging
import math
import os
import socket
import subprocess
import sys
import tempfile
import threading
import time

logging.disable(logging.CRITICAL)

import can  # noqa: E402
import canmatrix  # noqa: E402
import canmatrix.formats  # noqa: E402
import msgpack  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402
from cross_check_test import protect  # noqa: E402
from e2e import frame_crc  # noqa: E402

PORT = 43122  # a multicast port of its own, not the shipped 43113

RAW = {  # raw values of one consistent set of sensor frames
    "IMU_Rates": {"IMU_RollRate": 1000, "IMU_PitchRate": -200, "IMU_YawRate": 1500,
                  "IMU_RatesStatus": 0},
    "IMU_Accel": {"IMU_AccelX": -1200, "IMU_AccelY": 300, "IMU_AccelZ": 9810,
                  "IMU_AccelStatus": 0},
    "GNSS_Position": {"GNSS_Latitude": 454064000, "GNSS_Longitude": 119000000},
    "GNSS_Velocity": {"GNSS_Speed": 2000, "GNSS_Course": 9000, "GNSS_Altitude": 1234,
                      "GNSS_FixType": 3, "GNSS_NumSats": 12, "GNSS_HorizontalAccuracy": 15},
    "VIF_WheelSpeed": {"VIF_FrontWheelSpeed": 2010, "VIF_RearWheelSpeed": 2020,
                       "VIF_VehicleSpeed": 2050, "VIF_WheelStatus": 4},
    "VIF_RiderInput": {"VIF_Throttle": 50, "VIF_FrontBrakePressure": 200,
                       "VIF_RearBrakePressure": 100, "VIF_BrakeSwitch": 1, "VIF_Gear": 3,
                       "VIF_EngineSpeed": 1200, "VIF_RiderStatus": 0},
    "RADAR_Target": {"RADAR_Range": 4550, "RADAR_RangeRate": -300, "RADAR_Azimuth": 50,
                     "RADAR_TargetValid": 1, "RADAR_Status": 0},
}


class Sender(threading.Thread):
    """Sends every sensor message at its DBC cycle with counter and CRC, like the ECUs."""

    def __init__(self, db, bus, corrupt_after=None):
        super().__init__(daemon=True)
        self.db, self.bus, self.stop, self.corrupt_after = db, bus, False, corrupt_after

    def run(self):
        counters = {}
        start = time.monotonic()
        tick = 0
        while not self.stop:
            for name, raw in RAW.items():
                frame = self.db.frame_by_name(name)
                cycle = int(frame.attributes.get("GenMsgCycleTime", 10))
                if (tick * 10) % cycle:
                    continue
                values = dict(raw)
                counter = next((s.name for s in frame.signals if s.name.endswith("Counter")), None)
                if counter:
                    values[counter] = counters.get(name, 0)
                    counters[name] = (counters.get(name, 0) + 1) % 16
                payload = bytearray(frame.encode(values))
                if counter:
                    protect(frame.arbitration_id.id, payload)
                    if self.corrupt_after is not None and time.monotonic() - start > self.corrupt_after:
                        payload[7] ^= 0xFF  # wrong CRC from now on
                self.bus.send(can.Message(arbitration_id=frame.arbitration_id.id,
                                          data=bytes(payload), is_extended_id=False))
            tick += 1
            time.sleep(max(0.0, start + tick * 0.01 - time.monotonic()))


def first(process, what, predicate=lambda s: True, timeout=10.0):
    return process.wait_json(predicate, timeout, what)


def main(gateway, topic, cw, dbc):
    db = canmatrix.formats.loadp_flat(dbc)
    record = tempfile.NamedTemporaryFile(suffix=".log", delete=False).name
    # A multicast port of its own (not the shipped 43113), as its DDS domain is its own.
    node = Process([gateway, "--record", record, "--can", "udp-multicast://239.74.163.2:%d" % PORT],
                   name="aras-gateway")
    echoes = {t: Process([topic, "echo", "aras/sensor/" + t, "--json"], name=t)
              for t in ("imu", "gnss", "vehicle", "radar")}
    bus = can.Bus(interface="udp_multicast", channel="239.74.163.2", port=PORT)
    sender = Sender(db, bus)
    planner = None
    try:
        time.sleep(1.0)
        sender.start()
        imu = first(echoes["imu"], "IMU sample", lambda s: s["rates_valid"] and s["accel_valid"])
        check(abs(imu["roll_rate"] - 0.1) < 1e-9 and abs(imu["yaw_rate"] - 0.15) < 1e-9, "rates %r" % imu)
        check(abs(imu["accel_z"] - 9.81) < 1e-9 and abs(imu["accel_x"] + 1.2) < 1e-9, "accel %r" % imu)
        check(imu["header"]["source"] == "gateway", "source %r" % imu["header"])
        gnss = first(echoes["gnss"], "GNSS sample", lambda s: s["valid"])
        check(abs(gnss["latitude_deg"] - 45.4064) < 1e-9, "latitude %r" % gnss)
        check(abs(gnss["course"] - math.pi / 2) < 1e-9, "course 90 deg in rad: %r" % gnss["course"])
        check(gnss["fix_type"] == "GNSS_FIX_3D" and gnss["satellites"] == 12, "fix %r" % gnss)
        vehicle = first(echoes["vehicle"], "vehicle sample",
                        lambda s: s["wheel_speeds_valid"] and s["rider_inputs_valid"])
        check(abs(vehicle["throttle"] - 0.2) < 1e-9, "throttle 20 %% as 0.2: %r" % vehicle["throttle"])
        check(abs(vehicle["front_brake_pressure"] - 10.0e5) < 1e-3, "10 bar in Pa: %r" % vehicle)
        check(abs(vehicle["engine_speed"] - 6000 * 2 * math.pi / 60) < 1e-6, "rpm in rad/s")
        check(vehicle["abs_active"] and vehicle["gear"] == 3, "bits and gear: %r" % vehicle)
        radar = first(echoes["radar"], "radar sample", lambda s: s["valid"])
        check(abs(radar["range"] - 45.5) < 1e-9 and radar["target_valid"], "radar %r" % radar)

        # The cw node's UNAVAILABLE warning (no state, no road) comes back on CAN.
        planner = Process([cw], name="aras-cw")
        deadline = time.monotonic() + 15.0
        frames = []
        while time.monotonic() < deadline and len(frames) < 3:
            message = bus.recv(timeout=1.0)
            if message is not None and message.arbitration_id == 0x300:
                frames.append(message)
        check(len(frames) == 3, "ARAS_Warning frames on CAN: %d" % len(frames))
        warning = db.frame_by_name("ARAS_Warning")
        counters = []
        for m in frames:
            data = bytes(m.data)
            check(data[7] == frame_crc(0x300, data), "CRC of %s" % data.hex())
            decoded = {k: float(v.phys_value) for k, v in warning.decode(data).items()}
            check(decoded["ARAS_Function"] == 1 and decoded["ARAS_Level"] == 7,
                  "curve warning UNAVAILABLE: %r" % decoded)
            counters.append(int(decoded["ARAS_WarningCounter"]))
        check(all((b - a) % 16 == 1 for a, b in zip(counters, counters[1:])), "counters %r" % counters)

        # Frames with a wrong CRC are dropped and counted in the gateway's health.
        sender.corrupt_after = 0.0
        health = Process([topic, "echo", "aras/health", "--json"], name="health")
        try:
            dropped = first(health, "gateway drops", lambda h: h["component_name"] == "gateway"
                            and h["drops"] > 10 and "wrong CRC" in h["reason"], timeout=10.0)
            check("IMU_Rates: wrong CRC" in dropped["reason"], "per message: %r" % dropped["reason"])
            # Datagrams that are not one frame are counted too (they never were in node mode),
            # and one larger than the read buffer is not taken for the frame it starts with.
            raw = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            raw.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton("127.0.0.1"))
            group = ("239.74.163.2", PORT)
            for i in range(100):
                raw.sendto(b"\xc1garbage %d" % i, group)
            for i in range(50):
                raw.sendto(msgpack.packb([1, 2, 3]), group)
            before = dropped["drops"]
            malformed = first(health, "malformed datagrams counted",
                              lambda h: h["component_name"] == "gateway"
                              and "malformed datagram" in h["reason"], timeout=10.0)
            check(malformed["drops"] >= before + 150, "%d drops after 150 bad datagrams, %d before"
                  % (malformed["drops"], before))
            frame = {"timestamp": time.time(), "arbitration_id": 0x100, "is_extended_id": False,
                     "is_remote_frame": False, "is_error_frame": False, "channel": None,
                     "dlc": 8, "data": bytes(8), "is_fd": False, "bitrate_switch": False,
                     "error_state_indicator": False}
            raw.sendto(msgpack.packb(frame, use_bin_type=True) + bytes(20000), group)
            first(health, "an oversized datagram refused",
                  lambda h: h["component_name"] == "gateway"
                  and "larger than any frame" in h["reason"], timeout=10.0)
            raw.close()
        finally:
            health.stop()
        # The --record log is a candump log the gateway itself can replay.
        node.stop()
        replay = subprocess.run([gateway, "--decode", "--dbc", dbc, "--can", "candump:" + record,
                                 "--fast"], capture_output=True, text=True, timeout=60)
        decoded = [json.loads(line) for line in replay.stdout.splitlines()]
        check(replay.returncode == 0 and len(decoded) > 100, "replayed %d frames" % len(decoded))
        check(any(d["valid"] and d["message"] == "IMU_Rates" for d in decoded), "valid IMU frames")
        print("gateway: sensor frames -> DDS in SI units, warnings -> CAN with E2E, bad CRC dropped")
    finally:
        sender.stop = True
        for process in [planner, node] + list(echoes.values()):
            if process is not None:
                process.stop()
        bus.shutdown()
        os.unlink(record)


if __name__ == "__main__":
    main(*sys.argv[1:5])
    print("gateway node: passed")
