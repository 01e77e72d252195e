# autograsp: the README's commands. `make run` and `make test` do all set-up.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
SEED ?= 7
# `make install`: where (the data folder is compiled in, so the build is
# configured with it); DESTDIR stages the install below another root.
PREFIX ?= /usr/local
# ccache keys on paths relative to the checkout, so a fresh clone elsewhere
# reuses the compiles of an earlier one.
export CCACHE_BASEDIR ?= $(CURDIR)

.PHONY: deps configure build run test test-sanitize install bench fuzz clean

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=$(PREFIX) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# One seeded pick-and-place with pictures and the trial's JSON in out/demo.
run: build
	$(BUILD_DIR)/bin/autograsp run pick-place --seed $(SEED) --record out/demo --video

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 900

# Headers, static libraries, the CMake package autograsp, the CLI and the data
# files (models/, tasks/, data/) into PREFIX (docs/api.md).
install: build
	DESTDIR="$(DESTDIR)" cmake --install $(BUILD_DIR)

# Every test again on an ASan + UBSan build (build-asan, -O1 with line tables:
# a third of -O2 -g's compile time): any report fails the
# test (UBSan halts on its first finding; ASan on any error, leaks included,
# apart from the third-party leaks in scripts/sanitizers/lsan.supp).
SANITIZE_DIR ?= build-asan
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/sanitizers/lsan.supp \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Line tables put the build directory into the objects, and ccache then keys on
# it: without this a fresh checkout elsewhere would recompile everything.
test-sanitize: export CCACHE_NOHASHDIR = 1
test-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
	  -DAUTOGRASP_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && $(SANITIZE_ENV) ctest --output-on-failure -j $(JOBS) --timeout 1800

bench: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DAUTOGRASP_BUILD_BENCH=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD_DIR) -j $(JOBS) --target autograsp-bench
	$(BUILD_DIR)/bin/autograsp-bench

# libFuzzer harnesses (clang), each run for FUZZ_SECONDS on its seed corpus.
FUZZ_SECONDS ?= 30
FUZZERS = task_xml_fuzz mjcf_fuzz urdf_fuzz object_library_fuzz calibration_yaml_fuzz scene_config_fuzz obj_mesh_fuzz robot_description_fuzz eval_report_fuzz orientation_dataset_fuzz
fuzz:
	./scripts/install-deps --fuzz
	CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DAUTOGRASP_BUILD_FUZZ=ON -DAUTOGRASP_BUILD_TESTS=OFF
	cmake --build build-fuzz -j $(JOBS) --target $(FUZZERS)
	for f in $(FUZZERS); do \
	  mkdir -p build-fuzz/corpus/$$f && cp fuzz/corpus/$$f/* build-fuzz/corpus/$$f/ 2>/dev/null; \
	  build-fuzz/bin/$$f -max_total_time=$(FUZZ_SECONDS) build-fuzz/corpus/$$f || exit 1; \
	done

clean:
	rm -rf $(BUILD_DIR)
