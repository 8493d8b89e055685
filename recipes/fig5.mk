# recipes/fig5.mk - Figure 5 and Figure S4: quasi-static shear rheology of
# the isotropic, soft nematic and plastic nematic solids (paper: section
# "Shear rheological response" and Appendix C).
#
# Protocol
#   Steady state: the Fig. 3 protocol (recipes/fig3.mk: N = 1000, P0 = -0.5,
#     m = -1, alpha = beta = -sqrt(ab), T2 at t2_area = 1e-3, from the relaxed
#     tissue of the seed) to t = 4e4.  Seed 1 is the Fig. 3 run itself (dt =
#     0.02: recipes/fig3.mk; dt = 0.01: sweep fig3c of recipes/timestep.mk);
#     seeds 2 and 3 are the runs of sweeps fig3s / fig3c where those have them
#     (ab = 1.8 .. 2.6) and runs of sweep fig5ss, the same protocol, elsewhere.
#     The shear run starts from it with init= (a link in RUN_DIR/fig5/init/
#     names the steady state whichever sweep made it; fig5_init below).
#   Shear: vmsim shear_dgamma = Delta gamma every shear_every = 100 (the
#     paper's Delta t_gamma), up to strain 3: 300 increments at Delta gamma =
#     0.01, t from 4e4 to 7e4.  The strain is raised right after the state is
#     recorded, so the last /series row of each strain (series every 10) is
#     the relaxed state at the end of its increment; frames every 100 hold
#     exactly those states (and /frames/box their strain).
#   <sigma_xy>: the mean over live cells of the total cell stress sigma_el_xy
#     + alpha Qxy (the paper's sigma_J = sigma_el + sigma_act, averaged over
#     cells), which /series sigma_xy is (src/core/obsdef.h); vmanalyze
#     rheology source=frames recomputes it from the frames, and
#     tests/cli/rheology.sh checks both against an independent computation
#     from the vertices (Python).
#   Numbers per run (vmanalyze rheology summary=1; src/analysis/rheology.h):
#     G0 the least-squares slope over gamma in [0, 0.05] (6 points at Delta
#     gamma = 0.01, 11 at 0.005); sigma_max the largest value of the running
#     mean over |gamma' - gamma| <= 0.025; sigma_py the mean over gamma in
#     [2.5, 3] (the paper's); gamma_c the first strain at which the running
#     mean comes within 2 delta of sigma_max (delta: its scatter over the
#     post-yield window), i.e. the peak's strain where the curve has a peak
#     and the onset of the plateau where it rises into one without a peak;
#     gamma_half the strain at which the running mean has risen half-way
#     from its value at 0 to sigma_max (the end of a soft, stress-free range).
#   Seeds: 1, 2, 3, averaged (mean, standard error over the seeds).
#   Time step: dt = 0.02 (the paper's) for ab = 0, 0.2, ..., 2.4; again at
#     dt = 0.01 (the converged step, report "Time step") for ab = 0.6, 1.4, 2.2.
#   Delta gamma check: Delta gamma = 0.005 (halved; shear_every unchanged) at
#     ab = 0.6 (G0 of the isotropic solid) and 1.4 (gamma_c of the soft one).
#   Snapshots (panels c-e, Fig. S4): seed 1, dt = 0.02, ab = 0.6, 1.4, 2.2,
#     the frame at strain gamma = 1 (past the peak of the isotropic solid and
#     past the soft range, before the post-yield window); cells shaded by q_J
#     with directors (Fig. 5) and by their sigma_xy (Fig. S4, diverging
#     palette centred on 0, symmetric about 0 over the largest |sigma_xy|).
#   SCALE=quick (the regression gate): N = 100, from the quick Fig. 3 runs
#     (t = 1000), ab = 0.6, 1.6, 2.4, seed 1, Delta gamma = 0.05 every 20 to
#     strain 3 (60 increments), G0 over [0, 0.15], running mean +-0.05;
#     dt = 0.01 at ab = 1.6; Delta gamma halved at 0.6.  Five shear runs of
#     6e4 steps at N = 100, a few seconds in all.
#
# Cost at SCALE=paper, one core (a dt = 0.02 N = 1000 run to t = 4e4, 2e6
#   steps, about 3 min): a shear run at dt = 0.02 is 1.5e6 steps (~2.3 min),
#   at dt = 0.01 3e6 (~4.5 min), the halved Delta gamma at dt = 0.02 3e6
#   (~4.5 min); a steady state of fig5ss 3 min (dt = 0.02) or 6 min (0.01).
#   `make print-fig5-cost` prints the counts and the total; `make -j2 -k
#   fig5-runs` makes them, most important first (see fig5-runs below).
#
# Outputs
#   $(DATA_DIR)/fig5/sweep.tsv        one row per shear run (template): ab alpha
#                                     dt shear_dgamma seed init t_end run_ok, then
#                                     vmanalyze rheology summary=1
#   $(DATA_DIR)/fig5/summary.tsv      dt = 0.02, Delta gamma = 0.01, one row per ab:
#                                     alpha_beta G0 G0_se gamma_c gamma_c_se sigma_max
#                                     sigma_max_se sigma_py sigma_py_se gamma_half
#                                     gamma_half_se gamma_peak gamma_peak_se peaks seeds
#                                     failed not_made rigid
#                                     (recipes/fig5.awk; rigid: sigma_py > 2 standard
#                                     errors, else gamma_c is not drawn)
#   $(DATA_DIR)/fig5/checks.tsv       every (dt, Delta gamma, ab) group, the same columns
#   $(DATA_DIR)/fig5/curves.tsv       panel (a): per ab, the curve averaged over seeds
#                                     with the seeds' min and max (recipes/fig5_curves.awk)
#   $(DATA_DIR)/fig5/values.tsv       key value: the numbers the report quotes
#   $(DATA_DIR)/fig5/snapshot_abX.tsv, centroids_abX.tsv   panels (c-e)
#   $(DATA_DIR)/figS4/snapshot_abX.tsv                     Fig. S4: cells with sigma_xy
#   $(DATA_DIR)/figS4/values.tsv      key value: per snapshot the mean sigma_xy, the
#                                     fraction of cells with sigma_xy > 0, the 99th
#                                     percentile of |sigma_xy| (recipes/figS4_values.awk);
#                                     figS4_p99 over all three is the palette's half-range
#   $(FIG_DIR)/fig5.pdf, .png, $(FIG_DIR)/figS4.pdf, .png
#
# Until the paper-scale runs are made, `make fig5` / `make figS4` at
# SCALE=paper stop with a message: make the data with `make -j2 -k
# fig5-runs`, then `make fig5-data`.
#
# Claims and what we find (paper/src/fig5.md has the numbers, from values.tsv):
#   G0 falls about linearly with ab and vanishes near 1     holds, both steps
#   soft nematic solid: stress ~ 0 up to a finite gamma_c    holds at dt = 0.02
#                                                            (ab 1.2-2.0); at 0.01 the
#                                                            soft range is narrower
#   sigma_max, sigma_py finite, falling with activity        holds; at dt = 0.01 they
#                                                            are 1.6-2x (0.6), 6-7x (1.4)
#                                                            smaller (values.tsv: fig5_ratio_*)
#   sigma_max, sigma_py vanish in the plastic solid          holds from ab = 2.2
#
# Regression tolerance: none (exact), as Fig. 3: the runs are deterministic.

