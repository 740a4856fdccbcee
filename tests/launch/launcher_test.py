"""aras-launch with stand-in processes (this interpreter running a few lines each): the order and
sd_notify readiness, the run ending with its main process, a process that dies named with its
status, SIGTERM stopping everything, and a process that never gets ready.

usage: launcher_test.py ARAS_LAUNCH
"""

import os
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check, die_with_parent  # noqa: E402

LAUNCH = sys.argv[1]

# A stand-in node: notes its start, says READY=1 unless told not to, exits 0 on SIGTERM, or
# after a while with a status of its own.
NODE = r'''
import os, signal, socket, sys, time
name, order, ready, lifetime, status = sys.argv[1:6]
signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
open(order, "a").write(name + "\n")
address = os.environ.get("NOTIFY_SOCKET", "")
if ready == "yes" and address:
    s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    s.sendto(b"READY=1", "\0" + address[1:] if address.startswith("@") else address)
time.sleep(float(lifetime))
sys.exit(int(status))
'''


def launch_file(workdir, processes):
    script = os.path.join(workdir, "node.py")
    open(script, "w").write(NODE)
    order = os.path.join(workdir, "order")
    open(order, "w").close()
    lines = ["processes:"]
    for name, ready, lifetime, status, extra in processes:
        lines.append("  %s:" % name)
        lines.append("    command: %s" % sys.executable)
        lines.append("    args: [%s, %s, %s, %s, '%s', '%s']" % (script, name, order, ready,
                                                                 lifetime, status))
        for key, value in extra.items():
            lines.append("    %s: %s" % (key, value))
    path = os.path.join(workdir, "launch.yaml")
    open(path, "w").write("\n".join(lines) + "\n")
    return path, order


def run(path, timeout=60, stop_after=None):
    proc = subprocess.Popen([LAUNCH, path], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, preexec_fn=die_with_parent)
    if stop_after is not None:
        time.sleep(stop_after)
        proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


def main():
    with tempfile.TemporaryDirectory() as workdir:
        path, order = launch_file(workdir, [("a", "yes", 30, 0, {}), ("b", "yes", 30, 0, {}),
                                            ("ride", "no", 1, 0, {"ready": "started",
                                                                  "main": "true"})])
        code, out, err = run(path)
        check(code == 0, "main ended 0: exit %d: %s" % (code, err))
        check(open(order).read().split() == ["a", "b", "ride"], "order %r" % open(order).read())
        check("ride (main) exited with status 0" in err, err)
        rows = [line.split()[0] for line in out.splitlines()[1:]]
        check(rows == ["a", "b", "ride"] and "exited with status 0" in out, out)

        path, _ = launch_file(workdir, [("a", "yes", 30, 0, {}), ("fusion", "yes", 0.5, 3, {}),
                                        ("ride", "no", 30, 0, {"ready": "started",
                                                               "main": "true"})])
        code, out, err = run(path)
        check(code == 1, "a process died: exit %d" % code)
        check("fusion exited with status 3: stopping the others" in err, err)

        path, _ = launch_file(workdir, [("a", "yes", 30, 0, {}),
                                        ("ride", "no", 30, 0, {"ready": "started",
                                                               "main": "true"})])
        started = time.monotonic()
        code, out, err = run(path, stop_after=1.5)
        check(code == 130, "SIGTERM: exit %d: %s" % (code, err))
        check(time.monotonic() - started < 10, "stopped promptly")
        check(out.count("exited with status 0") == 2, "both stopped cleanly: %s" % out)

        path, _ = launch_file(workdir, [("late", "no", 30, 0, {"ready_timeout": 0.5})])
        code, out, err = run(path)
        check(code == 1 and "late not ready within 0.5 s" in err, "%d %s" % (code, err))

        path, _ = launch_file(workdir, [("a", "yes", 30, 0, {"colour": "red"})])
        code, out, err = run(path)
        check(code == 2 and len(err.strip().splitlines()) == 1 and "unknown key" in err,
              "bad file: %d %r" % (code, err))
    print("PASS")


if __name__ == "__main__":
    main()
