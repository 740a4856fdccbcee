#!/usr/bin/env bash
# The demo, run by `deploy/aras demo` inside a loopback-only network namespace: the whole ARAS
# chain, every process on its own (config/launch/demo.yaml, started by aras-launch): the ride
# simulator and the gateway on a udp-multicast CAN bus, fusion, the digital road, the curve
# warning, the speed alert, the frontal collision warning, the HMI manager, the recorder and the
# monitor on the DDS bus, the HMI's commands back to the simulated rider. By default the reactive
# rider on the S-bends of config/maps/demo_curves.xodr, a 50 km/h village at 800 m and a car ahead
# slowing for it, the "effective" HMI, in lockstep time. The monitor prints one line per event and a summary,
# the launcher one line per process (CPU, memory); each process's log and the recorder's MCAP file
# (ride.mcap) are in the log directory, and aras-eval's report and figures of the ride in its
# eval/ directory.
#   deploy/aras demo [--scenario FILE] [--rider NAME|FILE] [--hmi acceptance|effective|off]
#                    [--clock lockstep|fast|real] [--duration S] [--log-dir DIR] [--can URL]
set -euo pipefail

build_dir="${ARAS_BUILD_DIR:?}"
root="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/.." && pwd)"
usage="usage: deploy/aras demo [--scenario FILE] [--rider NAME|FILE] [--hmi acceptance|effective|off] [--clock lockstep|fast|real] [--duration S] [--log-dir DIR] [--can URL]"

scenario="$root/config/scenarios/demo.yaml"
hmi=effective
clock=lockstep
duration=0
log_dir="$build_dir/demo-logs"
can=""
rider=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scenario) scenario="$(readlink -f "${2:?$usage}")"; shift 2 ;;
    --rider) rider="${2:?$usage}"; shift 2 ;;  # a file, or a name of config/scenarios/riders/
    --hmi) hmi="${2:?$usage}"; shift 2 ;;
    --clock) clock="${2:?$usage}"; shift 2 ;;
    --duration) duration="${2:?$usage}"; shift 2 ;;
    --log-dir) log_dir="${2:?$usage}"; shift 2 ;;
    --can) can="${2:?$usage}"; shift 2 ;;  # the simulated CAN bus (one per concurrent run)
    -h|--help) echo "$usage"; exit 0 ;;
    *) echo "deploy/aras demo: unknown option '$1'" >&2; echo "$usage" >&2; exit 2 ;;
  esac
done
case "$clock" in
  lockstep) node_clock=lockstep ;;
  fast|real) node_clock=sim ;;
  *) echo "deploy/aras demo: --clock: lockstep, fast or real, not '$clock'" >&2; exit 2 ;;
esac
case "$hmi" in
  acceptance|effective|off) ;;
  *) echo "deploy/aras demo: --hmi: acceptance, effective or off, not '$hmi'" >&2; exit 2 ;;
esac
[[ -f "$scenario" ]] || { echo "deploy/aras demo: --scenario: no file '$scenario'" >&2; exit 2; }
if [[ -n "$rider" ]]; then
  if [[ -f "$rider" ]]; then
    rider="$(readlink -f "$rider")"
  elif [[ -f "$root/config/scenarios/riders/$rider.yaml" ]]; then
    rider="$root/config/scenarios/riders/$rider.yaml"
  else
    riders="$(cd "$root/config/scenarios/riders" && ls ./*.yaml | sed 's|^./||; s|\.yaml$||' | paste -sd,)"
    echo "deploy/aras demo: --rider: no file '$rider' and no rider of that name ($riders)" >&2
    exit 2
  fi
fi
# The road node and fusion need the scenario's map.
map="$(sed -n 's/^road:[[:space:]]*\([^[:space:]#]*\).*/\1/p' "$scenario")"
[[ "$map" = /* ]] || map="$(dirname "$scenario")/$map"

bins=()
for dir in "$build_dir"/components/*/ "$build_dir"/gateway/; do bins+=(--bin "$dir"); done
echo "ARAS demo: $(basename "$scenario")${rider:+ with $(basename "$rider" .yaml)}, HMI setup '$hmi', $clock time; logs in $log_dir"
echo
status=0
"$build_dir/components/launch/aras-launch" "$root/config/launch/demo.yaml" "${bins[@]}" \
  --log-dir "$log_dir" --set "scenario=$scenario" --set "map=$map" --set "hmi_setup=$hmi" \
  --set "node_clock=$node_clock" --set "sim_clock=$clock" --set "duration=$duration" \
  --set "rider=$rider" --set "recording=$log_dir/ride.mcap" \
  ${can:+--set "can=$can"} || status=$?
echo
echo "the ride (aras-ridesim): $(grep -h '"event":"summary"' "$log_dir/ridesim.log" || echo 'no summary')"
echo "logs: $log_dir/*.log; the recording (MCAP, opens in Foxglove): $log_dir/ride.mcap"
# The ride's evaluation: the report, its tables and Figs. 6, 7 and 10 (aras-eval).
if [[ -f "$log_dir/ride.mcap" ]]; then
  echo
  "$build_dir/components/eval/aras-eval" "$log_dir/ride.mcap" --output "$log_dir/eval" ||
    status=$?
fi
exit "$status"