include recipes/sweep.mk

# At SCALE=paper the figures join `make figures` and `make paper` once their
# data exists (so neither starts the paper-scale runs); `make fig5` says
# what to run until then.
FIGURES += $(if $(or $(filter quick,$(SCALE)),$(wildcard $(DATA_DIR)/fig5/summary.tsv)),fig5 figS4)
PAPER_SECTIONS += paper/src/fig5.md
PAPER_VALUES += $(wildcard $(DATA_DIR)/fig5/values.tsv $(DATA_DIR)/figS4/values.tsv)

ifeq ($(SCALE),paper)
  FIG5_N := 1000
  FIG5_T0 := 40000
  FIG5_AB := 0 0.2 0.4 0.6 0.8 1 1.2 1.4 1.6 1.8 2 2.2 2.4
  FIG5_SEEDS := 1 2 3
  FIG5_DGAMMA := 0.01
  FIG5_DGAMMA_HALF := 0.005
  FIG5_EVERY := 100
  FIG5_FRAME := 100
  FIG5_DT2_AB := 0.6 1.4 2.2
  FIG5_HALF_AB := 0.6 1.4
  FIG5_SNAP_AB := 0.6 1.4 2.2
  FIG5_CURVE_AB := 0 0.6 1 1.4 1.8 2.2
  FIG5_G0_TO := 0.05
  FIG5_SMOOTH := 0.025
  # the activities at which recipes/timestep.mk runs seeds 2 and 3 (TS_SEEDS_AB)
  FIG5_TS_SEEDS_AB = $(TS_SEEDS_AB)
