#!/bin/sh
# PID 1 of the guest that socketcan_kernel_test.py boots: Debian's kernel with its own CAN modules,
# a vcan0, and the gateway on it. Every result goes to the console between "@@ begin NAME" and
# "@@ end NAME" lines, for the host to judge; "@@ fail WHAT" when a step could not run. The host
# writes /guest.env (the programs' paths, the frames to play) into the same initramfs.
# Busybox's shell and tools, iproute2's ip (busybox's knows no vcan) and can-utils.
export PATH=/bin:/usr/bin:/sbin:/usr/sbin
mkdir -p /proc /sys /dev
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
# The initramfs itself is writable: /tmp is not mounted over, since the programs may live there.
mkdir -p /dev/shm /tmp
mount -t tmpfs shm /dev/shm # where a node looks for dead processes' Fast DDS files
. /guest.env

fail() {
    echo "@@ fail $*"
    for log in /tmp/*.err; do [ -s "$log" ] && echo "$log:" && cat "$log"; done
    poweroff -f
}
show() { # NAME FILE: the file on the console
    echo "@@ begin $1"
    cat "$2"
    echo "@@ end $1"
}
# until COMMAND... succeeds, at most 60 s (a program's start is slow under emulation); else
# fail naming WHAT
wait_until() {
    what=$1
    shift
    tries=0
    while ! "$@"; do
        tries=$((tries + 1))
        [ $tries -gt 600 ] && fail "$what after 60 s"
        sleep 0.1
    done
}
has_line() { grep -q "$2" "$1"; }
# the kernel lists N receivers on vcan0 in /proc/net/can/LIST: the sockets bound, filters set
has_receivers() { [ "$(grep -c ' vcan0 ' "/proc/net/can/$1")" -ge "$2" ]; }
wait_receivers() { wait_until "no $2 receivers in /proc/net/can/$1" has_receivers "$1" "$2"; }

for module in can can-raw can-dev vcan; do
    insmod "/modules/$module.ko" || fail "insmod $module"
done
ip link set lo up
ip link set lo multicast on
ip link add dev vcan0 type vcan || fail "ip link add vcan0 type vcan"
ip link set vcan0 up || fail "ip link set vcan0 up"
echo "@@ kernel $(uname -r)"

# 1. The bench mode: what cansend puts on vcan0, decoded one JSON line per frame.
"$GATEWAY" --decode --dbc "$DBC" --can socketcan:vcan0 --count "$DECODE_COUNT" --timeout 120 \
    >/tmp/decoded 2>/tmp/decode.err &
decoder=$!
wait_receivers rcvlist_all 1
for frame in $DECODE_FRAMES; do
    cansend vcan0 "$frame" || fail "cansend vcan0 $frame"
done
wait $decoder
echo "@@ decode exit $?"
show decoded /tmp/decoded
show decode.err /tmp/decode.err

# 2. The node: its kernel filters, what it receives of a played log, what it sends.
candump -L vcan0 >/tmp/bus.log &
candump=$!
"$GATEWAY" --can socketcan:vcan0 --record /tmp/received.log 2>/tmp/gateway.err &
gateway=$!
"$HMI" 2>/tmp/hmi.err &
hmi=$!
"$TOPIC" echo aras/sensor/imu --json --count 3 --timeout 120 >/tmp/imu 2>/tmp/imu.err &
imu=$!
"$TOPIC" echo aras/health --json --count 1000000 >/tmp/health 2>/tmp/health.err &
health=$!
wait_receivers rcvlist_all 1    # candump (no filter)
wait_receivers rcvlist_sff 1    # the gateway's identifiers
wait_receivers rcvlist_err 1    # and its error frames
show rcvlist_sff /proc/net/can/rcvlist_sff
# The gateway reads its socket once its node is up: what arrives before waits in the kernel's
# queue, which a start slowed by emulation overflows (counted, but not what is tested here).
wait_until "no gateway health in /tmp/health" has_line /tmp/health '"component_name":"gateway"'
# The log again until aras-topic has its samples: the nodes' discovery is slow under emulation.
plays=0
while kill -0 $imu 2>/dev/null; do
    [ $plays -ge 30 ] && fail "aras/sensor/imu: no 3 samples after 30 plays of the log"
    canplayer -I /played.log vcan0=can0 || fail "canplayer"
    plays=$((plays + 1))
done
wait $imu
echo "@@ imu exit $?"
echo "@@ plays $plays"
sleep 1                         # the gateway's health of the last played second, and more sends
kill $hmi $gateway $health
wait $hmi $gateway $health
sleep 0.2
kill $candump
show received /tmp/received.log
show bus /tmp/bus.log
show imu /tmp/imu
show health /tmp/health
for log in gateway hmi imu health; do show "$log.err" "/tmp/$log.err"; done
echo "@@ done"
poweroff -f
