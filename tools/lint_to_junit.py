"""Runs `catkin_lint -W2 --strict` on the package and records the outcome as a JUnit test,
so that `make test` counts it (and fails on any lint problem)."""
import os
import subprocess
import sys
import tempfile
from xml.sax.saxutils import escape

package_dir, out_path = sys.argv[1], sys.argv[2]
# catkin_lint wants the package's folder to carry its name; a clone may have any name
# (CI clones into its own folder), so lint through a link named after the package.
# The link lives outside the repository, so no symlink loop is left inside the package.
with tempfile.TemporaryDirectory(prefix="bala-lint-") as link_dir:
    link = os.path.join(link_dir, "bala")
    os.symlink(os.path.abspath(package_dir), link)
    # Without ROS_PACKAGE_PATH, which would point catkin_lint back at the real folder.
    env = {k: v for k, v in os.environ.items() if k != "ROS_PACKAGE_PATH"}
    proc = subprocess.run(["catkin_lint", "-W2", "--strict", link], env=env,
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
