# Thin wrapper over CMake/CTest: `make run` (the main job), `make test` (the whole suite) and
# `make package` (the Debian package). Each first installs the Debian packages it needs
# (scripts/install-deps.sh with its groups; idempotent, and quick when everything is there).
# On a bare Debian 12 without make, `./setup.sh run|test|package` installs make too and calls these.
BUILD ?= build
SAN_BUILD ?= build-sanitize
JOBS ?= 2
SCENE ?= scenarios/scene3-dynamic.yaml
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release -DUSVPLAN_WERROR=ON
# `make test` and `make bench` need the tests and benchmarks, and say so when their packages are
# missing (by default CMake builds them only when GoogleTest / Google Benchmark are found).
TEST_FLAGS = -DUSVPLAN_BUILD_TESTS=ON -DUSVPLAN_BUILD_BENCH=ON

.PHONY: deps deps-build deps-test deps-package configure configure-test build run test test-sanitize \
  bench package clean

deps:
	bash scripts/install-deps.sh
deps-build:
	bash scripts/install-deps.sh build
deps-test:
	bash scripts/install-deps.sh build test
deps-package:
	bash scripts/install-deps.sh build package

configure:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)
configure-test:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS) $(TEST_FLAGS)

# Everything the configured tree has (library, CLI, and tests, benchmarks, Python module and man
# page when their packages are there).
build: deps-test configure
	cmake --build $(BUILD) -j$(JOBS)

# The main job: validate scene 3, simulate it (COC-RRT* + the proposed local planner), write
# results and pictures under out/. Builds the library and the CLI only.
run: deps-build configure
	cmake --build $(BUILD) -j$(JOBS) --target usvplan_cli
	mkdir -p out
	./$(BUILD)/usvplan check $(SCENE)
	./$(BUILD)/usvplan simulate $(SCENE) --json out/scene3.json --csv out/scene3.csv \
	  --png out/scene3.png --svg out/scene3.svg --html out/scene3.html
	@echo "results: out/scene3.json out/scene3.csv  picture: out/scene3.png  replay: out/scene3.html"

# The whole default test suite (long runs are labelled `long` and excluded), in the same build
# tree as `make run` (its library and CLI are not rebuilt).
test: deps-test configure-test
	cmake --build $(BUILD) -j$(JOBS)
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS) -LE long
	bash scripts/extra-tests.sh $(BUILD)

# Address + undefined-behaviour sanitizers (CI runs this too). -O1, as the sanitizers' authors
# advise: about twice as fast as -O0 and still exact stack traces (no inlining of note).
test-sanitize: deps-test
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" -DUSVPLAN_WERROR=ON \
	  -DUSVPLAN_SANITIZE=ON -DUSVPLAN_BUILD_TESTS=ON -DUSVPLAN_BUILD_BENCH=OFF -DUSVPLAN_WITH_PYTHON=OFF
	cmake --build $(SAN_BUILD) -j$(JOBS)
	ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j$(JOBS) -LE long

bench: deps-test configure-test
	bash scripts/run-benchmarks.sh $(BUILD)

# The Debian package usvplan_<version>_amd64.deb (CPack's DEB generator; docs/install.md) in the
# project root. CPack installs from the configured tree after building it (its `preinstall` builds
# `all`, one job at a time, hence the parallel build first); with the build and package groups
# alone that is the library, the CLI, the Python module and the man page.
package: deps-package configure
	cmake --build $(BUILD) -j$(JOBS)
	rm -f $(BUILD)/packages/usvplan_*.deb
	cd $(BUILD) && cpack -G DEB -B $(CURDIR)/$(BUILD)/packages
	cp $(BUILD)/packages/usvplan_*_amd64.deb .
	@ls -l usvplan_*_amd64.deb

clean:
	rm -rf $(BUILD) $(SAN_BUILD) out
