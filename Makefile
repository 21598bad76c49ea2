# bala: one-command setup, build, test and benchmarks.
#   make test    installs the Debian packages, builds, runs every test, prints "N passed, N failed"
#   make build   builds into build/ (git-ignored; one catkin devel space build/devel)
#   make bench   runs the benchmarks and writes results/bench.json
#   make lint    catkin_lint -W2 on the package
#   make e2e     the live end-to-end test with the paper-figure thresholds (RUNS=N repeats it)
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

# ---------------------------------------------------------------- perception pretraining
# `make pretrain` exports the stand-in's pretraining and held-out corpora (once; skipped when
# their index.json exists), then trains the CNN, the LSTM and the vocabularies into models/
# (scripts/pretrain: deterministic given PRETRAIN_SEED, resumable: rerun it after an interruption).
# `make pretrain-train CORPUS=DIR HELDOUT=DIR` trains on any existing corpora (stand-in or
# imported with scripts/import_msvd). Extra options: PRETRAIN_ARGS="--window 50 ...".
#
# EXPORT_CMD: the stand-in's offline exporter, called as $(call EXPORT_CMD,FIRST_SEED,LAST_SEED,OUT_DIR[,OPTIONS]):
# it renders every scene's clips for seeds FIRST_SEED..LAST_SEED into OUT_DIR (doc/corpus_format.md).
# PRETRAIN_EXPORT_ARGS: extra exporter options for the pretraining corpus only, e.g.
# --shared-appearance (clip k of every scene one person in one room; README "Shared appearance").
EXPORT_CMD ?= source $(DEVEL_SETUP) && rosrun bala export_corpus --first-seed $(1) --clips-per-scene $$(( $(2) - $(1) + 1 )) \
  --out $(3) --jobs 2 $(if $(VARIATIONS),--variations $(VARIATIONS)) $(4)
# The shipped set: the familiar world only (config/scene_types.yaml): 47 looks (seeds 0-46), each
# performing the 14 familiar scenes (README "Shared appearance"); no clip of a novel type.
PRETRAIN_EXPORT_ARGS ?= --shared-appearance --scenes familiar
# Seed ranges (doc/corpus_format.md): pretraining within 0-99,999, held-out within 100,000-199,999.
# 658 pretraining clips + 3 held-out clips of every scene (familiar and novel: scored, never trained
# on) fit the 45-minute budget on the 2-core machine (`timing` in models/manifest.json).
PRETRAIN_SEEDS ?= 0 46
HELDOUT_SEEDS ?= 100000 100002
PRETRAIN_CORPUS ?= data/corpus/pretrain
HELDOUT_CORPUS ?= data/corpus/heldout
PRETRAIN_WORK ?= data/pretrain_work
MODELS ?= models
PRETRAIN_SEED ?= 0
PRETRAIN_THREADS ?= 2
PRETRAIN_ARGS ?=
PRETRAIN_PY = PYTHONPATH=$(CURDIR)/src $(PYTHON) scripts/pretrain --corpus $(1) --heldout $(2) --out $(MODELS) \
  --work $(PRETRAIN_WORK) --seed $(PRETRAIN_SEED) --threads $(PRETRAIN_THREADS) $(PRETRAIN_ARGS)

.PHONY: pretrain pretrain-train
pretrain: build $(PRETRAIN_CORPUS)/index.json $(HELDOUT_CORPUS)/index.json $(MODELS)/knowledge.db
	$(call PRETRAIN_PY,$(PRETRAIN_CORPUS),$(HELDOUT_CORPUS)) --record-command "make pretrain" \
	  --record-command '$(call EXPORT_CMD,$(word 1,$(PRETRAIN_SEEDS)),$(word 2,$(PRETRAIN_SEEDS)),$(PRETRAIN_CORPUS),$(PRETRAIN_EXPORT_ARGS))' \
	  --record-command '$(call EXPORT_CMD,$(word 1,$(HELDOUT_SEEDS)),$(word 2,$(HELDOUT_SEEDS)),$(HELDOUT_CORPUS))'

