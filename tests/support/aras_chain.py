"""The ARAS chain of the demo on the wall clock, process by process, for the deployment tests
(faults, start order): the simulator in real time on the demo ride, the gateway on a udp-multicast
CAN bus, fusion, the road, the three warning functions, the HMI and the recorder, each started
from a build tree, and the HMI's commands echoed."""

import os

from process_harness import Process

FUNCTIONS = ["ARAS_FUNCTION_CURVE_WARNING", "ARAS_FUNCTION_SPEED_ALERT",
             "ARAS_FUNCTION_FRONTAL_COLLISION_WARNING"]
CW, SA, FCW = FUNCTIONS
# Every component of the chain but the simulator, upstream first, and the functions shown
# UNAVAILABLE while it is missing.
COMPONENTS = [("gateway", [CW, SA, FCW]), ("fusion", [CW, SA, FCW]), ("road", [CW, SA]),
              ("cw", [CW]), ("speed_alert", [SA]), ("fcw", [FCW]), ("hmi", []), ("record", [])]
DEPENDANTS = dict(COMPONENTS)
TOOLS = {"gateway": ("gateway", "aras-gateway"), "fusion": ("components/fusion", "aras-fusion"),
         "road": ("components/road", "aras-road-node"), "cw": ("components/cw", "aras-cw"),
         "speed_alert": ("components/speed_alert", "aras-speed-alert"),
         "fcw": ("components/fcw", "aras-fcw"), "hmi": ("components/hmi", "aras-hmi"),
         "record": ("components/record", "aras-record"),
         "ridesim": ("components/ridesim", "aras-ridesim"),
         "topic": ("components/topic", "aras-topic")}


class Chain:
    def __init__(self, build, config, can, recording=os.devnull):
        self.build, self.config, self.can, self.recording = build, config, can, recording

    def binary(self, name):
        directory, tool = TOOLS[name]
        return os.path.join(self.build, directory, tool)

    def start(self, name, recording=None, env=None):
        return Process(self.args(name, recording), env=env, name=name)

    def args(self, name, recording=None):
        args = [self.binary(name)]
        if name == "gateway":
            args += ["--config", os.path.join(self.config, "can", "gateway.yaml"), "--can",
                     self.can]
        elif name == "record":
            args += ["--output", recording or self.recording]
        elif name in ("fusion", "road"):
            args += ["--set", "map=" + os.path.join(self.config, "maps", "demo_curves.xodr")]
        return args

    def simulator(self, duration):
        return Process([self.binary("ridesim"), "--scenario",
                        os.path.join(self.config, "scenarios", "demo.yaml"), "--clock", "real",
                        "--can", self.can, "--duration", str(duration)], name="ridesim")

    def hmi_echo(self):
        return Process([self.binary("topic"), "echo", "aras/hmi/command", "--json", "--count",
                        "1000000"], name="hmi echo")


def all_available(command):
    return not any(f in command["unavailable"] for f in FUNCTIONS)
