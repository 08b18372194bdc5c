# rotcheck — the two commands a user needs are `make report` and `make test` (README.md).
#
#   make deps      install exactly the missing Debian 12 packages (tools/deps.sh)
#   make test      deps, configure, build, run every test (ctest, in parallel)
#   make report    deps, build, run the default studies, render reports/latest/
#   make asan      the whole test suite under AddressSanitizer + UBSan
#   make bench     the benchmarks, release preset, results into the report's input folder
#   make bench-record  record that run in studies/bench/last-run and regenerate the bench
#                  README's tables from it (studies/bench/README.md, "Last run")
#   make properties-thorough   every property with at least 10,000 cases
#   make accuracy-full         the accuracy study at 10^6 inputs per operation and scalar
#                              (ten times the default run: hours), then the report again
#   make reynolds  Reynolds 2020 reproduced with his whole trial schedule (a few minutes),
#                  recorded in studies/reynolds/last-run (the report shows that recorded run)
#   make drift-sweep  the 10^7-step drift sweep through a throw-away one-node Slurm
#                  (tools/drift-sweep-on-local-slurm.sh; its time per generator: studies/drift/SWEEP.md)
#   make peers     the optional ecosystem peers (Bullet, tf2, Assimp, OSG, OGRE, Irrlicht,
#                  KDL, Ceres, Boost.QVM): their packages (tools/deps-peers.sh), build/peers,
#                  ctest -L ecosystem, rotcheck peers --ecosystem, recorded in
#                  properties/peers/last-run, and its report (properties/peers/README.md)
#
# PRESET selects the CMake preset for test/report (default: ci, warnings as errors).
# SKIP_DEPS=1 skips the package check (for non-Debian systems with the packages installed).

PRESET ?= ci
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
BUILD_DIR = build/$(PRESET)
ROTCHECK = $(BUILD_DIR)/src/cli/rotcheck
STUDY_DIR ?= build/studies
REPORT_DIR ?= reports/latest

.PHONY: all deps configure build test report asan bench bench-record properties-thorough accuracy-full reynolds drift-sweep peers clean help

all: build

help:
	@sed -n '1,20p' Makefile

deps:
ifeq ($(SKIP_DEPS),1)
	@echo "deps: skipped (SKIP_DEPS=1)"
else
	@tools/deps.sh
endif

configure: deps
	@command -v cmake >/dev/null || { echo "cmake is missing: run 'make deps' (Debian: apt-get install cmake)"; exit 1; }
	cmake --preset $(PRESET) >/dev/null

build: configure
	cmake --build --preset $(PRESET) -j $(JOBS)