else
  FIG5_N := 100
  FIG5_T0 := 1000
  FIG5_AB := 0.6 1.6 2.4
  FIG5_SEEDS := 1
  FIG5_DGAMMA := 0.05
  FIG5_DGAMMA_HALF := 0.025
  FIG5_EVERY := 20
  FIG5_FRAME := 20
  FIG5_DT2_AB := 1.6
  FIG5_HALF_AB := 0.6
  FIG5_SNAP_AB := 0.6 1.6 2.4
  FIG5_CURVE_AB := 0.6 1.6 2.4
  FIG5_G0_TO := 0.15
  FIG5_SMOOTH := 0.05
  FIG5_TS_SEEDS_AB =
endif
FIG5_GMAX := 3
FIG5_SERIES := 10
FIG5_PY := 2.5 3
FIG5_NEAR := 2
FIG5_SNAP_GAMMA := 1
FIG5_DT := 0.02
FIG5_DT2 := 0.01

# ---- steady states: seed 1 is the Fig. 3 run (fig3 at dt = 0.02, fig3c at
# 0.01); seeds 2 and 3 are fig3s / fig3c runs at FIG5_TS_SEEDS_AB, fig5ss
# runs elsewhere.  fig5ss declares every (ab, dt, seed > 1) of the figure;
# fig5-runs makes only those no other sweep provides.
fig5_seeds_gt1 := $(filter-out 1,$(FIG5_SEEDS))
fig5ss_points := $(foreach ab,$(FIG5_AB),$(foreach s,$(fig5_seeds_gt1),ab=$(ab),dt=$(FIG5_DT),seed=$(s))) \
    $(foreach ab,$(FIG5_DT2_AB),$(foreach s,$(fig5_seeds_gt1),ab=$(ab),dt=$(FIG5_DT2),seed=$(s)))
ifneq ($(strip $(fig5ss_points)),)
fig5ss_GRID := $(fig5ss_points)
fig5ss_NAME := ab dt seed
fig5ss_FIXED := N=$(FIG5_N) init=relaxed P0=-0.5 m=-1 $(VM_MODEL) t_end=$(FIG5_T0) \
    frame_every=$(FIG5_FRAME) series_every=$(FIG5_SERIES)
fig5ss_SUMMARY := from=$(FIG5_T0)
fig5ss_TITLE := Fig. 5 steady states (the Fig. 3 protocol) for seeds > 1; N = $(FIG5_N), t_end = $(FIG5_T0)
$(call vm_sweep,fig5ss)
endif

# $(call fig5_ss,AB,DT,SEED): the steady-state run (deferred: the sweeps of
# recipes/timestep.mk are read after this file, so use it in $$ contexts)
fig5_ss = $(strip $(if $(filter 1,$(3)), \
    $(if $(filter $(FIG5_DT),$(2)),$(RUN_DIR)/fig3/ab$(1)_s1.h5,$(RUN_DIR)/fig3c/ab$(1)_s1.h5), \
    $(if $(filter $(1),$(FIG5_TS_SEEDS_AB)), \
      $(if $(filter $(FIG5_DT),$(2)),$(RUN_DIR)/fig3s/ab$(1)_s$(3).h5,$(RUN_DIR)/fig3c/ab$(1)_s$(3).h5), \
      $(RUN_DIR)/fig5ss/ab$(1)_dt$(2)_s$(3).h5)))
