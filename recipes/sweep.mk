# recipes/sweep.mk - sweeps: a grid of vmsim runs, one summary row per run,
# one TSV of the rows in grid order.
#
# Declaring a sweep NAME (in a figure recipe, after `include recipes/sweep.mk`):
#
#   NAME_AXES    := ab=0,0.6,1.2 seed=1,2      the grid as a Cartesian product
#                                              (first axis slowest), or
#   NAME_GRID    := ab=0,dt=0.02 ab=3,dt=0.01  explicit points, or
#   NAME_GRID_TSV := recipes/NAME.grid.tsv     a TSV: header of keys, a point a line
#   NAME_FIXED   := N=100 init=relaxed P0=-0.5 t_end=1000 ...   every run's keys
#   NAME_SUMMARY := from=500 tau=20            vmanalyze summary keys (all rows)
#   NAME_ANALYSIS := rheology                  the vmanalyze command of the rows
#                                              (default summary; its keys NAME_SUMMARY)
#   NAME_COLUMNS := q q_se v v_se k_T1         summary columns kept (default all)
#   NAME_NAME    := ab seed                    keys naming a run (default: the grid's)
#   NAME_TITLE   := what the TSV is            its first comment line
#   NAME_DIR, NAME_TSV   default $(RUN_DIR)/NAME/ and $(DATA_DIR)/NAME/sweep.tsv
#   NAME_KEEP_DIR := $(DATA_DIR)/NAME/runs    keep the rows there, committed
#                                              (below; default: none)
#   NAME_AFTER_RUN = ...                       with kept rows: a recipe line
#                                              $(call NAME_AFTER_RUN,RUN,STEM)
#                                              run after a run's row (below)
#   $(call vm_sweep,NAME)
#
# Every point sets the same keys, in the same order; $(call vm_join,0 0.6 1.2)
# gives 0,0.6,1.2 for an axis made from a make list.
# A grid point may set any vmsim key (dt, seed, N, P0, t1_threshold, ...),
# overriding NAME_FIXED, and (there or in NAME_FIXED) two keys of the
# template's own:
#   ab=X            alpha = beta = -sqrt(X)  (alpha_beta=X is the same)
#   init=relaxed    start from the relaxed tissue of N and seed
#                   ($(RUN_DIR)/relaxed_N<N>_s<seed>.h5, recipes/runs.mk)
# recipes/sweep_expand.awk turns the declaration into the runs.
#
# What it makes, per run (stem: the NAME_NAME values, e.g. ab2.4_dt0.01_s1):
#   NAME_DIR/STEM.h5         the run: vmsim $(cat STEM.h5.args) out=STEM.h5
#   NAME_DIR/STEM.h5.args    its arguments, one per line, rewritten only when
#                            they change: a changed key reruns exactly the runs
#                            it affects (the run depends on this file); a run
#                            found without one is kept if its root attributes
#                            equal the arguments (recipes/sweep_adopt.sh)
#   NAME_DIR/STEM.h5.failed  instead of the run when vmsim failed numerically
#                            (exit 3, recipes/runs.mk): the row says run_ok = 0
#   NAME_DIR/STEM.h5.row     its summary row: the grid columns (the point's
#                            keys, and alpha after ab), run_ok, then
#                            vmanalyze summary RUN $(NAME_SUMMARY)
# and NAME_TSV, the rows in grid order (recipes/sweep_cat.awk; failed rows
# padded with nan).  Targets NAME-runs, NAME-rows, NAME-data (the TSV);
# variables NAME_RUNS, NAME_ROWS (grid order).  `make -j2` runs and analyses
# two at a time; a new grid point simulates and analyses one run.
#
# The TSV is committed data (common.mk): its prerequisites count only when it
# is missing, under FORCE=1, or when its '# sweep spec:' line (a checksum of
# the expanded grid, fixed keys, summary keys and columns) differs from the
# declaration's, so a changed grid remakes it, reusing every row still valid.
# A TSV without that line (made before this template) is taken as it is.
# Committed data made from a remade TSV (through vm_data_deps) is remade too.
#
# Kept rows (NAME_KEEP_DIR): for a sweep finished over several sessions on
# machines that do not keep data/runs.  The row of each run is then
# NAME_KEEP_DIR/STEM.row, holding only NAME_COLUMNS and a line
# '# sweep run: ...' (the run's expanded point, analysis keys and columns),
# and is committed as it comes.  A kept row stands for its run: the run is
# made only when its row is missing, under FORCE=1, or when the row's
# '# sweep run:' line differs from the declaration's (a changed key or
# analysis: recipes/sweep_kept.awk lists those rows when make reads the
# sweep; their runs join VM_STALE_DATA, so committed data made from those
# runs is remade too).  NAME-runs then makes the rows, a run only where
# its row needs one.

