# Thin wrapper over CMake/CTest: `make run` (the main job) and `make test` (the whole suite).
# Both install the Debian packages first (scripts/install-deps.sh is idempotent).
BUILD ?= build
SAN_BUILD ?= build-sanitize
JOBS ?= 2
SCENE ?= scenarios/scene3-dynamic.yaml
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DUSVPLAN_WERROR=ON

.PHONY: deps configure build run test test-sanitize bench clean

deps:
	bash scripts/install-deps.sh

configure:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps configure
	cmake --build $(BUILD) -j$(JOBS)

# The main job: validate scene 3, simulate it (COC-RRT* + the proposed local planner), write
# results and pictures under out/.
run: build
	mkdir -p out
	./$(BUILD)/usvplan check $(SCENE)
	./$(BUILD)/usvplan simulate $(SCENE) --json out/scene3.json --csv out/scene3.csv \
	  --png out/scene3.png --svg out/scene3.svg --html out/scene3.html
	@echo "results: out/scene3.json out/scene3.csv  picture: out/scene3.png  replay: out/scene3.html"

# The whole default test suite (long runs are labelled `long` and excluded).
test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS) -LE long
	bash scripts/extra-tests.sh $(BUILD)

# Address + undefined-behaviour sanitizers (CI runs this too). -O1, as the sanitizers' authors
# advise: about twice as fast as -O0 and still exact stack traces (no inlining of note).
test-sanitize: deps
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DUSVPLAN_WERROR=ON \
	  -DUSVPLAN_SANITIZE=ON -DUSVPLAN_BUILD_BENCH=OFF -DUSVPLAN_WITH_PYTHON=OFF
	cmake --build $(SAN_BUILD) -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j$(JOBS) -LE long

bench: build
	bash scripts/run-benchmarks.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(SAN_BUILD) out
