# Thin wrapper over CMake. `make demo` and `make test` do all set-up on a fresh Debian 12 machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build install demo docs-frames test sanitize fuzz bench clean format

all: build

deps:
	@tools/install-deps

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# PREFIX=DIR installs there instead of CMake's default (/usr/local); DESTDIR stages as usual.
install: build
	cmake --install $(BUILD) $(if $(PREFIX),--prefix $(PREFIX))

# The demo needs the binary only: building the test suites too (half the objects, three quarters
# of the compile time) would more than double a fresh clone's wait for it.
demo: configure
	cmake --build $(BUILD) -j $(JOBS) --target glasssim
	tools/demo $(BUILD)

# docs/physics.md's frames (docs/images/surface-tension.png, walls.png, cold-glass.png from
# scenarios/docs/; pull-spike.png, cooling-cube.png, light-move.png from the shipped scenes): about
# two minutes of one core; prints what each shows.
docs-frames: configure
	cmake --build $(BUILD) -j $(JOBS) --target glasssim
	tools/docs-frames --build $(BUILD)

# Tests run side by side, one OpenMP thread each: two 2-thread processes on 2 cores would spend
# their time waiting at barriers. Tests that need more threads ask for them (solver.threads).
test: build
	cd $(BUILD) && OMP_NUM_THREADS=1 ctest --output-on-failure -j $(JOBS) $(CTEST_FLAGS)

# The unit tests of core, io and the Falcon code, and the clients.* and install tests (Python
# reading what the glasssim binary writes, so the binary runs sanitized too), built with
# AddressSanitizer and UndefinedBehaviorSanitizer (CUDA off, -O1), run through CTest (label unit);
# any finding fails the test that made it (umockdev-run's LD_PRELOAD cannot come before ASan's
# runtime: that test is left out). Only these targets are built, so that CI stays within its time.
# Leaks inside libhdf5 itself are suppressed, and only those (tools/lsan-suppressions.txt says which
# and why). The suppression needs the frames inside libhdf5, which has no frame pointers, so the
# gtest suites unwind allocation stacks in full (fast_unwind_on_malloc=0). The tests that run the
# binary do not: it renders with llvmpipe, whose JIT registers unwind tables, and a full unwind
# from malloc inside that registration deadlocks in libgcc (they never read a damaged dump, where
# libhdf5 leaks). SAN_TARGETS may add glasssim_app_tests or glasssim_render_tests (minutes more).
SAN_BUILD ?= build-sanitize
SAN_TARGETS ?= glasssim glasssim_completion glasssim_man glasssim_core_tests glasssim_io_tests \
  glasssim_falcon_tests
SAN_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
SAN_ASAN := detect_leaks=1:strict_string_checks=1
SAN_ENV := LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan-suppressions.txt:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 OMP_NUM_THREADS=1
SAN_BINARY_TESTS := ^(clients|install)\.
sanitize: deps
	cmake -S . -B $(SAN_BUILD) -G Ninja -DGLASSSIM_CUDA=OFF -DCMAKE_BUILD_TYPE=Sanitize \
	  -DCMAKE_CXX_FLAGS_SANITIZE="$(SAN_FLAGS)" -DCMAKE_C_FLAGS_SANITIZE="$(SAN_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="-fsanitize=address,undefined" $(CMAKE_FLAGS)
	cmake --build $(SAN_BUILD) -j $(JOBS) --target $(SAN_TARGETS)
	cd $(SAN_BUILD) && $(SAN_ENV) ASAN_OPTIONS=$(SAN_ASAN):fast_unwind_on_malloc=0 \
	  ctest --output-on-failure -j $(JOBS) -L unit \
	  -E '_NOT_BUILT$$|UnderUmockdevRun|$(SAN_BINARY_TESTS)' $(CTEST_FLAGS)
	cd $(SAN_BUILD) && $(SAN_ENV) ASAN_OPTIONS=$(SAN_ASAN) \
	  ctest --output-on-failure -j $(JOBS) -L unit -R '$(SAN_BINARY_TESTS)' $(CTEST_FLAGS)

# libFuzzer harnesses (tests/fuzz/) built with clang, ASan and UBSan; each runs FUZZ_SECONDS from
# the seed corpus in tests/fuzz/<harness>/. Findings (crash, leak, timeout) fail the target and
# are left in $(FUZZ_BUILD)/findings/.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_SEED ?= 0
fuzz: deps
	FUZZ_SEED=$(FUZZ_SEED) tools/fuzz $(FUZZ_BUILD) $(FUZZ_SECONDS)

bench: build
	$(BUILD)/app/glasssim bench

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp' '*.cu' '*.cuh')

clean:
	rm -rf $(BUILD)
