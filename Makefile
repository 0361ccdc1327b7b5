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

demo: build
	./$(BUILD)/fragcheck render examples/seed/scene.json -o $(BUILD)/demo.png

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
