# Runs every test of the built package and prints the closing line.
# Usage: bash tools/run_tests.sh BUILD_DIR DEVEL_DIR   (called by `make test`)
# gtest, rostest and pytest run through catkin's run_tests target; catkin_lint is
# recorded as one more JUnit result; tools/test_summary.py counts them all.
build="$1"
devel="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pkg_build="$build/bala"
results="$pkg_build/test_results"
# shellcheck disable=SC1091
source "$devel/setup.bash"
set -uo pipefail
rm -rf "$results"
mkdir -p "$results/bala"

start=$(date +%s)
# The suite writes about 2 GB (build, logs, temporary model files): say what the disk holds, so a
# run that ends in "No space left on device" is told apart from a failing test.
df -h "$build" "${TMPDIR:-/tmp}" | awk 'NR == 1 || !seen[$0]++' | sed 's/^/disk: /'
# run_tests exits 0 when tests fail (catkin's design) and non-zero when a test does not build.
make --no-print-directory -C "$pkg_build" -j2 tests >"$build/build_tests.log" 2>&1 \
  || { tail -40 "$build/build_tests.log"; echo "run_tests: building the tests failed (log: $build/build_tests.log)"; }
make --no-print-directory -C "$pkg_build" -j1 run_tests 2>&1 | tee "$build/run_tests.log" \
  | grep --line-buffered -E '^\[ *(FAILED|PASSED) *\]|^(FAILED|ERROR|FAIL):|^ \* RESULT|^=+ .*(passed|failed)|Error [0-9]|^-- run_tests.py: execute' || true
run_rc=${PIPESTATUS[0]}

/usr/bin/python3 "$here/tools/lint_to_junit.py" "$here" "$results/bala/catkin_lint.xml"

echo "tests took $(( $(date +%s) - start )) s"
extra=()
if [ "$run_rc" -ne 0 ]; then
  echo "run_tests failed to build or run some tests (exit $run_rc); see $build/run_tests.log"
  extra=(--add-failure "run_tests exited $run_rc")
fi
/usr/bin/python3 "$here/tools/test_summary.py" "$results" --expect-min 10 "${extra[@]}"
