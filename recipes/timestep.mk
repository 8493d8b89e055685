# recipes/timestep.mk - is the paper's time step dt = 0.02 converged?
#
# The question (report, section "Time step"): the Fig. 3 protocol run at
# smaller steps from the same relaxed tissue.  Three sweeps, on the template
# of recipes/sweep.mk, and two figures:
#
#   fig3c   Fig. 3 again at dt = 0.01 (the converged step, see dtconv), seed 1
#           for every ab, seeds 2 and 3 as well for ab = 1.8 .. 2.6 where one
#           seed is noisy; plotted over the dt = 0.02 data of recipes/fig3.mk
#           and of sweep fig3s (seeds 2, 3 at dt = 0.02).  `make fig3c`.
#   dtconv  the convergence study proper (`make dtconv`): ab = 1.2, 1.6, 2.0,
#           2.4, 3.0 at dt = 0.02 (the fig3 runs), 0.01 (the fig3c runs) and
#           0.005 (runs of its own); the mechanism check at dt = 0.02 with the
#           T1 threshold and new-edge length raised above the unstable band
#           (0.03 and 0.045); the neighbourhood weighting (align_weight=equal)
#           at dt = 0.01 for ab = 1.6, 2.4, 3.0.  Panels: k_T1(t) and <v>(t),
#           q, s, k_T1 and <v> against ab for each dt, the T2 counts, the
#           edge-length histograms at dt = 0.02 and 0.01, and the critical
#           edge length of the Euler step (bin/vmstability) against dt.
#
# Protocol (every run): the Fig. 3 protocol of recipes/fig3.mk: N = 1000,
#   P0 = -0.5, m = -1, alpha = beta = -sqrt(ab), T2 at t2_area = 1e-3
#   (VM_MODEL), from the relaxed tissue of its seed (relaxed at dt = 0.02,
#   the same tissue for every dt), t_end = 4e4, frames every 100, series
#   every 10; steady-state window [2e4, 4e4]; <v> with tau = 100.
#   Exception: the dt = 0.005 runs stop at t = 2e4 (window [1e4, 2e4]),
#   for want of compute (8e6 steps to t = 4e4).
#   SCALE=quick: N = 100, t_end = 1000, frames every 20, window [500, 1000],
#   tau = 20, ab = 1.6 and 3.0 only, one seed.
#
# Cost at SCALE=paper, one core (make bench (a): about 40-50 us per step at
#   N = 1000 on a quiet machine): a dt = 0.02 run 2e6 steps, ~1.5 min; 0.01:
#   4e6 steps, ~3 min; 0.005: 4e6 steps to t = 2e4, ~3 min.  fig3c: 16 + 10 runs at
#   dt = 0.01 (~80 min); fig3s: 10 runs at 0.02 (~15 min); dtconv: 5 at
#   0.005, 5 at 0.02, 3 at 0.01 (~50 min).  `make -j2 timestep-runs` makes
#   them in order of importance (the dtconv points first).

include recipes/sweep.mk

ifeq ($(SCALE),paper)
  TS_N := 1000
  TS_TEND := 40000
  TS_FRAME := 100
  TS_FROM := 20000
  TS_TAU := 100
  TS_AB := 1.2 1.6 2 2.4 3
  TS_FIG3C_AB := 0 0.2 0.4 0.6 0.8 1 1.2 1.4 1.6 1.8 2 2.2 2.4 2.6 2.8 3
  TS_SEEDS_AB := 1.8 2 2.2 2.4 2.6
  TS_SEEDS := 2 3
  TS_EQUAL_AB := 1.6 2.4 3
  # dt = 0.005 costs 8e6 steps to t = 4e4: its runs stop at 2e4, window [1e4, 2e4]
  TS_TEND_005 := 20000
  TS_FROM_005 := 10000
else
  TS_N := 100
  TS_TEND := 1000
  TS_FRAME := 20
  TS_FROM := 500
  TS_TAU := 20
  TS_AB := 1.6 3
  TS_FIG3C_AB := 0.6 1.6 2.4 3
  TS_SEEDS_AB :=
  TS_SEEDS :=
  TS_EQUAL_AB := 3
  TS_TEND_005 := $(TS_TEND)
  TS_FROM_005 := $(TS_FROM)
