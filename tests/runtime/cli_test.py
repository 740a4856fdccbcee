"""Every program's command line (cli.hpp, run_node.hpp): --help prints the usage to stdout and
exits 0; an unknown flag, a flag without its value, a stray word and a malformed number are exit
code 2 with exactly one line on stderr, "PROGRAM: ...", naming the flag or word. All of them are
decided before a program joins the bus.

usage: cli_test.py ARAS_TOPIC ARAS_ROAD ARAS_ROAD_NODE ARAS_GATEWAY ARAS_CLOCK BUS_PROBE
                   LOCKSTEP_RIDER ARAS_CW ARAS_SPEED_ALERT ARAS_PLAN
"""

import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check  # noqa: E402


def run(args, env=None):
    merged = dict(os.environ)
    merged.update(env or {})
    return subprocess.run(args, capture_output=True, text=True, timeout=30,
                          stdin=subprocess.DEVNULL, env=merged)


def expect_help(program, args, mentions=()):
    result = run(program + args)
    name = os.path.basename(program[0])
    check(result.returncode == 0, "%s %r: exit %d" % (name, args, result.returncode))
    check(result.stderr == "", "%s %r: stderr %r" % (name, args, result.stderr))
    check("usage" in result.stdout.lower() and name in result.stdout,
          "%s %r: no usage on stdout: %r" % (name, args, result.stdout[:200]))
    for word in mentions:
        check(word in result.stdout, "%s %r: the usage does not mention %s" % (name, args, word))


def expect_error(program, args, names, env=None):
    """Exit 2 and one line on stderr that starts with the program's name and contains `names`."""
    result = run(program + args, env)
    name = os.path.basename(program[0])
    check(result.returncode == 2, "%s %r: exit %d, expected 2 (stderr %r)"
          % (name, args, result.returncode, result.stderr))
    lines = result.stderr.splitlines()
    check(len(lines) == 1 and lines[0].startswith(name + ": ") and names in lines[0],
          "%s %r: expected one line naming %r, got %r" % (name, args, names, result.stderr))
    check(result.stdout == "", "%s %r: printed %r" % (name, args, result.stdout[:200]))
    return lines[0]


def main(topic, road, road_node, gateway, clock, probe, rider, cw, speed_alert, plan):
    # (program, arguments that make a valid start, a flag that takes a value, a numeric flag)
    programs = [
        ([topic], ["list"], "--wait", "--wait"),
        ([topic], ["echo", "aras/health"], "--timeout", "--count"),
        ([road], ["sample", "--xodr", "x.xodr", "--step", "1"], "--road", "--step"),
        ([road_node], [], "--config", None),
        ([cw], [], "--config", None),
        ([speed_alert], [], "--config", None),
        ([gateway], [], "--dbc", None),
        ([gateway], ["--decode", "--dbc", "x.dbc"], "--can", "--timeout"),
        ([clock], [], "--participants", "--step"),
        ([probe], ["sub"], "--config", None),
        ([probe], ["pub"], "--rate", "--rate"),
        ([rider], [], "--x", "--y"),
        ([plan], ["--road", "x.xodr", "--s0", "0", "--speed", "20"], "--road-id", "--speed"),
    ]
    for program, start, value_flag, number_flag in programs:
        expect_help(program, ["--help"])
        expect_help(program, start + ["-h"])
        expect_error(program, start + ["--bogus"], "--bogus")
        expect_error(program, start + ["--bogus=3"], "--bogus")
        expect_error(program, start + [value_flag], value_flag)
        expect_error(program, start + ["stray"], "'stray'")
        if number_flag:
            line = expect_error(program, start + [number_flag, "1e-6x"], number_flag)
            check("'1e-6x'" in line, "the malformed number is quoted: %r" % line)

    expect_help([gateway], ["--help"], mentions=["--decode", "--count", "--fast", "--record"])
    expect_help([topic], ["--help"], mentions=["list", "echo", "hz", "--domain"])
    expect_help([road], ["ahead", "--help"], mentions=["--length", "--lane"])
    expect_error([gateway], ["--count", "3"], "--decode")
    expect_error([gateway], ["--decode", "--record", "x.log"], "--record")
    expect_error([topic], ["list", "hz"], "'hz'")
    expect_error([topic], ["frob"], "'frob'")
    expect_error([topic], ["echo", "aras/health", "--domain", "233"], "[0, 232]")
    expect_error([road], [], "info, sample or ahead")
    expect_error([road], ["ahead", "--xodr", "x.xodr"], "--road")
    expect_error([road], ["sample", "--xodr", "x.xodr", "--step", "1", "--lane", "0"], "--lane")
    expect_error([clock], ["--step", "20"], "--step: 20 is out of range [1e-06, 10]")
    expect_error([road_node], ["--config", "/nonexistent.yaml"], "/nonexistent.yaml")
    # The environment of every program that joins the bus is judged alike: exit 2, one line
    # naming the variable (a bad ARAS_DOMAIN_ID was exit 1 in one tool and 2 in another).
    for program, start in (([road_node], []), ([cw], []), ([speed_alert], []), ([clock], []),
                           ([probe], ["sub"]), ([rider], []), ([topic], ["list"])):
        expect_error(program, start, "ARAS_DOMAIN_ID", env={"ARAS_DOMAIN_ID": "abc"})
        expect_error(program, start, "ARAS_DOMAIN_ID", env={"ARAS_DOMAIN_ID": "233"})
    for program, start in (([road_node], []), ([cw], []), ([speed_alert], []), ([clock], [])):
        line = expect_error(program, start, "ARAS_DDS_PROFILES",
                            env={"ARAS_DDS_PROFILES": "/nonexistent/profiles.xml"})
        check("/nonexistent/profiles.xml: cannot open" in line, line)
    expect_error([plan], ["--road", "x.xodr", "--s0", "0"], "--speed")
    expect_error([plan], ["--road", "x.xodr", "--s0", "0", "--speed", "-3"], "--speed")
    expect_error([plan], ["--road", "x.xodr", "--s0", "0", "--speed", "9", "--step", "2"],
                 "--approach")


if __name__ == "__main__":
    main(*sys.argv[1:11])
    print("cli of every program: passed")
