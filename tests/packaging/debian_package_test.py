"""The Debian package: built with CPack from the build tree, inspected, installed and run.

1. Contents: every binary a unit starts, each unit and the target, the preset, the system user's
   sysusers.d file, the default configuration, the DDS profiles, the DBC and the maps; files only
   under /usr and /etc/aras, every file in /etc/aras a conffile; binaries stripped.
2. Dependencies: dpkg-shlibdeps found the runtime libraries (Fast DDS, Ipopt, yaml-cpp, ...).
3. Installed with dpkg into a fresh root (a copy-on-write view of this machine in a mount
   namespace of its own, so its Debian packages are what dpkg checks the dependencies against and
   nothing lands on the machine): postinst makes the system user `aras`; one node started from
   the installed tree as that user finds /etc/aras, sends READY=1 and stops on SIGTERM with exit
   0; `dpkg --remove` takes the binaries and keeps the configuration.

usage: debian_package_test.py CPACK_CONFIG
"""

import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check  # noqa: E402

RUNTIME_LIBRARIES = ["libfastrtps2.9", "libfastcdr1", "coinor-libipopt1v5", "libyaml-cpp0.7",
                     "libsystemd0", "libproj25", "libpugixml1v5"]
EXPECTED_FILES = ["/usr/lib/systemd/system/aras.target",
                  "/usr/lib/systemd/system-preset/90-aras.preset",
                  "/usr/lib/sysusers.d/aras.conf",
                  "/etc/aras/dds/aras_profiles.xml", "/etc/aras/dds/aras_topics.xml",
                  "/etc/aras/dds/vehicle_participant.xml", "/etc/aras/can/motorcycle.dbc",
                  "/etc/aras/launch/vehicle.yaml", "/etc/aras/cw/cw.yaml",
                  "/etc/aras/maps/demo_curves.xodr", "/usr/bin/aras-shm-clean"]

# Runs as root in a mount namespace: a tmpfs-backed overlay over /, /proc, /dev and the test's
# directory inside, then dpkg and the node chrooted there.
INSTALL_AND_RUN = r"""
set -eu
if ! mount --make-rprivate / 2>/dev/null; then
  # In a chroot / is no mount point: the work directory is made one, private, everything is
  # mounted below it, and it is detached at the end whatever the propagation above it.
  mount --bind $WORK $WORK
  mount --make-private $WORK
  trap 'umount -l $WORK' EXIT
fi
root=$WORK/root
mount -t tmpfs tmpfs $WORK/layers
mkdir -p $WORK/layers/upper $WORK/layers/work $root
mount -t overlay overlay -o lowerdir=/,upperdir=$WORK/layers/upper,workdir=$WORK/layers/work $root
mount -t proc proc $root/proc
mount --rbind /dev $root/dev
mkdir -p $root/run/aras-test
mount --bind $WORK/share $root/run/aras-test
chroot $root dpkg -i /run/aras-test/package.deb
chroot $root getent passwd aras
chroot $root sh -c 'ls -l /usr/bin/aras-road-node /etc/aras/road/road.yaml'
chroot $root setpriv --reuid=aras --regid=aras --clear-groups \
  env NOTIFY_SOCKET=/run/aras-test/notify ARAS_LOG_LEVEL=info /usr/bin/aras-road-node \
  > $WORK/share/node.out 2>&1 &
node=$!
echo "node $node"
for i in $(seq 1 200); do
  [ -e $WORK/share/ready ] && break
  sleep 0.1
done
kill -TERM $node
status=0; wait $node || status=$?
echo "node exit $status"
chroot $root dpkg --remove aras
left=$(chroot $root sh -c 'ls /usr/bin/aras-road-node 2>&1; ls /etc/aras/dds/aras_profiles.xml')
echo "after remove: $left"
"""


def run(args, **kwargs):
    result = subprocess.run(args, capture_output=True, text=True, **kwargs)
    check(result.returncode == 0, "%s: exit %d\n%s%s" % (" ".join(args), result.returncode,
                                                         result.stdout, result.stderr))
    return result.stdout


