# Thin entry points; CMake does the real work.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: setup build run test test-sanitize clean

setup:
	scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# The main job.
run: build
	$(BUILD)/bin/mpcb run --out results
	$(BUILD)/bin/mpcb report results --out results/report.html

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

clean:
	rm -rf $(BUILD) $(BUILD)-asan
