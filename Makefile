# bala: one-command setup, build, test and benchmarks.
#   make test    installs the Debian packages, builds, runs every test, prints "N passed, N failed"
#   make build   builds into build/ (git-ignored; one catkin devel space build/devel)
#   make bench   runs the benchmarks and writes results/bench.json
#   make lint    catkin_lint -W2 on the package
# Everything ROS runs on Debian's /usr/bin/python3; the pyenv python3 on PATH has no ROS.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
export PYTHON := /usr/bin/python3
export ROS_PYTHON_VERSION := 3
# Tests and benchmarks keep ROS logs and learned memory inside the workspace, never in ~/.ros.
export ROS_HOME := $(CURDIR)/build/ros_home

# The build is kept inside the repository (git-ignored), laid out like a catkin workspace's:
# each package is configured with plain CMake into build/<package>, all sharing one catkin
# devel space devel/ (as catkin_make_isolated --merge does). No workspace symlink points
# back into the repository, and rosrun skips build/, so `rosrun bala X` finds X once.
BUILD ?= $(CURDIR)/build
DEVEL ?= $(CURDIR)/devel
JOBS ?= 2
DEVEL_SETUP := $(DEVEL)/setup.bash
CMAKE_ARGS := -DPYTHON_EXECUTABLE=$(PYTHON) -DCATKIN_ENABLE_TESTING=ON -DCMAKE_BUILD_TYPE=Release \
	-DCATKIN_DEVEL_PREFIX=$(DEVEL) -DCMAKE_INSTALL_PREFIX=$(BUILD)/install
# Drop CMake's and make's chatter from the build log shown in the terminal.
QUIET := grep -v -E '^-- (Looking|Found|Detecting|Check|Performing|Using|catkin|BUILD_SHARED|Configuring|Generating|Build files|Success)|^make\[[0-9]+\]: (Entering|Leaving)'

.PHONY: setup build test lint bench clean

setup:
	@bash tools/setup

# cmake_package NAME SOURCE_DIR: configure and build one catkin package into the shared devel space.
define cmake_package
	mkdir -p $(BUILD)/$(1) $(ROS_HOME)
	{ [ ! -f $(DEVEL_SETUP) ] || source $(DEVEL_SETUP); } && cd $(BUILD)/$(1) && \
	  cmake $(2) $(CMAKE_ARGS) 2>&1 | $(QUIET); exit $${PIPESTATUS[0]}
	{ [ ! -f $(DEVEL_SETUP) ] || source $(DEVEL_SETUP); } && $(MAKE) --no-print-directory -C $(BUILD)/$(1) -j$(JOBS) 2>&1 | $(QUIET); exit $${PIPESTATUS[0]}
endef

build: setup
	@if [ -d compat/baxter_core_msgs ] && ! bash tools/have_package baxter_core_msgs; then \
	  echo "build: no baxter_core_msgs installed; building the interface-compatible compat/baxter_core_msgs"; \
	  $(MAKE) --no-print-directory build-compat; fi
	$(call cmake_package,bala,$(CURDIR))
	@touch $(DEVEL)/CATKIN_IGNORE  # keeps catkin_lint (and catkin crawls) out of the devel space

build-compat:
	$(call cmake_package,baxter_core_msgs,$(CURDIR)/compat/baxter_core_msgs)

lint:
	@$(PYTHON) tools/lint_to_junit.py $(CURDIR) $(BUILD)/catkin_lint.xml

# Runs every test (gtest, rostest, pytest via catkin's run_tests, then catkin_lint),
# collects the JUnit results and ends with one line "N passed, N failed, N skipped".
test: build
	bash tools/run_tests.sh $(BUILD) $(DEVEL)

# Each benchmark prints one JSON object; tools/bench.py (its registry) merges them into results/bench.json.
bench: build
	source $(DEVEL_SETUP) && $(PYTHON) tools/bench.py --out results/bench.json $(if $(ONLY),--only $(ONLY))

clean:
	rm -rf $(BUILD) $(DEVEL)
