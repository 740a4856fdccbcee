#!/usr/bin/env bash
# The demo, run by `deploy/aras demo` inside a loopback-only network namespace.
# What exists so far is the bus foundation: a node publishing aras/sensor/imu at 100 Hz, a node
# watching it, the topic tool inspecting the bus, and what happens when the publisher dies.
set -euo pipefail

build_dir="${ARAS_BUILD_DIR:?}"
probe="$build_dir/tests/runtime/bus_probe"
topic="$build_dir/components/topic/aras-topic"
export ARAS_DOMAIN_ID="${ARAS_DOMAIN_ID:-0}"

pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT

echo "== starting a 100 Hz aras/sensor/imu publisher and a subscriber that watches its freshness"
"$probe" pub --rate 100 >/dev/null &
publisher=$!
pids+=("$publisher")
"$probe" sub > >(sed -u 's/^/   subscriber: /') &
pids+=($!)
sleep 1

echo
echo "== aras-topic list"
"$topic" list --wait 1
echo
echo "== aras-topic echo aras/sensor/imu --count 1"
"$topic" echo aras/sensor/imu --count 1
echo "== aras-topic hz aras/sensor/imu (3 s)"
"$topic" hz aras/sensor/imu --duration 3.5
echo
echo "== killing the publisher with SIGKILL: the subscriber reports the deadline miss and the loss"
kill -KILL "$publisher"
wait "$publisher" 2>/dev/null || true
sleep 1.5
echo
echo "== aras-topic echo aras/health --count 2 (the subscriber's view, transient local)"
"$topic" echo aras/health --count 2 --json --timeout 5