# the link a shear run starts from: init/ab<AB>_dt<DT>_s<SEED>.h5
FIG5_INIT_DIR := $(RUN_DIR)/fig5/init
# (no % in the rule's own text: make would put the stem there)
fig5_init_words = $(subst _, ,$(patsubst ab%,%,$(1)))
fig5_init_ss = $(call fig5_ss,$(word 1,$(call fig5_init_words,$(1))),$(patsubst dt%,%,$(word 2,$(call \
    fig5_init_words,$(1)))),$(patsubst s%,%,$(word 3,$(call fig5_init_words,$(1)))))
$(FIG5_INIT_DIR)/%.h5: $$(call fig5_init_ss,$$*)
	@mkdir -p $(@D)
	ln -sfn "$$(realpath --relative-to=$(@D) $<)" $@
.PRECIOUS: $(FIG5_INIT_DIR)/%.h5

# ---- the shear runs (recipes/sweep.mk): one per (ab, dt, Delta gamma, seed)
# t_end = start + (strain / Delta gamma) increments of shear_every
fig5_tend = $(shell awk 'BEGIN { printf "%.10g", $(FIG5_T0) + $(FIG5_GMAX) / $(1) * $(FIG5_EVERY) }')
fig5_point = ab=$(1),dt=$(2),shear_dgamma=$(3),seed=$(4),init=@RUN_DIR@/fig5/init/ab$(1)_dt$(2)_s$(4).h5,t_end=$(call fig5_tend,$(3))
FIG5_TEND := $(call fig5_tend,$(FIG5_DGAMMA))
FIG5_TEND_HALF := $(call fig5_tend,$(FIG5_DGAMMA_HALF))
fig5_GRID := \
    $(foreach ab,$(FIG5_AB),$(foreach s,$(FIG5_SEEDS),ab=$(ab),dt=$(FIG5_DT),shear_dgamma=$(FIG5_DGAMMA),seed=$(s),init=@RUN_DIR@/fig5/init/ab$(ab)_dt$(FIG5_DT)_s$(s).h5,t_end=$(FIG5_TEND))) \
    $(foreach ab,$(FIG5_DT2_AB),$(foreach s,$(FIG5_SEEDS),ab=$(ab),dt=$(FIG5_DT2),shear_dgamma=$(FIG5_DGAMMA),seed=$(s),init=@RUN_DIR@/fig5/init/ab$(ab)_dt$(FIG5_DT2)_s$(s).h5,t_end=$(FIG5_TEND))) \
    $(foreach ab,$(FIG5_HALF_AB),$(foreach s,$(FIG5_SEEDS),ab=$(ab),dt=$(FIG5_DT),shear_dgamma=$(FIG5_DGAMMA_HALF),seed=$(s),init=@RUN_DIR@/fig5/init/ab$(ab)_dt$(FIG5_DT)_s$(s).h5,t_end=$(FIG5_TEND_HALF)))
fig5_NAME := ab dt shear_dgamma seed
fig5_FIXED := P0=-0.5 m=-1 $(VM_MODEL) shear_every=$(FIG5_EVERY) \
    frame_every=$(FIG5_FRAME) series_every=$(FIG5_SERIES)
fig5_ANALYSIS := rheology
fig5_SUMMARY := summary=1 g0_to=$(FIG5_G0_TO) smooth=$(FIG5_SMOOTH) py_from=$(word 1,$(FIG5_PY)) \
    py_to=$(word 2,$(FIG5_PY)) near=$(FIG5_NEAR)
fig5_TITLE := Fig. 5: quasi-static shear from the steady state (t = $(FIG5_T0)) to strain $(FIG5_GMAX), shear_every = $(FIG5_EVERY); N = $(FIG5_N)
fig5_DIR := $(RUN_DIR)/fig5
FIG5_D := $(DATA_DIR)/fig5
FIGS4_D := $(DATA_DIR)/figS4
fig5_TSV := $(FIG5_D)/sweep.tsv
$(call vm_sweep,fig5)

