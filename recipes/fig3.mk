# recipes/fig3.mk - Figure 3: the activity sweep at P0 = -0.5.
#
# Panels
#   (a) snapshots of the last frame at ab = 0.6 (isotropic solid), 1.6 (soft
#       nematic solid) and 2.4 (plastic nematic solid): cells coloured by q_J,
#       directors drawn as sticks of length proportional to q_J
#   (b) q and s (left axis), <v> and k_T1 (right axis, logarithmic) against ab
#
# Parameters: alpha = beta = -sqrt(ab), P0 = -0.5, m = -1, Kp = 0.1,
#   neighbour alignment (area-weighted, see README), dt = 0.02, seed 1,
#   every run starts (init=) from the same relaxed tissue, t = 0 with Q = 0;
#   T2 extrusion of collapsing cells, t2_area = 0.001 (VM_MODEL in
#   recipes/runs.mk; README, "cell collapse").  A run that still fails
#   numerically leaves RUN.failed instead of RUN (recipes/runs.mk); its row
#   of sweep.tsv is NaN with run_ok = 0, the plot marks it with a cross,
#   and summary.tsv lists it (fig3_failed_runs) and leaves it out of every
#   other number.
#   SCALE=paper: N = 1000, t_end = 4e4, ab = 0, 0.2, ..., 3.0 (16 runs),
#                frames every 100, series every 10; steady-state window
#                t in [2e4, 4e4] (200 frame intervals).
#   SCALE=quick: N = 100, t_end = 1000, ab = 0, 0.6, 1.2, 1.6, 2.4, 3.0
#                (6 runs; it holds the three snapshot activities), frames
#                every 20; window t in [500, 1000].
#   <v>: tau = 100 (paper) / 20 (quick), 10 origins t0 evenly spaced in the
#   window (Appendix D).  k_T1 = N_T1 / (window N), N_T1 counted over the
#   whole window.
#   Error bars: standard errors of q, s, ... from 10 contiguous block means
#   over the window; of <v> over the 10 origins; of k_T1 from 10 blocks of
#   frame intervals (all from bin/vmanalyze summary, one call per run).
#
# The sweep is declared once (fig3_AXES, fig3_FIXED, ... below) and made by
#   the template of recipes/sweep.mk: one target per run, named by ab and
#   seed (data/runs/SCALE/fig3/ab2.4_s1.h5, its arguments in .h5.args), one
#   summary row per run (.h5.row), sweep.tsv the rows in grid order (the
#   summary columns of fig3_COLUMNS).  `make -j2` runs and analyses two at a
#   time; a new ab simulates and analyses one run.
#
# Right axis of (b): logarithmic.  <v> and k_T1 differ by about two orders of
#   magnitude where both are finite, and the claim to check is the contrast
#   between "close to 0" (soft solid) and "clearly positive" (plastic solid),
#   which spans several decades: on a linear axis either k_T1 is invisible
#   next to <v> or the soft-solid values are indistinguishable from 0.  The
#   floor is 1e-8, below the k_T1 of a single T1 in the paper-scale window
#   (5e-8); a value below it (k_T1 = 0 when no T1 happened in the window,
#   <v> ~ 1e-19 in a tissue at rest) is drawn as an open down-triangle on the
#   floor.  The thresholds recipes/fig3.awk uses (<v> = 5e-4, the paper's
#   "negligible motion" cut; k_T1 = 1e-5) are drawn as dotted lines.
#
# The paper's claims checked (Sec. III A)
#   - q ~ 0 for ab < 1; q and s rise past ab = 1;
#   - 1 < ab < 2: <v> and k_T1 ~ 0 in the steady state (soft nematic solid);
#   - ab >~ 2: <v> and k_T1 clearly positive (plastic nematic solid).
#   $(DATA_DIR)/fig3/summary.tsv holds the numbers the report quotes
#   (recipes/fig3.awk lists them); paper/src/fig3.md sets them beside the claims.
#   Outcome at SCALE=paper (paper/report.md): q <= 0.11 below ab = 1, q and s
#   rise monotonically above; <v> <= 4e-5 and at most 1 T1 in the window for
#   ab = 1.2-1.8; marginal, bursty flow at 2.0-2.2; sustained flow from 2.4
#   (<v> ~ 1e-3-1.5e-2, k_T1 ~ 7e-5-2e-3); q and s level off at 3.0.  T2
#   extrusions by t = 4e4 (of 1000): 0 for ab <= 1, 2-7 per run up to 2.4, 91
#   and 242 at 2.8 and 3.0 (data/fig3/summary.tsv).  All at dt = 0.02, which
#   is not converged above ab ~ 1.5 (the report's "Time step" section).
#
# Time: SCALE=paper 2.5-3 min per run on one core (2e6 steps), 16 runs: about
#   45 min with make -j1, 27 min with make -j2 (measured); the analysis of
#   the 16 runs ~20 s.  SCALE=quick: 6 runs of 5e4 steps and the analysis,
#   about 5 s in all.
#
# Outputs
#   $(DATA_DIR)/fig3/sweep.tsv            one row per ab: ab alpha run_ok, then fig3_COLUMNS
#                                         (vmanalyze summary --help says what each is)
#   $(DATA_DIR)/fig3/snapshot_abX.tsv     cells as closed polygons: cell x y q theta
#   $(DATA_DIR)/fig3/centroids_abX.tsv    one row per cell: cell x y q theta
#   $(DATA_DIR)/fig3/summary.tsv          key value (recipes/fig3.awk)
#   $(FIG_DIR)/fig3.pdf, fig3.png
#
# Regression tolerance: none (exact).  The runs are deterministic (same
#   binary, parameters and seed give bit-identical trajectories) and the
#   analysis prints fixed digits, so the quick-scale data is reproduced
#   exactly on the machine that made the reference.  A different compiler or
#   libm may change the trajectories (the dynamics are chaotic above ab = 1);
#   regenerate the reference there (make update-reference FIGS=fig3).

