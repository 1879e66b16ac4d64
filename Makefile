# dfslam entry points. `make demo` and `make test` work on a fresh Debian machine: both first run
# scripts/setup.sh, which installs the Debian packages and builds in Release (quick when nothing
# changed).
BUILD ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
TSAN_BUILD ?= build-tsan
JOBS ?= $(shell nproc)
DEMO_OUT ?= demo_output

.PHONY: setup demo test test-sanitize test-tsan bench bench-suite fuzz clean report

setup:
	scripts/setup.sh $(BUILD) Release

demo: setup
	$(BUILD)/apps/dfslam demo --out $(DEMO_OUT)

test: setup
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The core and io tests, and the fuzz seed corpora, under AddressSanitizer + UndefinedBehaviorSanitizer.
test-sanitize: setup
	@[ -f $(ASAN_BUILD)/build.ninja ] || cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DDFSLAM_SANITIZE=ON -DDFSLAM_BUILD_BENCH=OFF
	cmake --build $(ASAN_BUILD) --parallel $(JOBS) --target test_core test_io fuzz_targets
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) -L '^(core|io|fuzz)$$'

# The slam tests (snapshots under concurrent tracking and mapping, the realtime system) under
# ThreadSanitizer, in CI after test-sanitize (its build and run add about 9 minutes on 2 cores).
# libgomp is not built with TSan, so the barriers of an OpenMP region are invisible to it and its
# workers' writes "race" with the code after the region: OMP_THREAD_LIMIT=1 runs every region on
# the thread that opens it, and what TSan checks is dfslam's own threads (tracking, mapping).
test-tsan: setup
	@[ -f $(TSAN_BUILD)/build.ninja ] || cmake -S . -B $(TSAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DDFSLAM_TSAN=ON -DDFSLAM_BUILD_BENCH=OFF
	cmake --build $(TSAN_BUILD) --parallel $(JOBS) --target test_slam
	TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$(CURDIR)/tests/slam/tsan.supp" \
	  OMP_THREAD_LIMIT=1 ctest --test-dir $(TSAN_BUILD) --output-on-failure -j $(JOBS) \
	  -R '^(MapKeyframe\.|TrackingWorker\.|System\.ReadingFramesAheadLeavesTheRunAsItIs|System\.RealtimeModeMapsOnItsOwnThread|System\.MultiFrameInitialisationInRealtimeMode)'

# The HTML report of a run folder: make report RUN=runs/r1 [REPORT=runs/r1/report.html]
RUN ?= demo_output
REPORT ?= $(RUN)/report.html
report: setup
	$(BUILD)/apps/dfslam report $(RUN) --out $(REPORT) --force

bench: setup
	@for b in $(BUILD)/bench/bench_*; do echo "== $$b"; $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; done

# The evaluation suite (docs/bench.md): the quick suite's tables into $(BENCH_OUT)/results.md.
BENCH_SUITE ?= bench/suites/quick.yaml
BENCH_OUT ?= bench_quick
bench-suite: setup
	$(BUILD)/apps/dfslam bench $(BENCH_SUITE) --out $(BENCH_OUT) $(if $(FORCE),--force,)

# libFuzzer targets for every text parser (clang); run one: $(FUZZ_BUILD)/fuzz/fuzz_NAME fuzz/corpus/NAME
fuzz: setup
	@[ -f $(FUZZ_BUILD)/build.ninja ] || CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -G Ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDFSLAM_FUZZ=ON -DDFSLAM_BUILD_TESTS=OFF -DDFSLAM_BUILD_BENCH=OFF
	cmake --build $(FUZZ_BUILD) --parallel $(JOBS)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) $(TSAN_BUILD)