def main():
    cpack_config = sys.argv[1]
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "out")
        run(["cpack", "--config", cpack_config, "-B", out])
        packages = [f for f in os.listdir(out) if f.endswith(".deb")]
        check(len(packages) == 1, "one package: %r" % packages)
        deb = os.path.join(out, packages[0])
        print("%s: %.1f MB" % (packages[0], os.path.getsize(deb) / 1e6))

        depends = run(["dpkg-deb", "-f", deb, "Depends"]).strip()
        for library in RUNTIME_LIBRARIES:
            check(re.search(r"(^|, )%s( |,|$)" % re.escape(library), depends),
                  "Depends names %s: %s" % (library, depends))
        print("Depends: " + depends)

        listing = run(["dpkg-deb", "-c", deb]).splitlines()
        files = sorted(line.split()[5][1:] for line in listing if not line.endswith("/"))
        for expected in EXPECTED_FILES:
            check(expected in files, "the package holds %s" % expected)
        outside = [f for f in files if not (f.startswith("/usr/") or f.startswith("/etc/aras/"))]
        check(not outside, "files only under /usr and /etc/aras: %r" % outside)
        extracted = os.path.join(work, "extracted")
        run(["dpkg-deb", "-R", deb, extracted])
        services = [f for f in files if re.match(r"/usr/lib/systemd/system/aras-.*\.service$", f)]
        check(len(services) >= 7, "a unit per component: %r" % services)
        for service in services:
            text = open(extracted + service).read()
            for command in re.findall(r"^Exec\w*=(\S+)", text, re.M):
                check(command in files,
                      "%s starts %s, which the package holds" % (service, command))
        conffiles = open(os.path.join(extracted, "DEBIAN", "conffiles")).read().split()
        in_etc = [f for f in files if f.startswith("/etc/")]
        check(sorted(conffiles) == in_etc,
              "every file in /etc/aras a conffile: missing %r, extra %r" %
              (sorted(set(in_etc) - set(conffiles)), sorted(set(conffiles) - set(in_etc))))
        sections = run(["readelf", "--sections", "--wide", extracted + "/usr/bin/aras-cw"])
        check(".debug_info" not in sections, "binaries stripped of their debug information")
        print("%d files: %d units, %d conffiles" % (len(files), len(services) + 1, len(conffiles)))

        share = os.path.join(work, "share")
        os.makedirs(share)
        os.makedirs(os.path.join(work, "layers"))
        shutil.copy(deb, os.path.join(share, "package.deb"))
        notify = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        notify.bind(os.path.join(share, "notify"))
        os.chmod(os.path.join(share, "notify"), 0o777)
        os.chmod(share, 0o777)
        installer = subprocess.Popen(["unshare", "--mount", "--propagation", "unchanged", "sh",
                                      "-c", INSTALL_AND_RUN], env=dict(os.environ, WORK=work),
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        notify.settimeout(60.0)
        messages = ""
        try:
            while "READY=1" not in messages:
                messages += notify.recv(4096).decode() + "\n"
        except socket.timeout:
            pass
        open(os.path.join(share, "ready"), "w").close()
        output, _ = installer.communicate(timeout=120)
        node = open(os.path.join(share, "node.out")).read() if os.path.exists(
            os.path.join(share, "node.out")) else ""
        check(installer.returncode == 0, "install and run, exit %d:\n%s\nnode:\n%s" %
              (installer.returncode, output, node))
        check(re.search(r"^aras:x:\d+:\d+:", output, re.M),
              "postinst made the user aras:\n" + output)
        check("READY=1" in messages, "the installed node sent READY=1: %r\n%s\nnode:\n%s" %
              (messages, output, node))
        check("node exit 0" in output, "the node stopped on SIGTERM with exit 0:\n%s\n%s" %
              (output, node))
        check(re.search(r"after remove: .*No such file.*\n/etc/aras/dds/aras_profiles.xml$", output,
                        re.M),
              "dpkg --remove took the binaries, kept the configuration:\n" + output)
        print("installed in a fresh root, user aras made, aras-road-node READY=1 as aras, "
              "stopped with exit 0, removed")
    print("PASS")


if __name__ == "__main__":
    main()