# the shear run of (AB, DT, DGAMMA, SEED)
fig5_run = $(fig5_DIR)/ab$(1)_dt$(2)_shear_dgamma$(3)_s$(4).h5

# ---- fig5-runs: in the order a later session should make them (make -j2 -k):
# seed 1 at dt = 0.02 (its steady states exist: the Fig. 3 runs), the
# snapshot activities first; then the steady states and shear runs of seeds
# 2 and 3; then dt = 0.01; then the Delta gamma check.
fig5_runs_main = $(foreach s,$(FIG5_SEEDS),$(foreach ab,$(FIG5_SNAP_AB) $(filter-out $(FIG5_SNAP_AB),$(FIG5_AB)),$(call fig5_run,$(ab),$(FIG5_DT),$(FIG5_DGAMMA),$(s))))
fig5_runs_dt2 = $(foreach s,$(FIG5_SEEDS),$(foreach ab,$(FIG5_DT2_AB),$(call fig5_run,$(ab),$(FIG5_DT2),$(FIG5_DGAMMA),$(s))))
fig5_runs_half = $(foreach s,$(FIG5_SEEDS),$(foreach ab,$(FIG5_HALF_AB),$(call fig5_run,$(ab),$(FIG5_DT),$(FIG5_DGAMMA_HALF),$(s))))
# the steady states that only fig5ss makes (deferred: see fig5_ss)
fig5_ss_own = $(filter $(RUN_DIR)/fig5ss/%,$(foreach s,$(fig5_seeds_gt1),$(foreach ab,$(FIG5_AB),$(call fig5_ss,$(ab),$(FIG5_DT),$(s))) \
    $(foreach ab,$(FIG5_DT2_AB),$(call fig5_ss,$(ab),$(FIG5_DT2),$(s)))))
fig5_ss_other = $(filter-out $(RUN_DIR)/fig5ss/%,$(foreach s,$(FIG5_SEEDS),$(foreach ab,$(FIG5_AB),$(call fig5_ss,$(ab),$(FIG5_DT),$(s))) \
    $(foreach ab,$(FIG5_DT2_AB),$(call fig5_ss,$(ab),$(FIG5_DT2),$(s)))))
.PHONY: fig5-runs print-fig5-cost print-fig5-runs
fig5-runs: $$(fig5_runs_main) $$(fig5_runs_dt2) $$(fig5_runs_half)
print-fig5-runs:
	@printf '%s\n' $(fig5_runs_main) $(fig5_runs_dt2) $(fig5_runs_half)
# minutes of one core per run (header: ~3 min per 2e6 steps at N = 1000)
print-fig5-cost:
	@awk -v main=$(words $(fig5_runs_main)) -v dt2=$(words $(fig5_runs_dt2)) -v half=$(words $(fig5_runs_half)) \
	  -v ss2=$(words $(filter %_dt$(FIG5_DT)_s2.h5 %_dt$(FIG5_DT)_s3.h5,$(fig5_ss_own))) \
	  -v ss1=$(words $(filter %_dt$(FIG5_DT2)_s2.h5 %_dt$(FIG5_DT2)_s3.h5,$(fig5_ss_own))) \
	  -v steps=$$(awk 'BEGIN { print $(FIG5_GMAX) / $(FIG5_DGAMMA) * $(FIG5_EVERY) / $(FIG5_DT) }') \
	  -v ss_steps=$$(awk 'BEGIN { print $(FIG5_T0) / $(FIG5_DT) }') \
	  'BEGIN { m = 3.0 / 2e6; \
	    printf "shear runs: %d at dt = $(FIG5_DT), %d at dt = $(FIG5_DT2), %d with Delta gamma halved\n", main, dt2, half; \
	    printf "steady states of fig5ss (the others exist in fig3, fig3s, fig3c): %d at dt = $(FIG5_DT), %d at dt = $(FIG5_DT2)\n", ss2, ss1; \
	    t = m * (main * steps + dt2 * 2 * steps + half * 2 * steps + ss2 * ss_steps + ss1 * 2 * ss_steps); \
	    printf "about %.0f core-minutes (%.1f core-hours) at N = $(FIG5_N) (3 min per 2e6 steps)\n", t, t / 60 }'
	@echo 'steady states made by other sweeps (make them first if missing): $(words $(fig5_ss_other))'

