# Convenience front door: bootstrap the Debian packages, configure, build, run.
BUILD ?= build
JOBS ?= 2
PRESET ?= release

.PHONY: all bootstrap configure build demo test sanitize bench clean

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
	@cmake --build --preset asan -j $(JOBS) --target fragcheck_tests
	ctest --preset asan -j $(JOBS) -L unit

bench: build
	./$(BUILD)/fragcheck_bench

clean:
	rm -rf build build-asan
