#!/usr/bin/env python3
"""The last line of a test run: how many tests ran, passed, failed, and were skipped (by name).

Usage: test_summary.py LABEL JUNIT.xml      (ctest --output-junit JUNIT.xml)
       test_summary.py --self-test

ctest lists skipped tests among those that "did not run" but gives no count; a test that skips
(GTEST_SKIP: the developers' ../shared data absent, a sanitizer that cannot run it) passes
silently. `make test` prints this line after each suite so the count is always in front of the
reader. Exit status 0, or 2 when the file cannot be read.
"""

import sys
import tempfile
import xml.etree.ElementTree as ElementTree


def summarise(label, junit_path):
    root = ElementTree.parse(junit_path).getroot()
    cases = root.iter("testcase")
    counts = {"run": 0, "fail": 0, "skipped": 0, "notrun": 0, "disabled": 0}
    skipped = []
    for case in cases:
        status = case.get("status", "run")
        # ctest marks a failed test status="fail", a GTEST_SKIP status="notrun" with a <skipped>
        # child, a test never started status="notrun" too, and DISABLED ones status="disabled".
        if case.find("skipped") is not None:
            status = "skipped"
            skipped.append(case.get("name"))
        elif case.find("failure") is not None:
            status = "fail"
        counts[status] = counts.get(status, 0) + 1
    total = sum(counts.values())
    line = (f"{label}: {total} tests, {counts['run']} passed, {counts['fail']} failed, "
            f"{len(skipped)} skipped")
    if counts["notrun"] or counts["disabled"]:
        line += f", {counts['notrun'] + counts['disabled']} not run"
    if skipped:
        line += ": " + ", ".join(sorted(skipped))
    return line


def self_test():
    junit = """<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="(empty)" tests="4" failures="1" disabled="0" skipped="1">
  <testcase name="A.Passes" status="run"><system-out>ok</system-out></testcase>
  <testcase name="B.Fails" status="fail"><failure message="Failed"/></testcase>
  <testcase name="C.Skips" status="notrun"><skipped message="SKIP_REGULAR_EXPRESSION_MATCHED"/></testcase>
  <testcase name="D.AlsoPasses" status="run"/>
</testsuite>
"""
    with tempfile.NamedTemporaryFile("w", suffix=".xml", delete=False) as f:
        f.write(junit)
    got = summarise("Release suite", f.name)
    want = "Release suite: 4 tests, 2 passed, 1 failed, 1 skipped: C.Skips"
    if got != want:
        print(f"self-test failed:\n  got  {got}\n  want {want}", file=sys.stderr)
        return 1
    print("self-test passed")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        print(summarise(argv[1], argv[2]))
    except (OSError, ElementTree.ParseError) as e:
        print(f"test_summary.py: cannot read {argv[2]}: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
