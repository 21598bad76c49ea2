"""Counts test cases in JUnit XML result files (gtest, rostest, pytest, catkin_lint)
and prints one closing line: ``N passed, N failed, N skipped``."""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


def count_file(path):
    """Returns (passed, failed, skipped, failures) for one JUnit XML file.

    A file that cannot be parsed counts as one failure: a crashed test binary or a
    half-written result must not pass silently."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as error:
        return 0, 1, 0, ["%s: unreadable result file (%s)" % (path, error)]
    passed = failed = skipped = 0
    failures = []
    cases = list(root.iter("testcase"))
    for case in cases:
        name = "%s.%s" % (case.get("classname", ""), case.get("name", ""))
        if case.find("failure") is not None or case.find("error") is not None:
            failed += 1
            failures.append("%s: %s" % (os.path.basename(path), name))
        elif case.find("skipped") is not None or case.get("status") == "notrun":
            skipped += 1
        else:
            passed += 1
    if not cases:
        # A suite-level error without test cases (for example a rostest whose test node never started).
        suites = [root] if root.tag == "testsuite" else list(root.iter("testsuite"))
        errors = sum(int(s.get("errors", 0) or 0) + int(s.get("failures", 0) or 0) for s in suites)
        if errors:
            failed += errors
            failures.append("%s: %d suite-level error(s)" % (os.path.basename(path), errors))
    return passed, failed, skipped, failures


def summarize(paths):
    totals = [0, 0, 0]
    failures = []
    for path in paths:
        p, f, s, fl = count_file(path)
        totals[0] += p
        totals[1] += f
        totals[2] += s
        failures += fl
    return totals[0], totals[1], totals[2], failures


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("results_dir", help="folder searched recursively for *.xml result files")
    parser.add_argument("--expect-min", type=int, default=1,
                        help="fail if fewer test cases than this ran (default 1)")
    parser.add_argument("--add-failure", action="append", default=[],
                        help="count one more failure with this description (repeatable)")
    args = parser.parse_args(argv)
    paths = sorted(glob.glob(os.path.join(args.results_dir, "**", "*.xml"), recursive=True))
    passed, failed, skipped, failures = summarize(paths)
    failures += args.add_failure
    failed += len(args.add_failure)
    for line in failures:
        print("FAILED " + line)
    if passed + failed < args.expect_min:
        print("only %d test cases ran, expected at least %d" % (passed + failed, args.expect_min))
        failed += 1
    print("%d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
