# recipes/common.mk - the machinery every figure recipe shares.
#
# A figure recipe recipes/figN.mk starts with `include recipes/common.mk`
# (this file is guarded, so the Makefile's own include of recipes/*.mk is
# harmless) and then declares:
#
#   FIGURES += figN                  so that `make figures`, the regression gate
#                                    and `make update-reference` know it
#   figN_DATA := ...                 the TSVs behind the figure, under $(DATA_DIR)/figN/
#   figN_TOL  := tol.COL=ABS[:REL]   regression tolerances (bin/vmtsvcmp syntax);
#                                    unlisted columns must match exactly
#   figN-data: $(figN_DATA)          (phony) make the TSVs only
#   figN: $(FIG_DIR)/figN.pdf $(FIG_DIR)/figN.png      (phony) the figure
#   PAPER_SECTIONS += paper/src/figN.md   optional: its report section
#   PAPER_VALUES   += $(DATA_DIR)/figN/summary.tsv  numbers the section quotes
#
# Variables (all may be set on the command line):
#
#   SCALE=paper   the paper's sizes (default).  Data in data/figN/ (committed),
#                 figures in figures/, raw runs in data/runs/paper/.
#   SCALE=quick   minutes, for CI.  Data in data/quick/figN/, figures in
#                 figures/quick/, runs in data/runs/quick/ (none committed).
#   FORCE=1       regenerate the data (and the runs behind it) even where it exists.
#   DATA_DIR, FIG_DIR, RUN_DIR   override the directories above (the regression
#                 gate points DATA_DIR at a scratch directory).
#
# Committed data and make's timestamps.  After `git clone` or `git checkout`
# every file's timestamp is the time of checkout, so ordinary prerequisites
# would make committed TSVs look stale (or not) at random.  A committed TSV
# therefore lists its prerequisites through vm_data_deps: they count only
# when the TSV is missing or FORCE=1.  So `make figN` on a fresh clone
# re-plots from the committed TSVs and simulates nothing; deleting a TSV, or
# FORCE=1, regenerates it.  A change to the code does not silently leave
# committed data stale: the regression gate (`make check`) recomputes every
# figure's data at SCALE=quick, from fresh runs in a scratch directory, and
# compares it with data/reference/quick/.
# Raw runs under data/runs/ are never committed.  They depend on the simulator
# order-only (recipes/runs.mk): a rebuilt bin/vmsim does not throw away hours
# of paper-scale runs; delete them, or FORCE=1 (via $(VM_FORCE)), to re-run.
#
# Writing outputs: write to $@.tmp and rename, so an interrupted recipe never
# leaves a file that looks finished (*.tmp is ignored by git).

ifndef VM_COMMON_MK
VM_COMMON_MK := 1

SCALE ?= paper
ifeq ($(filter $(SCALE),paper quick),)
  $(error SCALE must be 'paper' or 'quick', not '$(SCALE)')
endif
FORCE ?= 0
ifeq ($(SCALE),paper)
  DATA_DIR ?= data
  FIG_DIR ?= figures
else
  DATA_DIR ?= data/quick
  FIG_DIR ?= figures/quick
endif
RUN_DIR ?= data/runs/$(SCALE)
REF_DIR := data/reference/quick
GNUPLOT ?= gnuplot

FIGURES :=
PAPER_SECTIONS := paper/src/intro.md
PAPER_VALUES :=
# the report's order of sections (recipes register theirs in any order; a
# section not listed here comes after these)
PAPER_ORDER := intro fig2 fig3 timestep fig4 figS2 fig5 fig6 figS1 figS3 figS6
paper_sections_ordered = $(foreach s,$(PAPER_ORDER),$(filter paper/src/$(s).md,$(PAPER_SECTIONS))) \
    $(filter-out $(foreach s,$(PAPER_ORDER),paper/src/$(s).md),$(PAPER_SECTIONS))