# The properties run with a fixed seed (ROT_PROPERTY_SEED in the CMake cache, set through
# CTest in cmake/RotHelpers.cmake) unless RC_PARAMS is set; the regime gate runs after ctest
# whatever ctest's verdict, and either failing fails the target.
test: build
	@if [ -n "$${RC_PARAMS:-}" ]; then echo "property seed: from RC_PARAMS='$$RC_PARAMS' (replay: RC_PARAMS='$$RC_PARAMS')"; \
	  else seed=$$(sed -n 's/^ROT_PROPERTY_SEED:[A-Z]*=//p' $(BUILD_DIR)/CMakeCache.txt); \
	  echo "property seed: $$seed (replay: RC_PARAMS=seed=$$seed)"; fi
	@rm -f $(BUILD_DIR)/property-records/*.tsv
	@status=0; ctest --preset $(PRESET) -j $(JOBS) || status=$$?; \
	  tools/show-regimes.sh $(BUILD_DIR) || status=1; tools/skip-summary.sh $(BUILD_DIR); exit $$status

report: build
	$(ROTCHECK) study drift --preset default --out $(STUDY_DIR)
	$(ROTCHECK) study accuracy --preset default --out $(STUDY_DIR)
	@if $(ROTCHECK) study lecture --help >/dev/null 2>&1; then $(ROTCHECK) study lecture --out $(STUDY_DIR); \
	  else echo "report: rotcheck has no 'study lecture' yet"; fi
	@if $(ROTCHECK) opcount --help >/dev/null 2>&1; then $(ROTCHECK) opcount --json > $(STUDY_DIR)/opcount.json.tmp && \
	  mv $(STUDY_DIR)/opcount.json.tmp $(STUDY_DIR)/opcount.json; else echo "report: rotcheck has no 'opcount' yet"; fi
	$(ROTCHECK) study blend --out $(STUDY_DIR)
	$(ROTCHECK) study resample --out $(STUDY_DIR)
	@# Recorded runs the report shows beside this run's studies, not rerun here: Reynolds 2020
	@# reproduced (make reynolds, minutes) and the long drift sweep (make drift-sweep, hours).
	cp studies/reynolds/last-run/reynolds.json studies/reynolds/last-run/reynolds.csv \
	  studies/reynolds/last-run/reynolds_compare.csv $(STUDY_DIR)/
	rm -rf $(STUDY_DIR)/drift-sweep && cp -r studies/drift/last-run/drift-sweep $(STUDY_DIR)/drift-sweep
	$(ROTCHECK) peers --out $(STUDY_DIR)
	@# The ecosystem's libraries from the recorded make peers run (optional packages).
	@if [ -f properties/peers/last-run/peers.json ]; then cp properties/peers/last-run/peers.json $(STUDY_DIR)/peers-ecosystem.json; fi
	@# The claim ledger last: its verdicts are computed from the study outputs written above
	@# (and bench.json when make bench has run). prove exits 1 when a law misbehaves; the
	@# ledger and the report are still written, so that the report shows which, and then make
	@# fails with prove's status.
	@st=0; $(ROTCHECK) prove --all --json --evidence $(STUDY_DIR) > $(STUDY_DIR)/claims.json.tmp || st=$$?; \
	  mv $(STUDY_DIR)/claims.json.tmp $(STUDY_DIR)/claims.json; \
	  $(ROTCHECK) report --in $(STUDY_DIR) --out $(REPORT_DIR) || exit $$?; \
	  echo "report written to $(REPORT_DIR)/index.html and $(REPORT_DIR)/summary.md"; \
	  if [ $$st -ne 0 ]; then echo "report: rotcheck prove exited $$st: a law gave an unexpected result (the ledger shows which)"; fi; \
	  exit $$st

asan:
	$(MAKE) test PRESET=asan

# 10,000 cases per property, MPFR-256 included, with a random seed (or PROPERTY_SEED=N) that
# it prints; the summary goes to $(STUDY_DIR)/properties-thorough.json (tools/property-summary.sh
# gives its schema), then the regime gate runs.
properties-thorough:
	$(MAKE) build
	@seed=$${PROPERTY_SEED:-$$(od -An -N8 -tu8 /dev/urandom | tr -d ' ')}; params="seed=$$seed max_success=10000"; \
	  echo "property seed: $$seed (replay: RC_PARAMS=\"$$params\")"; \
	  rm -f $(BUILD_DIR)/property-records/*.tsv; started=$$(date -u +%Y-%m-%dT%H:%M:%SZ); t0=$$(date +%s); status=0; \
	  RC_PARAMS="$$params" ROT_PROPERTY_THOROUGH=1 ctest --preset $(PRESET) -L property -j $(JOBS) || status=$$?; \
	  tools/property-summary.sh $(BUILD_DIR) $(STUDY_DIR)/properties-thorough.json "$$seed" "$$params" $$status $$started $$(( $$(date +%s) - t0 )) || status=1; \
	  tools/show-regimes.sh $(BUILD_DIR) || status=1; exit $$status

accuracy-full: build
	$(ROTCHECK) study accuracy --preset default --samples 1000000 --out $(STUDY_DIR)
	$(ROTCHECK) report --in $(STUDY_DIR) --out $(REPORT_DIR)

reynolds: build
	$(ROTCHECK) study reynolds --out studies/reynolds/last-run
	$(ROTCHECK) readme --update studies/reynolds/README.md || true
	$(ROTCHECK) readme studies/reynolds/README.md

SWEEP_DIR ?= build/drift-sweep
drift-sweep: build
	@st=0; tools/drift-sweep-on-local-slurm.sh $(SWEEP_DIR) $(ROTCHECK) || st=$$?; \
	  for d in $(SWEEP_DIR)/*/; do g=$$(basename $$d); \
	    if [ -f $$d/drift_fits.csv ] && [ -f $$d/drift.json ]; then mkdir -p studies/drift/last-run/drift-sweep/$$g && \
	      cp $$d/drift_fits.csv $$d/drift.json studies/drift/last-run/drift-sweep/$$g/ && \
	      awk -F, 'NR == 1 || $$8 == "angle_u"' $$d/drift.csv > studies/drift/last-run/drift-sweep/$$g/drift_angle_u.csv.tmp && \
	      mv studies/drift/last-run/drift-sweep/$$g/drift_angle_u.csv.tmp studies/drift/last-run/drift-sweep/$$g/drift_angle_u.csv && \
	      echo "drift-sweep: recorded $$g"; fi; done; \
	  $(ROTCHECK) readme --update studies/drift/SWEEP.md || true; exit $$st

