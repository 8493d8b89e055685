# Vertex-model reproduction of Yu, Brauns & Marchetti (see README.md).
#
#   make            build the library and programs into bin/
#   make check      unit tests, physics checks, CLI tests, figure regression gate
#   make check SAN=1   the same under AddressSanitizer + UBSan (build/san/)
#   make bench      speed of the step loop (microseconds per step)
#   make bench-pad  which KERNEL_PAD (the step kernels' offset) is fastest
#   make fuzz       the fuzzer on the sanitizer build, FUZZ_BUDGET=5000 inputs
#   make figN       one figure of the paper (recipes/figN.mk); make figures: all
#   make help       every target, one line each
#   make figN RUNNER=slurm   its runs as a SLURM job array (recipes/slurm.mk)
#   make check-slurm   the SLURM test: a one-node cluster on this machine
#
# Figure targets take SCALE=paper (default) or SCALE=quick.

SHELL := /bin/bash
CC := gcc
# -ffp-contract=off: no fused multiply-adds, so every build and vector
# level rounds alike (tests/cli/kernels.sh checks).  -fno-trapping-math:
# nothing reads the floating-point exception flags, and without it GCC
# keeps the branches of the edge geometry kernel, which then does not
# vectorise (edges_geometry_body in src/core/mech.c); it changes no finite
# value (NaNs' signs and payloads may differ).
CSTD := -std=c99 -Wall -Wextra -pedantic -Werror -ffp-contract=off -fno-trapping-math \
        -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wpointer-arith -Wcast-qual \
        -Wwrite-strings -Wundef -Wformat=2
PKG_CFLAGS := $(shell pkg-config --cflags hdf5 gsl 2>/dev/null)
PKG_LIBS := $(shell pkg-config --libs hdf5 gsl 2>/dev/null) -lqhull_r -lm

ifeq ($(SAN),1)
  BUILD := build/san
  BIN := build/san/bin
  SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all
  OPT := -O1 -g -fno-omit-frame-pointer $(SANFLAGS)
else
  BUILD := build/opt
  BIN := bin
  OPT := -O3 -fno-math-errno -g
endif
CFLAGS := $(CSTD) $(OPT) -fopenmp $(PKG_CFLAGS) -Isrc/core -Isrc/analysis -Isrc/meanfield
# the step kernels' section first and page-aligned (src/core/kernels.ld);
# KERNEL_PAD shifts them, chosen by measurement (docs/PERFORMANCE.md)
KERNEL_LD := src/core/kernels.ld
KERNEL_PAD := 32
LINK_FLAGS := $(SANFLAGS) -fopenmp -Wl,-T,$(KERNEL_LD)
LDFLAGS := $(LINK_FLAGS) -Wl,--defsym=KERNEL_PAD=$(KERNEL_PAD)

# provenance stamped into the programs (the commit they were built from)
GIT_COMMIT := $(shell git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)$(shell \
    git diff --quiet HEAD -- src 2>/dev/null || echo -dirty)
