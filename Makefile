# Thin wrapper over the CMake presets. `make demo` and `make test` are the quick start.
SHELL := /bin/bash
JOBS ?= $(shell nproc)
HOST := build/host

.PHONY: all deps configure build test demo bench fw hil fuzz results docs twins asan clean help format format-check

all: build

help:
	@echo "make demo     install what is missing, build, run the main demo"
	@echo "make test     install what is missing, build, run every test (unit, firmware, QEMU, HIL, fuzz)"
	@echo "make bench    Google Benchmark JSON into build/bench/"
	@echo "make fw       all board firmware (STM32L4 MCU, QEMU, posix)"
	@echo "make hil      the HIL tests only (User-Mode Linux vcan bench)"
	@echo "make fuzz     longer fuzz runs (FUZZ_SECONDS=300 per target)"
	@echo "make results  build/results/*.json"
	@echo "make docs     regenerate docs/protocol.md from the packet definition"
	@echo "make twins    regenerate the robots' MJCF twins from their URDF"
	@echo "make asan     build and test with ASan + UBSan"
	@echo "make format   apply .clang-format to our sources (make test checks it: format-check)"

deps:
	@toolchain/install-deps

configure: deps
	@cmake --preset host > /dev/null

build: configure
	@cmake --build --preset host -j $(JOBS)

test: build format-check
	@ctest --preset host

# Our C++ sources as git tracks them (none outside a checkout: nothing to check).
FORMAT_SOURCES = $(shell git ls-files '*.cpp' '*.hpp' '*.h' 2>/dev/null)
format: deps
	@if [ -n "$(FORMAT_SOURCES)" ]; then clang-format -i $(FORMAT_SOURCES); fi
format-check: deps
	@if [ -n "$(FORMAT_SOURCES)" ]; then clang-format --dry-run -Werror $(FORMAT_SOURCES) && echo "clang-format: $(words $(FORMAT_SOURCES)) files clean"; fi

demo: build
	@tests/hil/demo.sh

BENCH_REPS ?= 10
bench: build
	@mkdir -p build/bench
	@for b in $(HOST)/tests/bench/bench_*; do n=$$(basename $$b); echo "== $$n"; \
	  $$b --benchmark_repetitions=$(BENCH_REPS) --benchmark_report_aggregates_only=true \
	    --benchmark_out=build/bench/$$n.json --benchmark_out_format=json || exit 1; done
	@echo "JSON in build/bench/"

fw: deps
	@cmake --preset fw-arm > /dev/null && cmake --build --preset fw-arm -j $(JOBS)
	@cmake --preset fw-qemu > /dev/null && cmake --build --preset fw-qemu -j $(JOBS)
	@cmake --preset host > /dev/null && cmake --build --preset host -j $(JOBS) --target skinwbc-skin-board skinwbc-ft-board

hil: build
	@ctest --preset host -L hil

FUZZ_SECONDS ?= 300
# TARGET:SEEDS (tests/fuzz/SEEDS); make test runs each for SKINWBC_FUZZ_SECONDS.
FUZZ_TARGETS := fuzz_can_dispatch:seeds fuzz_skin_assembler:seeds fuzz_ft_assembler:seeds fuzz_config:seeds_config \
                fuzz_skin_files:seeds_skin_files fuzz_urdf:seeds_urdf fuzz_scenario:seeds_scenario fuzz_image:seeds_image
fuzz: build
	@for ts in $(FUZZ_TARGETS); do t=$${ts%%:*}; s=$${ts#*:}; \
	  echo "== $$t ($(FUZZ_SECONDS) s)"; \
	  $(HOST)/tests/fuzz/$$t -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 -print_final_stats=1 \
	    $(HOST)/tests/fuzz/corpus/$$t tests/fuzz/$$s || exit 1; done

# Every run writes into an empty directory; a failed run or check fails make results.
results: build
	@rm -rf build/results && mkdir -p build/results
	@tests/results/skin-calibration.sh $(HOST) build/results
	@tests/results/table-5-3.sh $(HOST) build/results
	@tests/results/floating.sh $(HOST) build/results
	@tests/results/scenarios.sh $(HOST) build/results

docs: build
	@$(HOST)/host/tools/protogen/skinwbc-protogen --markdown docs/protocol.md && echo "docs/protocol.md regenerated"

ROBOTS := host/model/robots
twins: build
	@for r in planar2 puma560 humanoid23; do $(HOST)/host/tools/mjcf_twin/skinwbc-mjcf-twin $(ROBOTS)/$$r.urdf $(ROBOTS)/$$r.xml || exit 1; done
	@$(HOST)/host/tools/mjcf_twin/skinwbc-mjcf-twin --floating --root pelvis $(ROBOTS)/humanoid23.urdf $(ROBOTS)/humanoid23_floating.xml
	@$(HOST)/host/tools/mjcf_twin/skinwbc-mjcf-twin --bare $(ROBOTS)/icub/iCubGazeboV2_7.urdf $(ROBOTS)/icub/iCubGazeboV2_7.xml
	@$(HOST)/host/tools/mjcf_twin/skinwbc-mjcf-twin --bare --floating --root root_link $(ROBOTS)/icub/iCubGazeboV2_7.urdf $(ROBOTS)/icub/iCubGazeboV2_7_floating.xml

asan: deps
	@cmake --preset host-asan > /dev/null && cmake --build --preset host-asan -j $(JOBS) && ctest --preset host-asan

clean:
	rm -rf build