# ---- analysis: the TSVs behind the figures (committed at SCALE=paper)
FIG5_SNAP_FRAME := $(shell awk 'BEGIN { printf "%d", $(FIG5_SNAP_GAMMA) / $(FIG5_DGAMMA) * $(FIG5_EVERY) / $(FIG5_FRAME) + 0.5 }')
fig5_snap_run = $(call fig5_run,$(1),$(FIG5_DT),$(FIG5_DGAMMA),1)
FIG5_SNAPS := $(foreach ab,$(FIG5_SNAP_AB),$(FIG5_D)/snapshot_ab$(ab).tsv)
FIG5_CENTS := $(foreach ab,$(FIG5_SNAP_AB),$(FIG5_D)/centroids_ab$(ab).tsv)
FIGS4_SNAPS := $(foreach ab,$(FIG5_SNAP_AB),$(FIGS4_D)/snapshot_ab$(ab).tsv)
fig5_DATA := $(fig5_TSV) $(FIG5_D)/summary.tsv $(FIG5_D)/checks.tsv $(FIG5_D)/curves.tsv \
    $(FIG5_D)/values.tsv $(FIG5_SNAPS) $(FIG5_CENTS)
figS4_DATA := $(FIGS4_SNAPS) $(FIGS4_D)/values.tsv
fig5_TOL :=
figS4_TOL :=

FIG5_PROV = echo '\# protocol: N = $(FIG5_N); steady state t = $(FIG5_T0) (Fig. 3 protocol); Delta gamma = $(FIG5_DGAMMA) (check: $(FIG5_DGAMMA_HALF) at ab = $(FIG5_HALF_AB)) every $(FIG5_EVERY) to strain $(FIG5_GMAX); dt = $(FIG5_DT) (and $(FIG5_DT2) at ab = $(FIG5_DT2_AB)); seeds $(FIG5_SEEDS)' \
    && echo '\# numbers: G0 over gamma in [0, $(FIG5_G0_TO)], running mean +-$(FIG5_SMOOTH), sigma_py over [$(word 1,$(FIG5_PY)), $(word 2,$(FIG5_PY))], gamma_c within $(FIG5_NEAR) noise of sigma_max (vmanalyze rheology --help); _se: standard error over the seeds'

$(FIG5_D)/summary.tsv: $(call vm_data_deps,$(FIG5_D)/summary.tsv,$(fig5_TSV) recipes/fig5.awk)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 5(b): shear numbers per ab at dt = $(FIG5_DT) and Delta gamma = $(FIG5_DGAMMA); mean and standard error over the seeds,recipes/fig5.mk) \
	  && $(FIG5_PROV) && awk -v dt=$(FIG5_DT) -v dgamma=$(FIG5_DGAMMA) -f recipes/fig5.awk $(fig5_TSV); } > $@.tmp
	mv $@.tmp $@
$(FIG5_D)/checks.tsv: $(call vm_data_deps,$(FIG5_D)/checks.tsv,$(fig5_TSV) recipes/fig5.awk)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 5 checks: every (dt; Delta gamma; ab) group; mean and standard error over the seeds,recipes/fig5.mk) \
	  && $(FIG5_PROV) && awk -f recipes/fig5.awk $(fig5_TSV); } > $@.tmp
	mv $@.tmp $@