# The knowledge graph shipped with the models: co-occurrence of the pretraining captions'
# words plus WordNet relations (knowledge_node copies it into a new memory).
$(MODELS)/knowledge.db: $(PRETRAIN_CORPUS)/index.json
	rm -f $@ $@-wal $@-shm
	source $(DEVEL_SETUP) && rosrun bala build_knowledge_graph $(PRETRAIN_CORPUS) --database $@

$(PRETRAIN_CORPUS)/index.json: | build
	$(call EXPORT_CMD,$(word 1,$(PRETRAIN_SEEDS)),$(word 2,$(PRETRAIN_SEEDS)),$(PRETRAIN_CORPUS),$(PRETRAIN_EXPORT_ARGS))

$(HELDOUT_CORPUS)/index.json: | build
	$(call EXPORT_CMD,$(word 1,$(HELDOUT_SEEDS)),$(word 2,$(HELDOUT_SEEDS)),$(HELDOUT_CORPUS))

pretrain-train: setup
	@[ -n "$(CORPUS)" ] && [ -n "$(HELDOUT)" ] || { echo "usage: make pretrain-train CORPUS=DIR HELDOUT=DIR" >&2; exit 2; }
	$(call PRETRAIN_PY,$(CORPUS),$(HELDOUT)) --record-command "make pretrain-train CORPUS=$(CORPUS) HELDOUT=$(HELDOUT)"

# ---------------------------------------------------------------- evaluation (the paper's Table 1)
# `make eval`: the 4-scene protocol (the paper's four scenes), every method, 5 scene orders, on
# the test split; results/eval.json, table.md and the plots. `make eval-full`: all 22 scenes;
# results/eval_full.json, table_full.md. Both take the shipped settings only (doc/evaluation.md):
# one continuous stream, opaque names, costs in human acts. Their corpora are exported once:
# interactive seeds 400,000-, test seeds 450,000- (fresh: never used while choosing anything).
# `make eval-tuning` (SCENES=paper4|all, TUNING_ARGS="--q-setting NAME=VALUE ...") runs the same
# protocol on the tuning split (interactive seeds 200,000-, test 250,000-) into results/tuning/,
# the only run that may change settings; `make eval-budget` is the baselines' budget sweep there.
# EVAL_ARGS adds options a test run may take, e.g. "--names words --suffix _words" (names with
# words, beside the opaque headline) or "--stream clips --suffix _clips" (the true segmentation).
# VARIATIONS=FILE renders every corpus under other variation ranges (into folders of their own)
# and writes into results/shift-<file>/; ORDERS=N, METHODS=bala,cnn,..., NOISE=the wrong-answer
# rates of BALA's robustness runs (default 0.05,0.10; NOISE= runs none).
# Each seed pair is FIRST and FIRST + clips per scene - 1 (the exporter numbers the clips on).
EVAL_INTERACTIVE_SEEDS ?= 400000 400007
EVAL_TEST_SEEDS ?= 450000 450004
TUNING_INTERACTIVE_SEEDS ?= 200000 200007
TUNING_TEST_SEEDS ?= 250000 250004
VARIATIONS ?=
EVAL_TAG := $(if $(VARIATIONS),-$(notdir $(basename $(VARIATIONS))),)
# EVAL_APPEARANCE=world (default): one world per stream, as a robot's camera sees one: EVAL_WORLDS
# corpus pairs, world w one person in one room filmed by one camera (export_corpus --world-seed:
# the look of the world's first interactive seed, for its interactive and test clips alike),
# interactive seeds FIRST + 1000 w..., test seeds FIRST + 1000 w...; scene order i is played in
# world i mod EVAL_WORLDS. EVAL_APPEARANCE=clip: one corpus pair, every clip its own look, so the
# picture jumps where a clip begins (a cue a real camera does not give; kept to measure it).
EVAL_APPEARANCE ?= world
EVAL_WORLDS ?= 5
comma := ,
empty :=
space := $(empty) $(empty)
WORLD_IDS := $(shell seq 0 $$(( $(EVAL_WORLDS) - 1 )))
# $(call WORLD_FOLDERS,BASE): BASE-w0 BASE-w1 ... (world appearance) or BASE (clip appearance)
WORLD_FOLDERS = $(if $(filter world,$(EVAL_APPEARANCE)),$(foreach w,$(WORLD_IDS),$(1)-w$(w)),$(1))
EVAL_INTERACTIVE ?= $(call WORLD_FOLDERS,data/corpus/eval-interactive$(EVAL_TAG))
EVAL_TEST ?= $(call WORLD_FOLDERS,data/corpus/eval-test$(EVAL_TAG))
TUNING_INTERACTIVE ?= $(call WORLD_FOLDERS,data/corpus/tuning-interactive$(EVAL_TAG))
TUNING_TEST ?= $(call WORLD_FOLDERS,data/corpus/tuning-test$(EVAL_TAG))
commas = $(subst $(space),$(comma),$(strip $(1)))
# SHIFT: `make eval` also runs BALA on the paper's four scenes rendered under these
# wider-than-training ranges (never trained on), into methods.bala.shift.<file> of
# results/eval.json; SHIFT= runs none.
SHIFT ?= config/variations_wide.yaml
SHIFT_TAG := $(if $(SHIFT),-$(notdir $(basename $(SHIFT))))
SHIFT_INTERACTIVE = $(if $(SHIFT),$(call WORLD_FOLDERS,data/corpus/eval-interactive$(SHIFT_TAG)))
SHIFT_TEST = $(if $(SHIFT),$(call WORLD_FOLDERS,data/corpus/eval-test$(SHIFT_TAG)))
SHIFT_ARGS = $(if $(and $(SHIFT),$(filter world,$(EVAL_APPEARANCE)),$(if $(VARIATIONS),,yes)),\
  --shift-interactive $(call commas,$(SHIFT_INTERACTIVE)) --shift-test $(call commas,$(SHIFT_TEST)))