# Runs that stop: exit 3 is recorded (above).  Any other failure stops make;
# an interrupted run (SIGTERM, time limit) is made again by the same command,
# and vmsim resumes it from its checkpoint (OUT.ckpt) when it has one.  The
# template only removes a checkpoint that belongs to other arguments (the
# arguments of an attempt are kept in STEM.h5.started until it ends) or
# under FORCE=1.
#
# Partial sweeps: `make NAME-partial` writes NAME_TSV from the runs made so
# far (it analyses those without a row) and a row of nan with run_ok = -1
# for every run not made yet, under the declaration's own spec line, so the
# TSV can be committed and re-plotted while the sweep is being finished over
# several sessions.  To finish: `make NAME-runs`, then `rm NAME_TSV` and make
# the figure (or `make NAME-partial` again).
#
# Progress: on a terminal each run prints "NAME: run 5/169 done, 2 running,
# ETA 1h10m" (recipes/sweep_progress.sh); nothing otherwise.
#
# RUNNER=slurm: `make GOALS RUNNER=slurm` submits the runs GOALS need as a
# SLURM job array and GOALS as a job after it (recipes/slurm.sh).  Inside,
# RUNNER=list makes every out-of-date run append its path to $(VM_RUN_LIST)
# and fail with status 99 instead of running.

include recipes/runs.mk

ifndef VM_SWEEP_MK
VM_SWEEP_MK := 1

VMANALYZE = $(BIN)/vmanalyze
RUNNER ?= local
VM_RUN_LIST ?=
vm_comma := ,
vm_empty :=
vm_space := $(vm_empty) $(vm_empty)
# $(call vm_join,WORDS): the words joined by commas (an axis: ab=$(call vm_join,0 0.6 1.2))
vm_join = $(subst $(vm_space),$(vm_comma),$(strip $(1)))

# always out of date: the .args files are checked on every make
.PHONY: vm-sweep-check
vm-sweep-check: ;

# $(call vm_write_if_changed,FILE,WORDS): FILE gets WORDS one per line, and a
# new timestamp only when its content changes.
vm_write_if_changed = @mkdir -p $(dir $(1)); printf '%s\n' $(2) > $(1).$$$$.tmp; \
    if cmp -s $(1).$$$$.tmp $(1); then rm -f $(1).$$$$.tmp; else mv $(1).$$$$.tmp $(1); fi

# $(call vm_sweep_args,RUN,ARGS): RUN.args, rewritten only when ARGS change.
# A run that exists without one (made before the template, or .args deleted)
# is adopted when its root attributes equal ARGS (recipes/sweep_adopt.sh):
# the new file gets the run's date, so the run is not made again.
vm_sweep_args = @if [ ! -f $(1).args ] && [ -f $(1) ]; then \
      mkdir -p $(dir $(1)); printf '%s\n' $(2) > $(1).args; \
      if sh recipes/sweep_adopt.sh $(1) $(1).args; then touch -r $(1) $(1).args; \
        echo "sweep: $(1): kept (made with these arguments)"; fi; \
    else $(patsubst @%,%,$(call vm_write_if_changed,$(1).args,$(2))); fi

# progress lines only on a terminal; the state of this make in RUN_DIR/.progress/PID
vm_sweep_tty := $(shell [ -t 2 ] && echo 1)
ifeq ($(vm_sweep_tty),1)
  VM_MAKE_ID := $(shell echo $$PPID)
endif
vm_sweep_progress = $(if $(vm_sweep_tty),sh recipes/sweep_progress.sh $(2) \
    $(RUN_DIR)/.progress/$(VM_MAKE_ID) $(1) $($(1)_TODO) $(notdir $(3)) || true;)