endif
TS_SERIES := 10
# the Fig. 3 protocol, dt and the seed aside
TS_FIXED := N=$(TS_N) init=relaxed P0=-0.5 m=-1 $(VM_MODEL) t_end=$(TS_TEND) \
    frame_every=$(TS_FRAME) series_every=$(TS_SERIES)
TS_SUMMARY := from=$(TS_FROM) tau=$(TS_TAU) velocities=frames
# the raised T1 lengths of the mechanism check (above l_c = T dt / nu ~ 0.018)
TS_T1_RAISED := t1_threshold=0.03,t1_new_len=0.045
TS_T1_PAPER := t1_threshold=0.01,t1_new_len=0.015

# ---- sweep fig3c: Fig. 3 at dt = 0.01
fig3c_GRID := $(foreach ab,$(TS_FIG3C_AB),ab=$(ab),seed=1) \
    $(foreach ab,$(TS_SEEDS_AB),$(foreach s,$(TS_SEEDS),ab=$(ab),seed=$(s)))
fig3c_NAME := ab seed
fig3c_FIXED := $(TS_FIXED) dt=0.01
fig3c_SUMMARY := $(TS_SUMMARY)
fig3c_TITLE := Fig. 3 at dt = 0.01: activity sweep at P0 = -0.5 (alpha = beta = -sqrt(ab)); N = $(TS_N); window [$(TS_FROM), $(TS_TEND)]
$(call vm_sweep,fig3c)

# ---- sweep fig3s: the extra seeds at the paper's dt = 0.02
ifneq ($(TS_SEEDS_AB),)
fig3s_GRID := $(foreach ab,$(TS_SEEDS_AB),$(foreach s,$(TS_SEEDS),ab=$(ab),seed=$(s)))
fig3s_NAME := ab seed
fig3s_FIXED := $(TS_FIXED) dt=0.02
fig3s_SUMMARY := $(TS_SUMMARY)
fig3s_TITLE := Fig. 3 seeds 2 and 3 at dt = 0.02, ab = 1.8 .. 2.6; N = $(TS_N); window [$(TS_FROM), $(TS_TEND)]
$(call vm_sweep,fig3s)
endif

# ---- sweep dtconv: dt = 0.005, the mechanism check, the weighting
dtconv_GRID := \
    $(foreach ab,$(TS_AB),ab=$(ab),dt=0.005,$(TS_T1_PAPER),align_weight=area,t_end=$(TS_TEND_005)) \
    $(foreach ab,$(TS_AB),ab=$(ab),dt=0.02,$(TS_T1_RAISED),align_weight=area,t_end=$(TS_TEND)) \
    $(foreach ab,$(TS_EQUAL_AB),ab=$(ab),dt=0.01,$(TS_T1_PAPER),align_weight=equal,t_end=$(TS_TEND))
dtconv_NAME := ab dt t1_threshold align_weight
dtconv_FIXED := $(filter-out t_end=%,$(TS_FIXED)) seed=1
# the sweep's own TSV (data/dtconv/sweep.tsv) takes every row from t = 1e4
# (the dt = 0.005 runs end at 2e4); data/dtconv/summary.tsv, which the
# figure and the report use, takes [2e4, 4e4] except for dt = 0.005
dtconv_SUMMARY := from=$(TS_FROM_005) tau=$(TS_TAU) velocities=frames
dtconv_TITLE := time-step study: dt = 0.005, raised T1 lengths at dt = 0.02, equal weights at dt = 0.01; N = $(TS_N); window [$(TS_FROM), $(TS_TEND)]
$(call vm_sweep,dtconv)

# runs in the order of importance, for `make -j2 -k timestep-runs`: the
# dtconv points at dt = 0.01 and 0.02 first (they are Fig. 3 runs), then
# the mechanism check, dt = 0.005, the weighting, the rest of Fig. 3 at both
# steps, the seeds
ts_pick = $(filter $(foreach ab,$(2),%/ab$(ab)_s1.h5),$($(1)_RUNS))
.PHONY: timestep-runs
timestep-runs: $(call ts_pick,fig3,$(TS_AB)) $(call ts_pick,fig3c,$(TS_AB)) \
    $(filter %t1_threshold0.03_align_weightarea.h5,$(dtconv_RUNS)) \
    $(filter %dt0.005_t1_threshold0.01_align_weightarea.h5,$(dtconv_RUNS)) \
    $(dtconv_RUNS) $(fig3_RUNS) $(fig3c_RUNS) $(fig3s_RUNS)

