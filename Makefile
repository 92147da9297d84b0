# The README's two commands are `make demo` and `make test`; everything else is a helper.
# No "Entering/Leaving directory" lines from the gmake that cmake --build runs.
MAKEFLAGS += --no-print-directory
.PHONY: deps configure build test install build-sanitize test-sanitize build-threads test-threads build-fuzz fuzz lint demo figures results experiments bench clean clean-out

deps:
	@bash scripts/install_deps.sh

configure: deps
	@cmake --preset release > /dev/null

build: configure
	@cmake --build --preset release

test: build
	@ctest --preset release

# The CMake package, the CLI, headers, docs and tools: make install PREFIX=/opt/ehagp
# (default /usr/local), then find_package(ehagp 0.2 CONFIG) with CMAKE_PREFIX_PATH=PREFIX.
PREFIX ?= /usr/local
install: build
	@cmake --install build/release --prefix "$(PREFIX)"

# Each check's build alone is build-<check> (.ci/run starts them ahead of their steps: scripts/ci_prebuild.sh).
build-sanitize: deps
	@cmake --preset asan > /dev/null
	@cmake --build --preset asan

test-sanitize: build-sanitize
	@ctest --preset asan

# Under ThreadSanitizer: the sweep's thread pool (jobs 1, 2, 3; resume; shards; interruption),
# SharedOnlineGp (concurrent predicts, add racing predicts), and the Python module built with
# TSan, its OnlineGp shared by Python threads (libtsan preloaded into /usr/bin/python3).
build-threads: deps
	@cmake --preset tsan > /dev/null
	@cmake --build --preset tsan

test-threads: build-threads
	@TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" ctest --preset tsan
	@LD_PRELOAD="$$(g++ -print-file-name=libtsan.so)" TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
	  PYTHONPATH=build/tsan/python /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests/test_gp_threads.py

# libFuzzer targets (clang, ASan + UBSan), FUZZ_SECONDS per target (default 60).
build-fuzz: deps
	@FUZZ_BUILD_ONLY=1 bash scripts/fuzz.sh

fuzz: deps
	@bash scripts/fuzz.sh

# clang-tidy (.clang-tidy) and cppcheck (.cppcheck-suppressions) on src/ apps/ include/.
lint: configure
	@bash scripts/lint.sh

# The CLI only, its progress in a few lines (scripts/quiet_build.sh), then the reproduction.
demo: configure
	@bash scripts/quiet_build.sh release ehagp_cli
	@build/release/bin/ehagp reproduce --out out/reproduce

# The README's figures: the tuned scenario's four figures from a fresh reproduce.
figures: demo
	@mkdir -p docs/figures
	@cp out/reproduce/cobem2019-tuned/fig*.png docs/figures/
	@echo "figures: copied out/reproduce/cobem2019-tuned/fig*.png to docs/figures/"

# docs/results.md: the learning-GP comparison (issue 7), about a minute.
results: build
	@bash tools/results_table.sh build/release/bin/ehagp docs/results.md

# docs/experiments.md: the shipped sweeps (noise, mismatch, GP window), a few minutes.
experiments: build
	@bash tools/run_experiments.sh build/release/bin/ehagp

bench: build
	@for b in build/release/bin/bench_*; do echo "== $$b"; $$b; done

# Build outputs only: out/ holds the user's runs (README) and stays; `make clean-out` removes it.
clean:
	@rm -rf build

clean-out:
	@rm -rf out