# fields of an expanded run (recipes/sweep_expand.awk): stem|cols|values|args
vm_sw_f = $(subst |, ,$(2))
vm_sw_run = $($(1)_DIR)/$(firstword $(vm_sw_f)).h5
vm_sw_args = $(subst @RUN_DIR@,$(RUN_DIR),$(wordlist 4,100000,$(vm_sw_f)))
vm_sw_init = $(patsubst init=%,%,$(filter init=%,$(vm_sw_args)))
# what stands for run R: R.failed when vmsim failed on it (and not FORCE=1), else R
vm_sw_made = $(if $(and $(wildcard $(1).failed),$(filter-out 1,$(FORCE))),$(1).failed,$(1))
# the row of an expanded run: in NAME_KEEP_DIR when the sweep keeps its rows
vm_sw_row = $(if $($(1)_KEEP_DIR),$($(1)_KEEP_DIR)/$(firstword $(vm_sw_f)).row,$(call vm_sw_run,$(1),$(2)).row)
# the '# sweep run:' record of a kept row (recipes/sweep_kept.awk builds the same string)
vm_sw_record_tail = ; $(call vm_sweep_command,$(1)) $(strip $($(1)_SUMMARY)) ; $(strip $($(1)_COLUMNS))
# $(call vm_sw_row_deps,NAME,LINE,DEPS): what a row needs: DEPS, for a kept
# row only when it is missing, stale or FORCE=1 (see "Kept rows"); a stale row is remade even when its run is not (a changed column
# list), and it and its run join VM_STALE_DATA
vm_sw_row_deps = $(if $($(1)_KEEP_DIR),$(if $(filter 1,$(FORCE)),vm-force $(3),$(if \
    $(wildcard $(call vm_sw_row,$(1),$(2))),$(if $(filter $(firstword $(vm_sw_f)),$($(1)_STALE)),$(eval \
    VM_STALE_DATA += $(call vm_sw_run,$(1),$(2)) $(call vm_sw_row,$(1),$(2)))vm-force $(3)),$(3))),$(3))

# $(call vm_sweep_simulate,NAME,RUN): the recipe of one run
vm_sweep_simulate = @mkdir -p $(dir $(2)); \
    $(if $(filter list,$(RUNNER)),echo '$(2)' >> '$(VM_RUN_LIST)'; exit 99;) \
    $(if $(filter 1,$(FORCE)),rm -f $(2).ckpt;) \
    cmp -s $(2).args $(2).started 2>/dev/null || rm -f $(2).ckpt; cp $(2).args $(2).started; \
    echo "$(1): $(VMSIM) $$(tr '\n' ' ' < $(2).args)out=$(2)"; \
    $(call vm_sweep_progress,$(1),start,$(2)) \
    $(call vm_run_recording_failure,$(2),$(VMSIM) $$(cat $(2).args) out=$(2) quiet=1); \
    rm -f $(2).started $(2).ckpt; $(call vm_sweep_progress,$(1),done,$(2))

# the vmanalyze command of a sweep's rows (NAME_ANALYSIS, default summary)
vm_sweep_command = $(or $(strip $($(1)_ANALYSIS)),summary)

# $(call vm_sweep_analyse,NAME,RUN,COLS,VALS,ROW,LINE): the recipe of one row;
# a kept row (NAME_KEEP_DIR) gets its record line and only NAME_COLUMNS
vm_sweep_analyse = @$(vm_sweep_analyse_sh)
vm_sweep_analyse_sh = set -e; \
    c='$(subst :, ,$(3))'; v='$(subst :, ,$(4))'; o='$(5)'; mkdir -p $(dir $(5)); \
    { $(if $($(1)_KEEP_DIR),printf '\043 sweep run: %s\n' '$(6)$(call vm_sw_record_tail,$(1))';) \
    if [ -f $(2).failed ]; then \
        printf '\# failed: %s\n' "$$(tr '\n' ' ' < $(2).failed)"; \
        printf '%s\t' $$c; echo run_ok; printf '%s\t' $$v; echo 0; \
    else \
      $(VMANALYZE) $(call vm_sweep_command,$(1)) $(2) $(strip $($(1)_SUMMARY)) > $$o.$$$$.s.tmp; \
      awk -v c="$$c" -v v="$$v" -v keep='$(if $($(1)_KEEP_DIR),$(strip $($(1)_COLUMNS)))' \
          'BEGIN { gsub(/ /, "\t", c); gsub(/ /, "\t", v); nk = split(keep, k, " ") } \
          /^\#/ { print; next } \
          !h { n = nk ? nk : NF; for (j = 1; j <= n; j++) { ix[j] = j; if (nk) { ix[j] = 0; \
                 for (i = 1; i <= NF; i++) if ($$i == k[j]) ix[j] = i; \
                 if (!ix[j]) { print "sweep: $(2): no summary column " k[j] > "/dev/stderr"; exit 1 } } } } \
          { s = ""; for (j = 1; j <= n; j++) s = s "\t" $$ix[j]; \
            if (!h) { print c "\trun_ok" s; h = 1 } else print v "\t1" s }' $$o.$$$$.s.tmp; \
      rm -f $$o.$$$$.s.tmp; \
    fi; } > $$o.$$$$.tmp; mv $$o.$$$$.tmp $$o