include recipes/sweep.mk

FIGURES += fig3
PAPER_SECTIONS += paper/src/fig3.md
PAPER_VALUES += $(DATA_DIR)/fig3/summary.tsv

ifeq ($(SCALE),paper)
  FIG3_N := 1000
  FIG3_TEND := 40000
  FIG3_FRAME := 100
  FIG3_SERIES := 10
  FIG3_FROM := 20000
  FIG3_TAU := 100
  FIG3_AB := 0 0.2 0.4 0.6 0.8 1 1.2 1.4 1.6 1.8 2 2.2 2.4 2.6 2.8 3
else
  FIG3_N := 100
  FIG3_TEND := 1000
  FIG3_FRAME := 20
  FIG3_SERIES := 10
  FIG3_FROM := 500
  FIG3_TAU := 20
  FIG3_AB := 0 0.6 1.2 1.6 2.4 3
endif
FIG3_SEED := 1

# ---- the sweep (recipes/sweep.mk): one run per ab, all from the relaxed
# tissue of seed 1, and one summary row per run
FIG3_D := $(DATA_DIR)/fig3
fig3_AXES := ab=$(call vm_join,$(FIG3_AB))
fig3_NAME := ab seed
fig3_FIXED := N=$(FIG3_N) seed=$(FIG3_SEED) init=relaxed P0=-0.5 m=-1 $(VM_MODEL) \
    t_end=$(FIG3_TEND) frame_every=$(FIG3_FRAME) series_every=$(FIG3_SERIES)
fig3_SUMMARY := from=$(FIG3_FROM) tau=$(FIG3_TAU) velocities=frames
fig3_COLUMNS := q q_se s s_se shape_index shape_index_se tension tension_se dev_sigma_el \
    dev_sigma_el_se energy energy_se cells cells_se cells_end v v_se N_T1 k_T1 k_T1_se from to tau N
fig3_TITLE := Fig. 3(b): activity sweep at P0 = -0.5 (alpha = beta = -sqrt(ab)); steady-state window from t = $(FIG3_FROM) to t_end
fig3_DIR := $(RUN_DIR)/fig3
fig3_TSV := $(FIG3_D)/sweep.tsv
$(call vm_sweep,fig3)

# ---- analysis: the TSVs behind the figure (committed at SCALE=paper)
FIG3_SNAP_AB := 0.6 1.6 2.4
FIG3_SWEEP := $(FIG3_D)/sweep.tsv
FIG3_SNAPS := $(foreach ab,$(FIG3_SNAP_AB),$(FIG3_D)/snapshot_ab$(ab).tsv)
FIG3_CENTS := $(foreach ab,$(FIG3_SNAP_AB),$(FIG3_D)/centroids_ab$(ab).tsv)
fig3_DATA := $(FIG3_SWEEP) $(FIG3_SNAPS) $(FIG3_CENTS) $(FIG3_D)/summary.tsv
fig3_TOL :=

.PHONY: fig3
fig3-data: $(fig3_DATA)
fig3: $(FIG_DIR)/fig3.pdf $(FIG_DIR)/fig3.png $(fig3_DATA)

# the run of activity AB
fig3_run = $(RUN_DIR)/fig3/ab$(1)_s$(FIG3_SEED).h5

# snapshot_abX.tsv: the last frame of the run at ab = X, each cell a closed
# polygon with its q_J (panel a); centroids_abX.tsv: one row per cell at its
# centroid with q_J and the director angle theta (the sticks of panel a)
$(FIG3_SNAPS): $(FIG3_D)/snapshot_ab%.tsv: $$(call vm_data_deps,$$@,$$(call fig3_run,$$*) $(BIN)/vmanalyze)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 3(a): cells of the last frame at ab = $*,recipes/fig3.mk) \
	  && $(BIN)/vmanalyze snapshot $(call fig3_run,$*) frame=-1; } > $@.tmp
	mv $@.tmp $@
$(FIG3_CENTS): $(FIG3_D)/centroids_ab%.tsv: $$(call vm_data_deps,$$@,$$(call fig3_run,$$*) $(BIN)/vmanalyze)
	@mkdir -p $(@D)
	{ $(call vm_provenance,Fig. 3(a): cell centroids and directors of the last frame at ab = $*,recipes/fig3.mk) \
	  && $(BIN)/vmanalyze snapshot $(call fig3_run,$*) frame=-1 centroids=1; } > $@.tmp
	mv $@.tmp $@

$(FIG3_D)/summary.tsv: $(call vm_data_deps,$(FIG3_D)/summary.tsv,$(FIG3_SWEEP) recipes/fig3.awk)
	{ $(call vm_provenance,Fig. 3: numbers quoted by the report (recipes/fig3.awk),recipes/fig3.mk) \
	  && awk -v v_thr=$(VM_V_MIN) -v kT1_thr=$(VM_KT1_MIN) -f recipes/fig3.awk $(FIG3_SWEEP); } > $@.tmp
	mv $@.tmp $@

FIG3_PLOT_DEPS := $(FIG3_SWEEP) $(FIG3_SNAPS) $(FIG3_CENTS) recipes/fig3.gp recipes/style.gp
$(FIG_DIR)/fig3.pdf: $(FIG3_PLOT_DEPS)
	$(call vm_plot,recipes/fig3.gp,$(basename $@),pdf,$(FIG3_D))
$(FIG_DIR)/fig3.png: $(FIG3_PLOT_DEPS)
	$(call vm_plot,recipes/fig3.gp,$(basename $@),png,$(FIG3_D))