# ---- dtconv: the data behind the figure (committed at SCALE=paper)
#
#   data/dtconv/summary.tsv           one row per (ab, dt, variant): window means
#                                     (recipes/dtconv_row.sh lists the columns)
#   data/dtconv/series_abX_L.tsv      k_T1(t) and <v>(t) in blocks (recipes/dtconv_series.sh)
#   data/dtconv/edges_abX_L.tsv       edge-length histogram over the window
#                                     (vmanalyze edges, bin 1e-3)
#   data/dtconv/stability.tsv         l_c against dt (bin/vmstability)
# L labels a point: dt0.02, dt0.01, dt0.005 (the paper's model at that step),
# raised (dt = 0.02 with the T1 lengths 0.03 / 0.045), equal (dt = 0.01,
# align_weight=equal).
FIGURES += dtconv
PAPER_SECTIONS += $(wildcard paper/src/timestep.md)
PAPER_VALUES += $(DATA_DIR)/dtconv/values.tsv
DTC_D := $(DATA_DIR)/dtconv
DTC_BLOCK := $(if $(filter paper,$(SCALE)),10,5)
DTC_EDGE_AB := $(if $(filter paper,$(SCALE)),1.6 2.4,1.6 3)
DTC_POINTS := $(foreach ab,$(TS_AB),$(foreach l,dt0.02 dt0.01 dt0.005 raised,$(ab):$(l))) \
    $(foreach ab,$(TS_EQUAL_AB),$(ab):equal)
# the run behind point AB:L, and its step and variant
dtc_run = $(strip \
    $(if $(filter dt0.02,$(2)),$(RUN_DIR)/fig3/ab$(1)_s1.h5) \
    $(if $(filter dt0.01,$(2)),$(RUN_DIR)/fig3c/ab$(1)_s1.h5) \
    $(if $(filter dt0.005,$(2)),$(RUN_DIR)/dtconv/ab$(1)_dt0.005_t1_threshold0.01_align_weightarea.h5) \
    $(if $(filter raised,$(2)),$(RUN_DIR)/dtconv/ab$(1)_dt0.02_t1_threshold0.03_align_weightarea.h5) \
    $(if $(filter equal,$(2)),$(RUN_DIR)/dtconv/ab$(1)_dt0.01_t1_threshold0.01_align_weightequal.h5))
dtc_dt = $(if $(filter dt0.02 raised,$(1)),0.02,$(if $(filter dt0.01 equal,$(1)),0.01,0.005))
dtc_from = $(if $(filter dt0.005,$(1)),$(TS_FROM_005),$(TS_FROM))
dtc_variant = $(if $(filter raised,$(1)),t1_raised,$(if $(filter equal,$(1)),equal_weights,paper))
# the run, or RUN.failed when it failed numerically
dtc_run_or_failed = $(if $(and $(wildcard $(1).failed),$(filter-out 1,$(FORCE))),$(1).failed,$(1))
dtc_ab = $(word 1,$(subst :, ,$(1)))
dtc_l = $(word 2,$(subst :, ,$(1)))

DTC_ROWS := $(foreach p,$(DTC_POINTS),$(RUN_DIR)/dtconv-rows/ab$(call dtc_ab,$(p))_$(call dtc_l,$(p)).row)
DTC_SERIES := $(foreach p,$(DTC_POINTS),$(DTC_D)/series_ab$(call dtc_ab,$(p))_$(call dtc_l,$(p)).tsv)
DTC_EDGES := $(foreach ab,$(DTC_EDGE_AB),$(foreach l,dt0.02 dt0.01 dt0.005,$(DTC_D)/edges_ab$(ab)_$(l).tsv))
dtconv_DATA := $(DTC_D)/summary.tsv $(DTC_SERIES) $(DTC_EDGES) $(DTC_D)/stability.tsv $(DTC_D)/values.tsv
# the sweeps' runs are chaotic above ab = 1: exact only on the reference's machine
dtconv_TOL :=

define dtc_point_rules
$(RUN_DIR)/dtconv-rows/ab$(1)_$(2).row: $(call dtc_run_or_failed,$(call dtc_run,$(1),$(2))) recipes/dtconv_row.sh $$(VMANALYZE)
	@mkdir -p $$(@D)
	sh recipes/dtconv_row.sh $$(VMANALYZE) $(call dtc_run,$(1),$(2)) $(1) $(call dtc_dt,$(2)) $(call dtc_variant,$(2)) $(call dtc_from,$(2)) $(TS_TAU) > $$@.tmp
	@mv $$@.tmp $$@
