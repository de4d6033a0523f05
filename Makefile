# Thin entry points; CMake does the real work.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: setup build python run test test-sanitize fuzz clean

setup:
	scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# The Python module alone (build/python/mpcbuilder; `make build` builds it too): docs/python.md.
python: setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS) --target mpcb_python_core

# The main job, in two set-ups on the same drives (100 per scenario, seeds 0-99): ours
# (config/default.yaml: gap acceptance on) in results/, and the paper's set-up, gap acceptance off
# (the MPC alone decides when to turn and to change lanes), in results/paper-setup/. The report
# shows both rows; the paper's Table II compares with the paper's set-up row.
run: build
	$(BUILD)/bin/mpcb run --out results
	$(BUILD)/bin/mpcb run --set gap_acceptance.enabled=false --out results/paper-setup
	$(BUILD)/bin/mpcb report results --baseline results/paper-setup --out results/report.html

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The same tests under AddressSanitizer + UBSan, in a build folder of their own (-O1, line tables
# only: fast to build, readable reports). The closed-loop scenario drives (label closed_loop) run
# in `make test` only: at sanitizer speed they would take many minutes.
test-sanitize: setup
	cmake -S . -B $(BUILD)-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DMPCB_SANITIZE=ON -DMPCB_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD)-asan -j $(JOBS)
	ctest --test-dir $(BUILD)-asan --output-on-failure -j $(JOBS) --label-exclude closed_loop

# libFuzzer (clang, ASan + UBSan) on each reader of untrusted input for FUZZ_SECONDS each
# (docs/fuzzing.md): the corpus grows in $(BUILD)-fuzz/corpus/<name>, seeded from fuzz/corpus/;
# crash inputs land in $(BUILD)-fuzz/crashes/<name>/ (keep each in fuzz/crashes/<name>/).
FUZZ_SECONDS ?= 600
FUZZ_TARGETS ?= configuration scenario results replay commonroad
fuzz: setup
	CXX=clang++-14 cmake -S . -B $(BUILD)-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" -DMPCB_FUZZ=ON -DMPCB_NATIVE=OFF -DMPCB_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD)-fuzz -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(BUILD)-fuzz/corpus/$$t $(BUILD)-fuzz/crashes/$$t && \
	  $(BUILD)-fuzz/bin/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -max_len=131072 -timeout=10 -rss_limit_mb=2048 \
	    -artifact_prefix=$(BUILD)-fuzz/crashes/$$t/ $(BUILD)-fuzz/corpus/$$t fuzz/corpus/$$t || exit 1; \
	done

clean:
	rm -rf $(BUILD) $(BUILD)-asan $(BUILD)-fuzz
