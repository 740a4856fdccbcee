"""Small process limits are one line on stderr, never a crash without a word: an address-space
limit (ulimit -v) too small for a DDS participant made Fast DDS abort on an assertion (exit
134); now the node says "out of memory" and why, and exits 1.

usage: small_limits_test.py BUS_PROBE
"""

import resource
import subprocess
import sys


def limited(megabytes):
    def apply():
        limit = megabytes << 20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    return apply


def main(probe):
    for megabytes in (80, 110):
        result = subprocess.run([probe, "sub"], capture_output=True, text=True, timeout=30,
                                stdin=subprocess.DEVNULL, preexec_fn=limited(megabytes))
        lines = [line for line in result.stderr.splitlines() if ": warning: " not in line]
        if result.returncode != 1 or len(lines) != 1 or "out of memory" not in lines[0]:
            raise AssertionError("ulimit -v %d MiB: exit %d, stderr %r"
                                 % (megabytes, result.returncode, result.stderr))
        print("ulimit -v %d MiB: %s" % (megabytes, lines[0]))


if __name__ == "__main__":
    main(sys.argv[1])