# The cuts that classify a run (solid or flowing, isotropic or nematic, gas,
# liquid, rearranging), read from their one definition, src/analysis/
# thresholds.h, which the programs compile in: VM_V_MIN, VM_Q_MIN, VM_T_MIN,
# VM_DEV_FRAC, VM_KT1_MIN.
vm_threshold = $(shell sed -n 's/^\#define $(1) \([0-9.eE+-]*\)$$/\1/p' src/analysis/thresholds.h)
VM_V_MIN := $(call vm_threshold,VM_V_MIN)
VM_Q_MIN := $(call vm_threshold,VM_Q_MIN)
VM_T_MIN := $(call vm_threshold,VM_T_MIN)
VM_DEV_FRAC := $(call vm_threshold,VM_DEV_FRAC)
VM_KT1_MIN := $(call vm_threshold,VM_KT1_MIN)
ifeq ($(and $(VM_V_MIN),$(VM_Q_MIN),$(VM_T_MIN),$(VM_DEV_FRAC),$(VM_KT1_MIN)),)
  $(error recipes/common.mk: cannot read the thresholds from src/analysis/thresholds.h)
endif

# $(VM_FORCE) is a prerequisite that is always out of date when FORCE=1.
VM_FORCE := $(if $(filter 1,$(FORCE)),vm-force)
.PHONY: vm-force
vm-force: ;

# $(call vm_data_deps,TARGET,PREREQUISITES): the prerequisites of a committed
# data file: PREREQUISITES when TARGET is missing, those and vm-force when
# FORCE=1, nothing otherwise (see "Committed data and make's timestamps").
# Also PREREQUISITES when one of them is in VM_STALE_DATA, committed data
# known to be remade (a sweep TSV whose declaration changed, recipes/sweep.mk);
# TARGET then joins VM_STALE_DATA, so data made from it follows.
VM_STALE_DATA :=
vm_data_deps = $(if $(filter 1,$(FORCE)),vm-force $(2),$(if $(wildcard $(1)),$(if $(filter \
    $(VM_STALE_DATA),$(2)),$(eval VM_STALE_DATA += $(1))$(2)),$(2)))

# The git commit of the sources, "-dirty" when tracked files under src/,
# recipes/ or the Makefile differ from it (evaluated once, on first use).
VM_GIT_COMMIT = $(eval VM_GIT_COMMIT := $(shell git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)$(shell \
    git diff --quiet HEAD -- src recipes Makefile 2>/dev/null || echo -dirty))$(VM_GIT_COMMIT)

# $(call vm_provenance,WHAT,RECIPE): shell command printing '#' provenance
# lines for the TSV $@ made by RECIPE.  The gate ignores '#' lines, so the
# date and commit here never make a regression check fail.
vm_provenance = printf '\# %s\n' \
    "$(1)" \
    "made by: $(2), target $(or $(3),$@)" \
    "git commit: $(VM_GIT_COMMIT)" \
    "scale: SCALE=$(SCALE)" \
    "created: $$(date -u +%Y-%m-%dT%H:%M:%SZ)"

# $(call vm_plot,SCRIPT,OUTPUT-WITHOUT-EXTENSION,FORMAT,DATA-DIRECTORY): run a
# figure's gnuplot script for FORMAT (pdf or png), with the classification
# cuts set as v_min, q_min, T_min, dev_frac and kT1_min (the scripts draw them).  cairo stamps the time into
# a PDF; it is overwritten with a fixed date of the same length, so the same
# data always gives the same bytes (the PNG is reproducible as it is).
# $(call vm_pending_page,FIG): the recipe of FIG.pdf / FIG.png (pattern rule,
# stem the format) while FIG's paper-scale runs are not made: a page naming
# the commands that make them (FIG-runs, print-FIG-cost, FIG-data).
# The page is dated 1970, so that the first make after the data exists
# finds it out of date and draws the figure (a make that makes the data
# chose the pending rule before the data was there).
vm_pending_page = @echo "$(1): the paper-scale data is not made yet: make -j2 -k $(1)-runs (make print-$(1)-cost), then make $(1)-data; drawing a page that says so" >&2; \
    mkdir -p $(@D) && TZ=UTC $(GNUPLOT) -e "fmt='$*'; out='$@.tmp'; what='$(1)'; runs='$(1)-runs'; then='then make $(1)-data'" recipes/fig6_pending.gp \
    && $(if $(filter pdf,$*),$(VM_PDF_FIXDATE) $@.tmp &&) TZ=UTC touch -t 197001010000 $@.tmp && mv $@.tmp $@