$(DTC_D)/series_ab$(1)_$(2).tsv: $$(call vm_data_deps,$(DTC_D)/series_ab$(1)_$(2).tsv,$(call dtc_run_or_failed,$(call dtc_run,$(1),$(2))) recipes/dtconv_series.sh $$(VMANALYZE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,time-step study: k_T1(t) and <v>(t) at ab = $(1); dt = $(call dtc_dt,$(2)); $(call dtc_variant,$(2)); N = $(TS_N),recipes/timestep.mk) \
	  && sh recipes/dtconv_series.sh $$(VMANALYZE) $(call dtc_run,$(1),$(2)) $(TS_TAU) $(DTC_BLOCK); } > $$@.tmp
	@mv $$@.tmp $$@
endef
$(foreach p,$(DTC_POINTS),$(eval $(call dtc_point_rules,$(call dtc_ab,$(p)),$(call dtc_l,$(p)))))

define dtc_edges_rule
$(DTC_D)/edges_ab$(1)_$(2).tsv: $$(call vm_data_deps,$(DTC_D)/edges_ab$(1)_$(2).tsv,$(call dtc_run,$(1),$(2)) $$(VMANALYZE))
	@mkdir -p $$(@D)
	{ $$(call vm_provenance,time-step study: edge lengths from t = $(call dtc_from,$(2)) to the end at ab = $(1); dt = $(call dtc_dt,$(2)); N = $(TS_N),recipes/timestep.mk) \
	  && $$(VMANALYZE) edges $(call dtc_run,$(1),$(2)) from=$(call dtc_from,$(2)) bin=0.001; } > $$@.tmp
	@mv $$@.tmp $$@
endef
$(foreach ab,$(DTC_EDGE_AB),$(foreach l,dt0.02 dt0.01 dt0.005,$(eval $(call dtc_edges_rule,$(ab),$(l)))))

$(DTC_D)/summary.tsv: $(call vm_data_deps,$(DTC_D)/summary.tsv,$(DTC_ROWS) recipes/dtconv_row.sh)
	@mkdir -p $(@D)
	{ $(call vm_provenance,time-step study: the Fig. 3 protocol at dt = 0.02; 0.01; 0.005 and two variants; N = $(TS_N),recipes/timestep.mk) \
	  && echo '# runs: dt0.02 = $(RUN_DIR)/fig3/ab<ab>_s1.h5, dt0.01 = $(RUN_DIR)/fig3c/ab<ab>_s1.h5, the rest $(RUN_DIR)/dtconv/; seed 1, N = $(TS_N), t_end = $(TS_TEND)' \
	  && echo '# window [$(TS_FROM), $(TS_TEND)] (vmanalyze summary from=$(TS_FROM) tau=$(TS_TAU)), for dt = 0.005 [$(TS_FROM_005), $(TS_TEND_005)]; t2_count: extrusions over the whole run, t2_rate per unit time' \
	  && sh recipes/dtconv_row.sh --header \
	  && cat $(DTC_ROWS); } > $@.tmp
	mv $@.tmp $@

$(DTC_D)/stability.tsv: $(call vm_data_deps,$(DTC_D)/stability.tsv,$(BIN)/vmstability)
	@mkdir -p $(@D)
	{ $(call vm_provenance,time-step study: the critical edge length of the Euler step,recipes/timestep.mk) \
	  && $(BIN)/vmstability P0=-0.5,1,2 dt=0.0025,0.005,0.01,0.02,0.04; } > $@.tmp
	mv $@.tmp $@

# values.tsv: the numbers the report quotes (recipes/dtconv.awk)
$(DTC_D)/values.tsv: $(call vm_data_deps,$(DTC_D)/values.tsv,$(DTC_D)/summary.tsv $(DTC_D)/stability.tsv $(DTC_EDGES) recipes/dtconv.awk)
	{ $(call vm_provenance,time-step study: numbers quoted by the report (recipes/dtconv.awk),recipes/timestep.mk) \
	  && awk -f recipes/dtconv.awk $(DTC_D)/summary.tsv $(DTC_D)/stability.tsv $(DTC_EDGES) | LC_ALL=C sort; } > $@.tmp
	mv $@.tmp $@

