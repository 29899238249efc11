# walkmech - build, test and run. `make test` runs every test in four builds (see README).
# Everything is written under build/.

GCC      ?= gcc
GXX      ?= g++
CLANG    ?= clang
CLANGXX  ?= clang++
ARM_CC   ?= arm-none-eabi-gcc
ARM_SIZE ?= arm-none-eabi-size
ARM_OBJDUMP ?= arm-none-eabi-objdump
RV_CC    ?= riscv64-unknown-elf-gcc
QEMU_ARM ?= qemu-system-arm
PREFIX   ?= /usr/local

# the library's headers, core first: headers.txt is the one list (Makefile, CMake, coverage,
# fuzzing, the FFI generator; make arduino-test checks the Arduino and PlatformIO metadata)
HEADERS  := $(shell cat headers.txt)
TESTS    := $(patsubst tests/%.c,%,$(wildcard tests/test_*.c))
EXAMPLES := $(patsubst examples/%.c,%,$(wildcard examples/*.c))
FLAGSHIP ?= test_platform

STD      := -std=c99
WARN     := -Wall -Wextra -Wpedantic -Werror
FLOATW   := -DWM_FLOAT -Wdouble-promotion -Wfloat-conversion -Wconversion
M4F      := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
M4F_LINK := --specs=rdimon.specs -nostartfiles -T tests/m4f/mps2_an386.ld
DEPS     := $(HEADERS) tests/check.h examples/walker_params.h

.PHONY: all test examples run cross size bench shared static fuzz fuzz-replay coverage plots view qemu-test headers-check install uninstall consumer-test mujoco-example arduino-test python-test clean
.SUFFIXES:

all: examples $(addprefix build/gcc-double/,$(TESTS))

# ---- tests: the four builds ----
build/gcc-double/%: tests/%.c $(DEPS)
	@mkdir -p $(@D)
	$(GCC) $(STD) -O2 $(WARN) $< -o $@ -lm

build/gcc-float/%: tests/%.c $(DEPS)
	@mkdir -p $(@D)
	$(GCC) $(STD) -O2 $(WARN) $(FLOATW) $< -o $@ -lm

build/clang-asan/%: tests/%.c $(DEPS)
	@mkdir -p $(@D)
	$(CLANG) $(STD) -O1 -g $(WARN) -fsanitize=address,undefined -fno-sanitize-recover=all \
	    -fno-omit-frame-pointer $< -o $@ -lm

build/m4f/%.elf: tests/%.c $(DEPS) tests/m4f/startup.c tests/m4f/mps2_an386.ld
	@mkdir -p $(@D)
	$(ARM_CC) $(STD) -O2 $(WARN) $(FLOATW) $(M4F) $(M4F_LINK) tests/m4f/startup.c $< -lm -o $@

test:
	@sh tests/run.sh

qemu-test:
	@WM_ONLY=m4f sh tests/run.sh

# Each header alone, as C99 (double and float) and as C++11 (g++ and clang++), with every
# warning an error: -Wfloat-equal everywhere (the exact comparisons go through wm_exactly_),
# -Wold-style-cast and -Wuseless-cast in C++. Then every function of the library at -O0, where
# frames are largest, within -Wstack-usage=1024 in both precisions.
CXXW  := -Wold-style-cast -Wfloat-equal
headers-check: build/walkmech_so.c
	@mkdir -p build
	@for h in $(HEADERS); do \
	  printf '#include "%s"\n' $$h > build/hdr_check.c; \
	  $(GCC) $(STD) $(WARN) -Wfloat-equal -I. -fsyntax-only build/hdr_check.c || exit 1; \
	  $(GCC) $(STD) $(WARN) -Wfloat-equal $(FLOATW) -Wsign-conversion -I. -fsyntax-only build/hdr_check.c || exit 1; \
	  $(GXX) -std=c++11 $(WARN) $(CXXW) -Wuseless-cast -I. -x c++ -fsyntax-only build/hdr_check.c || exit 1; \
	  $(GXX) -std=c++11 $(WARN) $(CXXW) -Wuseless-cast -DWM_FLOAT -I. -x c++ -fsyntax-only build/hdr_check.c || exit 1; \
	  if command -v $(CLANGXX) >/dev/null 2>&1; then \
	    $(CLANGXX) -std=c++11 $(WARN) $(CXXW) -I. -x c++ -fsyntax-only build/hdr_check.c || exit 1; \
	    $(CLANGXX) -std=c++11 $(WARN) $(CXXW) -DWM_FLOAT -I. -x c++ -fsyntax-only build/hdr_check.c || exit 1; \
	  fi; \
	  echo "header $$h: alone in C99, C99 float and C++11: ok"; \
	done
	@$(GCC) $(STD) -O0 $(WARN) -Wstack-usage=1024 -fPIC -I. -c build/walkmech_so.c -o build/stack_o0.o && \
	 $(GCC) $(STD) -O0 $(WARN) $(FLOATW) -Wstack-usage=1024 -fPIC -I. -c build/walkmech_so.c -o build/stack_o0f.o && \
	 echo "stack: every function within 1024 bytes at -O0, double and float: ok"

# ---- examples ----
build/examples/%: examples/%.c $(HEADERS) examples/walker_params.h examples/winter.h
	@mkdir -p $(@D)
	$(GCC) $(STD) -O2 $(WARN) -I. $< -o $@ -lm

examples: $(addprefix build/examples/,$(EXAMPLES))

run: build/examples/$(FLAGSHIP)
	./build/examples/$(FLAGSHIP) build/$(FLAGSHIP).csv

# ---- cross builds: the float library for Cortex-M4F and freestanding RISC-V ----
PROBE := tests/firmware_probe.c
cross: $(addprefix build/m4f/,$(addsuffix .elf,$(TESTS)))
	@mkdir -p build/rv
	$(RV_CC) $(STD) -O2 $(WARN) $(FLOATW) -march=rv32imafc -mabi=ilp32f -ffreestanding \
	    -DWM_PROBE_FREESTANDING -c $(PROBE) -o build/rv/firmware_probe.o
	@echo "cross: Cortex-M4F test images built; the firmware probe compiles for freestanding RISC-V"

# The footprint of a linked Cortex-M4F firmware image (float, -Os, --gc-sections, newlib-nano):
# tests/size/firmware_loop.c calls the hot-path functions a knee-and-CMG controller needs at
# 1 kHz, the library is compiled once (tests/size/wm_lib.c); tests/size/analyze.py splits flash
# and RAM by origin from the map file, finds the worst stack chain from the disassembly (newlib's
# frames included) and fails when a double-precision helper is linked.
SIZE_DIR := build/size
size:
	@mkdir -p $(SIZE_DIR)
	@$(ARM_CC) $(STD) -Os $(WARN) $(FLOATW) $(M4F) -ffunction-sections -fdata-sections \
	    -c tests/size/wm_lib.c -o $(SIZE_DIR)/wm_lib.o
	@$(ARM_CC) $(STD) -Os $(WARN) $(M4F) -ffunction-sections -fdata-sections \
	    -c tests/size/firmware_loop.c -o $(SIZE_DIR)/firmware_loop.o
	@$(ARM_CC) $(STD) -Os $(WARN) $(M4F) -DWM_STARTUP_BARE -c tests/m4f/startup.c -o $(SIZE_DIR)/startup.o
	@$(ARM_CC) $(M4F) --specs=nano.specs --specs=nosys.specs -nostartfiles -Wl,--gc-sections \
	    -Wl,-Map=$(SIZE_DIR)/firmware.map -T tests/m4f/mps2_an386.ld $(SIZE_DIR)/startup.o \
	    $(SIZE_DIR)/firmware_loop.o $(SIZE_DIR)/wm_lib.o -lm -o $(SIZE_DIR)/firmware.elf
	@$(ARM_SIZE) $(SIZE_DIR)/firmware.elf
	@python3 tests/size/analyze.py map=$(SIZE_DIR)/firmware.map elf=$(SIZE_DIR)/firmware.elf \
	    objdump=$(ARM_OBJDUMP) indirect=shank_rhs

# Instructions and time per call of the hot-path functions, the 2-segment swing leg (generic
# multibody against a hand-written right-hand side) and one RK4 step of the WalkMECH leg, in
# double and float (tests/bench.sh; measured, never asserted).
bench:
	@GCC=$(GCC) sh tests/bench.sh

# A shared object of every header (functions with default visibility), for FFI users, in
# double and in float; each carries tables that describe its structs, enums, functions and
# constants (python/gen_ffi.py), which the Python package (python/walkmech) builds its types
# from and checks its layouts against.
shared: build/libwalkmech.so build/libwalkmech_float.so
build/walkmech_so.c: $(HEADERS)
	@mkdir -p build
	@printf '#define WM_API __attribute__((visibility("default")))\n' > build/walkmech_so.c
	@for h in $(HEADERS); do printf '#include "%s"\n' $$h >> build/walkmech_so.c; done
build/walkmech_ffi.c: $(HEADERS) python/gen_ffi.py
	@mkdir -p build
	python3 python/gen_ffi.py $@ $(HEADERS)

# The Python package against C, both precisions, and its worked example (tests/python/run.sh).
python-test:
	@GCC=$(GCC) sh tests/python/run.sh

# One compiled copy of the library as a static archive, for programs whose translation units
# include the headers with WM_DECLARATIONS_ONLY (no inline copies, one definition).
# build/libwalkmech_float.a is the same in float (for programs built with WM_FLOAT): a program
# linked against the other precision's archive fails to link (walkmech.h's precision guard).
static: build/libwalkmech.a build/libwalkmech_float.a
build/libwalkmech.a: build/walkmech_so.c
	$(GCC) $(STD) -O2 $(WARN) -I. -c build/walkmech_so.c -o build/walkmech_lib.o
	rm -f $@ && ar rcs $@ build/walkmech_lib.o
build/libwalkmech_float.a: build/walkmech_so.c
	$(GCC) $(STD) -O2 $(WARN) $(FLOATW) -I. -c build/walkmech_so.c -o build/walkmech_lib_float.o
	rm -f $@ && ar rcs $@ build/walkmech_lib_float.o
build/libwalkmech.so: build/walkmech_ffi.c
	$(GCC) $(STD) -O2 $(WARN) -fPIC -shared -fvisibility=hidden -I. build/walkmech_ffi.c -o $@ -lm
build/libwalkmech_float.so: build/walkmech_ffi.c
	$(GCC) $(STD) -O2 $(WARN) -DWM_FLOAT -fPIC -shared -fvisibility=hidden -I. build/walkmech_ffi.c -o $@ -lm

# libFuzzer with ASan and UBSan (needs clang and libclang-rt-14-dev): one harness per header
# (tests/fuzz/fuzz_<header>.c), each run for FUZZ_SECONDS from its seed corpus
# (tests/fuzz/corpus/<header>, copied afresh into build/fuzz/<header>/corpus for every run, so
# the repository stays clean and a run does not start from the last run's findings). An input that runs longer than FUZZ_TIMEOUT s counts as a hang. A finding is written
# to build/fuzz/<header>/ and `make fuzz` fails.
FUZZ_SECONDS ?= 60
FUZZ_TIMEOUT ?= 10
# extra libFuzzer flags: make test passes a fixed seed and run count, no time limit and a hang
# limit far above any input's cost, so that the same tree fuzzes the same inputs on any machine
# at any load
FUZZ_FLAGS ?=
FUZZERS := $(basename $(HEADERS))
fuzz:
	@fail=0; for h in $(FUZZERS); do \
	  rm -rf build/fuzz/$$h/corpus && mkdir -p build/fuzz/$$h/corpus && cp tests/fuzz/corpus/$$h/* build/fuzz/$$h/corpus/ && \
	  $(CLANG) -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	      tests/fuzz/fuzz_$$h.c -o build/fuzz/fuzz_$$h -lm || exit 1; \
	  if ./build/fuzz/fuzz_$$h -max_total_time=$(FUZZ_SECONDS) -timeout=$(FUZZ_TIMEOUT) -print_final_stats=1 $(FUZZ_FLAGS) \
	      -artifact_prefix=build/fuzz/$$h/ build/fuzz/$$h/corpus > build/fuzz/$$h.log 2>&1; then \
	    echo "fuzz $$h: $$(grep -m1 stat::number_of_executed_units build/fuzz/$$h.log | awk '{print $$2}') inputs , no finding"; \
	  else \
	    echo "fuzz $$h: FAILED (see build/fuzz/$$h.log)"; grep -E 'ERROR|SUMMARY|#[0-9]+ .* in (wm_|fuzz_)' build/fuzz/$$h.log | head -n 12; fail=1; \
	  fi; \
	done; exit $$fail

# A harness without libFuzzer (any C compiler) replays files, e.g. a finding under gdb:
#   make fuzz-replay H=prosthesis FILES=build/fuzz/prosthesis/crash-...
fuzz-replay:
	@mkdir -p build/fuzz
	$(GCC) $(STD) -g -O0 tests/fuzz/fuzz_$(H).c tests/fuzz/fz_main.c -o build/fuzz/replay_$(H) -lm
	./build/fuzz/replay_$(H) $(FILES)

# Branch and line coverage of each header by the test programs (gcc --coverage at -O0, gcov -b):
# a line per header and the closing line branch_coverage_pct = X.
coverage:
	@HEADERS="$(HEADERS)" GCC=$(GCC) sh tests/coverage.sh

# PNG figures of the examples' CSV output (gnuplot, Debian's gnuplot-nox) into build/plots.
PLOTTED := test_platform atknee_swing cmg_shank walkmech_stride muscle_curves r3r60_bench biped_swing reflex_walker
plots: $(addprefix build/examples/,$(PLOTTED))
	@command -v gnuplot >/dev/null 2>&1 || { echo "SKIP plots: gnuplot not found (apt-get install gnuplot-nox)"; exit 0; }; \
	mkdir -p build/plots; \
	for e in $(PLOTTED); do ./build/examples/$$e build/examples/$$e.csv > /dev/null || exit 1; done; \
	./build/examples/reflex_walker --amputee build/examples/reflex_walker_amputee.csv > /dev/null || exit 1; \
	./build/examples/reflex_walker --walkmech build/examples/reflex_walker_walkmech.csv > /dev/null || exit 1; \
	./build/examples/reflex_walker --published build/examples/reflex_walker_published.csv > /dev/null || exit 1; \
	./build/examples/reflex_walker --cmg build/examples/reflex_walker_cmg.csv > /dev/null || exit 1; \
	./build/examples/reflex_walker --cmg --trip 7 build/examples/reflex_walker_trip.csv > /dev/null || exit 1; \
	gnuplot tests/plots/plots.gp && \
	for v in build/examples/*_view.csv; do \
	  python3 examples/view/view.py filmstrip $$v build/plots/$$(basename $$v _view.csv)_filmstrip.png || exit 1; \
	done; ls build/plots/*.png

# One self-contained web page per whole-body run (examples/view/view.html; README "Viewing a
# run"): each run's CSV and its _view.csv in build/view, the page beside them.
VIEW_REF := data/winter1991_natural_2pct.csv
view: examples
	@mkdir -p build/view; set -e; \
	run() { name=$$1; shift; echo "  $$name: $$*"; "$$@" build/view/$$name.csv > build/view/$$name.log; }; \
	run reflex_walker ./build/examples/reflex_walker; \
	run reflex_walker_amputee ./build/examples/reflex_walker --amputee; \
	run reflex_walker_cmg ./build/examples/reflex_walker --cmg; \
	run reflex_walker_published ./build/examples/reflex_walker --published; \
	run reflex_walker_trip ./build/examples/reflex_walker --cmg --trip 7; \
	run biped_swing ./build/examples/biped_swing; \
	run walkmech_stride ./build/examples/walkmech_stride; \
	run test_platform ./build/examples/test_platform; \
	for v in build/view/*_view.csv; do \
	  python3 examples/view/view.py page $$v $${v%_view.csv}.html --reference $(VIEW_REF); \
	done; ls build/view/*.html

# make install / uninstall: the headers in include/walkmech/, a CMake package and walkmech.pc
# (arch-independent, under share/), LICENSE. The same layout as `cmake --install`.
VERSION  := $(shell awk '/^project.walkmech VERSION/ { print $$3 }' CMakeLists.txt)
SHARE    := $(DESTDIR)$(PREFIX)/share
install:
	install -d $(DESTDIR)$(PREFIX)/include/walkmech $(SHARE)/walkmech/cmake $(SHARE)/pkgconfig $(SHARE)/doc/walkmech
	install -m 644 $(HEADERS) $(DESTDIR)$(PREFIX)/include/walkmech/
	install -m 644 cmake/walkmechConfig-make.cmake $(SHARE)/walkmech/cmake/walkmechConfig.cmake
	install -m 644 cmake/walkmechTargets-make.cmake $(SHARE)/walkmech/cmake/walkmechTargets.cmake
	sed 's/@VERSION@/$(VERSION)/' cmake/walkmechConfigVersion-make.cmake > $(SHARE)/walkmech/cmake/walkmechConfigVersion.cmake
	sed 's|@WALKMECH_PC_PREFIX@|$(PREFIX)|; s|@PROJECT_VERSION@|$(VERSION)|' cmake/walkmech.pc.in > $(SHARE)/pkgconfig/walkmech.pc
	install -m 644 LICENSE $(SHARE)/doc/walkmech/LICENSE

uninstall:
	rm -f $(addprefix $(DESTDIR)$(PREFIX)/include/walkmech/,$(HEADERS))
	rm -f $(SHARE)/walkmech/cmake/walkmechConfig.cmake $(SHARE)/walkmech/cmake/walkmechConfigVersion.cmake \
	    $(SHARE)/walkmech/cmake/walkmechTargets.cmake
	rm -f $(SHARE)/pkgconfig/walkmech.pc $(SHARE)/doc/walkmech/LICENSE
	-rmdir $(DESTDIR)$(PREFIX)/include/walkmech $(SHARE)/walkmech/cmake $(SHARE)/walkmech $(SHARE)/doc/walkmech 2>/dev/null

# The MuJoCo route (Debian's libmujoco-dev): walkmech's knees inside MuJoCo 2.2 through
# mjcb_passive, against the library's own swing leg.
mujoco-example: build/mujoco_knee
	./build/mujoco_knee

build/mujoco_knee: examples/mujoco/mujoco_knee.c $(HEADERS)
	@mkdir -p build
	$(GCC) $(STD) -O2 $(WARN) $< -o $@ -lmujoco -lm

# The Arduino / PlatformIO route (library.properties, library.json, examples/KneeTorque).
arduino-test:
	@sh tests/arduino/run.sh

# A consumer built four ways and run: find_package after `make install` into a DESTDIR, the
# same after `cmake --install`, add_subdirectory, FetchContent from a clone, and pkg-config.
consumer-test:
	@sh tests/consumer/run.sh

clean:
	rm -rf build
