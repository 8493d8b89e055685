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
#   over the window (vmanalyze obs mean=1); of <v> over the 10 origins; of
#   k_T1 from 10 blocks of frame intervals (recipes/fig3_sweep.awk).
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
#   rise monotonically above; <v> <= 4e-5 and at most 3 T1s in the window for
#   ab = 1.2-1.8; marginal, bursty flow at 2.0-2.2; sustained flow from 2.4
#   (<v> ~ 2e-3-1.6e-2, k_T1 ~ 1e-4-2e-3); q and s level off at 3.0.  T2
#   extrusions: 0 for ab <= 1, 2-8 per run up to 2.4, 18, 74 and 250 (of 1000)
#   at 2.6, 2.8 and 3.0.
#
# Time: SCALE=paper 2.5-3 min per run on one core (2e6 steps), 16 runs: about
#   45 min with make -j1, 27 min with make -j2 (measured); the analysis of
#   the 16 runs ~20 s.  SCALE=quick: 6 runs of 5e4 steps and the analysis,
#   about 5 s in all.
#
# Outputs
#   $(DATA_DIR)/fig3/sweep.tsv            one row per ab (columns in recipes/fig3_sweep.awk)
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

include recipes/runs.mk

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
FIG3_RUNS := $(foreach ab,$(FIG3_AB),$(RUN_DIR)/fig3/ab$(ab)_s$(FIG3_SEED).h5)

.PHONY: fig3-runs
fig3-runs: $(FIG3_RUNS)

$(RUN_DIR)/fig3/ab%_s$(FIG3_SEED).h5: $(VM_FORCE) | $(RUN_DIR)/relaxed_N$(FIG3_N)_s$(FIG3_SEED).h5 $(VMSIM)
	@mkdir -p $(@D)
	$(call vm_run_or_record_failure,$(VMSIM) init=$(RUN_DIR)/relaxed_N$(FIG3_N)_s$(FIG3_SEED).h5 \
	    alpha=$(call vm_sqrt_neg,$*) beta=$(call vm_sqrt_neg,$*) P0=-0.5 m=-1 $(VM_MODEL) \
	    t_end=$(FIG3_TEND) frame_every=$(FIG3_FRAME) series_every=$(FIG3_SERIES) out=$@ quiet=1)

# ---- analysis: the TSVs behind the figure (committed at SCALE=paper)
FIG3_D := $(DATA_DIR)/fig3
FIG3_SNAP_AB := 0.6 1.6 2.4
FIG3_SWEEP := $(FIG3_D)/sweep.tsv
FIG3_SNAPS := $(foreach ab,$(FIG3_SNAP_AB),$(FIG3_D)/snapshot_ab$(ab).tsv)
FIG3_CENTS := $(foreach ab,$(FIG3_SNAP_AB),$(FIG3_D)/centroids_ab$(ab).tsv)
fig3_DATA := $(FIG3_SWEEP) $(FIG3_SNAPS) $(FIG3_CENTS) $(FIG3_D)/summary.tsv
fig3_TOL :=

.PHONY: fig3 fig3-data
fig3-data: $(fig3_DATA)
fig3: $(FIG_DIR)/fig3.pdf $(FIG_DIR)/fig3.png $(fig3_DATA)

# the run of activity AB
fig3_run = $(RUN_DIR)/fig3/ab$(1)_s$(FIG3_SEED).h5
# shell: print the root attribute NAME of the HDF5 file FILE ($(call fig3_attr,NAME,FILE))
fig3_attr = h5dump -a /$(1) $(2) 2>/dev/null | sed -n 's/^ *(0): //p' | tr -d '"'
# the run parameters recorded in the provenance lines (read back from the first run)
FIG3_PARAM_KEYS := N Ka Kp A0 P0 m tau_q nu dt t1_threshold t1_new_len t2_area align align_weight seed init t_end frame_every series_every