# Kept rows are written by the run's own recipe, as soon as the run ends:
# under make -j, make comes back to a row only on its next pass over the
# goal's prerequisites, after it has started the last run of the goal, so
# a sweep stopped before that (a session's end) would lose the rows of
# every run it finished.  The row's own rule then finds the row newer than
# its prerequisites and does nothing (vm_up_to_date; under FORCE=1 or for a
# stale row it analyses the run a second time, the same row); it still
# makes the rows of runs made earlier.  NAME_AFTER_RUN, when the
# declaration defines it, is called as $(call NAME_AFTER_RUN,RUN,STEM) for a
# recipe line run after the row (a figure's other per-run files; may be
# empty).  A failure of the analysis fails the run's target but keeps the
# run, as do make's signals: these runs are .PRECIOUS (vmsim writes
# OUT.tmp and renames it, so a run is never left half-written).
# $(call vm_if_failed,RUN,OUT,COMMANDS): shell text for a per-run file OUT
# of RUN: '# failed: ...' (vmsim's message) when RUN failed numerically
# (RUN.failed), else COMMANDS make it; decided when the shell runs (after
# the run's own recipe has made RUN)
vm_if_failed = if [ ! -f $(1) ] && [ -f $(1).failed ]; then \
      printf '\# failed: %s\n' "$$(tr '\n' ' ' < $(1).failed)" > $(2).$$$$.tmp; mv $(2).$$$$.tmp $(2); \
    else $(3); fi
# $(vm_up_to_date): a shell test, true when the target exists and is newer
# than every prerequisite (a phony one, such as vm-force, is never older)
vm_up_to_date = [ -f $@ ] && ( for p in $^; do [ -e "$$p" ] && [ $@ -nt "$$p" ] || exit 1; done )

# the rules of one run ($1 NAME, $2 its expanded line)
define vm_sweep_run_rules
$(1)_RUNS += $(call vm_sw_run,$(1),$(2))
$(1)_ROWS += $(call vm_sw_row,$(1),$(2))
$(call vm_sw_run,$(1),$(2)).args: vm-sweep-check
	$$(call vm_sweep_args,$(call vm_sw_run,$(1),$(2)),$(call vm_sw_args,$(1),$(2)))
$(call vm_sw_run,$(1),$(2)) $(call vm_sw_run,$(1),$(2)).failed: $(call vm_sw_run,$(1),$(2)).args \
    $$(VM_FORCE) | $$(VMSIM) $(call vm_sw_init,$(1),$(2))$(if $($(1)_KEEP_DIR), $($(1)_DIR)/summary.args $$(VMANALYZE))
	$$(call vm_sweep_simulate,$(1),$(call vm_sw_run,$(1),$(2)))
$(if $($(1)_KEEP_DIR),	$$(call vm_sweep_analyse,$(1),$(call vm_sw_run,$(1),$(2)),$(word 2,$(vm_sw_f)),$(word 3,$(vm_sw_f)),$(call vm_sw_row,$(1),$(2)),$(2))
	$$(if $$(value $(1)_AFTER_RUN),$$(call $(1)_AFTER_RUN,$(call vm_sw_run,$(1),$(2)),$(firstword $(vm_sw_f)))))
$(1)_MADE += $(call vm_sw_made,$(call vm_sw_run,$(1),$(2)))
$(if $($(1)_KEEP_DIR),.PRECIOUS: $(call vm_sw_run,$(1),$(2)) $(call vm_sw_run,$(1),$(2)).failed)
$(call vm_sw_row,$(1),$(2)): $(call vm_sw_row_deps,$(1),$(2),$(call vm_sw_made,$(call vm_sw_run,$(1),$(2))) \
    $($(1)_DIR)/summary.args $$(VMANALYZE))
	@$(if $($(1)_KEEP_DIR),if $$(vm_up_to_date); then :; else )$$(call vm_sweep_analyse_sh,$(1),$(call vm_sw_run,$(1),$(2)),$(word 2,$(vm_sw_f)),$(word 3,$(vm_sw_f)),$(call vm_sw_row,$(1),$(2)),$(2))$(if $($(1)_KEEP_DIR),; fi)
