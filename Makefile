# bala: one-command setup, build, test and benchmarks.
#   make test    installs the Debian packages, builds, runs every test, prints "N passed, N failed"
#   make build   builds the catkin workspace kept in .ws/ (git-ignored)
#   make bench   runs the benchmarks and writes results/bench.json
#   make lint    catkin_lint -W2 on the package
# Everything ROS runs on Debian's /usr/bin/python3; the pyenv python3 on PATH has no ROS.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
export PYTHON := /usr/bin/python3
export ROS_PYTHON_VERSION := 3
# Tests and benchmarks keep ROS logs and learned memory inside the workspace, never in ~/.ros.
export ROS_HOME := $(WS)/ros_home

WS ?= $(CURDIR)/.ws
JOBS ?= 2
DEVEL_SETUP := $(WS)/devel/setup.bash
RESULTS := $(WS)/build/test_results
CATKIN_ARGS := -DPYTHON_EXECUTABLE=$(PYTHON) -DCATKIN_ENABLE_TESTING=ON -DCMAKE_BUILD_TYPE=Release

.PHONY: setup workspace build test lint bench clean

setup:
	@bash tools/setup

# The workspace links this repository as its only source package (plus the
# interface-compatible baxter_core_msgs when no other one is installed).
workspace:
	@mkdir -p $(WS)/src $(ROS_HOME)
	@[ -L $(WS)/src/bala ] || ln -s $(CURDIR) $(WS)/src/bala
	@if [ -d compat/baxter_core_msgs ]; then \
	  if [ ! -L $(WS)/src/baxter_core_msgs ] && ! env -u ROS_PACKAGE_PATH catkin_find --first-only baxter_core_msgs >/dev/null 2>&1 \
	     && [ ! -e /usr/share/baxter_core_msgs ] \
	     && ! grep -rqs --include=package.xml '<name>baxter_core_msgs</name>' $(WS)/src; then \
	    ln -s $(CURDIR)/compat/baxter_core_msgs $(WS)/src/baxter_core_msgs; echo "build: using compat/baxter_core_msgs"; fi; fi

build: setup workspace
	cd $(WS) && catkin_make -j$(JOBS) $(CATKIN_ARGS) 2>&1 | grep -v -E '^-- (Looking|Found|Detecting|Check)|^make\[[0-9]+\]: (Entering|Leaving)' ; exit $${PIPESTATUS[0]}

lint: workspace
	catkin_lint -W2 --strict $(WS)/src/bala

# Runs every test (gtest, rostest, pytest via catkin's run_tests, then catkin_lint),
# collects the JUnit results and ends with one line "N passed, N failed, N skipped".
test: build
	bash tools/run_tests.sh $(WS)

# Benchmarks: the commands listed in tools/benchmarks.txt (each prints a JSON object);
# their keys are merged into results/bench.json. BENCH_ONLY=text runs a subset.
bench: build
	source $(DEVEL_SETUP) && $(PYTHON) tools/bench.py --list tools/benchmarks.txt --out results/bench.json --only "$(BENCH_ONLY)"

clean:
	rm -rf $(WS)
