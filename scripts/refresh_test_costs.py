#!/usr/bin/python3
"""Rewrite the costs in tests/test_costs.cmake from a ctest run's output.

    (cd build && ctest -j 2 | tee ../ctest.log)
    /usr/bin/python3 scripts/refresh_test_costs.py ctest.log [--min 10]

Every test that passed in at least --min seconds gets its time, rounded up to
a whole second, in the costs' list, costliest first; the rest of the file is
kept. The log must be of a whole run on 2 cores (two tests at a time), as
the costs are: the times of a run with fewer or more tests at once differ.
"""
import argparse
import math
import os
import re
import sys

LINE = re.compile(r"Test\s+#\d+:\s+(\S+).*\sPassed\s+([0-9.]+) sec")
HERE = os.path.dirname(os.path.abspath(__file__))
COSTS = os.path.join(HERE, "..", "tests", "test_costs.cmake")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log", help="the output of `ctest -j 2`")
    ap.add_argument("--min", type=float, default=10.0, help="seconds a test must take to be listed")
    a = ap.parse_args()
    times = {}
    with open(a.log) as f:
        for line in f:
            m = LINE.search(line)
            if m:
                times[m.group(1)] = float(m.group(2))
    if not times:
        sys.exit(f"{a.log}: no passed test found (the output of `ctest -j 2` is expected)")
    failed = re.findall(r"Test\s+#\d+:\s+(\S+).*\*\*\*(?:Failed|Timeout)", open(a.log).read())
    if failed:
        sys.exit(f"{a.log}: {len(failed)} tests did not pass ({failed[0]}, ...): refresh from a passing run")
    listed = sorted(((t, n) for n, t in times.items() if t >= a.min), reverse=True)
    if not listed:
        sys.exit(f"{a.log}: no test took {a.min} s or more")
    text = open(COSTS).read()
    start = text.index("set(seiche_test_costs\n")
    end = text.index(")", start)
    body = "\n".join(f"  {n} {math.ceil(t)}" for t, n in listed)
    with open(COSTS, "w") as f:
        f.write(text[:start] + "set(seiche_test_costs\n" + body + text[end:])
    print(f"{len(listed)} of {len(times)} tests listed in {os.path.relpath(COSTS)} (at least {a.min:g} s)")


if __name__ == "__main__":
    main()
