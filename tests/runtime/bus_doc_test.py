"""The README's bus table must match the bus as the code defines it: aras-topic's table (from
bus.hpp) for type, producer, rate and QoS class, and the XML profiles for reader deadlines.

usage: bus_doc_test.py ARAS_TOPIC README PROFILES_XML
"""

import json
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check  # noqa: E402

NS = {"dds": "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"}


def readme_rows(path):
    rows = {}
    for line in open(path):
        match = re.match(r"\| `(aras/[^`]+)` \| `(\w+)` .*?\| (.+?) \| (\d+) Hz.*?\| (\w+) \| (.+?) \|",
                         line)
        if match:
            topic, type_name, producer, rate, qos, deadline = match.groups()
            rows[topic] = dict(type=type_name, producer=producer, rate=float(rate), qos=qos,
                               deadline=deadline.strip())
    return rows


def reader_deadlines(path):
    deadlines = {}
    for reader in ElementTree.parse(path).getroot().iterfind(".//dds:data_reader", NS):
        period = reader.find("dds:qos/dds:deadline/dds:period", NS)
        if period is None:
            deadlines[reader.get("profile_name")] = "—"
            continue
        seconds = int(period.findtext("dds:sec", "0", NS)) + \
            int(period.findtext("dds:nanosec", "0", NS)) * 1e-9
        deadlines[reader.get("profile_name")] = "%d ms" % round(seconds * 1000)
    return deadlines


def main(topic_tool, readme, profiles):
    listed = subprocess.run([topic_tool, "list", "--json", "--wait", "0"], capture_output=True,
                            text=True, timeout=30, check=True)
    bus = {row["topic"]: row for row in map(json.loads, listed.stdout.splitlines())}
    documented = readme_rows(readme)
    deadlines = reader_deadlines(profiles)
    check(sorted(documented) == sorted(bus), "README topics %r != bus topics %r"
          % (sorted(documented), sorted(bus)))
    for topic, row in bus.items():
        doc = documented[topic]
        check("aras::msg::" + doc["type"] == row["type"], "%s: type %s vs %s"
              % (topic, doc["type"], row["type"]))
        check(doc["producer"] == row["producer"], "%s: producer %r vs %r"
              % (topic, doc["producer"], row["producer"]))
        check(doc["rate"] == row["rate_hz"], "%s: rate %s vs %s" % (topic, doc["rate"],
                                                                    row["rate_hz"]))
        check(doc["qos"] == row["qos"], "%s: QoS class %s vs %s" % (topic, doc["qos"], row["qos"]))
        check(doc["deadline"] == deadlines[topic], "%s: deadline %s in README, %s in XML"
              % (topic, doc["deadline"], deadlines[topic]))


if __name__ == "__main__":
    main(*sys.argv[1:4])
    print("bus documentation: passed")