$(FIG5_D)/values.tsv: $(call vm_data_deps,$(FIG5_D)/values.tsv,$(FIG5_D)/checks.tsv recipes/fig5_values.awk)
	{ $(call vm_provenance,Fig. 5: numbers quoted by the report (recipes/fig5_values.awk),recipes/fig5.mk) \
	  && awk -v dt=$(FIG5_DT) -v dt2=$(FIG5_DT2) -v dgamma=$(FIG5_DGAMMA) -v half=$(FIG5_DGAMMA_HALF) \
	     -f recipes/fig5_values.awk $(FIG5_D)/checks.tsv; } > $@.tmp
	mv $@.tmp $@

# curves.tsv: per ab of FIG5_CURVE_AB, the seeds' curves (vmanalyze rheology)
# pooled increment by increment
fig5_curve_runs = $(foreach ab,$(FIG5_CURVE_AB),$(foreach s,$(FIG5_SEEDS),$(call fig5_run,$(ab),$(FIG5_DT),$(FIG5_DGAMMA),$(s))))
$(FIG5_D)/curves.tsv: $(call vm_data_deps,$(FIG5_D)/curves.tsv,$(foreach r,$(fig5_curve_runs),$(call vm_sw_made,$(r))) recipes/fig5_curves.awk $(VMANALYZE))
	@mkdir -p $(@D)
	@set -e; t=$$(mktemp -d); \
	for ab in $(FIG5_CURVE_AB); do for s in $(FIG5_SEEDS); do \
	  r=$(fig5_DIR)/ab$${ab}_dt$(FIG5_DT)_shear_dgamma$(FIG5_DGAMMA)_s$$s.h5; \
	  if [ -f $$r ]; then $(VMANALYZE) rheology $$r $(filter-out summary=1,$(fig5_SUMMARY)) > $$t/ab$${ab}_s$$s.tsv; fi; \
	done; done; \
	{ $(call vm_provenance,Fig. 5(a): <sigma_xy> at the end of each increment; mean and min / max over the seeds; dt = $(FIG5_DT); Delta gamma = $(FIG5_DGAMMA),recipes/fig5.mk) \
	  && $(FIG5_PROV) && awk -f recipes/fig5_curves.awk $$(for ab in $(FIG5_CURVE_AB); do for s in $(FIG5_SEEDS); do \
	       f=$$t/ab$${ab}_s$$s.tsv; [ -f $$f ] && echo ab=$$ab $$f; done; done); } > $@.tmp; \
	rm -rf $$t; mv $@.tmp $@

# snapshots: the frame at strain FIG5_SNAP_GAMMA of seed 1
$(FIG5_SNAPS): $(FIG5_D)/snapshot_ab%.tsv: $$(call vm_data_deps,$$@,$$(call fig5_snap_run,$$*) $(BIN)/vmanalyze)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 5(c-e): cells at strain $(FIG5_SNAP_GAMMA) under shear at ab = $*; seed 1; dt = $(FIG5_DT),recipes/fig5.mk) \
	  && $(BIN)/vmanalyze snapshot $(call fig5_snap_run,$*) frame=$(FIG5_SNAP_FRAME); } > $@.tmp
	mv $@.tmp $@
$(FIG5_CENTS): $(FIG5_D)/centroids_ab%.tsv: $$(call vm_data_deps,$$@,$$(call fig5_snap_run,$$*) $(BIN)/vmanalyze)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 5(c-e): centroids and directors at strain $(FIG5_SNAP_GAMMA) under shear at ab = $*; seed 1; dt = $(FIG5_DT),recipes/fig5.mk) \
	  && $(BIN)/vmanalyze snapshot $(call fig5_snap_run,$*) frame=$(FIG5_SNAP_FRAME) centroids=1; } > $@.tmp
	mv $@.tmp $@
$(FIGS4_SNAPS): $(FIGS4_D)/snapshot_ab%.tsv: $$(call vm_data_deps,$$@,$$(call fig5_snap_run,$$*) $(BIN)/vmanalyze)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. S4: cells and their total shear stress sigma_xy at strain $(FIG5_SNAP_GAMMA) at ab = $*; seed 1; dt = $(FIG5_DT),recipes/fig5.mk) \
	  && $(BIN)/vmanalyze snapshot $(call fig5_snap_run,$*) frame=$(FIG5_SNAP_FRAME) cols=sigma_xy; } > $@.tmp
	mv $@.tmp $@

