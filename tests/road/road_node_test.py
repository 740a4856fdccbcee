"""The road node on the bus, and the chain state -> road -> cw -> warning.

A vehicle runs down the 400 m straight of config/maps/approach_curve.xodr at 25 m/s towards its
60 m radius curve: the road node publishes the road ahead (valid, lane -1, distance to the curve
shrinking); off the map the road ahead is invalid and the cw node's warning UNAVAILABLE. (The
chain's warnings before the curve: tests/runtime/lockstep_test.py, in lockstep time.)

usage: road_node_test.py ARAS_ROAD_NODE ARAS_CW LOCKSTEP_RIDER ARAS_TOPIC
"""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import Process, check  # noqa: E402


def main(road_node, cw, feeder, topic):
    road = Process([road_node], name="aras-road-node")
    planner = Process([cw], name="aras-cw")
    ahead = Process([topic, "echo", "aras/road/ahead", "--json"], name="road echo")
    warnings = Process([topic, "echo", "aras/warning", "--json"], name="warning echo")
    vehicle = None
    try:
        invalid = ahead.wait_json(lambda a: not a["valid"], 15.0, "invalid road ahead without state")
        check(invalid["kappa"] == [], "no samples while invalid")
        vehicle = Process([feeder, "--x", "100", "--y", "-1.75", "--yaw", "0", "--speed", "25"],
                          name="state feeder")
        first = ahead.wait_json(lambda a: a["valid"], 10.0, "a valid road ahead")
        check(first["road_id"] == "1" and first["lane_id"] == -1, "lane: %r" % first["lane_id"])
        check(abs(first["n"]) < 0.2 and abs(first["alpha"]) < 0.01, "on the lane centre")
        check(len(first["kappa"]) == 401 and first["sample_spacing"] == 1.0, "400 m every 1 m")
        check(first["speed_limit"][0] == 25.0, "90 km/h")
        check(abs(first["s"] + first["distance_to_next_curve"] - 404) < 3,
              "curve start near s = 404: s %.1f + %.1f" % (first["s"], first["distance_to_next_curve"]))
        later = ahead.wait_json(lambda a: a["valid"] and a["s"] > first["s"] + 20, 5.0,
                                "the vehicle moving on")
        check(later["distance_to_next_curve"] < first["distance_to_next_curve"], "curve nearer")

        # When the chain warns (the rider's timing before the curve) is judged in lockstep time,
        # where load cannot move it: tests/runtime/lockstep_test.py.
        vehicle.stop()

        vehicle = Process([feeder, "--x", "100", "--y", "300", "--yaw", "0", "--speed", "25"],
                          name="off-map feeder")
        off = ahead.wait_json(lambda a: not a["valid"], 10.0, "invalid road ahead off the map")
        check(off["distance_to_next_curve"] == -1.0, "nothing ahead off the map")
        warnings.wait_json(lambda w: w["level"] == "WARNING_LEVEL_UNAVAILABLE", 5.0,
                           "UNAVAILABLE off the map")
    finally:
        for process in (vehicle, warnings, ahead, planner, road):
            if process is not None:
                process.stop()


if __name__ == "__main__":
    main(*sys.argv[1:5])
    print("road node chain: passed")