VM_GP_THRESHOLDS = v_min = $(VM_V_MIN); q_min = $(VM_Q_MIN); T_min = $(VM_T_MIN); dev_frac = $(VM_DEV_FRAC); kT1_min = $(VM_KT1_MIN)
VM_PDF_FIXDATE := LC_ALL=C sed -i 's|/CreationDate (D:[0-9]\{14\}|/CreationDate (D:19700101000000|'
vm_plot = @echo "gnuplot $(1) -> $(2).$(3)" && mkdir -p $(dir $(2)) \
    && TZ=UTC $(GNUPLOT) -e "fmt='$(3)'; out='$(2).$(3).tmp'; datadir='$(4)'; $(VM_GP_THRESHOLDS)$(if $(5),; $(5))" $(1) \
    $(if $(filter pdf,$(3)),&& $(VM_PDF_FIXDATE) $(2).$(3).tmp) \
    && mv $(2).$(3).tmp $(2).$(3)

# ---- simulations: recipes/runs.mk (one make target per run, order-only on
# the simulator, numerical failures recorded as RUN.failed).

# ---- aggregate targets; FIGURES is complete only after every recipe is read,
# hence the second expansion ($$).
.SECONDEXPANSION:

figures: $$(FIGURES)

# `make paper`: the reproduction report paper/report.md (Markdown; the
# figures are referenced as ../figures/figN.png).  Built from paper/src/*.md,
# whose @@key@@ placeholders are filled from the figures' summary TSVs.
paper: paper/report.md
paper/report.md: $$(PAPER_SECTIONS) $$(PAPER_VALUES) recipes/fill.awk \
                 $$(foreach f,$$(FIGURES),$(FIG_DIR)/$$(f).png)
	@test "$(SCALE)" = paper || { echo "make paper: the report is built from SCALE=paper data" >&2; exit 2; }
	awk -f recipes/fill.awk $(PAPER_VALUES) $(paper_sections_ordered) > $@.tmp
	mv $@.tmp $@

# `make update-reference [FIGS="fig2 fig3"]`: recompute the SCALE=quick data
# of every figure (or of FIGS), from fresh runs as the gate does (or from
# REF_RUN_DIR=data/runs/quick, cached), and make it the new reference of the
# regression gate, data/reference/quick/figN/ (its TSVs only: the gate compares
# those; a sweep's kept rows, DATA_DIR/figN/runs/, are not references).  Review `git diff data/reference`
# before committing it.
FIGS ?= $(FIGURES)
REF_RUN_DIR ?=
update-reference:
	@set -e; tmp=$(REF_DIR).new; rm -rf $$tmp; \
	runs=$(if $(REF_RUN_DIR),$(REF_RUN_DIR),$$tmp/runs); \
	for f in $(FIGS); do \
	  echo "update-reference: $$f (SCALE=quick, runs in $$runs)"; \
	  $(MAKE) --no-print-directory $$f-data SCALE=quick DATA_DIR=$$tmp RUN_DIR=$$runs; \
	  rm -rf $$tmp/$$f/*/; \
	  mkdir -p $(REF_DIR); rm -rf $(REF_DIR)/$$f; mv $$tmp/$$f $(REF_DIR)/$$f; \
	done; rm -rf $$tmp

# Queries used by tests/figures.sh.
.PHONY: print-figures
print-figures:
	@echo $(FIGURES)
print-tol-%:
	@echo '$($*_TOL)'

endif
