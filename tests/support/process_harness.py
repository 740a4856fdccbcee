"""Shared harness for the multi-process tests: start a process, read its stdout as JSON lines
with a deadline, stop it. Standard library only (Debian's /usr/bin/python3)."""

import ctypes
import glob
import json
import os
import queue
import signal
import subprocess
import threading
import time


def monotonic_ns():
    # Same clock (CLOCK_MONOTONIC) as Header::stamp_ns and the probes' event stamps.
    return time.clock_gettime_ns(time.CLOCK_MONOTONIC)


_PR_SET_PDEATHSIG = 1
_libc = ctypes.CDLL(None, use_errno=True)


def die_with_parent():
    """preexec_fn: the child is killed when the test process dies, whatever kills it (a ctest
    timeout, an assertion before stop(), SIGKILL), so no node outlives its test on the bus.
    Linux sends the signal when the parent *thread* ends: start children from the main thread."""
    if _libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0:
        os._exit(127)
    if os.getppid() == 1:  # the parent died before prctl took effect
        os._exit(127)


class Process:
    """A child process whose stdout lines are collected by a thread."""

    def __init__(self, args, env=None, name=None):
        self.name = name or os.path.basename(args[0])
        merged = dict(os.environ)
        merged.update(env or {})
        self.proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     stdin=subprocess.DEVNULL, env=merged, text=True,
                                     preexec_fn=die_with_parent)
        self.lines = queue.Queue()
        self.stderr_lines = []
        threading.Thread(target=self._pump, args=(self.proc.stdout, self.lines.put),
                         daemon=True).start()
        threading.Thread(target=self._pump, args=(self.proc.stderr, self.stderr_lines.append),
                         daemon=True).start()

    @staticmethod
    def _pump(stream, sink):
        for line in stream:
            sink(line.rstrip("\n"))

    def next_line(self, timeout):
        try:
            return self.lines.get(timeout=max(timeout, 0.0))
        except queue.Empty:
            return None

    def drain(self):
        """Drops the lines read so far: what comes next was printed after this moment (give or
        take the pipe's few milliseconds)."""
        while True:
            try:
                self.lines.get_nowait()
            except queue.Empty:
                return

    def wait_json(self, predicate, timeout, what):
        """Returns the first JSON line satisfying predicate, or fails naming `what`."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            line = self.next_line(deadline - time.monotonic())
            if line is None:
                continue
            try:
                event = json.loads(line)
            except json.JSONDecodeError:
                continue
            if predicate(event):
                return event
        raise AssertionError("%s: no %s within %.1f s; stderr: %s" %
                             (self.name, what, timeout, " | ".join(self.stderr_lines[-5:])))

    def signal(self, signum):
        if self.proc.poll() is None:
            self.proc.send_signal(signum)

    def wait(self, timeout):
        return self.proc.wait(timeout=timeout)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


def launch_bins(build):
    """aras-launch's --bin arguments for every program of a build tree."""
    out = []
    for directory in sorted(glob.glob(os.path.join(build, "components", "*"))) + [
            os.path.join(build, "gateway")]:
        out += ["--bin", directory]
    return out


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def print_last_words(processes, lines=3):
    """Each process's last stderr lines: what a failing multi-process test shows of them."""
    for process in processes:
        print("%s: %s" % (process.name, " | ".join(process.stderr_lines[-lines:])))


def next_json(process, deadline):
    """The next JSON line of `process`'s stdout and when it arrived [monotonic s], or (None,
    None) at `deadline` [monotonic s]."""
    while time.monotonic() < deadline:
        line = process.next_line(deadline - time.monotonic())
        if line and line.startswith("{"):
            return json.loads(line), time.monotonic()
    return None, None


def wait_for_json(process, predicate, timeout, what):
    """The first JSON line of `process`'s stdout satisfying `predicate` and when it arrived, or
    fails naming `what` after `timeout` [s]."""
    deadline = time.monotonic() + timeout
    while True:
        value, arrived = next_json(process, deadline)
        check(value is not None,
              "%s: no line with %s within %.1f s" % (process.name, what, timeout))
        if predicate(value):
            return value, arrived


def sim_run(clock, participants, duration, real_time_factor, timeout=600):
    """Runs `participants` in simulated time (node.clock: sim) under `clock` publishing steps
    at `real_time_factor` without waiting for anyone, and returns the recorder's JSON lines and
    the clock's end record ({"steps", "sim_time", "wall_time"})."""
    sim = {"ARAS_CLOCK": "sim"}
    nodes = [Process(args, env=sim, name=component) for component, args in participants]
    try:
        # Free-running time does not wait for late joiners: give discovery its time first.
        time.sleep(2.0)
        owner = Process([clock, "--step", "0.01", "--duration", repr(duration), "--no-lockstep",
                         "--real-time-factor", repr(real_time_factor)], name="aras-clock")
        code = owner.wait(timeout)
        check(code == 0, "aras-clock exit %d: %s" % (code, " | ".join(owner.stderr_lines[-3:])))
        end = owner.wait_json(lambda e: e.get("event") == "end", 5.0, "end record")
        samples = []
        while True:
            line = nodes[0].next_line(0.5)
            if line is None:
                return samples, end
            samples.append(json.loads(line))
    finally:
        for process in reversed(nodes):
            process.stop()


def lockstep_run(clock, participants, duration, timeout=600):
    """Runs `participants` ((component, args) pairs, args[0] the program) in lockstep under
    `clock` (aras-clock) for `duration` simulated seconds, and returns what the first one, the
    recorder, printed as JSON lines."""
    lockstep = {"ARAS_CLOCK": "lockstep"}
    nodes = [Process(args, env=lockstep, name=component) for component, args in participants]
    try:
        owner = Process([clock, "--step", "0.01", "--duration", repr(duration), "--participants",
                         ",".join(component for component, _ in participants)], name="aras-clock")
        code = owner.wait(timeout)
        check(code == 0, "aras-clock exit %d: %s" % (code, " | ".join(owner.stderr_lines[-3:])))
        samples = []
        while True:
            line = nodes[0].next_line(0.5)
            if line is None:
                return samples
            samples.append(json.loads(line))
    finally:
        for process in reversed(nodes):
            process.stop()