# sweep.tsv: one row per ab (recipes/fig3_sweep.awk lists the columns).  A
# run that failed stands for itself by its RUN.failed, so that the sweep is
# not re-simulated on every make (delete RUN.failed, or FORCE=1, to retry it).
FIG3_RUNS_OR_FAILED = $(foreach r,$(FIG3_RUNS),$(if $(and $(wildcard $(r).failed),$(filter-out 1,$(FORCE))),$(r).failed,$(r)))
$(FIG3_SWEEP): $(call vm_data_deps,$(FIG3_SWEEP),$(FIG3_RUNS_OR_FAILED) $(BIN)/vmanalyze recipes/fig3_sweep.awk)
	@mkdir -p $(@D)
	@echo 'fig3: analysing $(words $(FIG3_AB)) runs -> $@'
	@set -e; t=$@.d; rm -rf $$t; mkdir -p $$t; \
	for r1 in $(FIG3_RUNS); do [ -f $$r1 ] && break; done; \
	{ $(call vm_provenance,Fig. 3(b): activity sweep at P0 = -0.5 (alpha = beta = -sqrt(ab)); steady-state window from t = $(FIG3_FROM) to t_end,recipes/fig3.mk); \
	  printf '# run parameters (root attributes of %s; alpha = beta = -sqrt(ab) per row):' "$$r1"; \
	  for a in $(FIG3_PARAM_KEYS); do printf ' %s=%s' $$a "$$($(call fig3_attr,$$a,$$r1))"; done; echo; \
	  printf '# runs: $(RUN_DIR)/fig3/ab<ab>_s$(FIG3_SEED).h5, all from the relaxed tissue of seed $(FIG3_SEED); vmsim git commit(s):'; \
	  for ab in $(FIG3_AB); do r=$(call fig3_run,$${ab}); [ ! -f $$r ] || echo "$$($(call fig3_attr,git_commit,$$r)) $$ab"; done \
	    | awk '!($$1 in a) { o[++n] = $$1 } { a[$$1] = a[$$1] ($$1 in a && a[$$1] != "" ? "," : "") $$2 } \
	           END { for (i = 1; i <= n; i++) printf " %s (ab = %s)", o[i], a[o[i]]; print "" }'; \
	  echo '# analysis: bin/vmanalyze obs RUN from=$(FIG3_FROM) mean=1 (block standard errors, 10 blocks);' \
	       'velocity RUN from=$(FIG3_FROM) tau=$(FIG3_TAU) (10 origins; v_se over origins);' \
	       't1rate RUN from=$(FIG3_FROM) (k_T1_se: 10 blocks of the series=1 rows);' \
	       'obs RUN from=$(FIG3_TEND) (cells_end: live cells in the last frame)'; \
	  echo '# units: lengths sqrt(A0), time nu/(Ka A0), stresses Ka A0, energy Ka A0^2 (sum over cells),' \
	       'v sqrt(A0) Ka A0/nu, k_T1 per cell per unit time; from, to: window; tau: lag of <v>; N: cells'; \
	  h=1; for ab in $(FIG3_AB); do \
	    r=$(call fig3_run,$${ab}); \
	    if [ -f $$r ]; then \
	      $(BIN)/vmanalyze obs $$r from=$(FIG3_FROM) mean=1 > $$t/obs; \
	      $(BIN)/vmanalyze velocity $$r from=$(FIG3_FROM) tau=$(FIG3_TAU) > $$t/vel; \
	      $(BIN)/vmanalyze t1rate $$r from=$(FIG3_FROM) > $$t/t1; \
	      $(BIN)/vmanalyze t1rate $$r from=$(FIG3_FROM) series=1 > $$t/t1s; \
	      $(BIN)/vmanalyze obs $$r from=$(FIG3_TEND) > $$t/last; \
	      awk -v ab=$$ab -v header=$$h -f recipes/fig3_sweep.awk \
	          $$t/obs $$t/vel $$t/t1 $$t/t1s $$t/last; \
	    elif [ -f $$r.failed ]; then \
	      printf '# ab = %s: the run failed (row of NaN, run_ok = 0): %s\n' $$ab "$$(tr '\n' ' ' < $$r.failed)"; \
	      awk -v ab=$$ab -v header=$$h -v failed=1 -f recipes/fig3_sweep.awk /dev/null; \
	    else echo "fig3: no run $$r (nor $$r.failed)" >&2; exit 1; fi; \
	    h=0; \
	  done; } > $@.tmp
	@rm -rf $@.d
	mv $@.tmp $@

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
	  && awk -f recipes/fig3.awk $(FIG3_SWEEP); } > $@.tmp
	mv $@.tmp $@

FIG3_PLOT_DEPS := $(FIG3_SWEEP) $(FIG3_SNAPS) $(FIG3_CENTS) recipes/fig3.gp recipes/style.gp
$(FIG_DIR)/fig3.pdf: $(FIG3_PLOT_DEPS)
	$(call vm_plot,recipes/fig3.gp,$(basename $@),pdf,$(FIG3_D))
$(FIG_DIR)/fig3.png: $(FIG3_PLOT_DEPS)
	$(call vm_plot,recipes/fig3.gp,$(basename $@),png,$(FIG3_D))
