"""The README's bus table is the one generated from idl/bus.yaml, verbatim.

usage: bus_doc_test.py README GENERATED_TABLE
"""

import difflib
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
from process_harness import check  # noqa: E402

BEGIN = "<!-- bus table: generated from idl/bus.yaml, keep equal -->"
END = "<!-- end of bus table -->"


def main(readme, generated):
    text = open(readme).read()
    check(BEGIN in text and END in text, "%s: no bus table between %r and %r" % (readme, BEGIN, END))
    documented = text.split(BEGIN, 1)[1].split(END, 1)[0].strip("\n") + "\n"
    expected = open(generated).read()
    diff = "".join(difflib.unified_diff(documented.splitlines(True), expected.splitlines(True),
                                        "README.md", "generated from idl/bus.yaml"))
    check(documented == expected, "README's bus table differs from idl/bus.yaml "
          "(paste %s into it):\n%s" % (generated, diff))


if __name__ == "__main__":
    main(*sys.argv[1:3])
    print("bus documentation: passed")
