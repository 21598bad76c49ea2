# Runs every test of the built workspace and prints the closing line.
# Usage: bash tools/run_tests.sh WORKSPACE   (called by `make test`)
# gtest, rostest and pytest run through catkin's run_tests target; catkin_lint is
# recorded as one more JUnit result; tools/test_summary.py counts them all.
ws="$1"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
results="$ws/build/test_results"
# shellcheck disable=SC1091
source "$ws/devel/setup.bash"
set -uo pipefail
rm -rf "$results"
mkdir -p "$results/bala"

start=$(date +%s)
# run_tests exits 0 when tests fail (catkin's design) and non-zero when a test does not build.
(cd "$ws/build" && make -j2 tests >"$ws/build_tests.log" 2>&1) || { tail -40 "$ws/build_tests.log"; echo "run_tests: building the tests failed (log: $ws/build_tests.log)"; }
(cd "$ws/build" && make -j1 run_tests 2>&1) | tee "$ws/run_tests.log" \
  | grep --line-buffered -E '^\[ *(RUN|FAILED|PASSED) *\]|^(FAILED|ERROR|FAIL):|^SUMMARY|^ \* RESULT|^=+ .*(passed|failed)|Error [0-9]' || true
run_rc=${PIPESTATUS[0]}

/usr/bin/python3 "$here/tools/lint_to_junit.py" "$ws/src/bala" "$results/bala/catkin_lint.xml"

echo "tests took $(( $(date +%s) - start )) s"
extra=()
if [ "$run_rc" -ne 0 ]; then
  echo "run_tests failed to build or run some tests (exit $run_rc); see $ws/run_tests.log"
  extra=(--add-failure "run_tests exited $run_rc")
fi
/usr/bin/python3 "$here/tools/test_summary.py" "$results" --expect-min 10 "${extra[@]}"
