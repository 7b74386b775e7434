# Thin wrapper around CMake/CTest. Everything real lives in CMakeLists.txt.
BUILD_DIR ?= build
BENCH_DIR ?= build-bench
JOBS ?= 2
PACKAGES := $(shell grep -v '^\#' deploy/debian-build-packages.txt)
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# Size of the bound-validity sweep that ctest runs (random receiver/emitter pairs).
LUXBOUND_SWEEP_PAIRS ?= 100000

.PHONY: deps configure build test bench demo clean fuzz-configure fuzz sanitize load

# Installs only what is missing, so a second run does nothing.
deps:
	@missing=$$(for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; \
	done); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	else echo "deps: all packages present"; fi

# Extra CMake flags for the default tree (CI passes line tables only: same code, a third less
# compile time).
CMAKE_FLAGS ?=

configure:
	cmake -S . -B $(BUILD_DIR) -G Ninja $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Then, unless SANITIZE=0, the sanitizer tests and a short fuzz run in the clang tree.
SANITIZE ?= 1
TEST_FUZZ_SECONDS ?= 5
test: deps build
	cd $(BUILD_DIR) && LUXBOUND_SWEEP_PAIRS=$(LUXBOUND_SWEEP_PAIRS) \
	  ctest --output-on-failure -j $(JOBS)
ifeq ($(SANITIZE),1)
	$(MAKE) sanitize
	$(MAKE) fuzz FUZZ_SECONDS=$(TEST_FUZZ_SECONDS)
endif

# The built-in office scene through a local server (deploy/demo.sh: a temporary data
# directory, progress streamed, the per-surface table and the EN 12464-1 verdict); the
# result JSON (and the maps) land in out/.
demo: deps build
	sh deploy/demo.sh $(BUILD_DIR)

# Benchmarks run from their own Release (-O3) tree: the default tree is RelWithDebInfo.
# The speed-against-error sweep takes about 10 minutes (up to 30 s per solve), the time to a
# guaranteed 10% on the demo about 5 more (up to 120 s per criterion), the scaling benchmark on
# furnished offices about 16 more (up to 60 s per solve).
bench: deps
	cmake -S . -B $(BENCH_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BENCH_DIR) -j $(JOBS) --target luxbound-bench-formfactor luxbound-bench-bounds luxbound-bench-speed-vs-error luxbound-bench-scaling
	$(BENCH_DIR)/bin/luxbound-bench-formfactor
	$(BENCH_DIR)/bin/luxbound-bench-bounds
	$(BENCH_DIR)/bin/luxbound-bench-speed-vs-error --out bench/results --max-seconds 30 \
	  --budgets 1000,4000,16000,64000,256000
	cmake --build $(BENCH_DIR) -j $(JOBS) --target luxbound
	sh bench/time_to_target.sh $(BENCH_DIR)/bin/luxbound bench/results 0.1 120
	$(BENCH_DIR)/bin/luxbound-bench-scaling --sizes 1,2,4,6,12,23 --meshed-sizes 23 --max-seconds 60 \
	  --compare-up-to 6 --out bench/results

# The load generator against a local luxbound-server (bench/README.md): 10, 50 and 200
# concurrent clients, then WatchJob streams held at once; stops by itself (--max-seconds).
load: build
	$(BUILD_DIR)/bin/luxbound-load $(LOAD_ARGS)

# One clang tree for the libFuzzer targets and the ASan + UBSan tests (fuzz/README.md):
# -O1 keeps assertions on; line tables are enough for the sanitizers' stack traces.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
# The whole tree and every test of it (what CI runs; the list of what is left out is below).
# WITH_SERVICE=0 leaves the gRPC service, the render library and everything above them out
# (the engine, API model and photometry tests only): a quicker check by hand.
WITH_SERVICE ?= 1
# Extra CMake flags for this tree (CI: -DLUXBOUND_TOOLS=OFF).
FUZZ_CMAKE_FLAGS ?=
ifeq ($(WITH_SERVICE),1)
FUZZ_TARGETS := scene_json_fuzzer obj_import_fuzzer ff_request_fuzzer photometry_fuzzer service_request_fuzzer
SANITIZE_TARGET := all
SANITIZE_LEFT_OUT :=
SANITIZE_LABELS_LEFT_OUT :=
else
FUZZ_TARGETS := scene_json_fuzzer obj_import_fuzzer ff_request_fuzzer photometry_fuzzer
SANITIZE_TARGET := sanitize-tests-core
SANITIZE_LEFT_OUT := |fuzz_replay_service_request_fuzzer
SANITIZE_LABELS_LEFT_OUT := -LE 'service|postgresql'
endif
# The bound-validity sweep under the sanitizers (the gcc tree runs LUXBOUND_SWEEP_PAIRS).
SANITIZE_SWEEP_PAIRS ?= 10000
# Left out under the sanitizers (fuzz/README.md): the reference cubatures of two tests (test
# code) take 0.6 s each in the gcc tree and 0.5 to 9 minutes here; the engine's form factor
# and moment are in the other tests of their files. The solver's tests for the residual scheme (their /residual
# instances) take 10-20 times their gcc time here (the Cornell one over 5 minutes);
# residual_scheme_test runs that scheme under the sanitizers instead. The cluster linking's
# thread-count test (a minute here) repeats what its other tests run. The kill -9 fault run
# kills the server 0.15-0.90 s apart, which is tuned to the gcc tree's solves: here solves
# are several times longer, the same job is killed mid-solve more often than the server's
# crash re-queue limit allows, and it ends FAILED as designed (seen in a CI trial), so the
# test fails for the tree's speed, not for a fault; the gcc tree runs it.
SANITIZE_EXCLUDE := _NOT_BUILT|PointFormFactor.MatchesCubatureAtRandomConfigurations|PointMoment.MatchesCubatureAtRandomConfigurations|/residual|ClusterLinking.ResultsDoNotDependOnTheThreadCount|KillRestartFaults.NoAcknowledgedJobIsLostDuplicatedOrChanged$(SANITIZE_LEFT_OUT)
# Tests at a time here: 3 were no faster than 2 on the shared machine (537 s against 513 s)
# and slowed the timing-bound tests further.
SANITIZE_JOBS ?= $(JOBS)
# Leaks in third-party libraries, each with its reason (fuzz/lsan.supp).
SANITIZE_ENV := LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan.supp:print_suppressions=0

fuzz-configure: deps
	cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 \
	  -DLUXBOUND_FUZZ=ON -DLUXBOUND_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" $(FUZZ_CMAKE_FLAGS)

# Runs each fuzz target for FUZZ_SECONDS (the corpus grows in $(FUZZ_DIR)/fuzz-corpus).
fuzz: fuzz-configure
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target $(FUZZ_TARGETS)
	sh fuzz/run.sh $(FUZZ_DIR) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

sanitize: fuzz-configure
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target $(SANITIZE_TARGET)
	cd $(FUZZ_DIR) && LUXBOUND_SWEEP_PAIRS=$(SANITIZE_SWEEP_PAIRS) $(SANITIZE_ENV) \
	  ctest --output-on-failure -j $(SANITIZE_JOBS) -E '$(SANITIZE_EXCLUDE)' $(SANITIZE_LABELS_LEFT_OUT)

clean:
	rm -rf $(BUILD_DIR) $(BENCH_DIR) $(FUZZ_DIR)
