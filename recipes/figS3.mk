# recipes/figS3.mk - Figure S3: the radius of the stress average that Q
# aligns with (paper: Appendix "Effect of the alignment radius").
#
# Panels
#   (a) the last frame at ab = 2 and 2.4 for n = 0, 1, 2, 3: cells shaded by
#       q_J, directors as sticks (as Fig. 3(a))
#   (b-d) q, k_T1 and <v> against ab for each n, with Fig. 3's neighbour
#       average (J and its edge neighbours) as the reference curve
#   (e) n = 0: G0, gamma_c, sigma_max and sigma_py against ab under the
#       shear protocol of Fig. 5, with Fig. 5's values (neighbour average)
#   (f, g) C_Q(R) for each n at ab = 2 and 2.4
#
# Protocol: the Fig. 3 tissue (P0 = -0.5, m = -1, alpha = beta = -sqrt(ab),
#   Kp = 0.1, T2 at t2_area = 1e-3: VM_MODEL, from the relaxed tissue of the
#   seed), with the elastic shear stress of Eq. (5) averaged over the cells
#   whose centroids lie within n R0 of J's, R0 = 1.075 (vmsim
#   align=radius:n; the sweep key align_n=n, recipes/sweep_expand.awk).
#   n = 0 is J alone.  The average is area-weighted, as the neighbour
#   average (vmsim align_weight=area).  The steady state is taken over the
#   window of Fig. 3 ([2e4, 4e4]), <v> from displacements over tau = 100
#   (velocities=frames), as Fig. 3.
#   Time step: dt = 0.02, the paper's; every n again at dt = 0.01 at ab =
#   2 and 2.4, where the report's "Time step" section finds dt = 0.02 not
#   converged, so the claims are checked at both steps there.
#   Shear (e): the Fig. 5 protocol exactly (its Delta gamma, shear_every,
#   strain range and rheology keys, read from recipes/fig5.mk), from the
#   n = 0 steady states of seeds 1, 2 and 3 (mean and standard error over
#   the seeds, recipes/fig5.awk), dt = 0.02.
#   C_Q(R) (f, g): vmanalyze corr over the window, bins of width 1 to half
#   the box; l_Q its first zero (vmanalyze corr --help).
#   SCALE=paper: N = 1000, t_end = 4e4, frames every 100; ab = 0, 0.4, 0.8,
#                then 1.2 to 2 in steps of 0.2 (the soft solid, where
#                gamma_c is judged, and the onset of flow), 2.4 and 2.8, for
#                n = 0..3; shear at the same ab up to 2.4.  93 runs (40 +
#                8 at dt = 0.01 + 18 steady states of seeds 2, 3 + 27 shear
#                runs), about 8 core-hours (make print-figS3-cost).  The
#                paper gives no grid.
#   SCALE=quick: N = 100, t_end = 1000, frames every 20, window [500, 1000],
#                tau = 20; ab = 0.6, 1.6, 2.4 for n = 0..3, snapshots at
#                1.6 and 2.4, dt = 0.01 at 2.4; shear at 0.6 and 1.6,
#                seed 1 (the Fig. 5 quick protocol).  18 runs, a minute.
#   Rows are kept (recipes/sweep.mk, "Kept rows") in DATA_DIR/figS3/runs
#   and runs_shear, so the sweeps resume on any machine; the snapshots and
#   C_Q files are made with the rows (figS3-runs) and committed beside them.
#
# The paper's claims checked (recipes/figS3.awk, DATA_DIR/figS3/summary.tsv;
# paper/src/figS3.md):
#   - n = 0: no long-range nematic order (the first zero l_Q of C_Q and its
#     far tail against n >= 1 at ab = 2 and 2.4; q, the mean of the cells'
#     q_J, is local order and is reported beside them);
#   - n >= 1 at ab = 2: correlations across the system whatever n (the far
#     tail of C_Q for every n >= 1); at ab = 2.4, l_Q growing with n;
#   - n = 0: gamma_c << 1 and independent of ab in the soft solid (the n = 0
#     gamma_c over the rigid soft-solid activities against Fig. 5's);
#   - n = 1-3 change q and k_T1 little (their largest spread over n = 1..3
#     at each ab above 1, against the neighbour average of Fig. 3);
#   - <v> grows with n in the plastic solid (at each ab where the runs of
#     n = 1..3 are all plastic: does <v> rise from n to n + 1, and by more
#     than the standard errors).
#
# Outputs: DATA_DIR/figS3/sweep.tsv (the steady states: align_n ab dt seed
#   alpha run_ok, the summary columns), shear.tsv (the n = 0 shear runs,
#   vmanalyze rheology summary=1), shear_summary.tsv (per ab, recipes/fig5.awk),
#   snapshot_nN_abX.tsv, centroids_nN_abX.tsv, corr_nN_abX_dtD.tsv,
#   summary.tsv; FIG_DIR/figS3.pdf, .png.  At SCALE=paper before the runs
#   are made the figure is a page that says so.
# Regression tolerance: none (exact), as Fig. 3.