$(FIGS4_D)/values.tsv: $(call vm_data_deps,$(FIGS4_D)/values.tsv,$(FIGS4_SNAPS) recipes/figS4_values.awk)
	{ $(call vm_provenance,Fig. S4: numbers quoted by the report and the palette range (recipes/figS4_values.awk),recipes/fig5.mk) \
	  && awk -f recipes/figS4_values.awk $(FIGS4_SNAPS); } > $@.tmp
	mv $@.tmp $@

# ---- fig5-partial-data: the TSVs of Figs. 5 and S4 again from the runs made
# so far (a sweep finished over several sessions): the sweep's partial TSV
# (rows of runs not made have run_ok = -1, and the summaries count them as
# not_made), then every other TSV with the missing runs taken as they are,
# so that nothing is simulated.  Replaces the committed data/fig5, data/figS4.
fig5_all_runs = $(fig5_runs_main) $(fig5_runs_dt2) $(fig5_runs_half)
.PHONY: fig5-partial-data
fig5-partial-data:
	rm -f $(filter-out $(fig5_TSV),$(fig5_DATA)) $(figS4_DATA)
	$(MAKE) --no-print-directory fig5-partial
	$(MAKE) --no-print-directory -o $(fig5_TSV) $(foreach r,$(filter-out $(wildcard $(fig5_all_runs)),$(fig5_all_runs)),-o $(r) -o $(r).failed) \
	    fig5-data figS4-data

# ---- the figures; at SCALE=paper only from data that exists
fig5_missing = $(if $(filter paper,$(SCALE)),$(filter-out $(wildcard $(1)),$(1)))
.PHONY: fig5 figS4 fig5-data figS4-data
fig5-data: $(fig5_DATA)
figS4-data: $(figS4_DATA)
fig5_guard = $(if $(and $(call fig5_missing,$($(1)_DATA)),$(filter-out 1,$(FORCE))),echo '$(1): the \
    paper-scale data is not made yet ($(words $(call fig5_missing,$($(1)_DATA))) files missing; first \
    $(firstword $(call fig5_missing,$($(1)_DATA)))): make -j2 -k fig5-runs; then make $(1)-data \
    (cost: make print-fig5-cost)' >&2; exit 2,true)
# the plots by a sub-make, after the guard, so that a missing paper-scale
# TSV never starts its runs from here
fig5:
	@$(call fig5_guard,fig5)
	@$(MAKE) --no-print-directory $(FIG_DIR)/fig5.pdf $(FIG_DIR)/fig5.png
figS4:
	@$(call fig5_guard,figS4)
	@$(MAKE) --no-print-directory $(FIG_DIR)/figS4.pdf $(FIG_DIR)/figS4.png

FIG5_PLOT_DEPS := $(FIG5_D)/summary.tsv $(FIG5_D)/checks.tsv $(FIG5_D)/curves.tsv $(FIG5_SNAPS) $(FIG5_CENTS) \
    recipes/fig5.gp recipes/style.gp
$(FIG_DIR)/fig5.pdf: $(FIG5_PLOT_DEPS)
	$(call vm_plot,recipes/fig5.gp,$(basename $@),pdf,$(FIG5_D))
$(FIG_DIR)/fig5.png: $(FIG5_PLOT_DEPS)
	$(call vm_plot,recipes/fig5.gp,$(basename $@),png,$(FIG5_D))
FIGS4_PLOT_DEPS := $(FIGS4_SNAPS) $(FIGS4_D)/values.tsv recipes/figS4.gp recipes/style.gp
$(FIG_DIR)/figS4.pdf: $(FIGS4_PLOT_DEPS)
	$(call vm_plot,recipes/figS4.gp,$(basename $@),pdf,$(FIGS4_D))
$(FIG_DIR)/figS4.png: $(FIGS4_PLOT_DEPS)
	$(call vm_plot,recipes/figS4.gp,$(basename $@),png,$(FIGS4_D))