.PHONY: dtconv dtconv-data
dtconv-data: $(dtconv_DATA)
dtconv: $(FIG_DIR)/dtconv.pdf $(FIG_DIR)/dtconv.png $(dtconv_DATA)
DTC_PLOT_DEPS := $(dtconv_DATA) recipes/dtconv.gp recipes/style.gp
$(FIG_DIR)/dtconv.pdf: $(DTC_PLOT_DEPS)
	$(call vm_plot,recipes/dtconv.gp,$(basename $@),pdf,$(DTC_D))
$(FIG_DIR)/dtconv.png: $(DTC_PLOT_DEPS)
	$(call vm_plot,recipes/dtconv.gp,$(basename $@),png,$(DTC_D))

# ---- fig3c: Fig. 3(b) at dt = 0.01 beside dt = 0.02 (committed at SCALE=paper)
#   data/fig3c/sweep.tsv     the dt = 0.01 sweep (template), seeds as rows
#   data/fig3s/sweep.tsv     seeds 2 and 3 at dt = 0.02 (SCALE=paper only)
#   data/fig3c/overlay.tsv   per dt and ab: seeds, mean, lo, hi of q s v k_T1
#                            (recipes/fig3c_overlay.awk)
#   data/fig3c/summary.tsv   recipes/fig3.awk on the seed-1 rows at dt = 0.01
#                            (keys prefixed fig3c_)
FIGURES += fig3c
PAPER_VALUES += $(DATA_DIR)/fig3c/summary.tsv
F3C_D := $(DATA_DIR)/fig3c
F3C_SEEDS_TSV := $(if $(TS_SEEDS_AB),$(fig3s_TSV))
fig3c_DATA := $(fig3c_TSV) $(F3C_SEEDS_TSV) $(F3C_D)/overlay.tsv $(F3C_D)/summary.tsv
fig3c_TOL :=

$(F3C_D)/overlay.tsv: $(call vm_data_deps,$(F3C_D)/overlay.tsv,$(fig3_TSV) $(F3C_SEEDS_TSV) $(fig3c_TSV) recipes/fig3c_overlay.awk)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 3(b) at dt = 0.02 and 0.01: seeds pooled (mean; lo and hi over the seeds); N = $(TS_N),recipes/timestep.mk) \
	  && echo '# sources: dt = 0.02 $(fig3_TSV) $(F3C_SEEDS_TSV); dt = 0.01 $(fig3c_TSV); window [$(TS_FROM), $(TS_TEND)]' \
	  && awk -f recipes/fig3c_overlay.awk dt=0.02 $(fig3_TSV) $(if $(F3C_SEEDS_TSV),dt=0.02 $(F3C_SEEDS_TSV)) dt=0.01 $(fig3c_TSV); } > $@.tmp
	mv $@.tmp $@

$(F3C_D)/summary.tsv: $(call vm_data_deps,$(F3C_D)/summary.tsv,$(fig3c_TSV) recipes/fig3.awk)
	{ $(call vm_provenance,Fig. 3 at dt = 0.01: numbers quoted by the report (recipes/fig3.awk on the seed-1 rows),recipes/timestep.mk) \
	  && awk -F'\t' '/^#/ { print; next } !h { for (i = 1; i <= NF; i++) if ($$i == "seed") c = i; h = 1; print; next } $$c == 1' $(fig3c_TSV) \
	     | awk -v v_thr=$(VM_V_MIN) -v kT1_thr=$(VM_KT1_MIN) -v prefix=fig3c_ -f recipes/fig3.awk; } > $@.tmp
	mv $@.tmp $@

.PHONY: fig3c
fig3c: $(FIG_DIR)/fig3c.pdf $(FIG_DIR)/fig3c.png $(fig3c_DATA)
F3C_PLOT_DEPS := $(F3C_D)/overlay.tsv recipes/fig3c.gp recipes/style.gp
$(FIG_DIR)/fig3c.pdf: $(F3C_PLOT_DEPS)
	$(call vm_plot,recipes/fig3c.gp,$(basename $@),pdf,$(F3C_D))
$(FIG_DIR)/fig3c.png: $(F3C_PLOT_DEPS)
	$(call vm_plot,recipes/fig3c.gp,$(basename $@),png,$(F3C_D))

# the runs behind the dtconv points (for partial studies: recipes/timestep.mk header)
.PHONY: print-dtconv-runs
print-dtconv-runs:
	@echo $(foreach p,$(DTC_POINTS),$(call dtc_run,$(call dtc_ab,$(p)),$(call dtc_l,$(p))))
