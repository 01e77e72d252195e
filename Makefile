# autograsp: the README's commands. `make run` and `make test` do all set-up.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
SEED ?= 7

.PHONY: deps configure build run test bench clean

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# One seeded pick-and-place with pictures and the trial's JSON in out/demo.
run: build
	$(BUILD_DIR)/bin/autograsp run pick-place --seed $(SEED) --record out/demo

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 900

bench: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DAUTOGRASP_BUILD_BENCH=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD_DIR) -j $(JOBS) --target autograsp-bench
	$(BUILD_DIR)/bin/autograsp-bench

clean:
	rm -rf $(BUILD_DIR)