endef

# the sweep's own rules ($1 NAME)
define vm_sweep_rules
.PHONY: $(1)-runs $(1)-rows $(1)-data
$(1)-runs: $(if $($(1)_KEEP_DIR),$($(1)_ROWS),$($(1)_MADE))
$(1)-rows: $($(1)_ROWS)
$(1)-data: $($(1)_TSV)
$($(1)_DIR)/summary.args: vm-sweep-check
	$$(call vm_write_if_changed,$$@,$(if $($(1)_ANALYSIS),analysis=$($(1)_ANALYSIS)) $($(1)_SUMMARY))
$($(1)_TSV): $(if $(call vm_sweep_stale,$(1)),$(eval VM_STALE_DATA += $($(1)_TSV))$($(1)_ROWS) recipes/sweep_cat.awk,$(call vm_data_deps,$($(1)_TSV),$($(1)_ROWS) recipes/sweep_cat.awk))
	@mkdir -p $$(@D)
	@echo '$(1): $(words $($(1)_ROWS)) rows -> $$@'
	@{ $$(call vm_provenance,$$($(1)_TITLE),recipes/sweep.mk (sweep $(1))); \
	   echo '# sweep spec: $($(1)_SPEC) (cksum of the expanded grid, fixed, summary keys and columns; recipes/sweep.mk)'; \
	   echo '# run parameters (fixed keys of every run; the grid columns vary): $(strip $($(1)_FIXED))'; \
	   echo '# runs, in grid order: $($(1)_DIR)/<name>.h5 (vmsim arguments in <name>.h5.args)'; \
	   echo '# analysis: vmanalyze $(call vm_sweep_command,$(1)) RUN $(strip $($(1)_SUMMARY)) (columns: vmanalyze $(call vm_sweep_command,$(1)) --help)'; \
	   awk -v columns='$(strip $($(1)_COLUMNS))' -f recipes/sweep_cat.awk $($(1)_ROWS); } > $$@.tmp
	@mv $$@.tmp $$@
endef

# $(call vm_sweep_partial_rules,NAME): NAME-partial (see the header)
define vm_sweep_partial_rules
.PHONY: $(1)-partial
$(1)-partial: $(foreach l,$($(1)_LINES),$(if $(wildcard $(call vm_sw_run,$(1),$(l)) $(call vm_sw_run,$(1),$(l)).failed),$(call vm_sw_row,$(1),$(l)))) recipes/sweep_cat.awk
	@mkdir -p $$(dir $($(1)_TSV))
	@set -e; t=$$$$(mktemp -d); rows=; \
	for l in $(foreach l,$($(1)_LINES),$(word 1,$(subst |, ,$(l)))@$(word 2,$(subst |, ,$(l)))@$(word 3,$(subst |, ,$(l)))); do \
	  stem=$$$${l%%@*}; rest=$$$${l#*@}; c=$$$${rest%%@*}; v=$$$${rest#*@}; \
	  r=$(if $($(1)_KEEP_DIR),$($(1)_KEEP_DIR)/$$$$stem.row,$($(1)_DIR)/$$$$stem.h5.row); \
	  case " $(call vm_sw_partial_skip,$(1)) " in *" $$$$stem "*) r=;; esac; \
	  if [ ! -f "$$$$r" ]; then r=$$$$t/$$$$stem.h5.row; \
	    { echo '# failed: not made yet'; echo "$$$$c:run_ok" | tr ':' '\t'; echo "$$$$v:-1" | tr ':' '\t'; } > $$$$r; fi; \
	  rows="$$$$rows $$$$r"; done; \
	{ $$(call vm_provenance,$$($(1)_TITLE),recipes/sweep.mk (sweep $(1); partial: make $(1)-partial)); \
	  echo '# sweep spec: $($(1)_SPEC) (cksum of the expanded grid, fixed, summary keys and columns; recipes/sweep.mk)'; \
	  echo '# partial: rows with run_ok = -1 are runs not made yet (make $(1)-runs, then rm this file and remake it)'; \
	  echo '# run parameters (fixed keys of every run; the grid columns vary): $(strip $($(1)_FIXED))'; \
	  echo '# runs, in grid order: $($(1)_DIR)/<name>.h5 (vmsim arguments in <name>.h5.args)'; \
	  echo '# analysis: vmanalyze $(call vm_sweep_command,$(1)) RUN $(strip $($(1)_SUMMARY)) (columns: vmanalyze $(call vm_sweep_command,$(1)) --help)'; \
	  awk -v columns='$(strip $($(1)_COLUMNS))' -f recipes/sweep_cat.awk $$$$rows; } > $($(1)_TSV).tmp; \
	rm -rf $$$$t; mv $($(1)_TSV).tmp $($(1)_TSV); echo '$(1): partial sweep -> $($(1)_TSV)'