SHIFT_CORPORA = $(if $(SHIFT_ARGS),$(call indexes,$(SHIFT_INTERACTIVE) $(SHIFT_TEST)))
indexes = $(foreach f,$(1),$(f)/index.json)
ORDERS ?= 5
METHODS ?= bala,cnn,rnn,cnn_rnn,dqn
NOISE ?= 0.05,0.10
EVAL_OUT ?= results$(if $(VARIATIONS),/shift$(EVAL_TAG))
TUNING_OUT ?= results/tuning$(EVAL_TAG)
SCENES ?= paper4
TUNING_ARGS ?=
BUDGET_SWEEP ?= 10,20,30,50,75,100,200,400,600,1000,1600
EVALUATE = source $(DEVEL_SETUP) && $(PYTHON) scripts/evaluate --models $(MODELS) --orders $(ORDERS) --methods $(METHODS) \
  --noise "$(NOISE)" $(if $(VARIATIONS),--variations $(VARIATIONS))
EVAL_ARGS ?=
EVALUATE_TEST = $(EVALUATE) --interactive $(call commas,$(EVAL_INTERACTIVE)) --test $(call commas,$(EVAL_TEST)) \
  --out $(EVAL_OUT) $(EVAL_ARGS)
EVALUATE_TUNING = $(EVALUATE) --tuning --interactive $(call commas,$(TUNING_INTERACTIVE)) \
  --test $(call commas,$(TUNING_TEST)) --out $(TUNING_OUT)
EVAL_CORPORA = $(call indexes,$(EVAL_INTERACTIVE) $(EVAL_TEST))
TUNING_CORPORA = $(call indexes,$(TUNING_INTERACTIVE) $(TUNING_TEST))

.PHONY: eval eval-paper4 eval-novel eval-full eval-tuning eval-budget readme-results
# The README's results block, generated from results/eval.json and results/eval_full.json.
readme-results:
	$(PYTHON) tools/readme_results.py

