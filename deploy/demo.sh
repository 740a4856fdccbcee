#!/usr/bin/env bash
# The demo, run by `deploy/aras demo` inside a loopback-only network namespace: a rider holds
# 25 m/s (90 km/h) on a straight towards a 60 m radius curve whose comfortable speed is about
# 15 m/s. The Curve Warning planner replans every 2.5 m (10 Hz at that speed), warm-started as
# the node does; the timeline shows the distance to the curve, the minimum of the planned speed,
# the plan's initial jerk and the warning level, then where the warnings started.
set -euo pipefail

build_dir="${ARAS_BUILD_DIR:?}"
root="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/.." && pwd)"
plan="$build_dir/components/cw/aras-plan"
road="$root/config/maps/approach_curve.xodr"
timeline="$(mktemp)"
trap 'rm -f "$timeline"' EXIT

echo "Curve Warning demo: $road"
"$build_dir/components/road/aras-road" info --xodr "$road" | sed -n '3,6p'
echo
echo "rider at 25.0 m/s from s = 100 m, constant speed; plans every 2.5 m:"
"$plan" --road "$road" --s0 100 --speed 25 --approach 300 --step 2.5 > "$timeline"

# Every 20 m, and every plan where the warning level changes.
awk 'NR == 1 { print; next }
     /^[0-9]+ plans:/ { summary = $0; next }
     { level = $7; if (level != last || NR % 8 == 2) print; last = level }
     END { print ""; print summary }' "$timeline"

echo
awk '/^ *[0-9]/ && $7 == "cautionary" && !c { c = 1; printf "CAUTIONARY from s = %s m, %s before the curve start (%.1f s at %s m/s)\n", $1, $3, $3 / $2, $2 }
     /^ *[0-9]/ && $7 == "imminent" && !i { i = 1; printf "IMMINENT   from s = %s m, %s before the curve start (%.1f s at %s m/s)\n", $1, $3, $3 / $2, $2 }' \
  "$timeline"
echo "(the paper: no warning at 180 m, a warning at 60 m, 2.5 s before the curve)"
