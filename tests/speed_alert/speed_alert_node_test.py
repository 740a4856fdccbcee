"""The speed alert node on the bus, in lockstep time under aras-clock (so that the machine's load
cannot change a decision). A rider holding 100 km/h towards a 50 km/h limit 300 m ahead hears of it
as CAUTIONARY about 207 m before it (reaction margin plus comfortable braking to 55 km/h), then
IMMINENT inside it; a rider at a legal 45 km/h through the same change is never warned. The feeder
records every aras/warning sample. The same approach once more in free-running simulated time
(node.clock: sim, the clock at 4x real time, no acknowledgements): the nodes stamp and judge in
that time, and the clock keeps its factor.

usage: speed_alert_node_test.py ARAS_SPEED_ALERT SPEED_FEEDER ARAS_CLOCK
"""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check, lockstep_run, sim_run  # noqa: E402

NONE, CAUTIONARY, IMMINENT, UNAVAILABLE = range(4)
SPEED_ALERT = 1  # ARAS_FUNCTION_SPEED_ALERT
KMH = 1 / 3.6
ZONE = 300.0  # where the 50 km/h limit starts [m]


def lockstep_ride(alert, feeder, clock, speed, zone, duration):
    """Every SPEED_ALERT warning the feeder received riding at `speed` [m/s] for `duration` [s]
    towards a 50 km/h limit from `zone` [m] on."""
    samples = lockstep_run(clock, [
        ("speed_feeder", [feeder, "--speed", repr(speed), "--zone-start", repr(zone)]),
        ("speed_alert", [alert])], duration, timeout=240)
    warnings = [s for s in samples if s["function"] == SPEED_ALERT]
    check(len(warnings) >= 9 * duration, "%d warnings in %g s at 10 Hz" % (len(warnings), duration))
    return warnings


def too_fast(alert, feeder, clock):
    warnings = lockstep_ride(alert, feeder, clock, 100 * KMH, ZONE, 12.5)  # the zone at 10.8 s
    judged = [w for w in warnings if w["level"] != UNAVAILABLE]
    check(all(w["t"] < 0.5 for w in warnings if w["level"] == UNAVAILABLE),
          "UNAVAILABLE only before the first inputs")
    first = next(w for w in judged if w["level"] != NONE)
    check(first["level"] == CAUTIONARY, "CAUTIONARY first: %r" % first)
    check(190 <= first["distance_to_event"] <= 215,
          "first warning %.0f m before the 50 km/h limit" % first["distance_to_event"])
    check(abs(first["position"] + first["distance_to_event"] - ZONE) < 5,
          "distance to the zone's start: %r" % first)
    check(first["recommended_accel"] == -1.5, "advice is the comfortable deceleration: %r" % first)
    for w in judged:
        if w["position"] < first["position"]:
            check(w["level"] == NONE, "warned %.0f m before the limit" % (ZONE - w["position"]))
        elif w["position"] < ZONE:
            check(w["level"] == CAUTIONARY, "CAUTIONARY all the way to the limit: %r" % w)
    inside = [w for w in judged if w["position"] >= ZONE + 6]  # two steps after entering it
    check(len(inside) >= 10, "%d warnings inside the 50 km/h zone" % len(inside))
    for w in inside:
        check(w["level"] == IMMINENT and w["distance_to_event"] == 0,
              "IMMINENT inside the zone at 100 km/h: %r" % w)
    check("where the limit is 13.9 m/s (50 km/h)" in inside[0]["reason"],
          "reason: %r" % inside[0])
    return first


def legal(alert, feeder, clock):
    zone = 100.0
    warnings = lockstep_ride(alert, feeder, clock, 45 * KMH, zone, 10.0)  # the zone at 8 s
    judged = [w for w in warnings if w["level"] != UNAVAILABLE]
    check(any(w["position"] > zone + 10 for w in judged), "rode into the 50 km/h zone")
    for w in judged:
        check(w["level"] == NONE, "warned at a legal 45 km/h: %r" % w)


def simulated_at_four_times_real_time(alert, feeder, clock):
    duration, factor = 12.5, 4.0
    samples, end = sim_run(clock, [
        ("speed_feeder", [feeder, "--speed", repr(100 * KMH), "--zone-start", repr(ZONE)]),
        ("speed_alert", [alert])], duration, factor, timeout=240)
    check(end["wall_time"] >= 0.95 * duration / factor,
          "%.2f s of wall time for %.1f s at %gx" % (end["wall_time"], duration, factor))
    warnings = [s for s in samples if s["function"] == SPEED_ALERT]
    check(len(warnings) >= 5 * duration, "%d warnings in %g simulated s" % (len(warnings), duration))
    check(all(0.0 <= w["t"] <= duration + 0.011 for w in warnings),
          "the feeder's clock is the simulated one")
    first = next(w for w in warnings if w["level"] not in (NONE, UNAVAILABLE))
    # Free-running: a sample may arrive a step or two late in simulated time (1 m at 100 km/h).
    check(first["level"] == CAUTIONARY and 185 <= first["distance_to_event"] <= 220,
          "first warning %r" % first)
    inside = [w for w in warnings if w["position"] >= ZONE + 10]
    # Free-running on a loaded machine an input may age past its deadline in simulated time: the
    # node then says UNAVAILABLE, which is honest; what it must never say inside is less.
    check(any(w["level"] == IMMINENT for w in inside), "IMMINENT inside the zone")
    check(all(w["level"] in (IMMINENT, UNAVAILABLE) for w in inside),
          "inside the zone only IMMINENT or UNAVAILABLE: %r"
          % sorted(set(w["level"] for w in inside)))
    return end


def main(alert, feeder, clock):
    first = too_fast(alert, feeder, clock)
    legal(alert, feeder, clock)
    end = simulated_at_four_times_real_time(alert, feeder, clock)
    print("simulated time at 4x: %.1f s in %.2f s of wall time" % (end["sim_time"],
                                                                   end["wall_time"]))
    print("CAUTIONARY %.0f m (%.1f s) before the 50 km/h limit at 100 km/h; none at 45 km/h"
          % (first["distance_to_event"], first["time_to_event"]))


if __name__ == "__main__":
    main(*sys.argv[1:4])
    print("speed alert node: passed")