eval: eval-paper4 eval-novel

eval-paper4: build $(EVAL_CORPORA) $(SHIFT_CORPORA)
	$(EVALUATE_TEST) --scenes paper4 $(SHIFT_ARGS)

eval-novel: build $(EVAL_CORPORA)
	$(EVALUATE_TEST) --scenes novel

eval-full: build $(EVAL_CORPORA)
	$(EVALUATE_TEST) --scenes all

eval-tuning: build $(TUNING_CORPORA)
	$(EVALUATE_TUNING) --scenes $(SCENES) $(TUNING_ARGS)

eval-budget: build $(TUNING_CORPORA)
	$(EVALUATE_TUNING) --scenes $(SCENES) --methods cnn,rnn,cnn_rnn --noise "" --budget-sweep $(BUDGET_SWEEP) $(TUNING_ARGS)

# `make ablation` (SCENES=paper4|novel|all, ONLY=name,...): the learner's rules of
# config/ablations.yaml removed one at a time on the tuning protocol, BALA only; results/tuning/
# ablation<suffix>.json and .md. One run per row (the shipped learner first).
ONLY ?=
.PHONY: ablation
ablation: build $(TUNING_CORPORA)
	source $(DEVEL_SETUP) && $(PYTHON) scripts/ablate --models $(MODELS) --orders $(ORDERS) --scenes $(SCENES) \
	  --interactive $(call commas,$(TUNING_INTERACTIVE)) --test $(call commas,$(TUNING_TEST)) --out $(TUNING_OUT) \
	  $(if $(ONLY),--only $(ONLY))

# `make eval-online`: the 4-scene protocol live through ROS (stand-in + nodes + simulated
# cooperator) on the same clips, one order (ONLINE_ORDER, default 0, of the offline orders),
# compared with the offline run of that order in $(EVAL_OUT)/eval.json (run `make eval` first).
ONLINE_ORDER ?= 0
.PHONY: eval-online
eval-online: build $(EVAL_INTERACTIVE)/index.json $(EVAL_TEST)/index.json
	@mkdir -p $(DEMO_DIR)
	source $(DEVEL_SETUP) && roslaunch bala evaluate_online.launch interactive:=$(CURDIR)/$(EVAL_INTERACTIVE) \
	  test:=$(CURDIR)/$(EVAL_TEST) offline:=$(CURDIR)/$(EVAL_OUT)/eval.json out:=$(CURDIR)/$(EVAL_OUT)/eval_online.json \
	  memory_dir:=$(DEMO_DIR)/online_memory order_index:=$(ONLINE_ORDER) orders:=$(ORDERS)

# $(call CORPUS_RULE,FOLDER,SEED PAIR,WORLD,WORLD SEED[,OPTIONS]): the rule that exports one
# corpus; world w shifts the seeds by 1000 w; WORLD SEED empty: every clip its own look.
plus = $(shell echo $$(( $(1) + $(2) )))
define CORPUS_RULE
$(1)/index.json: | build
	$$(call EXPORT_CMD,$(call plus,$(word 1,$(2)),$(3)000),$(call plus,$(word 2,$(2)),$(3)000),$(1),$(if $(4),--world-seed $(call plus,$(4),$(3)000)) $(5))
endef
ifeq ($(EVAL_APPEARANCE),world)
$(foreach w,$(WORLD_IDS),\
  $(eval $(call CORPUS_RULE,data/corpus/eval-interactive$(SHIFT_TAG)-w$(w),$(EVAL_INTERACTIVE_SEEDS),$(w),$(word 1,$(EVAL_INTERACTIVE_SEEDS)),--variations $(SHIFT)))\
  $(eval $(call CORPUS_RULE,data/corpus/eval-test$(SHIFT_TAG)-w$(w),$(EVAL_TEST_SEEDS),$(w),$(word 1,$(EVAL_INTERACTIVE_SEEDS)),--variations $(SHIFT))))
