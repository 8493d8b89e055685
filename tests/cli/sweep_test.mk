# tests/cli/sweep_test.mk - a small sweep for tests/cli/sweep.sh:
#   make -f Makefile -f tests/cli/sweep_test.mk swt-data SCALE=quick DATA_DIR=.. RUN_DIR=..
# Four runs of 30 cells (ab x seed), from the relaxed tissues of seeds 1
# and 2.  SWT_T2 sets t_end of the seed-2 runs, SWT_NAN makes the run
# ab = 2, seed 1 fail numerically at that step, SWT_EXTRA adds points,
# SWT_KEEP keeps the rows in that directory (SWT_COLUMNS: their columns).
SWT_T2 ?= 6
SWT_NAN ?= -1
SWT_EXTRA ?=
SWT_KEEP ?=
SWT_COLUMNS ?=
swt_GRID := ab=0.5,seed=1,t_end=6,inject_nan_step=-1 ab=0.5,seed=2,t_end=$(SWT_T2),inject_nan_step=-1 \
    ab=2,seed=1,t_end=6,inject_nan_step=$(SWT_NAN) ab=2,seed=2,t_end=$(SWT_T2),inject_nan_step=-1 \
    $(SWT_EXTRA)
swt_NAME := ab seed
swt_FIXED := N=30 init=relaxed frame_every=0.5 series_every=0.5 t2_area=0.001
swt_SUMMARY := from=2 tau=1
swt_TITLE := tests/cli/sweep.sh: a small sweep
swt_KEEP_DIR := $(SWT_KEEP)
swt_COLUMNS := $(SWT_COLUMNS)
$(call vm_sweep,swt)
# committed data made from the sweep's TSV: follows a remade TSV
SWT_COUNT := $(DATA_DIR)/swt/count.txt
.PHONY: swt-count
swt-count: $(SWT_COUNT)
$(SWT_COUNT): $(call vm_data_deps,$(SWT_COUNT),$(swt_TSV))
	grep -vc '^#' $(swt_TSV) > $@
