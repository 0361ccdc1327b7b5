# Convenience front door: bootstrap the Debian packages, configure, build, run.
BUILD ?= build
JOBS ?= 2
PRESET ?= release

.PHONY: all bootstrap configure build demo test sanitize fuzz fuzz-diff bench texture-conformance differential package install architecture-graph clean

all: build

bootstrap:
	@scripts/bootstrap

configure: bootstrap
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

# The seed lecture's diffuse + texture shader on a textured sphere, on every engine: prints the
# error-against-run-time table, writes images, report.json and a plot to $(BUILD)/demo.
demo: build
	./$(BUILD)/fragcheck compare examples/textured-sphere/scene.json --out $(BUILD)/demo

test: build
	ctest --preset $(PRESET) -j $(JOBS)
	$(MAKE) sanitize

# Unit tests under AddressSanitizer + UndefinedBehaviorSanitizer.
sanitize: bootstrap
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS) --target fragcheck_tests lighting_unit_test
	ctest --preset asan -j $(JOBS) -L unit

# The libFuzzer targets (fuzz/, docs/robustness.md "Fuzzing"), built with clang 14 under ASan +
# UBSan in build-fuzz, each run for FUZZ_SECONDS; fails on any crash, leak, timeout, OOM or
# sanitizer report, leaving the input in build-fuzz/artifacts.
FUZZ_SECONDS ?= 60
fuzz:
	@scripts/bootstrap fuzz
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS)
	scripts/run_fuzz build-fuzz $(FUZZ_SECONDS)

# Random differential testing against both Mesa drivers (docs/robustness.md): FUZZ_DIFF_COUNT
# generated shaders from FUZZ_DIFF_SEED, disagreements reduced into $(BUILD)/fuzz-diff.
FUZZ_DIFF_COUNT ?= 10000
FUZZ_DIFF_SEED ?= 1
fuzz-diff: build
	./$(BUILD)/fragcheck fuzz-diff --count $(FUZZ_DIFF_COUNT) --seed $(FUZZ_DIFF_SEED) \
	  --engines interp,cpp,mesa-softpipe,mesa-llvmpipe --out $(BUILD)/fuzz-diff

bench: build
	./$(BUILD)/fragcheck_bench

# The texture conformance set on interp, texture-reference, softpipe and llvmpipe (exact on and
# off): one line per failing case, a summary, and the per-case table in $(BUILD)/texture-conformance.md
# (docs/texture-conformance.md).
texture-conformance: build
	./$(BUILD)/fragcheck test --results $(BUILD)/texture-conformance.md conformance/cases/texture/*.json

# Every dEQP and piglit case on the interpreter and on the cpp engine (compiled C++ kernels):
# the outcomes must be the same case by case (docs/codegen.md). Cold, this compiles ~8800
# programs (about 0.2 s each); the objects are cached in $(BUILD)/codegen-cache.
differential: build
	FRAGCHECK_CACHE_DIR=$(CURDIR)/$(BUILD)/codegen-cache tests/conformance/run_differential.sh \
	  ./$(BUILD)/fragcheck ../shared all tests/conformance/expected full

# The Debian package (cmake/fragcheck_install.cmake) in $(BUILD)/package.
package: build
	cd $(BUILD) && cpack -G DEB

# Installs into PREFIX (default /usr/local): bin/fragcheck, libexec/fragcheck, share/fragcheck,
# lib/cmake/fragcheck.
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# docs/architecture-graph.svg: the libraries and what each links, from CMake's --graphviz
# output (needs Graphviz's dot, which nothing else needs: apt-get install graphviz).
architecture-graph: configure
	scripts/architecture_graph $(BUILD) docs/architecture-graph.svg

clean:
	rm -rf build build-asan build-debug build-fuzz
