"""Runs `catkin_lint -W2 --strict` on the package and records the outcome as a JUnit test,
so that `make test` counts it (and fails on any lint problem)."""
import os
import subprocess
import sys
from xml.sax.saxutils import escape

# The package is linted through the workspace link (.ws/src/bala), whose folder name
# matches the package name as catkin_lint expects.
package_dir, out_path = sys.argv[1], sys.argv[2]
proc = subprocess.run(["catkin_lint", "-W2", "--strict", package_dir],
                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
report = proc.stdout.strip()
os.makedirs(os.path.dirname(out_path), exist_ok=True)
failure = ""
if proc.returncode != 0:
    print(report)
    failure = '<failure message="catkin_lint reported problems">%s</failure>' % escape(report)
with open(out_path, "w") as f:
    f.write('<testsuite name="catkin_lint" tests="1" failures="%d">'
            '<testcase classname="catkin_lint" name="W2_strict">%s</testcase></testsuite>\n'
            % (1 if failure else 0, failure))
print("catkin_lint -W2: %s" % ("problems found" if failure else "clean"))
