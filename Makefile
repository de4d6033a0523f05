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

# The same tests under AddressSanitizer + UBSan, in a build folder of their own.
test-sanitize: setup
	cmake -S . -B $(BUILD)-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMPCB_SANITIZE=ON -DMPCB_BUILD_BENCHMARKS=OFF
	cmake --build $(BUILD)-asan -j $(JOBS)
	ctest --test-dir $(BUILD)-asan --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD) $(BUILD)-asan