include recipes/sweep.mk

# the shear protocol is Fig. 5's: recipes/fig5.mk is read first (the
# Makefile reads recipes/*.mk in name order)
ifeq ($(fig5_SUMMARY),)
  $(error recipes/figS3.mk needs recipes/fig5.mk read first (its shear protocol))
endif

FIGURES += figS3
PAPER_SECTIONS += paper/src/figS3.md

ifeq ($(SCALE),paper)
  FS3_N := 1000
  FS3_TEND := 40000
  FS3_FRAME := 100
  FS3_FROM := 20000
  FS3_TAU := 100
  FS3_AB := 0 0.4 0.8 1.2 1.4 1.6 1.8 2 2.4 2.8
  FS3_SNAP_AB := 2 2.4
  FS3_DT2_AB := 2 2.4
  FS3_SHEAR_AB := 0 0.4 0.8 1.2 1.4 1.6 1.8 2 2.4
else
  FS3_N := 100
  FS3_TEND := 1000
  FS3_FRAME := 20
  FS3_FROM := 500
  FS3_TAU := 20
  FS3_AB := 0.6 1.6 2.4
  FS3_SNAP_AB := 1.6 2.4
  FS3_DT2_AB := 2.4
  FS3_SHEAR_AB := 0.6 1.6
endif
FS3_NS := 0 1 2 3
FS3_DT := 0.02
FS3_DT2 := 0.01
FS3_SEEDS := $(FIG5_SEEDS)
FS3_V_MIN := $(VM_V_MIN)
FS3_Q_MIN := $(VM_Q_MIN)
FS3_KT1_MIN := $(VM_KT1_MIN)
FS3_D := $(DATA_DIR)/figS3
# the shear starts where the steady state ends, and from a seed-1 run of the
# grid; the snapshot and dt = 0.01 activities are grid points
ifneq ($(FS3_TEND),$(FIG5_T0))
  $(error recipes/figS3.mk: the steady state ends at $(FS3_TEND) but Fig. 5's shear starts at $(FIG5_T0))
endif
ifneq ($(filter-out $(FS3_AB),$(FS3_SHEAR_AB) $(FS3_SNAP_AB)),)
  $(error recipes/figS3.mk: FS3_SHEAR_AB and FS3_SNAP_AB must be in FS3_AB)
endif
ifneq ($(filter-out $(FS3_SNAP_AB),$(FS3_DT2_AB)),)
  $(error recipes/figS3.mk: FS3_DT2_AB must be in FS3_SNAP_AB (panels f, g draw both steps))
endif

# ---- the steady states: n x ab at dt = 0.02, n x FS3_DT2_AB at dt = 0.01
# (seed 1), and the n = 0 steady states of the other seeds for the shear
fs3_pt = align_n=$(1),ab=$(2),dt=$(3),seed=$(4)
figS3_GRID := $(foreach n,$(FS3_NS),$(foreach ab,$(FS3_AB),$(call fs3_pt,$(n),$(ab),$(FS3_DT),1))) \
    $(foreach n,$(FS3_NS),$(foreach ab,$(FS3_DT2_AB),$(call fs3_pt,$(n),$(ab),$(FS3_DT2),1))) \
    $(foreach s,$(filter-out 1,$(FS3_SEEDS)),$(foreach ab,$(FS3_SHEAR_AB),$(call fs3_pt,0,$(ab),$(FS3_DT),$(s))))
figS3_NAME := align_n ab dt seed
figS3_FIXED := N=$(FS3_N) init=relaxed P0=-0.5 m=-1 $(VM_MODEL) \
    t_end=$(FS3_TEND) frame_every=$(FS3_FRAME) series_every=10
figS3_SUMMARY := from=$(FS3_FROM) tau=$(FS3_TAU) velocities=frames
figS3_COLUMNS := q q_se s s_se v v_se N_T1 k_T1 k_T1_se cells_end twisted from to tau N
figS3_TITLE := Fig. S3(b-d): alignment with the stress averaged over a disk of radius n R0 (align_n = n); P0 = -0.5, alpha = beta = -sqrt(ab), N = $(FS3_N); window [$(FS3_FROM), $(FS3_TEND)]
figS3_DIR := $(RUN_DIR)/figS3
figS3_TSV := $(FS3_D)/sweep.tsv
figS3_KEEP_DIR := $(FS3_D)/runs
$(call vm_sweep,figS3)

# the steady-state run of (n, ab, dt, seed)
fs3_run = $(figS3_DIR)/n$(1)_ab$(2)_dt$(3)_s$(4).h5

# ---- (e) the shear runs of n = 0 (Fig. 5's protocol, from those steady states)
figS3sh_GRID := $(foreach s,$(FS3_SEEDS),$(foreach ab,$(FS3_SHEAR_AB),ab=$(ab),dt=$(FS3_DT),shear_dgamma=$(FIG5_DGAMMA),seed=$(s),init=$(subst \
    $(RUN_DIR),@RUN_DIR@,$(call fs3_run,0,$(ab),$(FS3_DT),$(s))),t_end=$(FIG5_TEND)))
figS3sh_NAME := ab dt shear_dgamma seed
figS3sh_FIXED := align_n=0 $(fig5_FIXED)
figS3sh_ANALYSIS := rheology
figS3sh_SUMMARY := $(fig5_SUMMARY)
figS3sh_TITLE := Fig. S3(e): the shear protocol of Fig. 5 with n = 0 (each cell aligns with its own stress); N = $(FS3_N)
figS3sh_DIR := $(RUN_DIR)/figS3sh
figS3sh_TSV := $(FS3_D)/shear.tsv
figS3sh_KEEP_DIR := $(FS3_D)/runs_shear
$(call vm_sweep,figS3sh)

# ---- per-run files of the snapshot activities, committed beside the rows:
# the figure needs frames and pair correlations that a summary row cannot
# hold, and the runs themselves do not outlive a session
fs3_snap_stems := $(foreach n,$(FS3_NS),$(foreach ab,$(FS3_SNAP_AB),n$(n)_ab$(ab)))
FS3_SNAPS := $(fs3_snap_stems:%=$(FS3_D)/snapshot_%.tsv)
FS3_CENTS := $(fs3_snap_stems:%=$(FS3_D)/centroids_%.tsv)
fs3_corr_stems := $(foreach n,$(FS3_NS),$(foreach ab,$(FS3_SNAP_AB),n$(n)_ab$(ab)_dt$(FS3_DT))) \
    $(foreach n,$(FS3_NS),$(foreach ab,$(FS3_DT2_AB),n$(n)_ab$(ab)_dt$(FS3_DT2)))
FS3_CORR := $(fs3_corr_stems:%=$(FS3_D)/corr_%.tsv)
# Their recipes, shared by their rules and by the run's own recipe
# (figS3_AFTER_RUN: written as soon as the run ends, as its row is;
# recipes/sweep.mk), as shell text for a shell under set -e:
# $(call fs3_snap_sh,nN_abX,OUT,KEYS) (KEYS: centroids=1 for the
# centroids), $(call fs3_corr_sh,nN_abX_dtD,OUT)
fs3_snap_run = $(figS3_DIR)/$(1)_dt$(FS3_DT)_s1.h5
fs3_snap_sh = $(call vm_if_failed,$(call fs3_snap_run,$(1)),$(2),echo "vmanalyze snapshot $(call fs3_snap_run,$(1)) frame=-1$(if $(3), $(3)) > $(2)"; \
    { $(call vm_provenance,Fig. S3(a): $(if $(3),centroids and directors,cells) of the last frame of $(1) (align_n and ab); seed 1; dt = $(FS3_DT),recipes/figS3.mk,$(2)); \
      $(VMANALYZE) snapshot $(call fs3_snap_run,$(1)) frame=-1$(if $(3), $(3)); } > $(2).$$$$.tmp; mv $(2).$$$$.tmp $(2))
fs3_corr_sh = $(call vm_if_failed,$(figS3_DIR)/$(1)_s1.h5,$(2),echo "vmanalyze corr $(figS3_DIR)/$(1)_s1.h5 from=$(FS3_FROM) velocities=frames > $(2)"; \
    { $(call vm_provenance,Fig. S3(f; g): velocity and nematic correlations of $(1) (align_n; ab; dt) over the window from t = $(FS3_FROM); seed 1,recipes/figS3.mk,$(2)); \
      $(VMANALYZE) corr $(figS3_DIR)/$(1)_s1.h5 from=$(FS3_FROM) velocities=frames; } > $(2).$$$$.tmp; mv $(2).$$$$.tmp $(2))
# the per-run files of the sweep's run STEM (nN_abX_dtD_sS), and their recipes
fs3_run_files = $(if $(filter $(1),$(fs3_snap_stems:%=%_dt$(FS3_DT)_s1)),$(FS3_D)/snapshot_$(patsubst %_dt$(FS3_DT)_s1,%,$(1)).tsv \
    $(FS3_D)/centroids_$(patsubst %_dt$(FS3_DT)_s1,%,$(1)).tsv) $(if $(filter $(1),$(fs3_corr_stems:%=%_s1)),$(FS3_D)/corr_$(patsubst %_s1,%,$(1)).tsv)
fs3_file_sh = $(if $(filter $(FS3_D)/snapshot_%,$(1)),$(call fs3_snap_sh,$(patsubst $(FS3_D)/snapshot_%.tsv,%,$(1)),$(1)),$(if \
    $(filter $(FS3_D)/centroids_%,$(1)),$(call fs3_snap_sh,$(patsubst $(FS3_D)/centroids_%.tsv,%,$(1)),$(1),centroids=1),$(call \
    fs3_corr_sh,$(patsubst $(FS3_D)/corr_%.tsv,%,$(1)),$(1))))
figS3_AFTER_RUN = $(if $(strip $(call fs3_run_files,$(2))),@set -e; mkdir -p $(FS3_D); \
    $(foreach f,$(call fs3_run_files,$(2)),$(call fs3_file_sh,$(f),$(1));))
# a stale kept row's files are remade with it
fs3_stale_force = $(if $(filter $(1),$(figS3_STALE)),vm-force)
# snapshot_nN_abX.tsv, centroids_nN_abX.tsv: the last frame of seed 1 at dt = 0.02
$(FS3_SNAPS): $(FS3_D)/snapshot_%.tsv: $$(call vm_data_deps,$$@,$$(call vm_sw_made,$$(call fs3_snap_run,$$*)) $(VMANALYZE)) \
    $$(call fs3_stale_force,$$*_dt$(FS3_DT)_s1)
	@mkdir -p $(@D)
	@if $(vm_up_to_date); then :; else set -e; $(call fs3_snap_sh,$*,$@); fi
$(FS3_CENTS): $(FS3_D)/centroids_%.tsv: $$(call vm_data_deps,$$@,$$(call vm_sw_made,$$(call fs3_snap_run,$$*)) $(VMANALYZE)) \
    $$(call fs3_stale_force,$$*_dt$(FS3_DT)_s1)
	@mkdir -p $(@D)
	@if $(vm_up_to_date); then :; else set -e; $(call fs3_snap_sh,$*,$@,centroids=1); fi
# corr_nN_abX_dtD.tsv: C_v and C_Q over the window (f, g), seed 1
$(FS3_CORR): $(FS3_D)/corr_%.tsv: $$(call vm_data_deps,$$@,$$(call vm_sw_made,$(figS3_DIR)/$$*_s1.h5) $(VMANALYZE)) \
    $$(call fs3_stale_force,$$*_s1)
	@mkdir -p $(@D)
	@if $(vm_up_to_date); then :; else set -e; $(call fs3_corr_sh,$*,$@); fi

.PHONY: print-figS3-cost
# figS3-runs (recipes/sweep.mk: the steady states' rows) also makes their
# per-run files and the shear runs' rows, so that once it is done the runs
# can be thrown away
figS3-runs: $(FS3_SNAPS) $(FS3_CENTS) $(FS3_CORR) figS3sh-runs
# minutes of one core per run of 2e6 steps at N = 1000 (t = 4e4 at dt =
# 0.02), by n: the disk search grows with the disk (measured 2026-12-21,
# build 6eebe6b, a quiet core: 46, 144, 242 and 444 us/step); a run at dt
# = 0.01 takes twice the steps, a shear run (Fig. 5's) r times a steady state
FS3_MIN_PER_RUN := 1.5 5 8 15
print-figS3-cost:
	@printf '%s\n' $(notdir $(figS3_RUNS)) | awk -v cost='$(FS3_MIN_PER_RUN)' -v sh=$(words $(figS3sh_RUNS)) \
	  -v todo='$(figS3_TODO) + $(figS3sh_TODO)' \
	  -v r=$$(awk 'BEGIN { print ($(FIG5_TEND) - $(FIG5_T0)) / $(FIG5_T0) }') \
	  'BEGIN { split(cost, c, " ") } \
	   { n = $$0; sub(/^n/, "", n); sub(/_.*/, "", n); dt = $$0; sub(/.*_dt/, "", dt); sub(/_s.*/, "", dt); \
	     t += c[n + 1] * 0.02 / dt; runs++; if (dt + 0 == 0.02) ss++; else ss2++ } \
	   END { t += r * c[1] * sh; \
	     printf "figS3 (SCALE=$(SCALE)): %d steady states at dt = $(FS3_DT), %d at $(FS3_DT2), %d shear runs (%s still to make); about %.1f core-hours at paper scale (make -j2 -k figS3-runs)\n", ss, ss2, sh, todo, t / 60 }'

# ---- analysis
$(FS3_D)/shear_summary.tsv: $(call vm_data_deps,$(FS3_D)/shear_summary.tsv,$(figS3sh_TSV) recipes/fig5.awk)
	{ $(call vm_provenance,Fig. S3(e): shear numbers per ab for n = 0 (recipes/fig5.awk; mean and standard error over the seeds $(FS3_SEEDS)),recipes/figS3.mk) \
	  && awk -v dt=$(FS3_DT) -v dgamma=$(FIG5_DGAMMA) -f recipes/fig5.awk $(figS3sh_TSV); } > $@.tmp
	mv $@.tmp $@
FS3_REF := $(DATA_DIR)/fig3/sweep.tsv $(DATA_DIR)/fig5/summary.tsv
$(FS3_D)/summary.tsv: $(call vm_data_deps,$(FS3_D)/summary.tsv,$(figS3_TSV) $(FS3_D)/shear_summary.tsv $(FS3_CORR) $(FS3_REF) recipes/figS3.awk)
	{ $(call vm_provenance,Fig. S3: numbers for the report (recipes/figS3.awk; plastic: q >= $(FS3_Q_MIN); v >= $(FS3_V_MIN); k_T1 >= $(FS3_KT1_MIN)),recipes/figS3.mk) \
	  && awk -v dt=$(FS3_DT) -v q_min=$(FS3_Q_MIN) -v v_min=$(FS3_V_MIN) -v kT1_min=$(FS3_KT1_MIN) \
	       -f recipes/figS3.awk part=sweep $(figS3_TSV) part=shear $(FS3_D)/shear_summary.tsv \
	       part=ref3 $(DATA_DIR)/fig3/sweep.tsv part=ref5 $(DATA_DIR)/fig5/summary.tsv \
	       $(foreach c,$(fs3_corr_stems),corr=$(c) $(FS3_D)/corr_$(c).tsv) | LC_ALL=C sort; } > $@.tmp
	mv $@.tmp $@

figS3_DATA := $(figS3_TSV) $(figS3sh_TSV) $(FS3_D)/shear_summary.tsv $(FS3_SNAPS) $(FS3_CENTS) $(FS3_CORR) $(FS3_D)/summary.tsv
figS3_TOL :=
.PHONY: figS3 figS3-data
figS3-data: $(figS3_DATA)
figS3: $(FIG_DIR)/figS3.pdf $(FIG_DIR)/figS3.png

# at SCALE=paper the figure waits for its runs (the TSVs, committed); until
# then `make figures` and `make paper` draw a page that says so, and the
# report's section quotes no number
FS3_PENDING := $(if $(filter paper,$(SCALE)),$(if $(wildcard $(FS3_D)/summary.tsv),,1))
ifeq ($(FS3_PENDING),1)
$(FIG_DIR)/figS3.pdf $(FIG_DIR)/figS3.png: $(FIG_DIR)/figS3.%: recipes/fig6_pending.gp
	$(call vm_pending_page,figS3)
else
PAPER_VALUES += $(FS3_D)/summary.tsv
$(FIG_DIR)/figS3.pdf $(FIG_DIR)/figS3.png: $(FIG_DIR)/figS3.%: $(figS3_DATA) $(FS3_REF) recipes/figS3.gp recipes/style.gp
	$(call vm_plot,recipes/figS3.gp,$(basename $@),$*,$(FS3_D),refdir='$(DATA_DIR)'; snap_ab='$(FS3_SNAP_AB)'; dt2_ab='$(FS3_DT2_AB)')
endif