endef

# the stale kept rows whose runs are not on this machine: not made, for -partial
vm_sw_partial_skip = $(foreach l,$($(1)_LINES),$(if $(filter $(word 1,$(subst |, ,$(l))),$($(1)_STALE)),$(if $(wildcard \
    $(call vm_sw_run,$(1),$(l)) $(call vm_sw_run,$(1),$(l)).failed),,$(word 1,$(subst |, ,$(l))))))

# a committed TSV made from another declaration (its spec line differs)
vm_sweep_stale = $(if $(wildcard $($(1)_TSV)),$(filter-out $($(1)_SPEC) x,$(or $(shell sed -n 's/^\# sweep spec: \([0-9]*\).*/\1/p' $($(1)_TSV) | head -1),x)))

# $(call vm_sweep,NAME): expand the declaration of NAME into its rules
vm_sweep = $(eval $(call vm_sweep_expand,$(1)))$(if $(filter VM_SWEEP_ERROR,$($(1)_LINES)),$(error sweep $(1): bad declaration (see above)))$(foreach l,$($(1)_LINES),$(eval $(call vm_sweep_run_rules,$(1),$(l))))$(eval $(call vm_sweep_count,$(1)))$(eval $(call vm_sweep_rules,$(1)))$(eval $(call vm_sweep_partial_rules,$(1)))

define vm_sweep_expand
$(1)_DIR := $(or $($(1)_DIR),$(RUN_DIR)/$(1))
$(1)_TSV := $(or $($(1)_TSV),$(DATA_DIR)/$(1)/sweep.tsv)
$(1)_TITLE := $(or $($(1)_TITLE),sweep $(1))
$(1)_RUNS :=
$(1)_MADE :=
$(1)_ROWS :=
$(1)_LINES := $(shell $(call vm_sweep_expand_cmd,$(1)) || echo VM_SWEEP_ERROR)
$(1)_STALE := $(if $($(1)_KEEP_DIR),$(if $(wildcard $($(1)_KEEP_DIR)/*.row),$(shell $(call vm_sweep_expand_cmd,$(1)) | \
    awk -v dir='$($(1)_KEEP_DIR)' -v tail='$(call vm_sw_record_tail,$(1))' -f recipes/sweep_kept.awk)))
endef
vm_sweep_expand_cmd = awk -v sweep='$(1)' -v axes='$(strip $($(1)_AXES))' -v grid='$(strip $($(1)_GRID))' \
    -v fixed='$(strip $($(1)_FIXED))' -v namekeys='$(strip $($(1)_NAME))' -f recipes/sweep_expand.awk \
    $($(1)_GRID_TSV) </dev/null

# the runs still to make (for the progress line) and the declaration's checksum
define vm_sweep_count
$(1)_TODO := $(words $(if $(filter 1,$(FORCE)),$($(1)_RUNS),$(foreach l,$($(1)_LINES),$(if $(wildcard \
    $(call vm_sw_run,$(1),$(l)) $(call vm_sw_run,$(1),$(l)).failed)$(if $($(1)_KEEP_DIR),$(if $(filter \
    $(word 1,$(subst |, ,$(l))),$($(1)_STALE)),,$(wildcard $(call vm_sw_row,$(1),$(l))))),,x))))
$(1)_SPEC := $(firstword $(shell printf '%s\n' $(subst |,/,$($(1)_LINES)) '$(if $($(1)_ANALYSIS),analysis=$($(1)_ANALYSIS) )$(strip $($(1)_SUMMARY))' '$(strip $($(1)_COLUMNS))' | cksum))
endef

endif