$(foreach w,$(WORLD_IDS),\
  $(eval $(call CORPUS_RULE,data/corpus/eval-interactive$(EVAL_TAG)-w$(w),$(EVAL_INTERACTIVE_SEEDS),$(w),$(word 1,$(EVAL_INTERACTIVE_SEEDS))))\
  $(eval $(call CORPUS_RULE,data/corpus/eval-test$(EVAL_TAG)-w$(w),$(EVAL_TEST_SEEDS),$(w),$(word 1,$(EVAL_INTERACTIVE_SEEDS))))\
  $(eval $(call CORPUS_RULE,data/corpus/tuning-interactive$(EVAL_TAG)-w$(w),$(TUNING_INTERACTIVE_SEEDS),$(w),$(word 1,$(TUNING_INTERACTIVE_SEEDS))))\
  $(eval $(call CORPUS_RULE,data/corpus/tuning-test$(EVAL_TAG)-w$(w),$(TUNING_TEST_SEEDS),$(w),$(word 1,$(TUNING_INTERACTIVE_SEEDS)))))
else
$(eval $(call CORPUS_RULE,data/corpus/eval-interactive$(EVAL_TAG),$(EVAL_INTERACTIVE_SEEDS),0,))
$(eval $(call CORPUS_RULE,data/corpus/eval-test$(EVAL_TAG),$(EVAL_TEST_SEEDS),0,))
$(eval $(call CORPUS_RULE,data/corpus/tuning-interactive$(EVAL_TAG),$(TUNING_INTERACTIVE_SEEDS),0,))
$(eval $(call CORPUS_RULE,data/corpus/tuning-test$(EVAL_TAG),$(TUNING_TEST_SEEDS),0,))
endif

# ---------------------------------------------------------------- demo
# `make demo`: the paper's story live on the stand-in (launch_xml/demo.launch), headless;
# GUI=1 also opens rviz, TEACHER=console lets you answer, VERBOSE=1 shows every node's log
# (otherwise in their log files under $ROS_HOME/log). The demo's memory goes to a fresh
# folder under build/demo/, never over a user's memory.
DEMO_DIR := $(CURDIR)/build/demo/$(shell date +%Y%m%d-%H%M%S)
GUI ?=
TEACHER ?= simulated
.PHONY: demo
demo: build
	@[ -f $(MODELS)/manifest.json ] || { echo "make demo: no trained models in $(MODELS)/ (make pretrain trains them)" >&2; exit 2; }
	@mkdir -p $(DEMO_DIR)
	source $(DEVEL_SETUP) && roslaunch bala demo.launch gui:=$(if $(GUI),true,false) teacher:=$(TEACHER) \
	  memory_dir:=$(DEMO_DIR)/memory summary_file:=$(DEMO_DIR)/summary.json $(if $(VERBOSE),node_output:=screen)

# `make e2e`: the end-to-end test on the stand-in (test/integration) with the paper-figure
# thresholds too (BALA_E2E_STRICT=1: <= 10 interactions for the first two scenes, no question
# about them afterwards, the fourth flagged as new), RUNS times (default 1); about 6 min a run.
# STORY=paper (the paper's four scenes, default), novel (four other scenes, novel types among
# them, another world) or a story file.
RUNS ?= 1
STORY ?= paper
.PHONY: e2e
e2e: build
	@[ -f $(MODELS)/manifest.json ] || { echo "make e2e: no trained models in $(MODELS)/ (make pretrain trains them)" >&2; exit 2; }
	@source $(DEVEL_SETUP) && failed=0; for i in $$(seq $(RUNS)); do \
	  echo "== e2e run $$i of $(RUNS) ($(STORY))"; BALA_E2E_STRICT=1 BALA_E2E_STORY=$(STORY) BALA_MODEL_DIR=$(abspath $(MODELS)) \
	  $(PYTHON) -m pytest -q -rA -p no:cacheprovider test/integration || failed=$$((failed + 1)); done; \
	  echo "e2e: $$failed of $(RUNS) runs had a failure"; [ $$failed -eq 0 ]
