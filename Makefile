# domain-infer: the two commands of the README, and the pieces they are made of.
#   make demo   install missing Debian packages, build Release, run the main job on shipped data
#   make test   same set-up, then the whole suite: Release tests, ASan+UBSan unit tests, fuzzing of the
#               PDDL parser and of every JSON loader
SHELL := /bin/bash
JOBS ?= $(shell nproc)
BUILD ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 30
FUZZ_LOADER_SECONDS ?= 10

.PHONY: all deps configure build build-cli demo test test-release test-asan test-fuzz bench clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

# Everything: the executable, the tests and the micro-benchmarks.
build: configure
	cmake --build $(BUILD) -j $(JOBS)

# What the demo runs and nothing else: the executable (and the libtorch module it loads).
build-cli: configure
	cmake --build $(BUILD) -j $(JOBS) --target domain-infer

# The main job: infer the domain of cook-and-plate, a composed task the relevance estimators never
# saw in training, from one shipped demonstration, with the shipped estimators' scores and
# Algorithm 1 (strict TAMP validation); print the domain; then solve and draw a 9-object problem
# with it.
demo: build-cli
	./$(BUILD)/domain-infer infer --demo data/demos/cook-and-plate-n3-s0.json --task cook-and-plate \
	  --validation 3 -o $(BUILD)/cook-and-plate-inferred.pddl
	@echo "--- $(BUILD)/cook-and-plate-inferred.pddl"
	@cat $(BUILD)/cook-and-plate-inferred.pddl
	@echo "---"
	./$(BUILD)/domain-infer solve --task cook-and-plate --objects 9 --seed 3 \
	  --domain $(BUILD)/cook-and-plate-inferred.pddl --render $(BUILD)/cook-and-plate-9.png

test: test-release test-asan test-fuzz

# Each suite ends with one line: how many tests ran, passed, failed and were skipped, by name
# (scripts/test_summary.py; ctest itself gives no count of skipped tests).
test-release: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) --timeout 900 \
	  --output-junit $(abspath $(BUILD))/junit.xml; \
	  status=$$?; python3 scripts/test_summary.py "Release suite" $(BUILD)/junit.xml; exit $$status

# The unit suite again under AddressSanitizer and UBSan (no benchmarks, no fuzzing).
# intercept_tls_get_addr=0: GCC 12's sanitizer runtime mistakes some of glibc's dynamic TLS blocks
# (those of the dlopen'ed libtorch module) for the pre-2.25 layout and reads a bogus range from
# them, and LeakSanitizer's tracer then dies with SIGSEGV at exit ("Tracer caught signal 11") after
# the test has passed. Without the interceptor leaks are still found; dynamic TLS is not scanned.
test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDI_SANITIZE=ON -DDI_BENCH=OFF
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) -L unit --timeout 900 \
	  --output-junit $(abspath $(ASAN_BUILD))/junit.xml; \
	  status=$$?; python3 scripts/test_summary.py "Sanitized suite" $(ASAN_BUILD)/junit.xml; exit $$status

# libFuzzer on the PDDL parser and on each JSON loader for a fixed time (a clang build of core,
# pddl and the loaders' few files only).
test-fuzz: deps
	CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDI_FUZZ=ON \
	  -DDI_FUZZ_SECONDS=$(FUZZ_SECONDS) -DDI_FUZZ_LOADER_SECONDS=$(FUZZ_LOADER_SECONDS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS)
	ctest --test-dir $(FUZZ_BUILD) --output-on-failure -j $(JOBS) \
	  --output-junit $(abspath $(FUZZ_BUILD))/junit.xml; \
	  status=$$?; python3 scripts/test_summary.py "Fuzzing" $(FUZZ_BUILD)/junit.xml; exit $$status

bench: build
	./$(BUILD)/domain-infer bench planner
	./$(BUILD)/domain-infer bench motion

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD)