# The ecosystem peers in their own build folder, so that the default build (make test) is not
# made longer: ROT_ECOSYSTEM_PEERS=ON, the libraries found are checked, the others skipped
# with a message at configure time.
PEERS_DIR ?= build/peers
peers:
ifeq ($(SKIP_DEPS),1)
	@echo "deps: skipped (SKIP_DEPS=1)"
else
	@tools/deps.sh
	@tools/deps-peers.sh
endif
	@mkdir -p $(PEERS_DIR)
	@cmake --preset $(PRESET) -B $(PEERS_DIR) -DROT_ECOSYSTEM_PEERS=ON > $(PEERS_DIR)/configure.log 2>&1 || \
	  { cat $(PEERS_DIR)/configure.log; exit 1; }
	@grep 'rot_peers_ecosystem' $(PEERS_DIR)/configure.log
	cmake --build $(PEERS_DIR) -j $(JOBS) --target rot_ecosystem_peers rotcheck rot_peers
	ctest --test-dir $(PEERS_DIR) -L ecosystem -j $(JOBS) --output-on-failure
	$(PEERS_DIR)/src/cli/rotcheck peers --ecosystem --out $(PEERS_DIR)/ecosystem-peers > $(PEERS_DIR)/ecosystem-peers.txt
	@# Recorded, as make reynolds and make drift-sweep record theirs: make report shows the
	@# recorded run beside its own peers (peers-ecosystem.json), properties/peers/README.md's
	@# generated tables read it.
	@mkdir -p properties/peers/last-run
	cp $(PEERS_DIR)/ecosystem-peers/peers.json properties/peers/last-run/peers.json.tmp
	mv properties/peers/last-run/peers.json.tmp properties/peers/last-run/peers.json
	$(PEERS_DIR)/src/cli/rotcheck readme --update properties/peers/README.md
	$(PEERS_DIR)/src/cli/rotcheck report --in $(PEERS_DIR)/ecosystem-peers --out $(PEERS_DIR)/report > $(PEERS_DIR)/report.log 2>&1 || \
	  { cat $(PEERS_DIR)/report.log; exit 1; }
	@echo "peers: $(PEERS_DIR)/ecosystem-peers.txt, $(PEERS_DIR)/ecosystem-peers/peers.json (recorded in properties/peers/last-run), report $(PEERS_DIR)/report/index.html"

bench: deps
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS) --target rot_bench rot_bench_native
	@mkdir -p $(STUDY_DIR)
	build/release/studies/bench/rot_bench --benchmark_out=$(STUDY_DIR)/bench.json.tmp --benchmark_out_format=json
	@mv $(STUDY_DIR)/bench.json.tmp $(STUDY_DIR)/bench.json
	build/release/studies/bench/rot_bench_native --benchmark_out=$(STUDY_DIR)/bench_native.json.tmp --benchmark_out_format=json
	@mv $(STUDY_DIR)/bench_native.json.tmp $(STUDY_DIR)/bench_native.json
	@echo "bench: wrote $(STUDY_DIR)/bench.json (-O2) and $(STUDY_DIR)/bench_native.json (-O3 -march=native)"

# The last make bench recorded, as make reynolds and make peers record theirs: the bench
# README's generated tables read studies/bench/last-run (test readme.numbers_come_from_the_data).
bench-record: configure
	@test -f $(STUDY_DIR)/bench.json -a -f $(STUDY_DIR)/bench_native.json || { echo "bench-record: run make bench first"; exit 1; }
	cmake --build --preset $(PRESET) -j $(JOBS) --target rotcheck
	@mkdir -p studies/bench/last-run
	cp $(STUDY_DIR)/bench.json studies/bench/last-run/bench.json.tmp && mv studies/bench/last-run/bench.json.tmp studies/bench/last-run/bench.json
	cp $(STUDY_DIR)/bench_native.json studies/bench/last-run/bench_native.json.tmp && \
	  mv studies/bench/last-run/bench_native.json.tmp studies/bench/last-run/bench_native.json
	@# The accuracy study's outputs of the same study folder, when there are any (make report or
	@# rotcheck study accuracy --out $(STUDY_DIR)): the README sets them beside the speed and
	@# says whether both are from the same commit.
	@rm -f studies/bench/last-run/accuracy.csv studies/bench/last-run/accuracy.json
	@if [ -f $(STUDY_DIR)/accuracy.csv ] && [ -f $(STUDY_DIR)/accuracy.json ]; then \
	  cp $(STUDY_DIR)/accuracy.csv $(STUDY_DIR)/accuracy.json studies/bench/last-run/ && echo "bench-record: with $(STUDY_DIR)/accuracy.{csv,json}"; fi
	$(ROTCHECK) readme --update studies/bench/README.md || true
	$(ROTCHECK) readme studies/bench/README.md

clean:
	rm -rf build $(REPORT_DIR)