$(BUILD)/prog/%.o: CFLAGS += -DVM_GIT_COMMIT='"$(GIT_COMMIT)"'
# the programs are recompiled when the commit changes, not only their
# sources: else a build made before a commit names the old (or -dirty) one
VM_COMMIT_STAMP := $(BUILD)/git_commit
$(shell mkdir -p $(BUILD) && { echo '$(GIT_COMMIT)' | cmp -s - $(VM_COMMIT_STAMP) || echo '$(GIT_COMMIT)' > $(VM_COMMIT_STAMP); })
$(patsubst src/%.c,$(BUILD)/%.o,$(wildcard src/prog/*.c)): $(VM_COMMIT_STAMP)
# the same for the link: a new KERNEL_PAD relinks every program
KERNEL_PAD_STAMP := $(BUILD)/kernel_pad
$(shell { echo '$(KERNEL_PAD)' | cmp -s - $(KERNEL_PAD_STAMP) || echo '$(KERNEL_PAD)' > $(KERNEL_PAD_STAMP); })

CORE_OBJ := $(patsubst src/%.c,$(BUILD)/%.o,$(wildcard src/core/*.c))
ANALYSIS_OBJ := $(patsubst src/%.c,$(BUILD)/%.o,$(wildcard src/analysis/*.c))
MEANFIELD_OBJ := $(patsubst src/%.c,$(BUILD)/%.o,$(wildcard src/meanfield/*.c))
# link order: analysis and meanfield use the core
LIBS := $(if $(ANALYSIS_OBJ),$(BUILD)/libvmanalysis.a) \
        $(if $(MEANFIELD_OBJ),$(BUILD)/libvmmeanfield.a) $(BUILD)/libvmcore.a
PROGS := $(patsubst src/prog/%.c,$(BIN)/%,$(wildcard src/prog/*.c))
# named here so that make treats them as ordinary (not intermediate) files
PROG_OBJ := $(patsubst src/prog/%.c,$(BUILD)/prog/%.o,$(wildcard src/prog/*.c))
TESTS := $(patsubst tests/unit/%.c,$(BUILD)/tests/%,$(wildcard tests/unit/test_*.c))

.PHONY: all check check-large bench bench-pad bench-instructions clean figures paper update-reference fuzz help
.DEFAULT_GOAL := all
all: $(PROGS) $(PROG_OBJ)

# -MMD: each object depends on the headers it includes (build/*/*.d)
$(BUILD)/%.o: src/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -MMD -MP -c $< -o $@
-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
$(BUILD)/libvmcore.a: $(CORE_OBJ)
	rm -f $@ && ar rcs $@ $^
$(BUILD)/libvmanalysis.a: $(ANALYSIS_OBJ)
	rm -f $@ && ar rcs $@ $^
$(BUILD)/libvmmeanfield.a: $(MEANFIELD_OBJ)
	rm -f $@ && ar rcs $@ $^
$(BIN)/%: $(BUILD)/prog/%.o $(LIBS) $(KERNEL_LD) $(KERNEL_PAD_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $< $(LIBS) $(PKG_LIBS) -o $@
$(BUILD)/tests/%: tests/unit/%.c $(LIBS) $(KERNEL_LD) $(KERNEL_PAD_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Itests/unit -MMD -MP $(LDFLAGS) $< $(LIBS) $(PKG_LIBS) -o $@

# The test runner prints one PASS/FAIL line per check and ends with
# "N passed, N failed".  CHECK_FIGURES=0 skips the figure regression gate.
check: $(PROGS) $(TESTS)
	@BIN=$(BIN) BUILD=$(BUILD) SAN=$(SAN) tests/run.sh

# The fuzzer (tests/unit/test_fuzz.c) on the sanitizer build, long budget.
FUZZ_BUDGET ?= 5000
fuzz:
	@$(MAKE) --no-print-directory SAN=1 all build/san/tests/test_fuzz
	@BIN=build/san/bin FUZZ_BUDGET=$(FUZZ_BUDGET) build/san/tests/test_fuzz

bench: $(PROGS) $(BUILD)/tests/bench_stream $(BUILD)/tests/bench_pages $(BUILD)/tests/bench_cores
	@BENCH_STREAM=$(BUILD)/tests/bench_stream BENCH_PAGES=$(BUILD)/tests/bench_pages \
	  BENCH_CORES=$(BUILD)/tests/bench_cores tests/bench.sh $(BIN)
# which KERNEL_PAD runs bench (a) fastest (tests/bench_pad.sh)
bench-pad: $(PROGS)
	@tests/bench_pad.sh $(BIN) $(CC) $(LINK_FLAGS) $(BUILD)/prog/vmsim.o $(LIBS) $(PKG_LIBS)
# one core's memory bandwidth, the bound of the step at large N (tests/bench.sh)
$(BUILD)/tests/bench_stream: tests/bench/stream.c tests/bench/bench.h
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $< -o $@
# what a load costs when its page translation is not at hand (tests/bench.sh)
$(BUILD)/tests/bench_pages: tests/bench/pages.c tests/bench/bench.h
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $< -o $@
# what two threads pay to share data: a line the other core wrote, a system call (tests/bench.sh)
$(BUILD)/tests/bench_cores: tests/bench/cores.c tests/bench/bench.h
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) -pthread $< -o $@

# large tissues start: N = 4e4 (seeds 1-4) and 1e5 (tens of minutes; not in check)
check-large: $(PROGS)
	@BIN=$(BIN) tests/large.sh

# instructions per vertex-step of bench (a), by callgrind (repeatable on a busy machine)
bench-instructions: $(PROGS)
	@tests/bench_instructions.sh $(BIN)

clean:
	rm -rf build bin data/quick figures/quick

# One line per target; keep in step with the targets of this file and recipes/*.mk.
help:
	@printf '%s\n' \
	  'make [all]              build the library and the programs into bin/' \
	  'make check              unit, physics and CLI tests, figure regression gate ("N passed, N failed");' \
	  '                        CHECK_FIGURES=0 skips the gate, SAN=1 builds with ASan/UBSan (build/san/)' \
	  'make bench              speed of the step loop (microseconds per step)' \
	  'make bench-instructions instructions per vertex-step of bench (a) (callgrind)' \
	  'make bench-pad          the KERNEL_PAD (offset of the step kernels) that runs bench (a) fastest' \
	  'make check-large        large tissues start: N = 4e4 seeds 1-4, N = 1e5 (tens of minutes)' \
	  'make fuzz               the long fuzz run (5000 mutated inputs on the sanitizer build)' \
	  'make demo               a short run and figures/demo.png (cells coloured by q_J, director sticks)' \
	  'make fig2, make fig3    one figure of the paper from the committed data (FORCE=1: regenerate it)' \
	  'make figN-data          the TSVs behind figure N only' \
	  'make NAME-runs, NAME-rows, NAME-data   a sweep'"'"'s runs, summary rows, TSV (recipes/sweep.mk)' \
	  'make NAME-partial       a sweep'"'"'s TSV from the runs made so far' \
	  'make fig4, make figS2   defects and flows (recipes/fig4.mk, figS2.mk; make figS2-data its TSVs)' \
	  'make fig4-runs, make figS2-runs   their runs, most important first (make -j2 -k fig4-runs)' \
	  'make fig4-partial, make figS2-partial   their TSVs from the runs made so far' \
	  'make print-fig4-cost, make print-figS2-cost   their runs and core-hours' \
	  'make fig3c, make dtconv the time-step study: Fig. 3(b) at dt = 0.01, the convergence study' \
	  '                        (recipes/timestep.mk; dtconv-data its TSVs)' \
	  'make timestep-runs      the study'"'"'s runs, most important first (make -j2 -k timestep-runs)' \
	  'make fig5, make figS4   Fig. 5 and S4, shear rheology (recipes/fig5.mk; figS4-data its TSVs)' \
	  'make fig5-runs          their runs, most important first (make -j2 -k fig5-runs)' \
	  'make fig5-partial-data  their TSVs again from the runs made so far (simulates nothing)' \
	  'make print-fig5-cost, make print-fig5-runs   their run count and core-hours, the run list' \
	  'make fig6, fig1         the phase diagram (Fig. 6) and Fig. 1 from the sweep of recipes/fig6.mk' \
	  'make table1, figS5      Table I (data/table1/table1.tsv and a chart) and Fig. S5; table1-data, figS5-data their TSVs' \
	  'make fig6-runs-1, fig6-runs-2   the phase-diagram runs in stages: 1 coarse grid at dt = 0.02, 2 the dt = 0.01 grid,' \
	  'make fig6-runs-3, fig6-runs-4   3 the cuts and lines, 4 the rest of the dt = 0.02 grid (fig6-runs: all, in this order)' \
	  'make print-fig6-cost    the number of phase-diagram runs and their core-hours' \
	  'make fig6-preview       the maps of Fig. 6 from the runs made so far (a partial sweep; simulates nothing)' \
	  'make figS6              Fig. S6, the sketches of the texture with periodic and free boundaries; figS6-data its TSVs' \
	  'make figS1              Fig. S1, m = +1 and alpha, beta varied apart (recipes/figS1.mk); figS1-data its TSVs' \
	  'make figS1-runs         its runs (make -j2 -k figS1-runs); make print-figS1-cost: their number' \
	  'make figS3              Fig. S3, the radius of the stress average Q aligns with (recipes/figS3.mk); figS3-data its TSVs' \
	  'make figS3-runs         its runs (make -j2 -k figS3-runs); make print-figS3-cost: their number and core-hours' \
	  'make figures            every implemented figure' \
	  'make paper              the reproduction report paper/report.md (SCALE=paper data)' \
	  'make update-reference   new SCALE=quick reference data for the regression gate [FIGS="fig3"]' \
	  'make movie RUN=F.h5 MOVIE=OUT.mp4   a movie of any run [FPS=10 QMAX=1.2]' \
	  'make videoS1 .. videoS4 the paper'"'"'s Videos S1-S4 (recipes/video.mk); make videos: all four' \
	  'make clean              remove build/, bin/ and the SCALE=quick outputs' \
	  'make check-slurm        the SLURM test: a one-node cluster on this machine (tests/slurm.sh)' \
	  'make help               this list' \
	  '' \
	  'Figure and video targets take SCALE=paper (default, the paper'"'"'s sizes) or SCALE=quick' \
	  '(small, seconds); runs go to data/runs/SCALE/.  Use make -j2 to run two jobs at a time;' \
	  'RUNNER=slurm submits the runs of a sweep as a SLURM job array (recipes/sweep.mk).'

# RUNNER=slurm: GOALS go to SLURM, and nothing else is read (recipes/slurm.mk)
-include $(if $(and $(filter slurm,$(RUNNER)),$(filter command line,$(origin RUNNER))),recipes/slurm.mk,$(wildcard recipes/*.mk))
